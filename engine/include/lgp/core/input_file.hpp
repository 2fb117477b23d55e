#pragma once
// Reading an input file (a scene, a domain, a problem) with the checks every reader shares: the
// path names a regular file (not a directory, a FIFO or a device, which are named as such and
// never opened), the file is no larger than the reader's limit, and its bytes are text. Errors
// are lgp::InputError naming the file; no raw bytes of the input ever reach a message.

#include <cstddef>
#include <string>
#include <string_view>

namespace lgp {

/// What `path` is when it is not a regular file, for messages: "does not exist", "is a
/// directory", "is a FIFO (named pipe), not a regular file", ...; "" for a regular file.
/// Symbolic links are followed.
std::string describeNonRegularFile(const std::string& path);

/// Throws InputError(path, field) unless `path` is a regular file: "'<what>' <path> is a
/// directory" and so on, `what` naming the role ("the domain file"), `hint` appended to the
/// "does not exist" case (e.g. where relative paths start).
void requireRegularFile(const std::string& path, const std::string& what,
                        const std::string& hint = "");

/// Reads a whole regular file of at most `maxBytes` bytes; throws InputError naming the file
/// when it is not a regular file (requireRegularFile), is larger ("the file is 80 MB; the limit
/// is 16 MB"), cannot be read, or is not text (checkText).
std::string readTextFile(const std::string& path, std::size_t maxBytes, const std::string& what);

/// Throws InputError(file) when `text` is longer than `maxBytes` or holds a byte that no text
/// file has: NUL or another control character but tab, line feed, carriage return and form
/// feed ("is not a text file (byte 0x00 at offset 7)").
void checkText(std::string_view text, const std::string& file, std::size_t maxBytes);

/// A size for messages: "812 bytes", "80 KB", "16 MB" (1 KB = 1024 bytes, rounded down).
std::string formatBytes(std::size_t bytes);

/// "the file is 80 MB; the limit is 16 MB" (exact byte counts where the rounded sizes are equal).
std::string tooLargeMessage(std::size_t bytes, std::size_t maxBytes);

/// `s` as it may appear in a message: printable ASCII kept, other bytes as \xNN, cut to
/// `maxChars` characters with "..." appended when longer.
std::string printable(std::string_view s, std::size_t maxChars = 40);

}  // namespace lgp

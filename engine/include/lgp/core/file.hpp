#pragma once
// Atomic file output: write to a temporary name beside the target, then rename, so a failed
// run never leaves a half-written file.

#include <string>

namespace lgp {

/// Writes `contents` to `path` atomically. Throws InputError (field "output") if the
/// directory is not writable.
void writeFileAtomic(const std::string& path, const std::string& contents);

/// Checks, before any work, that `file` could be written later (by writeFileAtomic): throws
/// InputError (field `flag`, e.g. "--json", the message naming `file`) when it is a directory, a
/// device, FIFO or socket, an existing file that is not writable, or when its directory does not
/// exist or is not writable. Nothing for "". Every output file flag of `lgp` and `lgp-workbench`
/// goes through this one check.
void checkOutputFile(const std::string& file, const std::string& flag);

/// Whether checkOutputDir accepts a directory that does not exist yet (it is created later).
enum class MissingDir { kReject, kCreate };

/// The same check for an output directory (`--frames DIR`, `--export DIR`): throws InputError
/// (field `flag`) when `dir` exists and is not a directory, is not writable, or is missing (with
/// kCreate: its parent is missing or not writable). Nothing for "".
void checkOutputDir(const std::string& dir, const std::string& flag, MissingDir missing);

/// Reads a whole file; throws InputError naming the file if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace lgp

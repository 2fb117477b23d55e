#pragma once
// Atomic file output: write to a temporary name beside the target, then rename, so a failed
// run never leaves a half-written file.

#include <string>

namespace lgp {

/// Writes `contents` to `path` atomically. Throws InputError (field "output") if the
/// directory is not writable.
void writeFileAtomic(const std::string& path, const std::string& contents);

/// Checks, before any work, that `file` could be written later: throws InputError (field `flag`,
/// e.g. "--json") when its directory does not exist or is not writable. Nothing for "".
void checkOutputDirectory(const std::string& file, const std::string& flag);

/// Reads a whole file; throws InputError naming the file if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace lgp

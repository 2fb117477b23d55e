#pragma once
// Atomic file output: write to a temporary name beside the target, then rename, so a failed
// run never leaves a half-written file.

#include <string>

namespace lgp {

/// Writes `contents` to `path` atomically, the one writer of every output file: into
/// "<path>.tmp.<pid>" (registered with TempFileGuard while it exists), every write checked,
/// fsync'ed, closed (checked), then renamed over `path`. On any failure the temporary file is
/// removed, `path` is left as it was, and InputError (field "output") says why ("write failed:
/// No space left on device").
void writeFileAtomic(const std::string& path, const std::string& contents);

/// Registers a temporary file for removal should the process end on a signal
/// (signals::installTerminationHandlers) while the guard lives; the guard does not remove the
/// file itself. At most 32 at a time (further ones are not registered).
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::string& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

 private:
  int slot_ = -1;
};

/// Unlinks every registered temporary file; async-signal-safe (the signal handlers call it).
void removeRegisteredTempFiles() noexcept;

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

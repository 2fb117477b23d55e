#pragma once
// SIGINT and SIGTERM for the command-line tools (docs/reliability.md, "Signals"). The handlers
// never leave a temporary file behind: every file being written (writeFileAtomic, the video
// writer) is registered (TempFileGuard) and unlinked before the process exits on a signal.
// A tool with something worth keeping (lgp plan: the best plan so far) asks for a graceful
// stop: the first signal only sets its flag, the tool finishes, writes, and exits 130 (143 for
// SIGTERM); a second signal exits at once.

#include <atomic>
#include <string>

namespace lgp::signals {

/// Installs the handlers of SIGINT and SIGTERM (once per process; later calls do nothing):
/// without a graceful stop, a signal removes the registered temporary files and exits with
/// 128 + the signal's number, as the default action's status reads in a shell.
void installTerminationHandlers();

/// From now on the first SIGINT or SIGTERM sets `*flag` (lock-free, set from the handler) and
/// prints one line saying so; the second exits at once as above. Null: back to exiting at once.
/// `flag` must outlive the process's handlers or be reset with null.
void setGracefulStop(std::atomic<bool>* flag);

/// The first signal received (SIGINT, SIGTERM), 0 if none.
int received();
/// "SIGINT", "SIGTERM" ("" for 0).
std::string name(int signal);
/// 128 + signal: the exit status a tool returns after a graceful stop.
inline int exitStatus(int signal) { return 128 + signal; }

}  // namespace lgp::signals

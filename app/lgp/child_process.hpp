#pragma once
// Running a command as a child process with a time limit (what `lgp soak` does with `lgp gen`
// and `lgp plan`): a crash, a signal or a hang of the child is a result, never a crash of the
// parent.

#include <string>
#include <vector>

namespace lgp::app {

struct ChildResult {
  bool started = false;   // false: the process could not be spawned (see error)
  bool timedOut = false;  // killed with SIGKILL after the time limit
  int exitCode = -1;      // the exit status when it exited normally, else -1
  int signal = 0;         // the signal that ended it (SIGKILL after a time out), else 0
  double seconds = 0.0;   // wall time from spawn to reap
  std::string error;      // why it did not start ("" when started)

  bool exited() const { return exitCode >= 0; }
  /// "exit 0", "signal 11 (Segmentation fault)", "timed out after 60 s", "not started: ...".
  std::string describe() const;
};

/// Runs argv[0] (an absolute path, not searched in PATH) with argv and the parent's environment
/// in `workingDirectory`, stdout and stderr both written to `outputFile` (relative to that
/// directory; created or truncated), and waits for it at most `timeoutSeconds` (> 0) before
/// killing it with SIGKILL.
ChildResult runChild(const std::vector<std::string>& argv, const std::string& workingDirectory,
                     const std::string& outputFile, double timeoutSeconds);

}  // namespace lgp::app

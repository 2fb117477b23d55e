#include "lgp/core/signals.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

#include "lgp/core/file.hpp"

namespace lgp::signals {
namespace {

std::atomic<std::atomic<bool>*> gGraceful{nullptr};
std::atomic<int> gReceived{0};
std::atomic<bool> gInstalled{false};

void say(const char* text) {
  // write(2) is async-signal-safe; a failed write has nowhere to be reported.
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

void onSignal(int sig) {
  int none = 0;
  const bool first = gReceived.compare_exchange_strong(none, sig);
  std::atomic<bool>* flag = gGraceful.load();
  if (first && flag) {
    flag->store(true);
    say(sig == SIGTERM
            ? "\nlgp: SIGTERM: stopping; the result so far is kept (again to quit now)\n"
            : "\nlgp: SIGINT: stopping; the result so far is kept (again to quit now)\n");
    return;
  }
  removeRegisteredTempFiles();
  ::_exit(128 + sig);
}

}  // namespace

void installTerminationHandlers() {
  if (gInstalled.exchange(true)) return;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

void setGracefulStop(std::atomic<bool>* flag) { gGraceful.store(flag); }

int received() { return gReceived.load(); }

std::string name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return signal == 0 ? "" : "signal " + std::to_string(signal);
}

}  // namespace lgp::signals

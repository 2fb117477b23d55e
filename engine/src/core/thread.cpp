#include "lgp/core/thread.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>

namespace lgp {
namespace {

id_t threadId() { return static_cast<id_t>(::syscall(SYS_gettid)); }

}  // namespace

int threadNice() {
  errno = 0;
  const int n = ::getpriority(PRIO_PROCESS, threadId());
  return errno != 0 ? 0 : n;
}

bool setThreadNice(int nice) {
  if (nice <= threadNice()) return true;
  return ::setpriority(PRIO_PROCESS, threadId(), nice) == 0;
}

}  // namespace lgp

#include "lgp/core/memory.hpp"

#include <cstddef>  // defines __GLIBC__ (through <features.h>) where it applies

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace lgp {

bool keepFreedMemory() {
#if defined(__GLIBC__)
  constexpr int kMmapThreshold = 32 << 20;   // glibc's upper limit on 64-bit systems
  constexpr int kTrimThreshold = 256 << 20;  // free heap kept before trimming
  return mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1 &&
         mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
#else
  return false;
#endif
}

}  // namespace lgp

#include "memory_policy.hpp"

#include <cstdlib>  // defines __GLIBC__ where glibc is the C library

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace app {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  // Fixed thresholds also switch off glibc's dynamic adjustment, so that
  // timings do not depend on what the process happened to free before.
  // 32 MiB is the largest mmap threshold glibc accepts: blocks above it
  // (meshes of millions of faces) still come and go by mmap.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
#endif
}

}  // namespace app

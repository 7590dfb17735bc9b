#include "reference/factorization_workspace.h"

#include <malloc.h>

#include <mutex>

namespace gsph::reference {

void keep_factorization_workspace_in_heap() {
  static std::once_flag once;
  std::call_once(once, [] {
    constexpr int kLargestHeapBlock = 32 << 20;  // glibc's ceiling for the mmap threshold (64-bit)
    mallopt(M_MMAP_THRESHOLD, kLargestHeapBlock);
    mallopt(M_TRIM_THRESHOLD, 4 * kLargestHeapBlock);
  });
}

}  // namespace gsph::reference

#include "rl/allocator.h"

#include <malloc.h>

namespace mtc::rl {

void reuse_large_allocations() {
  // 32 MiB is glibc's largest mmap threshold on 64-bit; the largest per-minibatch tensor
  // (the 3872 x 256 layer's gradient) is 4 MiB. Setting the threshold also stops glibc's
  // dynamic adjustment, and a high trim threshold keeps the heap's top from shrinking.
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    return true;
  }();
  (void)done;
}

}  // namespace mtc::rl

#pragma once
// glibc's allocator settings for the trainer.

namespace mtc::rl {

// Keeps freed blocks of up to 32 MiB in the heap instead of returning them to the kernel.
// libtorch allocates every gradient, activation and Adam temporary afresh per minibatch;
// those of more than glibc's mmap threshold (128 KiB at first) are mmap'ed and unmapped
// each time, so every minibatch page-faults and zeroes megabytes again: that made the
// fp32 update 2.7x slower (bench/results/amd-epyc-2cpu/train.csv). Process-wide and
// idempotent; changes where memory comes from, never a result.
void reuse_large_allocations();

}  // namespace mtc::rl

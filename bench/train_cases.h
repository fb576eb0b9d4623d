#pragma once
namespace mtc::bench {
// PPO update throughput (forward + backward + Adam, minibatch 128, 2 threads) for 1, 5 and
// 15 stacked frames: libtorch's plain fp32 path (the baseline) beside mtc's sharded fp32
// and bf16 updates, in one process.
void register_train_cases();
}  // namespace mtc::bench

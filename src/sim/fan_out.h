#pragma once
// The one fan-out of short parallel work: fn(t) for t = 0 .. width - 1, t = 0 on the calling
// thread, the others on threads started for the call and joined before it returns. Used by the
// PPO shards (rl/ppo.cpp), the fused optimizer step (rl/shard_adam.cpp) and `mtc baseline`'s
// settings. (env::VecEnv keeps persistent workers instead: it fans out every simulation step,
// where starting threads would cost more than the step.) Which thread runs which t never
// changes a result: callers split their work by t, not by thread.
#include <thread>
#include <vector>

namespace mtc::sim {

template <class Fn>
void fan_out(int width, const Fn& fn) {
  std::vector<std::thread> threads;
  for (int t = 1; t < width; ++t) threads.emplace_back([&fn, t] { fn(t); });
  fn(0);
  for (std::thread& th : threads) th.join();
}

}  // namespace mtc::sim

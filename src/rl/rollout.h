#pragma once
// Rollouts: the policy acts in every env of a VecEnv at once (one batched forward pass per
// step, in InferenceMode), and the steps go into a SampleBatch. Action noise is
// counter-based (seed, iteration, step, env, slot), so a rollout is a pure function of the
// weights, the seed and the iteration, whatever the thread count.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "env/vec_env.h"
#include "rl/networks.h"
#include "rl/sample_batch.h"

namespace mtc::rl {

struct RolloutStats {
  std::vector<env::FinishedEpisode> episodes;  // finished during this rollout
  int64_t env_steps = 0;
};

class Rollout {
 public:
  // action_low/high: the env's action bounds; samples in [-1, 1] map linearly onto them.
  Rollout(env::VecEnv& vec, ActorCritic model, double action_low, double action_high,
          uint64_t seed);

  // Resets every env into episode `first_episode` of its own seed stream (so an
  // iteration's data depends only on the iteration, not on what ran before), then runs
  // `steps` steps of every env.
  void collect(int64_t steps, uint64_t iteration, int64_t first_episode, bool deterministic,
               SampleBatch& out, RolloutStats& stats);

  // Policy outputs for the current observations (used by collect and evaluation).
  // Writes env actions [N, A] in the env's units; raw samples, dist inputs, logp and values
  // into the given buffers when they are not null.
  void act(uint64_t noise_key, bool deterministic, float* env_actions, float* raw, float* dist,
           float* logp, float* values);

  const env::Batch& batch() const { return batch_; }

  // Horizon truncations bootstrap from the value of the state the last action was taken in,
  // instead of ending the return there as FLOW + RLlib did. The horizon is not part of the
  // task and not in the observation, so without it the value targets depend on the unseen
  // time left (Pardo et al. 2018, "Time limits in reinforcement learning"). Crashes still
  // end the return.
  void set_bootstrap_horizon(bool on) { bootstrap_horizon_ = on; }

 private:
  torch::Tensor input();  // the current observations as the network's input

  env::VecEnv& vec_;
  ActorCritic model_;
  double low_, high_;
  uint64_t seed_;
  bool bootstrap_horizon_ = false;
  int64_t n_, a_dim_;
  std::vector<uint8_t> images_, terminated_, truncated_;
  std::vector<float> vectors_, rewards_, env_actions_, raw_, dist_, logp_, values_;
  std::vector<float> input_;
  env::Batch batch_;
};

}  // namespace mtc::rl

#pragma once
// Rollouts: the policy acts in every env of a VecEnv at once (one batched forward pass per
// step, in InferenceMode), and the steps go into a SampleBatch. Action noise is
// counter-based (seed, iteration, step, env, slot), so a rollout is a pure function of the
// weights, the seed and the iteration, whatever the thread count.
#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <tuple>
#include <vector>

#include "env/vec_env.h"
#include "rl/networks.h"
#include "rl/sample_batch.h"

namespace mtc::rl {

struct RolloutStats {
  std::vector<env::FinishedEpisode> episodes;  // finished during this rollout
  std::vector<int64_t> finished_step;          // the step of the rollout each one ended at
  int64_t env_steps = 0;
};

class Rollout {
 public:
  // action_low/high: the env's action bounds; samples in [-1, 1] map linearly onto them.
  // first_env: the index of vec's first env among the run's total_envs (a process's slice
  // of them, docs/distributed.md), so that its action noise is that env's. blocks
  // (train.rollout_blocks): the forward passes run over blocks [b E / blocks, (b + 1) E /
  // blocks) of the E = total_envs envs, one pass each; vec's envs must be whole blocks.
  // precise_state: image envs also write their precise state into the batch's vectors (a
  // precise critic's input does that anyway; distillation's teacher reads it).
  Rollout(env::VecEnv& vec, ActorCritic model, double action_low, double action_high, uint64_t seed,
          int64_t first_env = 0, int64_t total_envs = 0, int blocks = 1,
          bool precise_state = false);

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
  torch::Tensor input();         // the current observations as the network's input
  torch::Tensor critic_input();  // the value network's: input(), or the precise state
  // The policy's (mean, log-std) and the value of x's rows, block by block.
  std::pair<torch::Tensor, torch::Tensor> policy(const torch::Tensor& x);
  torch::Tensor value(const torch::Tensor& x);
  std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> policy_and_value(const torch::Tensor& x);
  // f's outputs over x: in one pass with one block, else block by block, each output joined.
  std::vector<torch::Tensor> by_blocks(
      const torch::Tensor& x,
      const std::function<std::vector<torch::Tensor>(const torch::Tensor&)>& f) const;

  env::VecEnv& vec_;
  ActorCritic model_;
  double low_, high_;
  uint64_t seed_;
  int64_t first_env_;
  std::vector<std::pair<int64_t, int64_t>> blocks_;  // (first row, rows) of each forward pass
  bool bootstrap_horizon_ = false;
  int64_t n_, a_dim_;
  std::vector<uint8_t> images_, terminated_, truncated_;
  std::vector<float> vectors_, rewards_, env_actions_, raw_, dist_, logp_, values_;
  std::vector<float> input_;
  env::Batch batch_;
};

}  // namespace mtc::rl

#pragma once
// Checkpoints: weights, Adam state, the KL coefficient and the counters, in one libtorch
// archive written to a temporary file and renamed, so a run killed at any moment leaves
// the previous checkpoint intact. Nothing else is needed to resume bit-exactly: rollout
// noise and minibatch shuffles are counter-based (seed, iteration).
#include <cstdint>
#include <string>

#include "rl/ppo.h"

namespace mtc::rl {

struct CheckpointMeta {
  int64_t iteration = 0;  // iterations completed
  int64_t env_steps = 0;  // RL steps sampled so far
  double wall_s = 0.0;    // training seconds so far (across resumes)
};

void save_checkpoint(const std::string& path, Ppo& ppo, const CheckpointMeta& meta);
// Throws std::runtime_error naming the path when it is missing or does not fit the model.
CheckpointMeta load_checkpoint(const std::string& path, Ppo& ppo);
// Loads only the weights (evaluation).
CheckpointMeta load_weights(const std::string& path, ActorCritic& model);

// FNV-1a over every parameter's bytes, in registration order: equal weights, equal digest.
std::string weights_digest(ActorCritic& model);

}  // namespace mtc::rl

#pragma once
// Generalised advantage estimation (Schulman et al. 2016) as RLlib computes it for PPO:
// delta_t = r_t + gamma V(s_{t+1}) (1 - done_t) - V(s_t),
// A_t = delta_t + gamma lambda (1 - done_t) A_{t+1}; value targets = A_t + V(s_t).
// Truncated episodes bootstrap from the value of the state they were cut in.
// Torch-free: the trainer calls it on rollout buffers (time-major, one env at a time).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mtc::rl {

struct GaeInput {
  const float* rewards;       // (T)
  const float* values;        // (T) V(s_t)
  const uint8_t* terminated;  // (T) episode ended by a crash: no bootstrap
  const uint8_t* truncated;   // (T) episode cut by the horizon: bootstrap from last_values
  const float* next_values;   // (T) V(s_{t+1}) of the state the step led to (before auto-reset)
  size_t steps;
};

// Writes advantages and value targets (each T floats).
void compute_gae(const GaeInput& in, float gamma, float lambda, float* advantages,
                 float* value_targets);

// Standardises x in place to zero mean and unit std (population), as RLlib does per batch.
void standardize(float* x, size_t n);

}  // namespace mtc::rl

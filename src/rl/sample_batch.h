#pragma once
// One iteration's experience, env-major (sample index = env x steps + t) so that each env's
// steps are contiguous for GAE. Observations stay uint8 for images (84x84 per channel) and
// are converted per minibatch; every buffer is sized once and reused across iterations.
#include <cstdint>
#include <vector>

namespace mtc::rl {

struct SampleBatch {
  int64_t envs = 0, steps = 0;  // size() = envs x steps
  int64_t image_bytes = 0;      // per sample (0 for vector observations)
  int64_t vector_dim = 0;       // per sample (0 for image observations)
  int64_t action_dim = 0;

  std::vector<uint8_t> images;       // [size, C, 84, 84]
  std::vector<float> vectors;        // [size, D]
  std::vector<float> actions;        // [size, A] raw Gaussian samples (before the squash)
  std::vector<float> dist_inputs;    // [size, 2A] means then log-stds when sampled
  std::vector<float> logp;           // [size]
  std::vector<float> values;         // [size] V(s_t) when sampled
  std::vector<float> rewards;        // [size]
  std::vector<uint8_t> done;         // [size] episode ended (crash or horizon): no bootstrap
  std::vector<uint8_t> cut;          // [size] segment ended mid-episode: bootstrap
  std::vector<float> next_values;    // [size] V(s_{t+1}) where cut
  std::vector<float> advantages;     // [size]
  std::vector<float> value_targets;  // [size]
  // [size, 2A] distillation's targets, the teacher's means then log-stds (rl/teacher.h);
  // empty: PPO's update.
  std::vector<float> teacher_dist;

  int64_t size() const { return envs * steps; }
  void resize(int64_t n_envs, int64_t n_steps, int64_t img_bytes, int64_t vec_dim,
              int64_t act_dim) {
    envs = n_envs, steps = n_steps, image_bytes = img_bytes, vector_dim = vec_dim;
    action_dim = act_dim;
    const auto n = static_cast<size_t>(size());
    images.resize(n * img_bytes);
    vectors.resize(n * vec_dim);
    actions.resize(n * act_dim);
    dist_inputs.resize(n * 2 * act_dim);
    logp.resize(n), values.resize(n), rewards.resize(n), done.resize(n), cut.resize(n);
    next_values.resize(n), advantages.resize(n), value_targets.resize(n);
  }
};

}  // namespace mtc::rl

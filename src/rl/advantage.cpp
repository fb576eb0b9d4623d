#include "rl/advantage.h"

#include <cmath>

namespace mtc::rl {

void compute_gae(const GaeInput& in, float gamma, float lambda, float* advantages,
                 float* value_targets) {
  double next_adv = 0.0;
  for (size_t k = in.steps; k-- > 0;) {
    const bool end = in.terminated[k] || in.truncated[k];
    // A crash has no future; a truncation's future is worth V(s_{t+1}).
    const double bootstrap =
        in.terminated[k] ? 0.0 : gamma * static_cast<double>(in.next_values[k]);
    const double delta = in.rewards[k] + bootstrap - in.values[k];
    const double adv = delta + (end ? 0.0 : gamma * lambda * next_adv);
    advantages[k] = static_cast<float>(adv);
    value_targets[k] = static_cast<float>(adv + in.values[k]);
    next_adv = adv;
  }
}

void standardize(float* x, size_t n) {
  if (n == 0) return;
  double mean = 0.0;
  for (size_t k = 0; k < n; ++k) mean += x[k];
  mean /= static_cast<double>(n);
  double var = 0.0;
  for (size_t k = 0; k < n; ++k) var += (x[k] - mean) * (x[k] - mean);
  const double sd = std::sqrt(var / static_cast<double>(n));
  for (size_t k = 0; k < n; ++k) x[k] = static_cast<float>((x[k] - mean) / (sd + 1e-8));
}

}  // namespace mtc::rl

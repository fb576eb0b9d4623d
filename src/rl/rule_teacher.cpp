#include "rl/rule_teacher.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "env/precise_obs.h"

namespace mtc::rl {

CrossingYieldTeacher::CrossingYieldTeacher(const RunConfig& cfg, int64_t vector_dim,
                                           int64_t action_dim)
    : low_(cfg.env.action_range[0]),
      high_(cfg.env.action_range[1]),
      log_std_(cfg.train.teacher_log_std),
      slots_(action_dim) {
  if (cfg.env.action_kind != "accel") {
    throw std::invalid_argument(
        fmt::format("train.teacher_rule: crossing_yield commands accelerations, this run's "
                    "action.kind is {}",
                    cfg.env.action_kind));
  }
  if (vector_dim != env::kCrossingEgoDim * action_dim) {
    throw std::invalid_argument(fmt::format(
        "train.teacher_rule: crossing_yield needs the ego view ({} floats per slot), the envs "
        "give {} floats for {} slots",
        env::kCrossingEgoDim, vector_dim, action_dim));
  }
  // Full acceleration and braking are the action's bounds.
  rule_.accel_mps2 = std::min(high_, -low_);
}

double CrossingYieldTeacher::action(const float* o) const {
  // The ego floats (env/precise_obs.cpp): [0] v / 30, [1] distance to the crossing / lap,
  // [4] foes within 30 m of it / fleet, [5] a foe still on it, [8] lap / 500 m.
  const double lap = 500.0 * o[8];
  const bool foe = o[4] > 0.0f || o[5] > 0.0f;
  const double a = env::crossing_yield_accel(rule_, 30.0 * o[0], lap * o[1], foe);
  return std::clamp(2.0 * (a - low_) / (high_ - low_) - 1.0, -1.0, 1.0);
}

void CrossingYieldTeacher::label(SampleBatch& b) {
  if (b.vector_dim != env::kCrossingEgoDim * slots_ || b.action_dim != slots_) {
    throw std::logic_error("CrossingYieldTeacher::label: the batch is not the ego view");
  }
  const int64_t n = b.size(), a = slots_;
  b.teacher_dist.resize(static_cast<size_t>(n * 2 * a));
  for (int64_t i = 0; i < n; ++i) {
    const float* v = b.vectors.data() + i * b.vector_dim;
    float* out = b.teacher_dist.data() + i * 2 * a;
    for (int64_t k = 0; k < a; ++k) {
      out[k] = static_cast<float>(action(v + env::kCrossingEgoDim * k));
      out[a + k] = static_cast<float>(log_std_);
    }
  }
}

}  // namespace mtc::rl

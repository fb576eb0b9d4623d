#pragma once
// A hand-written controller as distillation's teacher (train.teacher_rule, issue 13). PPO on
// the figure eight settles at an RV driving like an HV without noise, although a yielding
// rule gains +6.5 to +10.6 %: the gain is convex in how consistently the RV yields, so noise
// around "never yield" barely sees it (results/learning/README.md, "Figure eight, round 2").
// Cloning the rule first (train.teacher_iterations) asks the other half of the question:
// whether PPO keeps, or improves on, a yielding policy it is given.
#include <cstdint>

#include "env/crossing_yield.h"
#include "rl/teacher.h"
#include "rl/train_config.h"

namespace mtc::rl {

// The figure eight's yielding rule (env/crossing_yield.h) read from each slot's ego view
// (observation.precise_layout: ego, env/precise_obs.h): its acceleration as the normalised
// mean, train.teacher_log_std as the log-std.
class CrossingYieldTeacher final : public DistillationTeacher {
 public:
  // vector_dim and action_dim: the envs' precise state and slots; throws unless the state is
  // the ego layout's kCrossingEgoDim floats per slot.
  CrossingYieldTeacher(const RunConfig& cfg, int64_t vector_dim, int64_t action_dim);
  void label(SampleBatch& b) override;

  // The rule's normalised action for one slot's ego floats (kCrossingEgoDim of them).
  double action(const float* ego) const;

 private:
  env::CrossingYield rule_;
  double low_, high_, log_std_;
  int64_t slots_;
};

}  // namespace mtc::rl

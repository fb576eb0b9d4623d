#pragma once
// Distillation's teacher (train.teacher_run, issue 13): a trained precise-state policy that
// labels the states an image policy visits with its own action distribution. From precise
// state PPO converges to the ring's wave-damping behaviour on almost every seed, from
// pixels it does not (results/ring_seeds/README.md); regressing the pixel policy onto the
// precise one asks whether the CNN can represent that behaviour when it is told what to do.
#include <memory>
#include <string>

#include "rl/networks.h"
#include "rl/sample_batch.h"
#include "rl/train_config.h"

namespace mtc::rl {

// What distillation regresses the policy onto: something that labels a batch's states with
// a mean and log-std per slot from their precise state.
class DistillationTeacher {
 public:
  virtual ~DistillationTeacher() = default;
  // Fills b.teacher_dist [size, 2A]: the means, then the log-stds, of every sample.
  virtual void label(SampleBatch& b) = 0;
};

// A trained precise run's policy as the teacher.
class Teacher final : public DistillationTeacher {
 public:
  // run_dir: a precise run of the student's environment; its best.pt (the selected policy),
  // else its checkpoint.pt. vector_dim and action_dim: the student's envs' precise state and
  // slots, which the teacher's network must fit. Throws one line naming the folder.
  Teacher(const std::string& run_dir, const RunConfig& student, int64_t vector_dim,
          int64_t action_dim);

  // Fills b.teacher_dist [size, 2A] with the teacher's means and log-stds on b.vectors (the
  // means clipped to [-1, 1] with the student's train.teacher_clip_means).
  void label(SampleBatch& b) override;

  const std::string& checkpoint() const { return checkpoint_; }
  ActorCritic& model() { return model_; }

 private:
  ActorCritic model_{nullptr};
  std::string checkpoint_;
  bool clip_means_ = false;
};

// The run's teacher: train.teacher_rule's (rl/rule_teacher.h), else train.teacher_run's; null
// for PPO alone.
std::unique_ptr<DistillationTeacher> make_teacher(const RunConfig& cfg, int64_t vector_dim,
                                                  int64_t action_dim);

}  // namespace mtc::rl

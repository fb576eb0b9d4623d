#pragma once
// The deterministic evaluation during training (train.eval_every): mean actions on fixed
// episodes, seeds apart from training's, the same episodes at every evaluation. Its score is
// progress.csv's eval_metric_mean and what best.pt ranks by (train.select_by).
#include <memory>
#include <string>
#include <vector>

#include "env/vec_env.h"
#include "rl/networks.h"
#include "rl/rollout.h"
#include "rl/sample_batch.h"
#include "rl/train_config.h"

namespace mtc::rl {

class TrainingEvaluation {
 public:
  // enabled: false on the ranks that do not evaluate (and when eval_every is 0).
  TrainingEvaluation(const RunConfig& cfg, ActorCritic model, int threads, bool enabled);
  bool enabled() const { return !sets_.empty(); }

  // The score of the current weights. metric: what episodes are scored by (the resolved
  // select_by, or the paper's metric). With grid_min_gain: eval_envs episodes at every
  // setting, each setting's mean by the speed with the waiting vehicles at 0 (the paper's
  // metric where that is not a speed) over all-HV's at that setting, and the lowest of these
  // ratios (1 = all-HV at the worst setting).
  double run(const RunConfig& cfg, const std::string& metric);

 private:
  struct Set {
    std::unique_ptr<env::VecEnv> vec;
    std::unique_ptr<Rollout> rollout;
    std::string metric;   // grid_min_gain: what this setting's episodes are scored by
    double all_hv = 0.0;  // grid_min_gain: all-HV's mean at this setting (else unused)
  };
  std::vector<Set> sets_;
  SampleBatch batch_;
};

}  // namespace mtc::rl

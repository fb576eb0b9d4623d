#include "rl/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "env/baseline.h"
#include "env/env_spec.h"

namespace mtc::rl {
namespace {

constexpr uint64_t kEvalSeedOffset = 1000003;   // the evaluation episodes' seeds
constexpr uint64_t kAllHvSeedOffset = 2000003;  // grid_min_gain: the all-HV reference's
constexpr int32_t kAllHvSeeds = 10;             // episodes per setting of that reference

// What a grid setting's episodes are scored by: the speed counting the waiting vehicles (so
// that holding traffic out does not rank first), or the paper's metric (the bottleneck's
// outflow).
std::string grid_metric(const std::string& paper_metric) {
  return paper_metric == "mean_speed" ? "mean_speed_with_backlog" : paper_metric;
}

double all_hv_mean(const env::BaselineRow& row, const std::string& metric) {
  return metric == "mean_speed_with_backlog" ? row.mean_speed_with_backlog.mean : row.metric.mean;
}

}  // namespace

TrainingEvaluation::TrainingEvaluation(const RunConfig& cfg, ActorCritic model, int threads,
                                       bool enabled) {
  if (!enabled || cfg.train.eval_every <= 0) return;
  const uint64_t seed = static_cast<uint64_t>(cfg.train.seed);
  auto add = [&](const env::EnvConfig& c) {
    Set s;
    s.vec = std::make_unique<env::VecEnv>(c, cfg.train.eval_envs, seed + kEvalSeedOffset, threads);
    s.rollout =
        std::make_unique<Rollout>(*s.vec, model, c.action_range[0], c.action_range[1], seed);
    sets_.push_back(std::move(s));
  };
  if (!selects_over_grid(cfg.train)) {
    env::EnvConfig c = with_standstill_starts(cfg.env, cfg.train, cfg.train.eval_standstill_share);
    c.randomize_network = cfg.train.eval_randomize && cfg.env.randomize_network;
    add(c);
    return;
  }
  const env::EnvironmentSpec& spec = env::environment_spec(cfg.env.env);
  for (const env::BaselineSetting& setting : env::grid_settings(spec.grids.front())) {
    add(env::at_setting(cfg.env, setting));
    env::EnvConfig hv = env::at_setting(cfg.env, setting);
    hv.all_hv = true;
    const env::BaselineRow row =
        env::run_baseline(hv, "eval", setting, kAllHvSeeds, seed + kAllHvSeedOffset);
    sets_.back().metric = grid_metric(row.paper_metric);
    sets_.back().all_hv = all_hv_mean(row, sets_.back().metric);
  }
}

double TrainingEvaluation::run(const RunConfig& cfg, const std::string& metric) {
  const bool grid = selects_over_grid(cfg.train);
  double worst = std::numeric_limits<double>::infinity();
  for (Set& s : sets_) {
    RolloutStats es;
    s.rollout->collect(env::decisions_per_episode(s.vec->env(0).config()), 0, 0, true, batch_, es);
    if (es.episodes.empty()) return NAN;
    double sum = 0.0;
    for (const auto& e : es.episodes) sum += e.metrics.value(grid ? s.metric : metric);
    const double mean = sum / static_cast<double>(es.episodes.size());
    if (!grid) return mean;
    worst = std::min(worst, mean / s.all_hv);
  }
  return worst;
}

}  // namespace mtc::rl

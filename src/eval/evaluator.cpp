// The one libtorch translation unit of the evaluation: the policy and its forward passes.
#include "eval/evaluator.h"

#include <torch/torch.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "env/env_spec.h"
#include "env/vec_env.h"
#include "eval/protocol.h"
#include "rl/checkpoint.h"
#include "rl/networks.h"
#include "rl/rollout.h"

namespace mtc::eval {
namespace fs = std::filesystem;

class Policy {
 public:
  rl::ActorCritic model{nullptr};
  PolicyInfo info;
};

PolicyInfo policy_info(const Policy& p) { return p.info; }

rl::RunConfig load_run(const std::string& run_dir) {
  if (!fs::is_directory(run_dir)) {
    throw std::runtime_error("run folder '" + run_dir + "' does not exist");
  }
  const std::string path = (fs::path(run_dir) / "config.yaml").string();
  if (!fs::exists(path)) {
    throw std::runtime_error("'" + run_dir +
                             "' is not a run folder (no config.yaml; make one with mtc train)");
  }
  return rl::load_run_config(path);
}

std::shared_ptr<const Policy> load_policy(const std::string& run_dir, const rl::RunConfig& cfg,
                                          const std::string& checkpoint) {
  const std::string path = (fs::path(run_dir) / checkpoint).string();
  if (!fs::exists(path)) {
    throw std::runtime_error(
        "run folder '" + run_dir + "' has no " + checkpoint +
        (checkpoint == "checkpoint.pt"
             ? " (training has not finished an iteration)"
             : " (best.pt needs train.eval_every > 0; checkpoint.pt is the last iteration)"));
  }
  const env::Env probe(cfg.env, 0);
  const rl::NetSpec spec =
      rl::net_spec(cfg, probe.image_observation() ? probe.image_bytes() : 0, probe.vector_dim());
  auto p = std::make_shared<Policy>();
  p->model = rl::make_actor_critic(spec, probe.num_slots(), 0);
  // The checkpoint must be this run's: same environment, observation, model and config.
  const rl::CheckpointHeader identity = rl::run_identity(cfg, spec, probe.num_slots(), p->model);
  const rl::CheckpointMeta meta = rl::load_weights(path, p->model, &identity);
  // Sampled actions as the last trained iteration drew them (the mean does not depend on it).
  p->model->set_log_std_max(
      rl::log_std_ceiling(cfg.train, std::max<int64_t>(0, meta.iteration - 1)));
  p->info.model = spec.model;
  p->info.iteration = meta.iteration;
  p->info.env_steps = meta.env_steps;
  p->info.weights_digest = rl::weights_digest(p->model);
  return p;
}

int32_t count_stalled(const std::vector<RolloutResult>& rollouts) {
  int32_t n = 0;
  for (const RolloutResult& r : rollouts) n += r.mean_speed_mps < kStalledMps;
  return n;
}

namespace {

// What the rollouts' first env says about the setting: the metric, the vehicles, the
// network length and the density.
void describe_setting(env::VecEnv& vec, const env::EnvConfig& cfg, EvalResult& r) {
  const scenarios::Scenario& sc = vec.env(0).scenario();
  r.paper_metric = sc.paper_metric;
  r.vehicles = vec.env(0).state().num_active;
  r.network_length_m = sc.loop_length_m > 0        ? sc.loop_length_m
                       : sc.network.routes.empty() ? 0.0
                                                   : sc.network.route_length_m(0);
  // The paper's ring density is 22 / L of the nominal length (the lap is 0.4 m longer:
  // four 0.1 m junction lanes); the figure eight's is 14 / lap.
  const double lap = env::environment_spec(cfg.env).density_of_nominal_length ? cfg.ring_length_m
                                                                              : sc.loop_length_m;
  r.density_veh_per_km = lap > 0 ? density_veh_per_km(r.vehicles, lap) : 0.0;
}

// A finished episode's numbers into its rollout (and the windows into the result).
void record_rollout(const env::FinishedEpisode& f, uint64_t seed, RolloutResult& rr,
                    EvalResult& r) {
  rr.seed = seed;
  rr.metric = f.metrics.paper_value(r.paper_metric);
  rr.mean_speed_mps = f.metrics.mean_speed_mps;
  rr.outflow_vph = f.metrics.outflow_vph;
  rr.episode_return = f.episode_return;
  rr.length = f.length;
  rr.terminated = f.terminated;
  rr.collisions = f.metrics.collisions;
  rr.inserted = f.metrics.inserted;
  rr.backlog = f.metrics.backlog;
  rr.mean_speed_with_backlog_mps = f.metrics.mean_speed_with_backlog_mps;
  rr.stopped = f.metrics.stopped;
  r.speed_window_s = f.metrics.speed_window_s;
  r.outflow_window_s = f.metrics.outflow_window_s;
}

// The moments across the rollouts, the counts summed.
void summarize_rollouts(EvalResult& r) {
  std::vector<double> metric, speed, outflow, ret, backlog, speed_backlog;
  std::vector<std::vector<double>> stopped;
  for (const RolloutResult& rr : r.rollouts) {
    metric.push_back(rr.metric);
    speed.push_back(rr.mean_speed_mps);
    outflow.push_back(rr.outflow_vph);
    ret.push_back(rr.episode_return);
    backlog.push_back(static_cast<double>(rr.backlog));
    speed_backlog.push_back(rr.mean_speed_with_backlog_mps);
    r.terminated += rr.terminated;
    r.collisions += rr.collisions;
    stopped.resize(rr.stopped.size());
    for (size_t k = 0; k < rr.stopped.size(); ++k) stopped[k].push_back(rr.stopped[k].second);
  }
  r.stalled = count_stalled(r.rollouts);
  r.metric = across_rollouts(metric);
  r.mean_speed = across_rollouts(speed);
  r.outflow = across_rollouts(outflow);
  r.episode_return = across_rollouts(ret);
  r.backlog = across_rollouts(backlog);
  r.mean_speed_with_backlog = across_rollouts(speed_backlog);
  if (!r.rollouts.empty()) {
    for (size_t k = 0; k < r.rollouts[0].stopped.size(); ++k) {
      r.stopped.emplace_back(r.rollouts[0].stopped[k].first, across_rollouts(stopped[k]));
    }
  }
}

}  // namespace

EvalResult evaluate(const rl::RunConfig& run, const env::EnvConfig& c, const Policy* policy,
                    const EvalOptions& o) {
  if (o.rollouts < 1) throw std::invalid_argument("evaluation needs at least one rollout");
  at::set_num_threads(1);  // as in training: parallelism comes from the env threads
  env::EnvConfig cfg = rl::with_standstill_starts(c, run.train, o.standstill_start_share);
  if (!policy) cfg.all_hv = true;
  EvalResult r;
  r.env = cfg.env;
  r.observation = cfg.observation;
  r.all_hv = cfg.all_hv;
  r.stochastic = o.stochastic && policy;
  r.rollouts.resize(static_cast<size_t>(o.rollouts));
  const int32_t group = o.one_per_process ? 1 : o.rollouts;
  const int64_t total_steps = cfg.warmup_steps + cfg.horizon_steps;
  for (int32_t g0 = 0; g0 < o.rollouts; g0 += group) {
    const int32_t n = std::min(group, o.rollouts - g0);
    std::vector<uint64_t> seeds;
    for (int32_t i = 0; i < n; ++i) seeds.push_back(rollout_seed(o.seed, g0 + i));
    env::VecEnv vec(cfg, seeds, o.threads);
    RecordingEngine* rec = nullptr;
    for (int32_t i = 0; i < n; ++i) {
      std::unique_ptr<env::Engine> engine = o.engine_factory ? o.engine_factory() : nullptr;
      if (g0 == 0 && i == 0 && (o.record_time_space || o.record_final_frame)) {
        const auto every = std::max<int64_t>(1, std::llround(o.sample_every_s / cfg.dt_s));
        auto wrapped = std::make_unique<RecordingEngine>(std::move(engine), total_steps, every);
        rec = wrapped.get();
        engine = std::move(wrapped);
      }
      if (engine) vec.set_engine(i, std::move(engine));
    }
    const int64_t a_dim = vec.num_slots();
    std::vector<float> actions(static_cast<size_t>(n * a_dim), 0.0f);
    // Without a policy the observations are still written (the env needs somewhere to
    // write them) but nobody reads them.
    std::vector<uint8_t> images;
    std::vector<float> vectors, rewards(n);
    std::vector<uint8_t> term(n), trunc(n);
    env::Batch own;
    std::unique_ptr<rl::Rollout> ro;
    if (policy) {
      ro = std::make_unique<rl::Rollout>(vec, policy->model, cfg.action_range[0],
                                         cfg.action_range[1], rollout_seed(o.seed, -1 - g0));
    } else {
      if (vec.image_observation()) {
        images.resize(static_cast<size_t>(n) * vec.image_bytes());
      } else {
        vectors.resize(static_cast<size_t>(n) * vec.vector_dim());
      }
      own.images = images.empty() ? nullptr : images.data();
      own.vectors = vectors.empty() ? nullptr : vectors.data();
      own.rewards = rewards.data();
      own.terminated = term.data();
      own.truncated = trunc.data();
    }
    const env::Batch& batch = ro ? ro->batch() : own;
    vec.reset(batch);
    if (g0 == 0) describe_setting(vec, cfg, r);
    std::vector<uint8_t> done(n, 0);
    int32_t remaining = n;
    for (uint64_t t = 0; remaining > 0; ++t) {
      if (ro) ro->act(t, !o.stochastic, actions.data(), nullptr, nullptr, nullptr, nullptr);
      vec.step(actions.data(), batch);
      for (env::FinishedEpisode& f : vec.take_finished()) {
        if (done[f.env]) continue;  // a later episode of an env that already finished
        done[f.env] = 1;
        --remaining;
        record_rollout(f, seeds[f.env], r.rollouts[static_cast<size_t>(g0 + f.env)], r);
      }
    }
    if (rec) {
      r.time_space = std::move(rec->samples);
      r.time_space_road_m = rec->road_length_m;
      r.final_frame = std::move(rec->final_frame);
    }
  }
  summarize_rollouts(r);
  return r;
}

}  // namespace mtc::eval

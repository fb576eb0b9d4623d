#include "rl/train_config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "env/env_spec.h"

namespace mtc::rl {

void apply_profile(TrainConfig& t, const std::string& profile) {
  const TrainConfig paper;
  t.profile = profile;
  if (profile == "paper") {
    t.lr = paper.lr, t.sgd_iters = paper.sgd_iters, t.minibatch = paper.minibatch;
    t.episodes_per_batch = paper.episodes_per_batch, t.envs = paper.envs;
    t.kl_coeff = paper.kl_coeff, t.clip = paper.clip, t.eval_every = paper.eval_every;
  } else if (profile == "fast") {
    // Two cores and minutes instead of a cluster and hours: fewer, larger steps. Chosen by
    // the measurements in docs/training.md (5e-4 was unstable on the ring, 2e-4 learned);
    // everything else stays the paper's.
    t.lr = 2e-4;
    t.sgd_iters = 5;
    t.minibatch = 512;
    t.episodes_per_batch = 6;
    t.envs = 6;
    t.eval_every = 2;
  } else {
    throw std::invalid_argument("unknown profile '" + profile + "' (paper or fast)");
  }
}

namespace {

using T = io::ConfigField::Type;

// Appends `train.<key>` fields to a schema.
struct TrainFields {
  std::vector<io::ConfigField>& s;
  void operator()(std::string key, T type, void* target, double lo, double hi, std::string help,
                  std::vector<std::string> choices = {}) const {
    s.push_back({"train." + key, type, target, lo, hi, std::move(choices), std::move(help)});
  }
};

// Distillation into an image policy (issue 13, rl/teacher.h).
void add_distillation_fields(const TrainFields& add, TrainConfig& t) {
  add("teacher_run", T::kText, &t.teacher_run, 0, 0,
      "a precise run's folder: distil its policy into this image policy on the states this one "
      "visits (DAgger) instead of PPO (empty: PPO)");
  add("teacher_obs", T::kChoice, &t.teacher_obs, 0, 0,
      "precise: `mtc reproduce` distils from the precise run of the same environment and seed, "
      "which it trains first (sets teacher_run); none: teacher_run alone decides",
      {"none", "precise"});
  add("teacher_clip_means", T::kBool, &t.teacher_clip_means, 0, 0,
      "distillation's mean targets clipped to [-1, 1], the normalised action range, where a "
      "mean beyond acts as its bound (false: the teacher's means as they are)");
  add("teacher_rule", T::kChoice, &t.teacher_rule, 0, 0,
      "a hand-written teacher instead of a run: crossing_yield (the figure eight's yielding "
      "rule, read from observation.precise_layout ego), for image and precise policies; none: "
      "teacher_run decides",
      {"none", "crossing_yield"});
  add("teacher_log_std", T::kDouble, &t.teacher_log_std, -5, 1,
      "the log-std (normalised action units) a teacher_rule's labels ask for");
  add("teacher_iterations", T::kInt, &t.teacher_iterations, 0, 1e9,
      "distil for the first N iterations only, then PPO from the distilled policy (0: the "
      "whole run distils)");
  add("teacher_lr", T::kDouble, &t.teacher_lr, 0, 1,
      "Adam's learning rate while distilling (0: train.lr)");
}

// The evaluation during training and what best.pt is chosen by.
void add_evaluation_fields(const TrainFields& add, TrainConfig& t) {
  add("eval_every", T::kInt, &t.eval_every, 0, 1e9,
      "deterministic evaluation every N iterations (0: never)");
  add("select_by", T::kChoice, &t.select_by, 0, 0,
      "what the evaluation during training and best.pt rank by: paper (the environment's "
      "metric), mean_speed_with_backlog (waiting vehicles at speed 0), or grid_min_gain "
      "(eval_envs episodes at every setting of the evaluation grid, the worst setting's "
      "metric over all-HV's, waiting vehicles at speed 0; 1 = all-HV)",
      {"paper", "mean_speed_with_backlog", "grid_min_gain"});
  add("eval_envs", T::kInt, &t.eval_envs, 1, 4096, "episodes per evaluation");
  add("eval_randomize", T::kBool, &t.eval_randomize, 0, 0,
      "evaluation networks drawn as in training (same episodes every time) instead of the "
      "evaluation setting");
  add("eval_standstill_share", T::kDouble, &t.eval_standstill_share, 0, 1,
      "share of the evaluation's episodes whose RV is held still at the warm-up's end "
      "(train.standstill_start_s), as training's standstill starts");
  add("keep_eval_checkpoints", T::kBool, &t.keep_eval_checkpoints, 0, 0,
      "keep each evaluated iteration's checkpoint as checkpoints/it<NNNN>.pt");
  add("keep_best", T::kBool, &t.keep_best, 0, 0,
      "write best.pt, the checkpoint of the highest evaluation (false: none, so the selected "
      "policy is the last checkpoint; the evaluations are still logged)");
}

// How the SGD passes compute (the results depend on these, not on --threads).
void add_arithmetic_fields(const TrainFields& add, TrainConfig& t) {
  add("precision", T::kChoice, &t.precision, 0, 0,
      "fp32, or bf16 for the SGD passes (fp32 master weights and Adam; see docs/training.md)",
      {"fp32", "bf16"});
  add("sgd_shards", T::kInt, &t.sgd_shards, 0, 1024,
      "minibatch gradient in this many parts, run in parallel (0: 2 for cnn, 1 for mlp); "
      "results depend on it, not on --threads");
  add("micro_batch", T::kInt, &t.micro_batch, 0, 1e7,
      "each shard's part of a minibatch in forward/backward chunks of at most this many samples, "
      "gradients summed (0: at once); faster for large CNN minibatches, changes rounding");
  add("rollout_blocks", T::kInt, &t.rollout_blocks, 1, 4096,
      "rollout forward passes over this many fixed blocks of envs (1: one pass over all); "
      "results depend on it; N processes need a multiple of N");
  add("channels_last", T::kBool, &t.channels_last, 0, 0,
      "fp32 SGD passes: convolutions in channels-last layout (faster here; changes rounding)");
  add("fused_adam", T::kBool, &t.fused_adam, 0, 0,
      "one fused, threaded pass for gradient sum + Adam + replica copies (false: libtorch's "
      "Adam; same formula, different rounding)");
}

// A rule teacher reads the view its rule is written for; cloning then PPO needs a teacher.
void check_teacher_rule(const RunConfig& r) {
  const TrainConfig& t = r.train;
  if (t.teacher_rule != "none") {
    if (!t.teacher_run.empty() || t.teacher_obs != "none") {
      throw std::invalid_argument(
          "train.teacher_rule and train.teacher_run / teacher_obs both name a teacher: keep one");
    }
    // (env::precise_kind's test, which this parser-only library cannot link.)
    if (env::environment_spec(r.env.env).ego_precise != env::PreciseKind::kCrossingEgo ||
        r.env.precise_layout != "ego") {
      throw std::invalid_argument(
          "train.teacher_rule: crossing_yield reads the figure eight's ego view: use env "
          "figure_eight with observation.precise_layout: ego");
    }
  }
  if (t.teacher_iterations > 0 && t.teacher_rule == "none" && t.teacher_run.empty() &&
      t.teacher_obs == "none") {
    throw std::invalid_argument(
        "train.teacher_iterations needs a teacher (train.teacher_rule, teacher_run or "
        "teacher_obs)");
  }
}
}  // namespace

std::vector<io::ConfigField> train_schema(TrainConfig& t) {
  std::vector<io::ConfigField> s;
  const TrainFields add{s};
  add("profile", T::kChoice, &t.profile, 0, 0, "paper or fast (the values it set are below)",
      {"paper", "fast"});
  add("model", T::kChoice, &t.model, 0, 0, "auto (cnn for images, mlp otherwise), cnn or mlp",
      {"auto", "cnn", "mlp"});
  add("mlp_hidden", T::kInt, &t.mlp_hidden, 1, 65536, "width of the two tanh layers");
  add("gamma", T::kDouble, &t.gamma, 0, 1, "discount");
  add("lambda", T::kDouble, &t.lambda, 0, 1, "GAE lambda");
  add("clip", T::kDouble, &t.clip, 0, 10, "PPO surrogate clip");
  add("vf_clip", T::kDouble, &t.vf_clip, 0, 1e9, "value clip");
  add("vf_coeff", T::kDouble, &t.vf_coeff, 0, 1e9, "value-loss coefficient");
  add("entropy_coeff", T::kDouble, &t.entropy_coeff, -1e9, 1e9, "entropy bonus");
  add("kl_coeff", T::kDouble, &t.kl_coeff, 0, 1e9, "initial adaptive-KL coefficient");
  add("kl_target", T::kDouble, &t.kl_target, 0, 1e9, "KL target");
  add("lr", T::kDouble, &t.lr, 0, 1, "Adam learning rate");
  add("lr_schedule", T::kChoice, &t.lr_schedule, 0, 0,
      "constant (reference) or linear (from lr down to 0 at train.iterations)",
      {"constant", "linear"});
  add("grad_clip", T::kDouble, &t.grad_clip, 0, 1e9,
      "clip each minibatch gradient's global L2 norm to this (0: off, the reference)");
  add("kl_stop", T::kDouble, &t.kl_stop, 0, 1e9,
      "end an iteration's SGD passes once a minibatch's mean KL exceeds this (0: off)");
  add("bootstrap_horizon", T::kBool, &t.bootstrap_horizon, 0, 0,
      "an episode cut by the horizon bootstraps from the value of its last state (false: the "
      "return ends there, as FLOW + RLlib did)");
  add("reward_scale", T::kDouble, &t.reward_scale, 1e-9, 1e9,
      "rewards times this before GAE: value targets of order 1 (1: the reference; reported "
      "rewards stay unscaled)");
  add("free_log_std", T::kBool, &t.free_log_std, 0, 0,
      "policy log-std: a learned vector, the same in every state (false: a network output, "
      "the reference)");
  add("log_std_init", T::kDouble, &t.log_std_init, -20, 2,
      "initial value of the free log-std (normalised action units; 0: std 1)");
  add("policy_mean_init", T::kDouble, &t.policy_mean_init, -1, 1,
      "the policy's initial mean in normalised action units, as its output bias (0: the "
      "reference); with policy_head_init small the same in every state");
  add("policy_head_init", T::kChoice, &t.policy_head_init, 0, 0,
      "CNN policy output layer: xavier (reference) or small (normc 0.01: mean ~0, std ~1)",
      {"xavier", "small"});
  add("shared_trunk", T::kBool, &t.shared_trunk, 0, 0,
      "the value function a linear head on the policy network's trunk, one trunk pass for "
      "both (false: a separate value network, the reference's vf_share_layers False)");
  add("critic_obs", T::kChoice, &t.critic_obs, 0, 0,
      "what the value network sees: same (the policy's observation, the reference) or precise "
      "(image runs: the precise state through an MLP; the policy still sees only pixels)",
      {"same", "precise"});
  add_distillation_fields(add, t);
  add("log_std_min", T::kDouble, &t.log_std_min, -20, 2,
      "floor under the policy's log-std in normalised action units (-20: none)");
  add("std_ceiling_final", T::kDouble, &t.std_ceiling_final, 0, 1,
      "ceiling on the policy's std, falling log-linearly from 1 at the first iteration to this "
      "at the last (normalised action units; 0: none, the reference)");
  add("standstill_start_share", T::kDouble, &t.standstill_start_share, 0, 1,
      "ring: share of training episodes whose RV brakes and holds still for the warm-up's last "
      "standstill_start_s (0: none, the paper; evaluations never)");
  add("standstill_start_s", T::kDouble, &t.standstill_start_s, 1, 10000,
      "how long before the RL period such an RV starts braking (s; a shorter warm-up: from its "
      "start)");
  add("sgd_iters", T::kInt, &t.sgd_iters, 1, 1e6, "SGD passes over the batch per iteration");
  add("minibatch", T::kInt, &t.minibatch, 1, 1e7, "SGD minibatch size");
  add_arithmetic_fields(add, t);
  add("engine", T::kChoice, &t.engine, 0, 0,
      "the rollouts' simulator: native, or sumo (one env, no evaluations during training)",
      {"native", "sumo"});
  add("episodes_per_batch", T::kInt, &t.episodes_per_batch, 1, 1e6, "train batch = horizon x this");
  add("envs", T::kInt, &t.envs, 1, 4096, "rollout environments");
  add("iterations", T::kInt, &t.iterations, 1, 1e9, "training iterations");
  add_evaluation_fields(add, t);
  add("seed", T::kInt, &t.seed, 0, 2147483647, "the run's seed (mtc train --seed)");
  return s;
}

std::vector<io::ConfigField> run_schema(RunConfig& r) {
  std::vector<io::ConfigField> s = env::config_schema(r.env);
  for (auto& f : train_schema(r.train)) s.push_back(std::move(f));
  return s;
}

void check(const RunConfig& r) {
  env::check(r.env);
  const std::string model = resolved_model(r);
  if (model == "cnn" && r.env.observation != "image") {
    throw std::invalid_argument("model 'cnn' needs image observations");
  }
  if (r.train.rollout_blocks > r.train.envs) {
    throw std::invalid_argument("train.rollout_blocks is larger than train.envs");
  }
  if (resolved_shards(r) > r.train.minibatch) {
    throw std::invalid_argument("train.sgd_shards is larger than train.minibatch");
  }
  if (r.train.log_std_init != 0.0 && !r.train.free_log_std) {
    throw std::invalid_argument("train.log_std_init needs train.free_log_std: true");
  }
  for (const auto& [key, share] :
       {std::pair{"standstill_start_share", r.train.standstill_start_share},
        std::pair{"eval_standstill_share", r.train.eval_standstill_share}}) {
    if (share > 0.0 && env::environment_spec(r.env.env).id != scenarios::EnvId::kRing) {
      throw std::invalid_argument(std::string("train.") + key + " is for the ring only");
    }
  }
  if (r.train.critic_obs == "precise" && r.env.observation != "image") {
    throw std::invalid_argument("train.critic_obs: precise is for image observations");
  }
  if ((!r.train.teacher_run.empty() || r.train.teacher_obs != "none" ||
       r.train.teacher_clip_means) &&
      r.env.observation != "image") {
    throw std::invalid_argument("train.teacher_run: distillation is into image policies");
  }
  check_teacher_rule(r);
  if (r.train.critic_obs == "precise" && r.train.shared_trunk) {
    throw std::invalid_argument(
        "train.critic_obs: precise needs a separate value network (train.shared_trunk: false)");
  }
  if (r.train.minibatch > steps_per_env(r) * r.train.envs) {
    throw std::invalid_argument("train.minibatch is larger than the train batch");
  }
}

RunConfig load_run_config(const std::string& path, const std::string& expected_env,
                          const std::string& profile_beneath) {
  const std::string env = env::read_env_name(path, expected_env);
  RunConfig r;
  try {
    r.env = env::default_config(env);
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(path + ": " + e.what());
  }
  // A profile named in the file (or profile_beneath) sets its values first; explicit keys
  // then win.
  io::load_yaml(path, run_schema(r));
  const std::string profile = profile_beneath.empty() ? r.train.profile : profile_beneath;
  RunConfig fresh;
  fresh.env = env::default_config(env);
  apply_profile(fresh.train, profile);
  io::load_yaml(path, run_schema(fresh));
  fresh.train.profile = profile;
  if (fresh.env.env != env) throw io::ConfigError(path + ": 'env' given twice");
  check(fresh);
  return fresh;
}

void apply_run_overrides(RunConfig& r, const std::vector<std::string>& key_values) {
  for (const std::string& kv : key_values) {
    if (kv.rfind("env=", 0) == 0) throw io::ConfigError("--set cannot change the environment");
    io::apply_key_value(kv, run_schema(r));
  }
  check(r);
}

std::string to_yaml(RunConfig r) {
  return io::dump_yaml(run_schema(r), "# mtc run config (resolved): environment and trainer\n");
}

env::EnvConfig with_standstill_starts(env::EnvConfig e, const TrainConfig& t, double share) {
  if (share > 0.0 && env::environment_spec(e.env).id != scenarios::EnvId::kRing) {
    throw std::invalid_argument("standstill starts are for the ring only");
  }
  e.standstill_start_share = share;
  e.standstill_start_s = t.standstill_start_s;
  return e;
}

double scheduled_lr(const TrainConfig& t, int64_t it) {
  if (t.lr_schedule != "linear") return t.lr;
  const double frac = 1.0 - static_cast<double>(it) / std::max(1, t.iterations);
  return t.lr * std::max(0.0, frac);
}

double log_std_ceiling(const TrainConfig& t, int64_t it) {
  if (t.std_ceiling_final <= 0.0) return std::numeric_limits<double>::infinity();
  const double frac =
      t.iterations > 1 ? static_cast<double>(it) / static_cast<double>(t.iterations - 1) : 1.0;
  return std::log(t.std_ceiling_final) * std::clamp(frac, 0.0, 1.0);
}

std::string resolved_model(const RunConfig& r) {
  if (r.train.model != "auto") return r.train.model;
  return r.env.observation == "image" ? "cnn" : "mlp";
}

int resolved_shards(const RunConfig& r) {
  if (r.train.sgd_shards > 0) return r.train.sgd_shards;
  return resolved_model(r) == "cnn" ? 2 : 1;
}

int64_t steps_per_env(const RunConfig& r) {
  const int64_t total =
      static_cast<int64_t>(env::decisions_per_episode(r.env)) * r.train.episodes_per_batch;
  return (total + r.train.envs - 1) / r.train.envs;
}

}  // namespace mtc::rl

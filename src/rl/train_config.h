#pragma once
// The trainer's configuration: PPO as RLlib 1.5 ran it for the reference (paper profile),
// or a documented faster profile for small machines. A run's config is the environment's
// config plus a `train:` section; both are saved resolved into the run folder.
#include <cstdint>
#include <string>
#include <vector>

#include "env/config.h"
#include "io/config.h"

namespace mtc::rl {

struct TrainConfig {
  std::string profile = "paper";  // paper | fast (see apply_profile)
  std::string model = "auto";     // auto (cnn for images, mlp otherwise) | cnn | mlp
  int mlp_hidden = 256;           // MLP 256-256 tanh (the reference's fcnet_hiddens)

  // PPO (RLlib 1.5 defaults and the reference's train.py)
  double gamma = 0.999;
  double lambda = 0.97;
  double clip = 0.3;      // surrogate clip
  double vf_clip = 10.0;  // value clip
  double vf_coeff = 1.0;  // value-loss coefficient
  double entropy_coeff = 0.0;
  double kl_coeff = 0.2;  // initial adaptive-KL coefficient
  double kl_target = 0.02;
  double lr = 5e-5;  // Adam
  // Learning-rate schedule: constant (the reference) or linear from lr to 0 at
  // train.iterations (CleanRL's anneal_lr).
  std::string lr_schedule = "constant";
  // Stability switches for learning's sake (docs/paper-vs-reference.md rows 29-32; all off
  // in the reference, whose RLlib 1.5 PPO had none of them on):
  double grad_clip = 0.0;  // > 0: clip the minibatch gradient's global L2 norm to this
  double kl_stop = 0.0;    // > 0: end an iteration's SGD passes once a minibatch's KL exceeds it
  // Horizon truncations bootstrap from the value function instead of ending the return (FLOW
  // ends an episode at the horizon with done = True, so RLlib did not bootstrap there).
  bool bootstrap_horizon = false;
  // Rewards are multiplied by this before GAE, so the value function fits returns of order 1
  // instead of hundreds (1: the reference; a switch for learning's sake).
  double reward_scale = 1.0;
  bool free_log_std = false;  // the policy's log-std a learned vector, not a network output
  double log_std_init = 0.0;  // its initial value (free_log_std only)
  // The CNN policy's output layer: xavier (the reference) or small (normc 0.01, as RLlib's
  // fully connected nets: initial mean ~0 and std ~1 in every state, for every seed).
  std::string policy_head_init = "xavier";
  // The policy's initial mean in the normalised action units ([-1, 1] maps onto the action
  // range), as the output layer's bias (0: the reference's zero bias). With the small head
  // init the mean starts there in every state: the bottleneck's image policy can then start
  // at a speed cap that does not block the zippers (issue 13).
  double policy_mean_init = 0.0;
  double log_std_min = -20.0;  // floor under the log-std (-20: none)
  // The value function a linear head on the policy network's trunk (RLlib's vf_share_layers
  // True) instead of a separate network (the reference: False). Halves the update's work.
  bool shared_trunk = false;
  // What the value network sees: "same" (the policy's observation, the reference) or
  // "precise" (image runs: the environment's precise state, an MLP; asymmetric actor-critic,
  // Pinto et al. 2018). The value function exists only in training, so the policy still acts
  // from pixels alone; the critic's regression no longer has to be learnt from pixels, and
  // its CNN's forward and backward passes are gone (issue 13).
  std::string critic_obs = "same";
  // Non-empty: distillation instead of PPO (issue 13). The folder of a precise run of the
  // same environment (its best.pt, else checkpoint.pt) is the teacher; each iteration rolls
  // out this run's image policy (DAgger: the states the student visits), labels every state
  // with the teacher's mean and log-std from the precise state, and regresses the policy's
  // outputs onto them (squared error) instead of PPO's surrogate; the value net still trains.
  std::string teacher_run;
  // "precise": `mtc reproduce` trains the precise run of the same environment and training
  // seed first and sets teacher_run to its folder (a recipe cannot know that path); "none":
  // teacher_run alone decides. `mtc train` needs teacher_run given with it.
  std::string teacher_obs = "none";
  // Distillation's mean targets clipped to [-1, 1], the normalised action range: a mean
  // beyond it acts as its bound (actions are clipped), so the squared error need not charge
  // the distance beyond it (issue 13).
  bool teacher_clip_means = false;
  // A hand-written controller as the teacher instead of a trained run (issue 13):
  // "crossing_yield" (the figure eight's yielding rule, env/crossing_yield.h, read from the
  // RV's ego view: observation.precise_layout ego), for image and precise policies alike;
  // "none": teacher_run decides. Its means are the rule's actions, its log-std teacher_log_std.
  std::string teacher_rule = "none";
  double teacher_log_std = -1.0;
  // > 0: only the first N iterations distil, PPO trains from there on, starting from the
  // distilled policy and critic (the KL coefficient back at kl_coeff): cloning then PPO, which
  // separates finding a behaviour from improving on it. 0: the whole run distils.
  int teacher_iterations = 0;
  // > 0: Adam's learning rate while distilling (a regression onto fixed targets takes larger
  // steps than PPO's trust region); 0: train.lr throughout.
  double teacher_lr = 0.0;
  // > 0: a ceiling on the policy's std (normalised action units) that falls log-linearly
  // from 1 at the first iteration to this at the last, so that the late rollouts act about
  // as the mean action will in evaluation (0: none, the reference).
  double std_ceiling_final = 0.0;
  // Ring: the share of training episodes whose RV is made to brake (1 m/s^2) and hold still
  // for the last `standstill_start_s` of the warm-up, so that the RL period starts in the
  // state where the mean action stalled in evaluation (issue 13). Evaluations never do it.
  double standstill_start_share = 0.0;
  double standstill_start_s = 30.0;
  int sgd_iters = 10;  // passes over the batch per iteration
  int minibatch = 128;
  std::string precision =
      "fp32";  // fp32 | bf16: the SGD shards compute in bfloat16 (fp32 master weights)
  // Each minibatch's gradient as this many fixed parts (see ppo.h); 0 = auto: 2 for the CNN
  // (two cores' worth of work), 1 for the MLP (too small to split).
  int sgd_shards = 0;
  // Each shard's part of a minibatch runs forward and backward in chunks of at most this many
  // samples, their gradients summed (0: the whole part at once). The same gradient with a
  // different rounding. Smaller chunks keep the CNN's activations small (bench cases
  // ppo_update/*_mb512*: at minibatch 512 a sample costs 1.4-1.5x what it does in chunks of
  // 64; whether through the caches or rl/allocator.h's 32 MiB threshold was not measured).
  // Results depend on it, not on --threads.
  int micro_batch = 0;
  // The rollouts' policy forward passes run over this many fixed blocks of the envs (1: all
  // envs in one pass). libtorch's result for a row can depend on how many rows a pass has,
  // so a run split over N processes (docs/distributed.md) needs a multiple of N here, and
  // equals the one-process run with the same value.
  int rollout_blocks = 1;
  // fp32 SGD passes run the convolutions channels-last (oneDNN's faster fp32 layout here).
  bool channels_last = true;
  // The optimizer step fused with the shards' gradient sum and the replicas' copies, split
  // across threads (rl/shard_adam.h); false: torch::optim::Adam's own step. Same formula,
  // different rounding.
  bool fused_adam = true;
  std::string engine = "native";  // the rollouts' simulator: native or sumo (mtc train --engine)
  int episodes_per_batch = 10;    // train batch = horizon x this
  int envs = 10;                  // rollout environments (each runs batch/envs steps)
  int iterations = 200;
  // Every this many iterations, one episode per eval env with the policy's mean actions on
  // the environment's evaluation setting (network randomisation off): progress.csv's
  // eval_metric. 0 = never (the reference had no evaluation during training).
  int eval_every = 0;
  // What that evaluation (and so best.pt) ranks by: paper (the environment's reported
  // metric) or mean_speed_with_backlog (vehicles waiting to enter count at speed 0, so a
  // policy that holds traffic out of the network does not rank first; equal on loops), or
  // grid_min_gain (rl/evaluation.h: eval_envs episodes at every setting of the evaluation
  // grid, ranked by the worst setting's ratio to all-HV; eval_randomize and
  // eval_standstill_share do not apply). A policy picked at one setting can be below all-HV
  // at others (merge: results/merge_long/README.md).
  std::string select_by = "paper";
  int eval_envs = 2;  // the reference stopped at 200 training iterations
  // The evaluation's networks: false, the environment's evaluation setting (ring: L = 260);
  // true, drawn per eval env as training draws them (ring: L ~ U{220..270}), the same
  // episodes at every evaluation. best.pt chosen at one setting can be a policy that stalls
  // at others (results/learning/README.md, "Selecting best.pt").
  bool eval_randomize = false;
  // The share of those episodes (by a per-episode draw, the same ones every evaluation)
  // whose RV is held still for the warm-up's last train.standstill_start_s, as training's
  // standstill starts: best.pt then also ranks by whether the mean action drives off again
  // from a stop. A distilled ring student that stalled in some rollouts stopped behind a
  // wave and never restarted; two episodes from a moving start rarely met it (issue 13).
  double eval_standstill_share = 0.0;
  // Keep every evaluated iteration's checkpoint as checkpoints/it<NNNN>.pt (for studies of
  // the selection rule: each can be evaluated afterwards with mtc eval --checkpoint).
  bool keep_eval_checkpoints = false;
  // false: no best.pt, so the run's selected policy (reproduce's, scripts/run.sh's) is its
  // last checkpoint; the evaluations still run and are logged. For distillation, whose
  // checkpoints all score about the same at the one evaluation length (issue 13).
  bool keep_best = true;
  int seed = 0;
};

// Overwrites the PPO values that a profile sets. paper: the reference's values above.
// fast: see docs/training.md (a larger learning rate and smaller batches for two cores).
void apply_profile(TrainConfig& t, const std::string& profile);

// The keys of the `train:` section, bound to t's fields.
std::vector<io::ConfigField> train_schema(TrainConfig& t);

// select_by grid_min_gain: the evaluation during training scores the worst setting of the
// environment's evaluation grid against all-HV (rl/evaluation.h).
inline bool selects_over_grid(const TrainConfig& t) { return t.select_by == "grid_min_gain"; }

struct RunConfig {
  env::EnvConfig env;
  TrainConfig train;
};

// The environment's and the trainer's keys in one schema (for files and --set).
std::vector<io::ConfigField> run_schema(RunConfig& r);

// default config of the file's environment, then the file (env keys and `train:` keys).
// Throws io::ConfigError with file:line:col on problems.
// profile_beneath: a profile applied under the file's keys in place of the one it names
// (`mtc train --profile P --config FILE`: the file's explicit keys win over P's values).
RunConfig load_run_config(const std::string& path, const std::string& expected_env = "",
                          const std::string& profile_beneath = "");
// --set key=value for env or train keys.
void apply_run_overrides(RunConfig& r, const std::vector<std::string>& key_values);
std::string to_yaml(RunConfig r);
void check(const RunConfig& r);

// `e` with standstill starts (the ring only): `share` of its episodes hold the RVs still for
// the warm-up's last t.standstill_start_s. The one way the training envs
// (train.standstill_start_share), the in-training evaluation (train.eval_standstill_share)
// and `mtc eval --standstill-starts` get them. Throws std::invalid_argument off the ring.
env::EnvConfig with_standstill_starts(env::EnvConfig e, const TrainConfig& t, double share);

// The learning rate of iteration `it` (0-based) under train.lr_schedule.
double scheduled_lr(const TrainConfig& t, int64_t it);
// The log-std ceiling of iteration `it` (0-based; train.std_ceiling_final), +inf when off.
double log_std_ceiling(const TrainConfig& t, int64_t it);

// The model a run uses ("cnn" or "mlp") once "auto" is resolved.
std::string resolved_model(const RunConfig& r);
// train.sgd_shards once "auto" (0) is resolved.
int resolved_shards(const RunConfig& r);
// Steps each rollout env runs per iteration: ceil(horizon x episodes_per_batch / envs).
int64_t steps_per_env(const RunConfig& r);

}  // namespace mtc::rl

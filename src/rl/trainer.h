#pragma once
// The training loop: rollout -> GAE -> PPO update -> log -> checkpoint, once per iteration.
// A run folder holds config.yaml (resolved), progress.csv, a TensorBoard event file,
// checkpoint.pt (every iteration, atomically) and summary.json at the end. Iteration k's
// rollout resets every env into episode k x episodes-per-env, so a resumed run repeats
// exactly what an uninterrupted one does.
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "env/engine.h"
#include "rl/train_config.h"

namespace mtc::rl {

struct TrainOptions {
  std::string out;       // run folder
  bool resume = false;   // continue from out/checkpoint.pt with out/config.yaml
  int threads = 1;       // env threads and libtorch threads
  bool progress = true;  // progress bar (terminal) or lines (otherwise) on stderr
  // Makes the simulator named by train.engine when it is not "native" (the trainer does not
  // link SUMO; the command line does). SUMO runs one simulation per process, so training on
  // it needs train.envs = 1 and train.eval_every = 0.
  std::function<std::unique_ptr<env::Engine>()> engine_factory;
};

struct IterationLog {
  int64_t iteration = 0, env_steps = 0, episodes = 0;
  double reward_mean = 0.0, metric_mean = 0.0;  // over episodes finished this iteration
  double kl = 0.0, kl_coeff = 0.0, entropy = 0.0;
  double policy_loss = 0.0, vf_loss = 0.0, total_loss = 0.0;
  double eval_metric = NAN;  // deterministic evaluation (iterations divisible by eval_every)
  double rollout_s = 0.0, update_s = 0.0, samples_per_s = 0.0, wall_s = 0.0;
  int64_t sgd_steps = 0;   // optimizer steps this iteration (fewer when train.kl_stop ended it)
  double lr = 0.0;         // Adam's learning rate this iteration (train.lr_schedule)
  double grad_norm = 0.0;  // largest minibatch gradient norm (measured with train.grad_clip)
};

struct TrainResult {
  int64_t iterations = 0;
  std::string weights_digest;
  IterationLog last;
};

// Trains cfg (ignored with resume: the run folder's config is used, except
// train.iterations which may be raised). Throws with a clear message on a bad folder.
TrainResult train(RunConfig cfg, const TrainOptions& opt);

// The CSV header of progress.csv.
const char* progress_csv_header();

}  // namespace mtc::rl

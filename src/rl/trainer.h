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
#include "rl/process_group.h"
#include "rl/progress_log.h"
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
  // With resume: the config to run given the folder's (rl/run_flags.h, for the CLI).
  std::function<RunConfig(const RunConfig& stored)> resume_config;
  // A distributed run (docs/distributed.md): this process is one rank of `group`. Rank 0
  // does everything above with the folder (lock, config, checkpoints, logs, evaluation)
  // and sends the config and the start state to the others, which touch no file.
  ProcessGroup* group = nullptr;
  // Called half-way through each iteration (after its rollout, before the update) with the
  // iteration's number from 1: the fault-injection tests kill or hang a rank there
  // (apps/mtc/test_hooks.h).
  std::function<void(int64_t iteration)> after_rollout;
};

struct TrainResult {
  int64_t iterations = 0;
  std::string weights_digest;
  IterationLog last;
};

// Trains cfg into opt.out. The folder is locked for the whole run (io/run_lock.h). With
// resume, the folder's config.yaml is the run's config: opt.resume_config decides what the
// resume runs with (its default keeps the stored config and raises train.iterations to
// cfg's), and anything but train.iterations differing from the stored config is refused.
// Every check (lock, config, checkpoint header and checksum, best.json) comes before the
// first write, so a refused run changes nothing on disk. Throws one line naming the file.
TrainResult train(RunConfig cfg, const TrainOptions& opt);

// cfg as train() writes it into the run folder's config.yaml: "auto" choices resolved, so
// that the run does not depend on them.
RunConfig saved_config(RunConfig cfg);

}  // namespace mtc::rl

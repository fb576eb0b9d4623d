// `mtc train <env> --obs image|precise|position`: PPO from the environment's config
// (configs/<env>.yaml) plus the `train:` keys, into a run folder that --resume continues.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "dist_flags.h"
#include "engine_flag.h"
#include "rl/process_group.h"
#include "rl/run_flags.h"
#include "rl/train_config.h"
#include "rl/trainer.h"
#include "scenarios/registry.h"
#include "test_hooks.h"

namespace mtc::app {
namespace {

struct TrainFlags {
  rl::RunFlags run;  // what decides the run's config (rl/run_flags.h)
  int iterations = 0, envs = 0, seed = 0;
  CLI::Option *iterations_opt = nullptr, *envs_opt = nullptr, *seed_opt = nullptr;
  std::string out;
  int threads = 1;
  bool resume = false, quiet = false;
  DistFlags dist;  // distributed training (docs/distributed.md)

  rl::RunFlags given() const {
    rl::RunFlags r = run;
    if (iterations_opt->count()) r.iterations = iterations;
    if (envs_opt->count()) r.envs = envs;
    if (seed_opt->count()) r.seed = seed;
    return r;
  }
};

void run_train(const TrainFlags& f) {
  scenarios::require_environment(f.run.env);
  bool launched = false;
  std::unique_ptr<rl::ProcessGroup> group = join_job(f.dist, &launched);
  if (launched) return;
  const bool lead = !group || group->rank() == 0;
  const rl::RunFlags flags = f.given();
  rl::TrainOptions opt;
  opt.resume = f.resume;
  opt.threads = f.threads;
  opt.progress = !f.quiet && lead;
  opt.group = group.get();
  opt.after_rollout = fault_hook_from_environment(group ? group->rank() : 0);
  rl::RunConfig cfg;
  if (f.resume) {
    if (f.out.empty()) throw std::invalid_argument("--resume needs --out <run folder>");
    opt.out = f.out;
    // Checked here for an early answer, and again by the trainer with the folder locked.
    const std::string stored = f.out + "/config.yaml";
    if (std::filesystem::exists(stored)) {
      cfg = rl::resumed_run_config(rl::load_run_config(stored), flags);
    }
    opt.resume_config = [flags](const rl::RunConfig& s) {
      return rl::resumed_run_config(s, flags);
    };
  } else {
    cfg = rl::new_run_config(flags);
    opt.out = f.out.empty()
                  ? fmt::format("runs/{}-{}-s{}", f.run.env, cfg.env.observation, cfg.train.seed)
                  : f.out;
  }
  const std::string engine = cfg.train.engine;
  if (engine != "native") {
    make_engine(engine).reset();  // fails here, clearly, when SUMO is not built in
    opt.engine_factory = [engine] { return make_engine(engine); };
  }
  rl::TrainResult r;
  run_as_rank(group.get(), [&] { r = rl::train(cfg, opt); });
  if (!lead) return;  // rank 0 speaks for the job
  fmt::print("trained {} iterations into {} (weights {})\n", r.iterations, opt.out,
             r.weights_digest);
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto f = std::make_shared<TrainFlags>();
  auto* cmd = app.add_subcommand(
      "train", "train a PPO policy (progress.csv, TensorBoard events, checkpoints)");
  cmd->add_option("env", f->run.env, "environment (mtc envs lists them)")->required();
  cmd->add_option("--obs", f->run.obs, "observation: image, precise or position (ring)")
      ->check(CLI::IsMember({"image", "precise", "position"}));
  cmd->add_option("--config", f->run.config, "config file (default configs/<env>.yaml)");
  cmd->add_option("--set", f->run.set, "override a key, e.g. --set train.lr=1e-4 (repeatable)");
  cmd->add_option("--profile", f->run.profile, "paper (the reference's PPO values) or fast")
      ->check(CLI::IsMember({"paper", "fast"}));
  f->iterations_opt =
      cmd->add_option("--iterations", f->iterations,
                      "training iterations (paper: 200; on --resume: the new total)")
          ->check(CLI::Range(1, 1000000000));
  f->envs_opt =
      cmd->add_option("--envs", f->envs, "rollout environments")->check(CLI::Range(1, 4096));
  cmd->add_option("--threads", f->threads, "threads for envs and libtorch")
      ->check(CLI::Range(1, 256));
  f->seed_opt = cmd->add_option("--seed", f->seed, "seed (0 to 2147483647)")
                    ->check(CLI::Range(0, 2147483647));
  cmd->add_option("--out", f->out, "run folder (default runs/<env>-<obs>-s<seed>)");
  cmd->add_flag("--resume", f->resume, "continue the run in --out from its last checkpoint");
  cmd->add_flag("--quiet", f->quiet, "no progress output");
  add_dist_flags(cmd, f->dist,
                 "data-parallel, the same weights as one process with the same "
                 "train.sgd_shards");
  add_engine_flag(cmd, f->run.engine);
  cmd->callback([f] { run_train(*f); });
}

}  // namespace mtc::app

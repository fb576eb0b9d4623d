// `mtc train <env> --obs image|precise|position`: PPO from the environment's config
// (configs/<env>.yaml) plus the `train:` keys, into a run folder that --resume continues.
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

#include "commands.h"
#include "engine_flag.h"
#include "rl/train_config.h"
#include "rl/trainer.h"
#include "scenarios/registry.h"

namespace mtc::app {
namespace {

struct TrainFlags {
  std::string env, obs, config, out, profile;
  std::string engine;  // empty: not given (native for a new run; a resumed run keeps its own)
  std::vector<std::string> set;
  int iterations = -1, envs = -1, threads = 1, seed = 0;
  bool resume = false, quiet = false;
};

void run_train(const TrainFlags& f) {
  scenarios::require_environment(f.env);
  rl::RunConfig cfg;
  if (f.resume) {
    if (f.out.empty()) throw std::invalid_argument("--resume needs --out <run folder>");
    cfg.train.iterations = f.iterations;  // may extend the run; the folder's config wins
  } else {
    const std::string path = f.config.empty() ? env::default_config_path(f.env) : f.config;
    cfg = rl::load_run_config(path, f.env);
    if (!f.profile.empty()) rl::apply_profile(cfg.train, f.profile);
    if (!f.obs.empty()) cfg.env.observation = f.obs;
    if (f.iterations > 0) cfg.train.iterations = f.iterations;
    if (f.envs > 0) cfg.train.envs = f.envs;
    cfg.train.seed = f.seed;
    rl::apply_run_overrides(cfg, f.set);
  }
  rl::TrainOptions opt;
  opt.out =
      f.out.empty() ? fmt::format("runs/{}-{}-s{}", f.env, cfg.env.observation, f.seed) : f.out;
  opt.resume = f.resume;
  opt.threads = f.threads;
  opt.progress = !f.quiet;
  // The engine is part of the run (train.engine in config.yaml): a resumed run keeps its own.
  std::string engine;
  if (f.resume && std::filesystem::exists(opt.out + "/config.yaml")) {
    engine = rl::load_run_config(opt.out + "/config.yaml").train.engine;
    if (!f.engine.empty() && f.engine != engine) {
      throw std::invalid_argument("this run trains on the " + engine + " engine, not " + f.engine);
    }
  } else {
    if (!f.engine.empty()) cfg.train.engine = f.engine;  // else the config's (native)
    engine = cfg.train.engine;
  }
  if (engine != "native") {
    make_engine(engine).reset();  // fails here, clearly, when SUMO is not built in
    opt.engine_factory = [engine] { return make_engine(engine); };
  }
  const rl::TrainResult r = rl::train(cfg, opt);
  fmt::print("trained {} iterations into {} (weights {})\n", r.iterations, opt.out,
             r.weights_digest);
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto f = std::make_shared<TrainFlags>();
  auto* cmd = app.add_subcommand(
      "train", "train a PPO policy (progress.csv, TensorBoard events, checkpoints)");
  cmd->add_option("env", f->env, "environment (mtc envs lists them)")->required();
  cmd->add_option("--obs", f->obs, "observation: image, precise or position (ring)")
      ->check(CLI::IsMember({"image", "precise", "position"}));
  cmd->add_option("--config", f->config, "config file (default configs/<env>.yaml)");
  cmd->add_option("--set", f->set, "override a key, e.g. --set train.lr=1e-4 (repeatable)");
  cmd->add_option("--profile", f->profile, "paper (the reference's PPO values) or fast")
      ->check(CLI::IsMember({"paper", "fast"}));
  cmd->add_option("--iterations", f->iterations, "training iterations (paper: 200)");
  cmd->add_option("--envs", f->envs, "rollout environments");
  cmd->add_option("--threads", f->threads, "threads for envs and libtorch")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--seed", f->seed, "seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", f->out, "run folder (default runs/<env>-<obs>-s<seed>)");
  cmd->add_flag("--resume", f->resume, "continue the run in --out from its last checkpoint");
  cmd->add_flag("--quiet", f->quiet, "no progress output");
  add_engine_flag(cmd, f->engine);
  cmd->callback([f] { run_train(*f); });
}

}  // namespace mtc::app

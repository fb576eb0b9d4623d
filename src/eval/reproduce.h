#pragma once
// `mtc reproduce`: trains image and precise (ring: also position-only) policies for the
// chosen environments, evaluates and sweeps them beside the all-HV baseline, draws the
// paper's figures and writes REPORT.md with one table beside the paper's numbers.
// Several training seeds per (env, obs), recipes from configs/recipes, an optional SUMO
// transfer column. Resumable: finished trainings, sweeps and figures are skipped on a rerun.
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "env/engine.h"
#include "eval/results.h"
#include "eval/sweep_figures.h"
#include "rl/process_group.h"
#include "rl/train_config.h"

namespace mtc::eval {

struct ReproduceOptions {
  std::string budget = "quick";  // quick | standard | paper
  std::string out = "results";
  std::vector<std::string> envs;  // empty: all five
  int32_t threads = 1;
  int32_t rollouts = 10;
  bool stochastic = false;  // sample the policies' actions (the reference evaluated so)
  int32_t seeds = 0;        // training seeds 0..seeds-1; 0: the budget's (budget_seeds)
  // SUMO transfer column: each selected policy also evaluated on SUMO at the environment's
  // evaluation setting (eval_sumo.json). -1: the budget's default (on for standard).
  int32_t transfer = -1;
  int32_t transfer_rollouts = 3;
  // Makes a SUMO engine (set by the CLI when this mtc has the backend; null: transfer is
  // skipped with a message).
  std::function<std::unique_ptr<env::Engine>()> sumo_engine;
  int32_t iterations = -1;       // > 0: every run trains this many (smoke runs)
  std::vector<std::string> set;  // --set overrides for every run (smoke runs)
  std::string recipes;           // recipes folder (empty: recipes_dir(), configs/recipes)
  std::string command;           // the command line, for REPORT.md
  // No training or evaluation: the figures and REPORT.md from the files already in the run
  // folders (e.g. after copying in runs trained elsewhere). A missing all-HV evaluation is
  // left out of the figures, not run.
  bool report_only = false;
  // A job of several ranks (mtc reproduce --nproc N, or a launcher): the (env, obs, seed)
  // runs, each trained, evaluated and transferred by whichever rank claims it next
  // (rl/work_queue.h); rank 0 then draws the figures and writes REPORT.md. The run folders
  // must be on a file system every rank sees. Null: one process.
  rl::ProcessGroup* group = nullptr;
  std::function<void(int64_t)> after_rollout;  // every training's (rl::TrainOptions)
};

// Training iterations per environment: quick (sized for two cores with the fast profile),
// standard (the fast profile, longer; tuned by the training experiments), paper (200).
int quick_iterations(const std::string& env, const std::string& obs = "");
int standard_iterations(const std::string& env, const std::string& obs = "");
int budget_iterations(const std::string& budget, const std::string& env,
                      const std::string& obs = "");
// The budget's training profile (paper: paper; quick, standard: fast), default seed count
// (quick 1, standard 3, paper 3) and whether it evaluates on SUMO too (standard).
std::string budget_profile(const std::string& budget);
int budget_seeds(const std::string& budget);
bool budget_transfer(const std::string& budget);
// Observation kinds reproduce trains for env (ring: image, precise, position).
std::vector<std::string> observations_for(const std::string& env);
// The run config reproduce trains (env, obs) with for training seed `seed`: the env's
// config, the budget's profile, its iterations, the recipe file, --iterations, --set; a
// recipe's train.teacher_obs: precise resolved into teacher_run = teacher_dir(o, env, seed).
rl::RunConfig reproduce_run_config(const ReproduceOptions& o, const std::string& env,
                                   const std::string& obs, int seed);
// <out>/runs/<env>-precise-s<seed>: a distilled image run's teacher.
std::filesystem::path teacher_dir(const ReproduceOptions& o, const std::string& env, int seed);
// The checkpoint file of a run folder that reproduce evaluates: best.pt if present.
std::string policy_checkpoint(const std::filesystem::path& run_dir);

void reproduce(const ReproduceOptions& o);

}  // namespace mtc::eval

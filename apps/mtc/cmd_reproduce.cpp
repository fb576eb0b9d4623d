// `mtc reproduce`: the paper's results end to end (train, evaluate, sweep, baselines,
// figures, REPORT.md). Resumable: rerun the same command to continue.
#include <fmt/format.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "dist_flags.h"
#include "engine_flag.h"
#include "eval/reproduce.h"
#include "test_hooks.h"

namespace mtc::app {
namespace {

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (size_t k = 0; k < v.size(); ++k) s += (k ? sep : "") + v[k];
  return s;
}

void run_reproduce(eval::ReproduceOptions o, const DistFlags& dist) {
  bool launched = false;
  const std::unique_ptr<rl::ProcessGroup> group = join_job(dist, &launched);
  if (launched) return;
  o.group = group.get();
  o.after_rollout = fault_hook_from_environment(group ? group->rank() : 0);
  std::string cmd = fmt::format("mtc reproduce --budget {} --out {}", o.budget, o.out);
  if (!o.envs.empty()) cmd += " --envs " + join(o.envs, ",");
  cmd += fmt::format(" --threads {}", o.threads);
  if (o.rollouts != 10) cmd += fmt::format(" --rollouts {}", o.rollouts);
  if (o.stochastic) cmd += " --stochastic";
  if (o.seeds > 0) cmd += fmt::format(" --seeds {}", o.seeds);
  if (o.transfer >= 0) cmd += o.transfer ? " --transfer" : " --no-transfer";
  if (o.transfer_rollouts != 3) cmd += fmt::format(" --transfer-rollouts {}", o.transfer_rollouts);
  if (o.iterations > 0) cmd += fmt::format(" --iterations {}", o.iterations);
  for (const std::string& s : o.set) cmd += " --set " + s;
  if (o.report_only) cmd += " --report-only";
  if (group) cmd += fmt::format(" --nproc {}", group->world());
  o.command = cmd;
  if (sumo_built()) o.sumo_engine = [] { return make_engine("sumo"); };
  run_as_rank(group.get(), [&] { eval::reproduce(o); });
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<eval::ReproduceOptions>();
  auto dist = std::make_shared<DistFlags>();
  auto* cmd = app.add_subcommand(
      "reproduce",
      "train, evaluate and sweep image and precise policies, write figures and REPORT.md");
  cmd->add_option("--budget", o->budget,
                  "quick (fast profile, sized for two cores, 1 seed), standard (fast profile, "
                  "longer, 3 seeds, SUMO transfer) or paper (paper profile, 200 iterations, 3 "
                  "seeds)")
      ->check(CLI::IsMember({"quick", "standard", "paper"}));
  cmd->add_option("--seeds", o->seeds,
                  "training seeds per environment and observation, train.seed 0..N-1 (default: "
                  "quick 1, standard 3, paper 3)")
      ->check(CLI::Range(1, 100));
  auto transfer = std::make_shared<bool>(false), no_transfer = std::make_shared<bool>(false);
  cmd->add_flag("--transfer", *transfer,
                "also evaluate every policy on SUMO at the environment's evaluation setting "
                "(eval_sumo.json; default on for --budget standard)");
  cmd->add_flag("--no-transfer", *no_transfer, "no SUMO transfer evaluation (even for standard)");
  cmd->add_option("--transfer-rollouts", o->transfer_rollouts,
                  "rollouts of each SUMO transfer evaluation")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--out", o->out, "results folder (default results)");
  cmd->add_option("--recipes", o->recipes,
                  "the folder of the <env>-<obs>.yaml training recipes (default configs/recipes; "
                  "a missing file: the paper's config for that run)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--envs", o->envs, "environments, comma separated (default all five)")
      ->delimiter(',');
  cmd->add_option("--threads", o->threads, "threads for envs and libtorch")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--rollouts", o->rollouts, "evaluation rollouts per setting (the paper: 10)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--report-only", o->report_only,
                "train and evaluate nothing: draw the figures and write REPORT.md from the run "
                "folders' files");
  cmd->add_flag("--stochastic", o->stochastic,
                "evaluate with sampled actions, as the reference did (default: policy mean); "
                "a rerun with the other choice redoes the evaluations, not the training");
  // For smoke runs of the pipeline; not part of the paper's protocol.
  cmd->add_option("--iterations", o->iterations, "training iterations of every run (smoke tests)")
      ->check(CLI::Range(1, 1000000000))
      ->group("");
  cmd->add_option("--set", o->set, "config override for every run (smoke tests)")->group("");
  add_dist_flags(cmd, *dist,
                 "the runs spread over them, each trained and evaluated by one; the same "
                 "results as one process");
  cmd->callback([o, dist, transfer, no_transfer] {
    if (*transfer && *no_transfer) throw CLI::ValidationError("--transfer and --no-transfer");
    if (*transfer || *no_transfer) o->transfer = *transfer ? 1 : 0;
    run_reproduce(*o, *dist);
  });
}

}  // namespace mtc::app

// `mtc sweep RUN`: the paper's evaluation grid for the run's environment, the policy and the
// all-HV baseline at every setting (same protocol and seeds), into RUN/sweep.csv, sweep.json
// and a figure (RUN/sweep.png).
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "checkpoint_flag.h"
#include "commands.h"
#include "dist_flags.h"
#include "eval/evaluator.h"
#include "eval/reproduce.h"
#include "eval/results.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "rl/work_queue.h"
#include "seed_flag.h"

namespace mtc::app {
namespace {

struct SweepFlags {
  std::string run, checkpoint = "checkpoint.pt";
  int32_t rollouts = 10, threads = 1;
  uint64_t seed = 0;
  bool stochastic = false;
  DistFlags dist;
};

// This process's share of the sweep (all of it without a job); rank 0 writes the files.
void sweep_ranks_share(const SweepFlags& f, rl::ProcessGroup* group) {
  std::optional<rl::WorkQueue> queue;
  if (group) queue.emplace(group, "sweep");
  const std::string who = group ? fmt::format("rank {}: ", group->rank()) : "";
  const rl::RunConfig cfg = eval::load_run(f.run);
  const auto policy = eval::load_policy(f.run, cfg, f.checkpoint);
  io::ensure_writable_dir(f.run);
  eval::EvalOptions o;
  o.rollouts = f.rollouts;
  o.threads = f.threads;
  o.seed = f.seed;
  o.stochastic = f.stochastic;
  const bool tty = isatty(fileno(stderr)) && !group;  // ranks' lines interleave: no rewriting
  const auto rows = eval::run_sweep(
      cfg, *policy, o,
      [&](size_t k, size_t n, const std::string& l) {
        fmt::print(stderr, "{}{}sweep {} {}/{}: {}{}", tty ? "\r\033[K" : "", who, cfg.env.env,
                   k + 1, n, l, tty ? "" : "\n");
      },
      queue ? &*queue : nullptr);
  if (tty) fmt::print(stderr, "\r\033[K");
  if (group && group->rank() != 0) return;
  nlohmann::json j = {{"run", f.run},
                      {"env", cfg.env.env},
                      {"observation", cfg.env.observation},
                      {"checkpoint", f.checkpoint},
                      {"protocol",
                       {{"rollouts", f.rollouts},
                        {"stochastic", f.stochastic},
                        {"seed", f.seed},
                        {"engine", "native"}}},
                      {"git_rev", io::git_revision()},
                      {"rows", eval::sweep_json(rows)}};
  const std::filesystem::path dir(f.run);
  io::write_file_atomic((dir / "sweep.json").string(), j.dump(2) + "\n");
  io::write_file_atomic((dir / "sweep.csv").string(), eval::sweep_csv(rows));
  std::string warning;
  const std::string png = eval::write_grid_figure(f.run, "sweep_figure", cfg.env.env,
                                                  {{cfg.env.observation, rows}}, &warning);
  if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);
  fmt::print("{}", eval::sweep_table(rows));
  fmt::print("wrote {}/sweep.csv, sweep.json{}\n", f.run, png.empty() ? "" : ", sweep_figure.png");
}

void run_sweep_cmd(const SweepFlags& f) {
  bool launched = false;
  const std::unique_ptr<rl::ProcessGroup> group = join_job(f.dist, &launched);
  if (launched) return;
  // A job of several ranks: the settings spread over them; rank 0 writes the files.
  run_as_rank(group.get(), [&] { sweep_ranks_share(f, group.get()); });
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto f = std::make_shared<SweepFlags>();
  auto* cmd = app.add_subcommand(
      "sweep", "the paper's evaluation grid for a run, beside the all-HV baseline (RUN/sweep.csv)");
  cmd->add_option("run", f->run, "run folder (from mtc train)")->required();
  cmd->add_option("--rollouts", f->rollouts, "rollouts per setting (the paper: 10)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", f->threads, "env threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--seed", f->seed, "evaluation seed")->check(seed_range());
  cmd->add_flag("--stochastic", f->stochastic, "sample actions instead of the policy mean");
  add_checkpoint_flag(cmd, f->checkpoint);
  add_dist_flags(cmd, f->dist, "the settings spread over them; the same files as one process");
  cmd->callback([f] { run_sweep_cmd(*f); });
}

}  // namespace mtc::app

#pragma once
// `mtc reproduce`: trains image and precise (ring: also position-only) policies for the
// chosen environments, evaluates and sweeps them beside the all-HV baseline, draws the
// paper's figures and writes REPORT.md with one table beside the paper's numbers.
// Resumable: finished trainings, sweeps and figures are skipped on a rerun.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "eval/results.h"

namespace mtc::eval {

// One line of a grid figure: a run's (or the all-HV baseline's) metric per setting.
struct GridCurve {
  std::string name;
  std::vector<std::string> labels;
  std::vector<double> x;  // density (ring, figure eight) or the setting's axis value
  std::vector<env::Moments> values;
};

// The curves of sweep.json's "rows" (policy, then all-HV) under `name`.
std::pair<GridCurve, GridCurve> curves_from_sweep(const std::string& name,
                                                  const nlohmann::json& rows);

// The grid figure of an environment: mean speed vs density (ring: Fig. 3 left, figure
// eight: Fig. 4 left), merge bars per inflow pair (Fig. 4 right), bottleneck outflow bars
// (with the paper's numbers beside), intersection speed bars. First curve: all-HV.
std::string write_grid_figure(const std::string& dir, const std::string& stem,
                              const std::string& env, const std::vector<GridCurve>& curves,
                              std::string* warning);
// Convenience for one run's sweep.
std::string write_grid_figure(
    const std::string& dir, const std::string& stem, const std::string& env,
    const std::vector<std::pair<std::string, std::vector<SweepRow>>>& runs, std::string* warning);

// The sweep as a Markdown table (policy, all-HV, gain).
std::string sweep_table(const std::vector<SweepRow>& rows);

struct ReproduceOptions {
  std::string budget = "quick";  // quick | paper
  std::string out = "results";
  std::vector<std::string> envs;  // empty: all five
  int32_t threads = 1;
  int32_t rollouts = 10;
  bool stochastic = false;       // sample the policies' actions (the reference evaluated so)
  int32_t iterations = -1;       // > 0: every run trains this many (smoke runs)
  std::vector<std::string> set;  // --set overrides for every run (smoke runs)
  std::string command;           // the command line, for REPORT.md
};

// The training iterations `budget` gives env (quick: sized for two cores; paper: 200).
int quick_iterations(const std::string& env);
// Config overrides a reproduce run of (env, obs) gets before --set (the training recipe).
std::vector<std::string> recipe_overrides(const std::string& env, const std::string& obs,
                                          const std::string& budget);
// The checkpoint file of a run folder that reproduce evaluates: best.pt if present.
std::string policy_checkpoint(const std::filesystem::path& run_dir);

void reproduce(const ReproduceOptions& o);

}  // namespace mtc::eval

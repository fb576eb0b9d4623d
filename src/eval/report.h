#pragma once
// REPORT.md of `mtc reproduce`, written from every run's typed outcome (eval/run_outcome.h):
// the table beside the paper's numbers (the mean over training seeds with its 95 %
// confidence interval), per-seed values and stalled rollouts per setting, the goals
// under the rule, the SUMO transfer column, the figures and the runs.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "env/baseline.h"
#include "eval/run_outcome.h"
#include "eval/seeds.h"

namespace mtc::eval {

struct ReproduceOptions;

// The paper's numbers (Table I / II, ENVIRONMENTS.md): {all-HV, image, precise} per setting.
struct PaperRow {
  env::Moments hv, image, precise;
};
std::optional<PaperRow> paper_numbers(const std::string& env, const std::string& label);

// "4.84 ± 0.16" (outflow: one decimal); "+12.3 %" for a vs b ("—" when b is 0).
std::string fmt_moments(const env::Moments& m, bool outflow);
std::string pct_change(double a, double b);

// The rule for a goal at one setting: the mean over seeds meets `target` (strictly
// above it when `strict`) and no seed is below the all-HV value `hv`.
bool goal_holds(const SeedStats& s, double target, bool strict, double hv);

struct ReportInputs {
  const ReproduceOptions* options = nullptr;
  std::vector<std::string> envs;
  int seeds = 1;
  bool transfer = false;    // --transfer was on
  bool sumo_built = false;  // a SUMO engine was available
  std::filesystem::path out;
};
// Writes <out>/REPORT.md: one EnvOutcomes per environment of in.envs, in that order.
void write_report(const ReportInputs& in, const std::vector<EnvOutcomes>& outcomes);

}  // namespace mtc::eval

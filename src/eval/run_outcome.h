#pragma once
// What one reproduce run (environment, observation, training seed) produced, as typed
// values: reproduce's stages return them, its figures and REPORT.md are drawn from them. The
// run folder's files (summary.json, eval.json, eval_sumo.json, sweep.json) are their record
// on disk, so that a resumed reproduce, another rank's runs and --report-only find them;
// read_run_outcome reads that record back.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "eval/evaluator.h"
#include "eval/results.h"

namespace mtc::eval {

// summary.json's training totals.
struct TrainSummary {
  int64_t iterations = 0, env_steps = 0;
  double train_seconds = 0.0;
  std::string weights_digest;
};

struct RunOutcome {
  std::string env, obs;
  int seed = 0;
  std::optional<TrainSummary> trained;   // summary.json
  std::optional<EvalResult> at_setting;  // eval.json: the config's own setting
  std::optional<EvalResult> sumo;        // eval_sumo.json: the same on SUMO
  std::vector<SweepRow> sweep;           // sweep.json: the paper's grid (empty: none)
};

// Every run of one environment: per observation, one outcome per training seed 0..n-1.
struct EnvOutcomes {
  std::string env;
  std::vector<std::string> obs;
  std::map<std::string, std::vector<RunOutcome>> runs;
};

// sweep_json's inverse (the settings' labels and axis values; their overrides are not stored).
std::vector<SweepRow> sweep_rows_from_json(const nlohmann::json& rows);

std::optional<TrainSummary> read_train_summary(const std::filesystem::path& dir);
// An eval.json-like file (eval.json, eval_sumo.json, figures/<env>_eval_all_hv.json) and a
// sweep.json; nullopt / empty when missing or unreadable by this mtc (an older mtc's).
std::optional<EvalResult> read_eval_file(const std::filesystem::path& file);
std::vector<SweepRow> read_sweep_file(const std::filesystem::path& file);
// A run folder's eval_sumo.json, dropped when it was made with the other action choice than
// `stochastic` (not comparable).
std::optional<EvalResult> read_transfer_file(const std::filesystem::path& dir, bool stochastic);
// A run folder's outcome from its files. A missing file, or one this mtc cannot read (an
// older mtc's), leaves its part empty; so does an eval_sumo.json made with the other action
// choice than `stochastic` (not comparable).
RunOutcome read_run_outcome(const std::filesystem::path& dir, const std::string& env,
                            const std::string& obs, int seed, bool stochastic);

}  // namespace mtc::eval

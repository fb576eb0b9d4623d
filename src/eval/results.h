#pragma once
// Evaluation results as files: eval.json, the sweep's CSV/JSON, one-line summaries.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "env/baseline.h"
#include "eval/evaluator.h"
#include "rl/work_queue.h"

namespace mtc::eval {

// A JSON file's content; nullopt when it is missing or does not parse.
std::optional<nlohmann::json> read_json_file(const std::filesystem::path& p);

// Everything in an EvalResult but the recorded time-space samples and final frame.
// Deterministic: no timings or dates, so equal inputs give equal files.
nlohmann::json to_json(const EvalResult& r);
// to_json's inverse (without the recorded time-space samples and final frame): to_json of
// the result is to_json's input again, byte for byte. Throws on a malformed object.
EvalResult eval_result_from_json(const nlohmann::json& j);
// "ring image: mean_speed 4.123 ± 0.051 (10 rollouts, last 100 s)" and so on.
std::string summary_line(const EvalResult& r);
// E/W vehicles stopped at the last step (intersection), -1 elsewhere.
env::Moments east_west_queue(const EvalResult& r, bool* present);

struct SweepRow {
  env::BaselineSetting setting;
  EvalResult policy, hv;
};

// Evaluates policy and all-HV at every sweep setting of the run's environment (same seeds
// for both, so each pair differs only by the control). progress(k, n, label) is called
// before setting k.
// With a queue (a job of several ranks, rl/work_queue.h): each rank evaluates the settings
// it claims; rank 0 returns every row, in grid order, equal to one process's; the other
// ranks an empty vector.
std::vector<SweepRow> run_sweep(
    const rl::RunConfig& run, const Policy& policy, const EvalOptions& o,
    const std::function<void(size_t, size_t, const std::string&)>& progress = nullptr,
    rl::WorkQueue* queue = nullptr);

// sweep.csv: env,observation,setting,x,density_veh_per_km,paper_metric,policy_mean,
// policy_std,hv_mean,hv_std,gain_pct,policy_terminated,(intersection) queues.
std::string sweep_csv(const std::vector<SweepRow>& rows);
nlohmann::json sweep_json(const std::vector<SweepRow>& rows);

}  // namespace mtc::eval

namespace mtc::eval {

// Fig. 3 middle/right: the recorded rollout's time-space diagram (<stem>.png/.csv/.gp).
// Colour scale 0..8 m/s as in the reference's plots; the end of warm-up is marked.
std::string write_time_space_figure(const std::string& dir, const std::string& stem,
                                    const std::string& title, const EvalResult& r,
                                    double warmup_end_s, std::string* warning);
// Fig. 5: the network with its vehicles at the recorded rollout's last step.
std::string write_final_frame_figure(const std::string& dir, const std::string& stem,
                                     const std::string& title, const EvalResult& r,
                                     std::string* warning);

}  // namespace mtc::eval

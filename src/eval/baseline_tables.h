#pragma once
// The all-HV baseline's tables (`mtc baseline`): baseline.json, baseline.csv, baseline.md and
// the bottleneck's inflow curve. Pure formatting of rows env::run_baseline produced; the
// command writes the files.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "env/baseline.h"

namespace mtc::eval {

// What baseline.json says about the run besides its rows.
struct BaselineRunInfo {
  int32_t seeds = 0;
  uint64_t seed_base = 0;
  std::string engine;
  nlohmann::json hv_noise;  // the --hv-noise value, or "default"
  std::string git_rev;
};

// "3.310 ± 0.012": a mean and its std with `digits` decimals (both tables' cells).
std::string moments_text(const env::Moments& m, int digits);
// The moments every row of the baseline's and validate's JSON carries: metric, mean speed,
// outflow and wave onset as <name>_mean / <name>_std.
nlohmann::json row_moments_json(const env::BaselineRow& r);

// {seeds, seed_base, engine, hv_noise, git_rev, rows: [...]}, each row with its moments,
// collisions, max_backlog and stopped_<group>_mean / _std per lane group.
nlohmann::json baseline_json(const std::vector<env::BaselineRow>& rows, const BaselineRunInfo& run);
// One line per row: env, grid, setting, x, seeds, metric, speed, outflow and wave-onset moments,
// collisions.
std::string baseline_csv(const std::vector<env::BaselineRow>& rows);
// A markdown table: the paper's metric, mean speed, outflow and the vehicles stopped at the end,
// each as mean ± std.
std::string baseline_md(const std::vector<env::BaselineRow>& rows);

// The "inflow_curve" rows (the bottleneck's grid) as inflow, outflow mean and std; header only
// when there are none.
std::string inflow_curve_csv(const std::vector<env::BaselineRow>& rows);
// The gnuplot script that draws bottleneck_inflow_curve.csv into bottleneck_inflow_curve.png.
std::string inflow_curve_gnuplot();
bool has_inflow_curve(const std::vector<env::BaselineRow>& rows);

}  // namespace mtc::eval

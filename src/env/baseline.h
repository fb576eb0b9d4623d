#pragma once
// All-HV baselines on the paper's evaluation grids: every RV replaced by an HV, the
// paper's metric per setting as mean and std across seeds.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "env/config.h"
#include "env/engine.h"
#include "env/episode_metrics.h"
#include "scenarios/build.h"

namespace mtc::env {

struct BaselineSetting {
  std::string label;  // "L=230", "r=25", "F=1500/M=200", ...
  double x = 0.0;     // the grid's axis value (density veh/km, radius m, inflow veh/h)
  scenarios::Overrides overrides;
};

struct Moments {
  double mean = 0.0, std = 0.0;  // std: population (ddof 0, numpy's default)
};

struct BaselineRow {
  std::string env, grid, label;
  double x = 0.0;
  int32_t seeds = 0;
  std::string paper_metric;
  Moments metric, mean_speed, outflow;
  // The mean speed with the vehicles waiting to enter counted at speed 0.
  Moments mean_speed_with_backlog;
  Moments wave_onset_s;      // first near-standstill after all vehicles moved (-1: none)
  Moments speed_spread_mps;  // std of all (vehicle, step) speeds in the speed window
  Moments min_speed_mps;     // slowest speed in the speed window
  std::vector<std::pair<std::string, Moments>> stopped;  // per lane group
  int64_t collisions = 0;
  double max_backlog = 0.0;
};

struct GridSpec;

// The settings of one of a spec's grids (env/env_spec.h), without hv_noise or all_hv.
std::vector<BaselineSetting> grid_settings(const GridSpec& g);

// The grids of the paper for `env`: "eval" (ring L 210..290, figure eight r 18..32,
// intersection, the five merge pairs, bottleneck F 2300/2500) and, for the bottleneck,
// "inflow_curve" (F 1000..3500). hv_noise, when set, applies to every setting.
std::vector<std::pair<std::string, std::vector<BaselineSetting>>> paper_grids(
    std::string_view env, const scenarios::Overrides& common);

// A config at one setting: network randomisation off, the setting's network size / inflows
// written into the config's evaluation fields (its hv_noise and all_hv are not: a policy's
// evaluation at a baseline's setting keeps its RVs).
EnvConfig at_setting(EnvConfig c, const BaselineSetting& s);

// Runs seeds base_seed .. base_seed + seeds - 1 of one setting of `base` (its env's config,
// e.g. configs/<env>.yaml; the setting's hv_noise and all_hv apply too) on `engine` (null: the
// native engine; a SUMO engine is one per process, one thread). Pure: any thread may call.
BaselineRow run_baseline(const EnvConfig& base, const std::string& grid,
                         const BaselineSetting& setting, int32_t seeds, uint64_t base_seed,
                         Engine* engine = nullptr);

Moments moments(const std::vector<double>& v);

}  // namespace mtc::env

#pragma once
// EnvironmentSpec: everything known about one environment above the scenario builder, as
// plain data and kinds, so that no code path is chosen by an environment's name
// (shared/spec/ARCHITECTURE.md). It lives in env because its kinds are env's types; eval,
// the SUMO backend and the CLI read its fields. The name, id and scenario parameters are in
// the registry (scenarios/registry.h), which cannot see env's types.
//
// Adding an environment: a builder and a registry entry (scenarios/), a spec in
// env/env_spec.cpp, configs/<env>.yaml, and golden hashes (tests/data/).
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "env/precise_obs.h"
#include "env/reward.h"
#include "scenarios/registry.h"

namespace mtc::env {

// The defaults of EnvConfig that differ per environment (the paper's values; the reference
// code's where the paper is silent). Everything else keeps EnvConfig's own default.
struct ConfigDefaults {
  double dt_s = 0.1;
  int warmup_steps = 0;
  int horizon_steps = 0;
  std::string_view action_kind = "accel";
  double action_range[2] = {-1.0, 1.0};
  int slots = 1;
  double camera_radius_m = 28.75;
  bool camera_mask = true;
  bool camera_fixed = false;
  bool randomize_network = true;
  double inflow_vph = 0.0;
  double ramp_inflow_vph = 0.0;
  double desired_velocity_mps = 10.0;
};

// How a grid's points become settings: label, axis value and the override each sets.
enum class GridAxis {
  kRingLength,  // "L=<m>", x = density of the 22 vehicles (veh/km), ring length
  kRadius,      // "r=<m>", x = radius
  kSingle,      // one setting "paper" at the config's own values, x = 0
  kInflowPair,  // "F=<veh/h>/M=<veh/h>", x = F; main and ramp inflow
  kInflow,      // "F=<veh/h>", x = F; main inflow
};
struct GridSpec {
  std::string_view name;  // "eval", "inflow_curve", "sweep"
  GridAxis axis = GridAxis::kSingle;
  std::vector<std::pair<double, double>> points;  // (value, second value: the ramp inflow)
};

enum class PaperMetric { kMeanSpeed, kOutflow };
enum class FigureLayout { kLinesOverDensity, kBarsPerSetting };

// The paper's numbers (Table I / II) at one setting: all-HV, image, precise (mean, std).
struct PaperNumbers {
  std::string_view label;
  double hv[2], image[2], precise[2];
};
// The paper's own image-vs-precise comparison at a setting (text, e.g. merge's "+7 %").
struct PaperGap {
  std::string_view label, text;
};

// How the reference code (FLOW) configured SUMO: backends/sumo/reference_setup.h says what
// each field means.
struct SumoSettings {
  int speed_mode = 25;
  int lane_change_mode = 512;
  std::vector<std::pair<std::string_view, double>> min_gap_by_type = {};
  bool no_warnings = false;
  // `mtc validate` compares the engines without HV noise (the open networks: their
  // dynamics are deterministic then) or with it (the loops need noise to form waves).
  bool validate_without_noise = false;
};

struct EnvironmentSpec {
  scenarios::EnvId id;
  ConfigDefaults defaults;

  // --- actions ---
  // The only action kind the environment admits ("" any), and the refusal naming why.
  std::string_view required_action;
  std::string_view required_action_error;

  // --- rewards and observations ---
  RewardKind reward;  // the paper's reward
  // Help of the config key reward.kind, which switches the reward to kMeanSpeed ("": the
  // environment has no such key).
  std::string_view reward_kind_help;
  PreciseKind precise;        // the paper's precise layout
  bool position_observation;  // has observation.kind position (kRingPosition)
  // Has the key observation.precise_layout, whose value ego switches the precise layout to
  // ego_precise (figure eight: kCrossingEgo, merge: kMergeEgo; unused without the key).
  bool precise_layout_choice;
  PreciseKind ego_precise;
  std::string_view precise_layout_help;  // the key's help text
  // The mean-speed and outflow windows span the whole RL period of the config's horizon
  // (false: the builder's windows, e.g. the ring's last 100 s).
  bool metric_windows_span_rl_period;

  // --- metric and evaluation ---
  PaperMetric metric;
  // Density is vehicles per nominal network length (the ring's L; others: per lap).
  bool density_of_nominal_length;
  std::vector<GridSpec> grids;  // the paper's grids: "eval" first
  std::vector<PaperNumbers> paper;
  std::vector<PaperGap> paper_gaps;
  std::string_view paper_gap_note;  // replaces the gap column ("": none)
  double goal_share_of_precise;     // image's target as a share of precise
  bool report_queues;               // E/W queue rows (REPORT.md, validate)
  bool report_waves;                // a closed loop's wave statistics (validate)
  bool report_backlog;              // vehicles waiting to enter (REPORT.md)
  // The most any control could reach on the paper metric, and the speed at which (REPORT.md
  // states it beside the result; 0: no bound stated). The bottleneck's: the lane ceiling.
  double bound_metric = 0.0;
  double bound_speed_mps = 0.0;

  // --- reproduce: budget and figures ---
  int quick_iterations;
  // The image policy's, where its recipe was measured at another length (0: quick_iterations).
  int quick_iterations_image = 0;
  bool records_time_space;   // ring time-space figures
  bool records_final_frame;  // intersection final frame figures
  FigureLayout figure;
  std::string_view figure_title;
  double figure_floor = 0.0;  // bars: y axis from here unless a bar would hide under it

  SumoSettings sumo;
};

std::span<const EnvironmentSpec> environment_specs();
const EnvironmentSpec& environment_spec(scenarios::EnvId id);
// The spec of `env`; throws std::invalid_argument like scenarios::require_environment.
const EnvironmentSpec& environment_spec(std::string_view env);
// The spec of `env`, or null (for callers with a default).
const EnvironmentSpec* find_environment_spec(std::string_view env);

// A grid's name or null when the spec has none of that name.
const GridSpec* find_grid(const EnvironmentSpec& s, std::string_view name);

}  // namespace mtc::env

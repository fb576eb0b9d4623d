#include "env/env_spec.h"

#include <array>
#include <stdexcept>

#include "scenarios/bottleneck.h"
#include "scenarios/bottleneck_bound.h"
#include "scenarios/figure_eight.h"
#include "scenarios/intersection.h"
#include "scenarios/merge.h"
#include "scenarios/ring.h"

namespace mtc::env {
namespace {

using scenarios::EnvId;

// The episode timing, written once: in the scenario definition (scenarios/<env>.h).
template <class Def>
void timing_of(ConfigDefaults& c, const Def& d) {
  c.dt_s = d.dt_s, c.warmup_steps = d.warmup_steps, c.horizon_steps = d.horizon_steps;
}

// Points lo, lo + step, ... up to hi (step may be negative), each with no second value.
std::vector<std::pair<double, double>> points(int lo, int hi, int step) {
  std::vector<std::pair<double, double>> p;
  for (int v = lo; step > 0 ? v <= hi : v >= hi; v += step) p.emplace_back(v, 0.0);
  return p;
}

EnvironmentSpec ring() {
  EnvironmentSpec s{};
  s.id = EnvId::kRing;
  timing_of(s.defaults, scenarios::RingDef{});
  s.required_action = "accel";
  s.required_action_error =
      "the ring's action is an acceleration (its reward penalises it): action.kind accel";
  s.reward = RewardKind::kWave;
  s.precise = PreciseKind::kRingHeadway;
  s.position_observation = true;
  s.metric = PaperMetric::kMeanSpeed;
  s.density_of_nominal_length = true;
  // eval: L 290 .. 210 (densities 75.9 .. 104.8 veh/km); sweep: the lengths of the paper's
  // Fig. 3 densities (the authors' notebook; eval/protocol.h paper_ring_lengths_m reads them).
  s.grids = {{"eval", GridAxis::kRingLength, points(290, 210, -10)},
             {"sweep",
              GridAxis::kRingLength,
              {{290, 0}, {275, 0}, {259, 0}, {244, 0}, {232, 0}, {220, 0}, {210, 0}}}};
  s.paper_gap_note = "same level (figure only)";
  s.goal_share_of_precise = 0.98;
  s.quick_iterations = 25;
  // The ring/image recipe's 12 (results/learning/README.md, round 5: best.pt at iterations
  // 2 / 4 / 2, in-training evaluations declining after 4-8).
  s.quick_iterations_image = 12;
  s.records_time_space = true;
  s.report_waves = true;
  s.figure = FigureLayout::kLinesOverDensity;
  s.figure_title = "Ring: mean speed over the last 100 s vs density (Fig. 3 left)";
  s.sumo = {.speed_mode = 25, .min_gap_by_type = {{"human", 0.0}}};
  return s;
}

EnvironmentSpec figure_eight() {
  EnvironmentSpec s{};
  s.id = EnvId::kFigureEight;
  s.defaults = {
      .action_range = {-3.0, 3.0}, .camera_radius_m = 21.25, .desired_velocity_mps = 10.0};
  timing_of(s.defaults, scenarios::FigureEightDef{});
  s.report_waves = true;
  s.reward = RewardKind::kDesiredVelocity;
  s.reward_kind_help =
      "desired_velocity (paper) or mean_speed (the paper's metric / v_des, FLOW's evaluate "
      "reward)";
  s.precise = PreciseKind::kAllVehicles;
  s.precise_layout_choice = true;
  s.ego_precise = PreciseKind::kCrossingEgo;
  s.precise_layout_help =
      "precise observation (and the precise state an image run's teacher or critic reads): "
      "paper (every vehicle's speed and lap position) or ego (the RV's next crossing and the "
      "foes approaching it; a switch for learning's sake)";
  s.metric_windows_span_rl_period = true;
  s.metric = PaperMetric::kMeanSpeed;
  s.grids = {{"eval", GridAxis::kRadius, points(18, 32, 2)}};
  s.paper_gap_note = "same level (figure only)";
  s.goal_share_of_precise = 0.98;
  // The recipes' (results/figure_eight_clone/README.md): the precise run clones the yielding
  // rule for 40 iterations, then PPO (0.6 s an iteration); the image run distils from it for
  // 100, then PPO.
  s.quick_iterations = 150;
  s.quick_iterations_image = 150;
  s.figure = FigureLayout::kLinesOverDensity;
  s.figure_title = "Figure eight: mean speed over the RL period vs density (Fig. 4 left)";
  s.sumo = {.speed_mode = 1};
  return s;
}

EnvironmentSpec intersection() {
  EnvironmentSpec s{};
  s.id = EnvId::kIntersection;
  s.defaults = {.action_range = {-7.0, 7.0},
                .slots = 5,
                .camera_radius_m = 25.0,
                .camera_mask = false,
                .camera_fixed = true,
                .randomize_network = false};
  timing_of(s.defaults, scenarios::IntersectionDef{});
  s.reward = RewardKind::kDelay;
  s.precise = PreciseKind::kApproaches;
  s.metric_windows_span_rl_period = true;
  s.metric = PaperMetric::kMeanSpeed;
  s.grids = {{"eval", GridAxis::kSingle, {{0.0, 0.0}}}};
  s.paper = {{"", {3.50, 0.00}, {4.75, 0.02}, {5.90, 0.23}}};  // "": at every setting
  s.goal_share_of_precise = 1.0;
  s.report_queues = true;
  s.quick_iterations = 60;
  s.records_final_frame = true;
  s.figure = FigureLayout::kBarsPerSetting;
  s.figure_title = "Intersection: mean speed over the episode";
  s.sumo = {.speed_mode = 25, .validate_without_noise = true};
  return s;
}

EnvironmentSpec merge() {
  EnvironmentSpec s{};
  s.id = EnvId::kMerge;
  s.defaults = {.action_range = {-1.5, 1.5},
                .slots = 5,
                .camera_radius_m = 41.25,
                .randomize_network = false,
                .inflow_vph = scenarios::MergeDef{}.highway_inflow_vph,
                .ramp_inflow_vph = scenarios::MergeDef{}.ramp_inflow_vph,
                .desired_velocity_mps = 20.0};
  timing_of(s.defaults, scenarios::MergeDef{});
  s.reward = RewardKind::kMergeHeadway;
  s.reward_kind_help =
      "desired_velocity (paper: with the headway term below) or mean_speed (the paper's "
      "metric / v_des; a switch for learning's sake)";
  s.precise = PreciseKind::kSlotNeighbours;
  // The paper's 5 floats per RV do not say where the RV is; its image does (the ramps in
  // view). ego adds the RV's position and the next merge's nearest ramp vehicle.
  s.precise_layout_choice = true;
  s.ego_precise = PreciseKind::kMergeEgo;
  s.precise_layout_help =
      "precise observation (and the precise state an image run's teacher or critic reads): "
      "paper (each RV's speed, leader and follower) or ego (those, the RV's position, the next "
      "merge and the ramp vehicle nearest it; a switch for learning's sake)";
  s.metric_windows_span_rl_period = true;
  s.metric = PaperMetric::kMeanSpeed;
  s.grids = {{"eval",
              GridAxis::kInflowPair,
              {{1100, 200}, {1300, 100}, {1300, 200}, {1500, 200}, {1500, 300}}}};
  s.paper_gaps = {{"F=1100/M=200", "+7 %"},
                  {"F=1300/M=100", "worse"},
                  {"F=1300/M=200", "+8 % (+1.29 m/s)"},
                  {"F=1500/M=200", "+3 %"},
                  {"F=1500/M=300", "similar"}};
  s.goal_share_of_precise = 1.0;
  s.report_backlog = true;
  // The image policy first holds the inflow out (in-network speed up, iterations 10-30)
  // and lets it in again later (results/learning/README.md, "Merge: selection").
  s.quick_iterations = 90;
  s.figure = FigureLayout::kBarsPerSetting;
  s.figure_title = "Merge: mean speed over the rollout per inflow pair (Fig. 4 right)";
  s.sumo = {.speed_mode = 9, .validate_without_noise = true};
  return s;
}

EnvironmentSpec bottleneck() {
  EnvironmentSpec s{};
  s.id = EnvId::kBottleneck;
  s.defaults = {.action_kind = "speed_cap",
                .action_range = {0.01, 23.0},
                .slots = 15,
                .camera_radius_m = 25.0,
                .randomize_network = false,
                .inflow_vph = scenarios::BottleneckDef{}.inflow_vph};
  timing_of(s.defaults, scenarios::BottleneckDef{});
  s.required_action = "speed_cap";
  s.required_action_error = "the bottleneck's action is a speed cap (action.kind: speed_cap)";
  s.reward = RewardKind::kOutflow;
  s.precise = PreciseKind::kLaneSegments;
  s.metric = PaperMetric::kOutflow;
  s.grids = {{"eval", GridAxis::kInflow, {{2300, 0}, {2500, 0}}},
             {"inflow_curve", GridAxis::kInflow, points(1000, 3500, 250)}};
  s.paper = {{"F=2300", {1448.64, 23.40}, {1497.60, 26.94}, {1528.56, 49.26}},
             {"F=2500", {1447.20, 14.04}, {1506.96, 29.17}, {1513.44, 24.90}}};
  s.goal_share_of_precise = 1.0;
  // All-HV outflow plateaus at the zippers' queue discharge (docs/baselines.md); ideally
  // spaced platoons would pass the lane ceiling (results/bottleneck/README.md, "Bound").
  const scenarios::LaneCeiling ceiling = scenarios::bottleneck_lane_ceiling({});
  s.bound_metric = ceiling.flow_vph;
  s.bound_speed_mps = ceiling.speed_mps;
  s.quick_iterations = 20;
  s.figure = FigureLayout::kBarsPerSetting;
  // From 1000 veh/h, so that the differences between outflows of 1400-1700 show.
  s.figure_title = "Bottleneck: outflow over the last 500 s";
  s.figure_floor = 1000.0;
  s.sumo = {
      .speed_mode = 9, .lane_change_mode = 0, .no_warnings = true, .validate_without_noise = true};
  return s;
}

// In the registry's order (scenarios::environments()).
const std::array<EnvironmentSpec, 5>& specs() {
  static const std::array<EnvironmentSpec, 5> s = {ring(), figure_eight(), intersection(), merge(),
                                                   bottleneck()};
  return s;
}

}  // namespace

std::span<const EnvironmentSpec> environment_specs() { return specs(); }

const EnvironmentSpec& environment_spec(scenarios::EnvId id) {
  for (const EnvironmentSpec& s : specs()) {
    if (s.id == id) return s;
  }
  throw std::invalid_argument("environment id without a spec");
}

const EnvironmentSpec& environment_spec(std::string_view env) {
  return environment_spec(scenarios::require_environment(env).id);
}

const EnvironmentSpec* find_environment_spec(std::string_view env) {
  const scenarios::EnvironmentInfo* e = scenarios::find_environment(env);
  return e ? &environment_spec(e->id) : nullptr;
}

const GridSpec* find_grid(const EnvironmentSpec& s, std::string_view name) {
  for (const GridSpec& g : s.grids) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

}  // namespace mtc::env

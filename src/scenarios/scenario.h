#pragma once
// A scenario is plain data: the network, vehicle types, initial state and episode timing.
// Builders (ring.h, ...) fill it; tests, benchmarks and the CLI all use the same builders.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/network.h"
#include "sim/state.h"
#include "sim/step.h"

namespace mtc::scenarios {

// The lane groups that other layers look up, named once here (the builders make them).
inline constexpr std::string_view kEastWestApproaches = "east_west_approaches";  // E/W queue
inline constexpr std::string_view kObsIncoming = "obs_incoming";  // precise: approach lanes
inline constexpr std::string_view kObsEdges = "obs_edges";        // precise: observed lanes
inline constexpr std::string_view kObsSegments = "obs_segments";  // precise: segmented lanes

// Named sets of lanes the metrics need (e.g. the intersection's east/west approaches).
struct LaneGroup {
  std::string name;
  std::vector<int32_t> lanes;
  std::vector<int32_t> segments =
      {};  // optional, per lane: how many equal segments it is split into
};

struct Scenario {
  std::string name;
  sim::Network network;
  sim::Params params;         // dt, lookahead, vehicle types
  sim::State initial;         // vehicles placed, derived fields refreshed
  int32_t warmup_steps = 0;   // simulated with every vehicle driven as an HV, never returned
  int32_t horizon_steps = 0;  // RL steps after the warm-up
  std::vector<LaneGroup> lane_groups;
  // The paper's metric for this environment (env/episode_metrics.h computes it):
  // mean speed over the last speed_window_s of the episode, or outflow over the last
  // outflow_window_s; "paper_metric" names which one the paper reports.
  std::string paper_metric = "mean_speed";
  double speed_window_s = 0.0;
  double outflow_window_s = 0.0;
  // Length of one lap of the main route for time-space diagrams (0: open network).
  double loop_length_m = 0.0;

  const LaneGroup* group(std::string_view group_name) const {
    for (const LaneGroup& g : lane_groups) {
      if (g.name == group_name) return &g;
    }
    return nullptr;
  }
};

}  // namespace mtc::scenarios

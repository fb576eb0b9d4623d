#pragma once
// Traffic demand: deterministic inflows (SUMO's vehsPerHour: equally spaced departures).
//
// A flow makes vehicle j due at begin_s + j * 3600 / vehs_per_hour. Due vehicles that
// cannot be inserted safely wait in their queue (one per entry edge, FIFO across the flows
// of that edge) and go in as soon as there is room; the waiting count is the backlog.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/network.h"

namespace mtc::sim {

enum class DepartLane : uint8_t {
  kFirst = 0,   // the flow's first route
  kRandom = 1,  // a uniformly random route of the flow, redrawn at every attempt (SUMO "random")
  kFree = 2,    // the route whose first lane has the most free space at its start (SUMO "free")
};

struct Flow {
  std::string name;
  int32_t type = 0;
  bool is_rv = false;
  double vehs_per_hour = 0.0;
  double begin_s = 1.0;  // FLOW's inflows begin at 1 s
  double end_s = 86400.0;
  double depart_speed_mps = 0.0;
  DepartLane depart_lane = DepartLane::kFirst;
  Range routes;       // candidate routes (one per entry lane), into Demand::flow_routes
  int32_t queue = 0;  // backlog queue (entry edge) this flow waits in
};

struct Demand {
  std::vector<Flow> flows;
  std::vector<int32_t> flow_routes;
  int32_t num_queues = 0;

  // Adds a flow over the given candidate routes; returns its index.
  int32_t add_flow(Flow flow, const std::vector<int32_t>& routes);
};

// Vehicles of flow f due by time t_s (departures at begin + j * period, j = 0, 1, ...).
int64_t due_count(const Flow& f, double t_s);

}  // namespace mtc::sim

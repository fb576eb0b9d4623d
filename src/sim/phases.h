#pragma once
// The phases of sim::step, one file each (internal to the sim library).
#include "sim/network.h"
#include "sim/state.h"
#include "sim/step.h"

namespace mtc::sim::detail {

// The lane after route position `route_pos` (looping routes wrap), or -1 at a route end.
struct NextLane {
  int32_t lane, route_pos;
};
inline NextLane next_on_route(const Network& net, int32_t route, int32_t route_pos) {
  const Route& r = net.routes[route];
  int32_t p = route_pos + 1;
  if (p >= r.lanes.count) {
    if (r.loop_to < 0) return {-1, -1};
    p = r.loop_to;
  }
  return {net.route_lanes[r.lanes.begin + p], p};
}
// The route position before `route_pos` (wrapping on looping routes), or -1.
inline int32_t prev_route_pos(const Network& net, int32_t route, int32_t route_pos) {
  const Route& r = net.routes[route];
  if (route_pos > 0) return route_pos - 1;
  return r.loop_to >= 0 ? r.lanes.count - 1 : -1;
}

// lane_index.cpp
void index_lanes(const Network& net, State& s);
void find_leaders(const Network& net, const Params& params, State& s);
// junction.cpp: virtual leaders at merges and stop distances at yield/occupied links.
void resolve_junctions(const Network& net, const Params& params, State& s);
// insertion.cpp: inflow departures into free room at their entry lanes.
void insert_vehicles(const Network& net, const Params& params, State& s);
// motion.cpp
void choose_speeds(const Network& net, const Params& params, State& s);
void move(const Network& net, const Params& params, State& s);

}  // namespace mtc::sim::detail

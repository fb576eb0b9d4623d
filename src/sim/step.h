#pragma once
// One simulation step for every scenario: sim::step(network, params, state).
#include <vector>

#include "sim/demand.h"
#include "sim/network.h"
#include "sim/state.h"
#include "sim/vehicle_type.h"

namespace mtc::sim {

struct Params {
  double dt_s = 0.1;
  // How far ahead (m) the leader search follows the route; beyond it the road is free.
  double lookahead_m = 250.0;
  std::vector<VehicleType> types;
  Demand demand;  // inflows; empty for closed networks (ring, figure eight)

  // Junctions. A minor vehicle enters only if every major vehicle's occupation of the
  // conflict point stays this far (s) from its own; vehicles look this far (m) ahead for
  // junctions and this far upstream for foes.
  double junction_gap_s = 1.0;
  double junction_lookahead_m = 100.0;
  // SUMO's foe visibility at minor links: a yielding vehicle farther than this from the
  // stop line cannot see the major road yet, so it approaches as if it had to stop there;
  // only within this distance does it check the gaps and go. 0 disables the crawl.
  double minor_visibility_m = 4.5;
  // Zipper merges: within this distance of the merge point vehicles on both lanes order
  // themselves by distance to it (SUMO's zipper look-ahead is 100 m as well).
  double zipper_range_m = 100.0;
  // SUMO's conflict size at a crossing (the foe lane's width), for crossing leaders.
  double crossing_width_m = 3.2;
};

// Checks params against the network/state (throws std::invalid_argument): construction time.
void validate(const Network& net, const Params& params, const State& s);

// Rebuilds the derived fields (lane index, leader, gap) from positions. Call after
// placing vehicles by hand; step() keeps them current itself.
void refresh(const Network& net, const Params& params, State& s);

// Advances the state by params.dt_s. Never allocates, throws or reads a clock.
void step(const Network& net, const Params& params, State& s);

}  // namespace mtc::sim

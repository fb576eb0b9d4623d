#pragma once
// One simulation step for every scenario: sim::step(network, params, state).
#include <vector>

#include "sim/network.h"
#include "sim/state.h"
#include "sim/vehicle_type.h"

namespace mtc::sim {

struct Params {
  double dt_s = 0.1;
  // How far ahead (m) the leader search follows the route; beyond it the road is free.
  double lookahead_m = 250.0;
  std::vector<VehicleType> types;
};

// Checks params against the network/state (throws std::invalid_argument): construction time.
void validate(const Network& net, const Params& params, const State& s);

// Rebuilds the derived fields (lane index, leader, gap) from positions. Call after
// placing vehicles by hand; step() keeps them current itself.
void refresh(const Network& net, const Params& params, State& s);

// Advances the state by params.dt_s. Never allocates, throws or reads a clock.
void step(const Network& net, const Params& params, State& s);

}  // namespace mtc::sim

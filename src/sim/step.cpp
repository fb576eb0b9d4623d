#include "sim/step.h"

#include <stdexcept>
#include <string>

#include "sim/phases.h"

namespace mtc::sim {

using namespace detail;

void validate(const Network& net, const Params& params, const State& s) {
  if (!(params.dt_s > 0.0)) throw std::invalid_argument("dt must be > 0");
  if (!(params.lookahead_m > 0.0)) throw std::invalid_argument("lookahead must be > 0");
  if (static_cast<int32_t>(s.lane_start.size()) != net.num_lanes() + 1) {
    throw std::invalid_argument("state was made for a different network");
  }
  for (const Flow& f : params.demand.flows) {
    if (f.type < 0 || f.type >= static_cast<int32_t>(params.types.size())) {
      throw std::invalid_argument("flow '" + f.name + "' has an unknown vehicle type");
    }
    for (int32_t k = f.routes.begin; k < f.routes.end(); ++k) {
      const int32_t r = params.demand.flow_routes[k];
      if (r < 0 || r >= static_cast<int32_t>(net.routes.size())) {
        throw std::invalid_argument("flow '" + f.name + "' has an unknown route");
      }
    }
  }
  if (static_cast<size_t>(s.flow_inserted.size()) != params.demand.flows.size()) {
    throw std::invalid_argument("state was made for a different number of flows");
  }
  for (const VehicleType& t : params.types) {
    if (!(t.length_m > 0.0) || !(t.idm.accel_mps2 > 0.0) || !(t.idm.decel_mps2 > 0.0) ||
        !(t.idm.v0_mps > 0.0) || !(t.safe_decel_mps2 > 0.0) || !(t.noise_sigma >= 0.0)) {
      throw std::invalid_argument("vehicle type '" + t.name + "' has a non-positive parameter");
    }
  }
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    if (s.type[id] < 0 || s.type[id] >= static_cast<int32_t>(params.types.size())) {
      throw std::invalid_argument("vehicle " + std::to_string(id) + " has an unknown type");
    }
  }
}

void refresh(const Network& net, const Params& params, State& s) {
  s.index_dirty = true;  // positions may have been edited by hand
  index_lanes(net, s);
  const int64_t before = s.collisions;
  find_leaders(net, params, s);
  s.collisions = before;  // a refresh observes, it does not count collisions
  s.last_step_collisions = 0;
  resolve_junctions(net, params, s);
}

// The step is a fixed list of phases; each reads what the previous one wrote. The derived
// fields (lane index, leaders, junction stops) are rebuilt at the end, so a State between
// steps is always self-consistent for observations.
void step(const Network& net, const Params& params, State& s) {
  insert_vehicles(net, params, s);    // inflow departures due by now, where there is room
  choose_speeds(net, params, s);      // IDM + noise or commands, capped by the safe speed
  move(net, params, s);               // Euler position update, lane changes along routes
  index_lanes(net, s);                // per-lane order for the new positions
  find_leaders(net, params, s);       // new leaders and gaps; negative gaps are collisions
  resolve_junctions(net, params, s);  // merge leaders, stops at yield links and crossings
  ++s.step;
}

}  // namespace mtc::sim

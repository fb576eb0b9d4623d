#include "scenarios/bottleneck_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "scenarios/common.h"
#include "sim/rng.h"
#include "sim/step.h"

namespace mtc::scenarios {

IdealPlatoon bottleneck_ideal_platoon(double v_mps, uint64_t seed) {
  BottleneckDef def;
  def.inflow_vph = 0.0;
  def.hv_noise = 0.0;
  def.all_hv = true;
  const Scenario sc = build_bottleneck(def, seed);
  const sim::Network& net = sc.network;
  sim::State s = sim::make_state(net, static_cast<int32_t>(sc.params.types.size()),
                                 static_cast<int32_t>(sc.initial.active.size()), seed,
                                 static_cast<int32_t>(sc.params.demand.flows.size()));
  // The global order alternates at both zippers: routes 0, 2, 1, 3 merge pairwise (0+1,
  // 2+3) into the two lanes of edge 4 and those into edge 5, one vehicle at a time.
  const int32_t lane_order[4] = {0, 2, 1, 3};
  const std::array<FleetClass, 6> fleet = bottleneck_fleet(def);
  const sim::CounterRng rng(seed);
  const int32_t last = net.routes[0].lanes.count - 1;  // edge 5, shared by every route
  const int32_t exit_lane = net.route_lane(0, last);
  const double zippers_from_m = net.route_offset(0, last - 3);  // the first zipper's start
  IdealPlatoon out;
  double x = net.route_length_m(0) - 1.0;  // the first front, just before the exit
  double measured_spacing = 0.0, last_spacing = 0.0;
  for (int32_t n = 0; x > 1.0; ++n) {
    const double u = rng.uniform(sim::Stream::kScenario, 0x1dea, static_cast<uint32_t>(n));
    // The class whose share holds u; the RV class (the last) drives as passenger cars (type 0).
    int32_t type = 0;
    for (double cum = fleet[0].share; type + 1 < 6 && u >= cum;) cum += fleet[++type].share;
    if (type == 5) type = 0;
    const int32_t route = lane_order[n % 4];
    int32_t pos = 0;
    while (pos < last && net.route_offset(route, pos + 1) <= x) ++pos;
    sim::VehicleSpec v;
    v.type = type, v.route = route, v.route_pos = pos, v.speed_mps = v_mps;
    v.pos_m = x - net.route_offset(route, pos);
    const int32_t id = sim::add_vehicle(net, s, v);
    s.control[id] = static_cast<uint8_t>(sim::Control::kAccel);
    // Front to front: this vehicle's length and its follower's gap.
    const double spacing =
        sc.params.types[type].length_m + idm_equilibrium_gap_m(v_mps, def.speed_limit_mps);
    if (x < zippers_from_m) ++out.measured, measured_spacing += spacing, last_spacing = spacing;
    x -= spacing;
    ++out.placed;
  }
  // The measured vehicles' k crossings span the k - 1 spacings behind all but the last.
  out.placed_flow_vph = 3600.0 * v_mps * (out.measured - 1) / (measured_spacing - last_spacing);
  sim::refresh(net, sc.params, s);
  // Every vehicle asks to hold v (the engine's safe speed and zipper caps may still brake
  // it). The times its front passes the middle of edge 5, interpolated within the step, of
  // the vehicles that start upstream of both zippers give the zippers' throughput.
  const double mark = 0.5 * net.lanes[exit_lane].length_m;
  std::vector<double> crossings;
  std::vector<double> before(s.active.size());
  const double dt = sc.params.dt_s;
  for (int64_t step = 0; step < 20000 && s.num_active > 0; ++step) {
    for (size_t i = 0; i < s.active.size(); ++i) {
      if (!s.active[i]) continue;
      s.command[i] = (v_mps - s.speed_mps[i]) / dt;
      before[i] = s.lane[i] == exit_lane ? s.pos_m[i] : -1.0;
    }
    sim::step(net, sc.params, s);
    for (size_t i = 0; i < s.active.size(); ++i) {
      if (!s.active[i]) continue;
      out.min_speed_mps = std::min(out.min_speed_mps, s.speed_mps[i]);
      if (s.lane[i] != exit_lane || s.pos_m[i] < mark || before[i] >= mark) continue;
      const double from = std::max(before[i], 0.0);  // entered edge 5 this step: from its start
      crossings.push_back(dt * (step + (mark - from) / std::max(s.pos_m[i] - from, 1e-9)));
    }
  }
  out.collisions = s.collisions;
  const size_t k = std::min<size_t>(static_cast<size_t>(out.measured), crossings.size());
  if (k >= 2) {
    out.zipper_flow_vph =
        3600.0 * static_cast<double>(k - 1) / (crossings.back() - crossings[crossings.size() - k]);
  }
  return out;
}

}  // namespace mtc::scenarios

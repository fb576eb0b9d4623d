#pragma once
// How much any control could gain at the bottleneck (issue 13, goal 3). All-HV outflow
// plateaus at the zippers' queue discharge with no capacity drop (docs/baselines.md), so the
// bound is what the last edge's single lane carries with ideal spacing: every vehicle at
// one speed and at its IDM equilibrium gap, arriving at the zippers in alternating order.
// bottleneck_ideal_platoon checks on the engine that the zippers pass such a platoon
// without braking (results/bottleneck/README.md, "Bound").
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "scenarios/bottleneck.h"
#include "scenarios/common.h"

namespace mtc::scenarios {

// The IDM equilibrium gap (m) of the bottleneck's drivers (SUMO's defaults: s0 2.5 m, T 1 s)
// at speed v behind a leader at v, for desired speed v0 (> v).
inline double idm_equilibrium_gap_m(double v_mps, double v0_mps) {
  const sim::IdmParams& p = kSumoDefaultIdm;
  return (p.min_gap_m + v_mps * p.time_headway_s) / std::sqrt(1.0 - std::pow(v_mps / v0_mps, 4));
}

// The all-HV bottleneck's fleet as (length m, share of all vehicles): the five HV classes
// of the HV inflow (kBottleneckHvMix), then the RV flow, driven as 5 m passenger cars.
struct FleetClass {
  double length_m;
  double share;
};
inline std::array<FleetClass, 6> bottleneck_fleet(const BottleneckDef& def) {
  std::array<FleetClass, 6> f{};
  for (int k = 0; k < 5; ++k) {
    f[k] = {kBottleneckHvMix[k].length_m, (1.0 - def.rv_share) * kBottleneckHvMix[k].share};
  }
  f[5] = {5.0, def.rv_share};
  return f;
}

// The flow (veh/h) of one lane carrying the bottleneck's fleet with every vehicle at v and
// at its equilibrium gap behind the one ahead (speed factor 1: v0 = the lane limit).
inline double bottleneck_lane_flow_vph(const BottleneckDef& def, double v_mps) {
  double mean_length = 0.0;
  for (const FleetClass& c : bottleneck_fleet(def)) mean_length += c.share * c.length_m;
  return 3600.0 * v_mps / (mean_length + idm_equilibrium_gap_m(v_mps, def.speed_limit_mps));
}

// The lane's ceiling: max over v of bottleneck_lane_flow_vph, and the speed at which. Inline,
// like the functions above, so that the environment specs (also built into the parser fuzzers,
// without the simulator) can state it.
struct LaneCeiling {
  double flow_vph = 0.0;
  double speed_mps = 0.0;
};
inline LaneCeiling bottleneck_lane_ceiling(const BottleneckDef& def) {
  LaneCeiling best;
  for (int k = 1; 0.1 * k < def.speed_limit_mps; ++k) {  // one peak: a 0.1 m/s grid finds it
    const double q = bottleneck_lane_flow_vph(def, 0.1 * k);
    if (q > best.flow_vph) best = {q, 0.1 * k};
  }
  return best;
}

struct IdealPlatoon {
  int32_t placed = 0;            // vehicles in the platoon
  int32_t measured = 0;          // of which started upstream of both zippers (the measured ones)
  double placed_flow_vph = 0.0;  // of the measured vehicles: v / their mean spacing as placed
  double zipper_flow_vph = 0.0;  // of the same, at the middle of edge 5 (after both zippers)
  double min_speed_mps = std::numeric_limits<double>::infinity();
  int64_t collisions = 0;
};

// The all-HV bottleneck (no noise, speed factor 1) with no inflow and the whole route filled
// by one platoon at speed v: each vehicle at its equilibrium gap behind the one ahead, in an
// order that alternates at both zippers, fleet types drawn by the seed, every vehicle asking
// to hold v (the engine's safe speed and zipper caps may still brake it). If the zippers pass
// it untouched, min_speed_mps == v and zipper_flow_vph == placed_flow_vph.
IdealPlatoon bottleneck_ideal_platoon(double v_mps, uint64_t seed);

}  // namespace mtc::scenarios

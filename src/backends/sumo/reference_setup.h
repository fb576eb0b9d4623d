#pragma once
// How the reference code (FLOW) configured SUMO per environment: the parts of its setup
// that are SUMO options rather than scenario data (reference notes 1.3-1.5, 3.2, 4.2, 5.2,
// 6.2, 7.2). The values are each environment's spec (env/env_spec.h SumoSettings), so the
// exporter and engine stay free of environment names.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/vehicle_type.h"

namespace mtc::sumo {

struct ReferenceSetup {
  // SUMO speed mode of every vehicle (bit 0 safe speed, 1 max accel, 2 max decel, 3 right
  // of way, 4 hard braking at red/yield): ring, intersection 25; figure eight 1; merge,
  // bottleneck 9. It governs the vehicles SUMO drives as well as the commanded ones.
  int speed_mode = 25;
  int lane_change_mode = 512;  // FLOW's "no_lc_safe"; the bottleneck uses 0
  // SUMO vType minGap of the vehicle types mtc drives (FLOW-IDM HVs), by type name; types
  // not listed get SUMO's default 2.5 m. The ring's HVs have minGap 0 in the reference.
  std::vector<std::pair<std::string, double>> min_gap_by_type;
  bool no_warnings = false;  // FLOW's print_warnings=False (bottleneck)
};

// The reference's setup for environment `env` (a scenario's name); unknown names get the
// defaults above.
ReferenceSetup reference_setup(std::string_view env);

// True if SUMO's own IDM drives vehicles of this type in the reference (intersection,
// merge, bottleneck HVs and the ring RV's reference warm-up): a type whose desired speed
// follows the lane (SUMO's speedFactor) or whose IDM parameters are SUMO's vType defaults.
// Vehicles of other types are driven by mtc's IDM + noise through slowDown, as FLOW did.
bool sumo_drives(const sim::VehicleType& t);

// SUMO's vType minGap for type t under setup r.
double sumo_min_gap(const ReferenceSetup& r, const sim::VehicleType& t);

}  // namespace mtc::sumo

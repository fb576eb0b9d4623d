#pragma once
// Intersection (paper Sec. "Intersection"; reference notes Sec. 5): a one-lane 4-way
// priority junction without signals. North/south is major, east/west yields.
#include <cstdint>

#include "scenarios/scenario.h"

namespace mtc::scenarios {

struct IntersectionDef {
  double approach_length_m = 100.0;
  double speed_limit_mps = 25.0;
  double junction_half_m = 9.4;         // the junction polygon spans +-9.4 m (netconvert)
  double ns_inflow_vph = 4000.0 / 3.0;  // per N/S approach, of which rv_share are RVs
  double rv_share = 0.2;
  double ew_inflow_vph = 500.0;  // per E/W approach, HVs only
  double depart_speed_mps = 20.0;
  double max_speed_mps = 20.0;
  double decel_mps2 = 7.5;
  double hv_noise = 0.2;
  bool all_hv = false;
  double dt_s = 0.1;
  int32_t warmup_steps = 0;
  int32_t horizon_steps = 400;
};

Scenario build_intersection(const IntersectionDef& def, uint64_t seed);

}  // namespace mtc::scenarios

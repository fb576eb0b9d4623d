#include "backends/sumo/reference_setup.h"

#include "scenarios/common.h"

namespace mtc::sumo {

ReferenceSetup reference_setup(std::string_view env) {
  ReferenceSetup r;
  if (env == "ring") {
    r.speed_mode = 25;
    r.min_gap_by_type = {{"human", 0.0}};
  } else if (env == "figure_eight") {
    r.speed_mode = 1;
  } else if (env == "intersection") {
    r.speed_mode = 25;
  } else if (env == "merge") {
    r.speed_mode = 9;
  } else if (env == "bottleneck") {
    r.speed_mode = 9;
    r.lane_change_mode = 0;
    r.no_warnings = true;
  }
  return r;
}

bool sumo_drives(const sim::VehicleType& t) {
  const sim::IdmParams& a = t.idm;
  const sim::IdmParams& b = scenarios::kSumoDefaultIdm;
  const bool sumo_idm = a.accel_mps2 == b.accel_mps2 && a.decel_mps2 == b.decel_mps2 &&
                        a.time_headway_s == b.time_headway_s && a.min_gap_m == b.min_gap_m &&
                        a.delta == b.delta;
  return t.v0_from_lane || sumo_idm;
}

double sumo_min_gap(const ReferenceSetup& r, const sim::VehicleType& t) {
  if (sumo_drives(t)) return t.idm.min_gap_m;
  for (const auto& [name, gap] : r.min_gap_by_type) {
    if (name == t.name) return gap;
  }
  return 2.5;
}

}  // namespace mtc::sumo

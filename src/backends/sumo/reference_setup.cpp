#include "backends/sumo/reference_setup.h"

#include "env/env_spec.h"
#include "scenarios/common.h"

namespace mtc::sumo {

ReferenceSetup reference_setup(std::string_view env) {
  ReferenceSetup r;
  const env::EnvironmentSpec* spec = env::find_environment_spec(env);
  if (!spec) return r;
  const env::SumoSettings& s = spec->sumo;
  r.speed_mode = s.speed_mode;
  r.lane_change_mode = s.lane_change_mode;
  for (const auto& [type, gap] : s.min_gap_by_type) r.min_gap_by_type.emplace_back(type, gap);
  r.no_warnings = s.no_warnings;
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

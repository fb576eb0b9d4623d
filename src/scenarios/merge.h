#pragma once
// Merge with two on-ramps (paper Sec. "Merge"; reference notes Sec. 6): a one-lane highway
// joined by a ramp at x = 150 (ramp yields) and another at x = 350 (highway yields, as
// netconvert decided in the reference network).
#include <cstdint>

#include "scenarios/scenario.h"

namespace mtc::scenarios {

struct MergeDef {
  double highway_inflow_vph = 1500.0;  // F, of which rv_share are RVs
  double ramp_inflow_vph = 200.0;      // M, on each ramp
  double rv_share = 0.1;
  double speed_limit_mps = 30.0;
  double highway_depart_speed_mps = 10.0;
  double ramp_depart_speed_mps = 7.5;
  // Reference quirk: top-ramp vehicles leave at the end of top_merge (x = 350) and never
  // reach the second merge. false lets them continue to the end of the highway.
  bool top_ramp_leaves_early = true;
  double hv_noise = 0.2;
  bool all_hv = false;
  double dt_s = 0.5;
  int32_t warmup_steps = 0;
  int32_t horizon_steps = 750;
};

Scenario build_merge(const MergeDef& def, uint64_t seed);

}  // namespace mtc::scenarios

#pragma once
// Heterogeneous bottleneck (paper Sec. "Bottleneck"; reference notes Sec. 7): four lanes
// drop to two and then one through zipper merges; five HV types of different lengths.
#include <cstdint>

#include "scenarios/scenario.h"

namespace mtc::scenarios {

struct BottleneckDef {
  double inflow_vph = 2500.0;  // F: total, of which rv_share are RVs
  double rv_share = 0.1;
  double speed_limit_mps = 23.0;
  double depart_speed_mps = 10.0;
  double zipper_length_m = 40.0;  // internal lanes of the two lane-drop junctions
  double hv_noise = 0.2;
  bool all_hv = false;
  double dt_s = 0.5;
  int32_t warmup_steps = 40;
  int32_t horizon_steps = 1000;
};

// The HV mix: (type name, length m, share of the HV inflow).
struct HvShare {
  const char* name;
  double length_m;
  double share;
};
inline constexpr HvShare kBottleneckHvMix[5] = {{"passenger", 5.0, 0.70},
                                                {"semitruck", 21.9, 0.10},
                                                {"motorcycle", 1.5, 0.10},
                                                {"delivery", 8.0, 0.05},
                                                {"public_bus", 12.2, 0.05}};

Scenario build_bottleneck(const BottleneckDef& def, uint64_t seed);

}  // namespace mtc::scenarios

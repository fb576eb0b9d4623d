#pragma once
// Figure eight (paper Sec. "Figure Eight"; reference notes Sec. 4): two 3/4-circle loops of
// radius r joined by a one-lane crossing, 13 HVs + 1 RV. Northbound has the right of way.
#include <cstdint>

#include "scenarios/scenario.h"

namespace mtc::scenarios {

struct FigureEightDef {
  double radius_m = 25.0;  // evaluation sweeps 18..32; training draws U[20, 30]
  double train_radius_min_m = 20.0;
  double train_radius_max_m = 30.0;
  int32_t num_hv = 13;
  int32_t num_rv = 1;
  double speed_limit_mps = 30.0;
  double crossing_length_m = 9.4;  // internal lanes through the centre node (netconvert)
  int32_t arc_points = 40;
  double hv_noise = 0.2;
  bool all_hv = false;  // RVs replaced by HVs (baselines)
  double dt_s = 0.1;
  int32_t warmup_steps = 750;
  int32_t horizon_steps = 1500;
};

Scenario build_figure_eight(const FigureEightDef& def, uint64_t seed);

}  // namespace mtc::scenarios

#pragma once
// The ring road (paper Sec. "Ring"; reference notes Sec. 3): 22 vehicles on a one-lane
// circle, stop-and-go waves forming from human-driver noise.
#include <cstdint>

#include "scenarios/scenario.h"

namespace mtc::scenarios {

// How the RV drives during the warm-up (before a policy controls it).
enum class RvWarmup {
  kHuman,             // paper: "the 22 vehicles act as HVs" (FLOW IDM + noise)
  kReferenceSumoIdm,  // reference code: SUMO's IDM with its vType defaults, no noise
};

struct RingDef {
  double length_m = 260.0;           // circumference of the normal lanes
  int32_t train_length_min_m = 220;  // training draws L ~ U{min..max} per reset
  int32_t train_length_max_m = 270;
  int32_t num_hv = 21;
  int32_t num_rv = 1;
  double speed_limit_mps = 30.0;
  // Each of the 4 nodes has an internal junction lane of this length, as netconvert
  // builds it for FLOW's ring (network length L + 0.4 m). 0 removes them.
  double junction_length_m = 0.1;
  int32_t arc_points = 40;  // polyline points per quarter (FLOW's resolution)
  double hv_noise = 0.2;    // sigma of the HV acceleration noise
  RvWarmup rv_warmup = RvWarmup::kHuman;
  bool all_hv = false;  // the RV is an HV (baselines): not flagged as an RV, so no env controls it
  double dt_s = 0.1;
  int32_t warmup_steps = 3000;
  int32_t horizon_steps = 3000;
};

// Human driver of the ring: FLOW's IDM (v0 30, T 1, a 1, b 1.5, delta 4, s0 2), 5 m long.
sim::VehicleType ring_human_type(double noise_sigma);
// The RV until a policy commands it: like an HV (paper) or as SUMO drove it (reference).
sim::VehicleType ring_robot_type(double noise_sigma, RvWarmup warmup);

// Builds the ring and places vehicles uniformly at speed 0 in the reference order
// (human_0 .. human_{n-1}, then the RVs; human_0 is the first RV's leader).
// Throws std::invalid_argument for impossible definitions (vehicles that do not fit).
Scenario build_ring(const RingDef& def, uint64_t seed);

}  // namespace mtc::scenarios

#pragma once
// One entry point for every environment by name, with the overrides the CLI exposes.
#include <cstdint>
#include <optional>
#include <string_view>

#include "scenarios/ring.h"
#include "scenarios/scenario.h"

namespace mtc::scenarios {

struct Overrides {
  std::optional<double> ring_length_m;    // ring
  std::optional<double> radius_m;         // figure eight
  std::optional<double> inflow_vph;       // merge highway F, bottleneck F
  std::optional<double> ramp_inflow_vph;  // merge M
  std::optional<double> hv_noise;         // all
  std::optional<RvWarmup> rv_warmup;      // ring
  bool all_hv = false;                    // RVs replaced by HVs (baselines)
};

// Throws std::invalid_argument for unknown names, and for overrides the environment does
// not have (e.g. --radius on the ring), naming the flag.
Scenario build_scenario(std::string_view env, const Overrides& o, uint64_t seed);

// The same checks without building: unknown names and foreign overrides throw.
void check_overrides(std::string_view env, const Overrides& o);

}  // namespace mtc::scenarios

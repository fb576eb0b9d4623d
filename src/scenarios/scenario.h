#pragma once
// A scenario is plain data: the network, vehicle types, initial state and episode timing.
// Builders (ring.h, ...) fill it; tests, benchmarks and the CLI all use the same builders.
#include <cstdint>
#include <string>

#include "sim/network.h"
#include "sim/state.h"
#include "sim/step.h"

namespace mtc::scenarios {

struct Scenario {
  std::string name;
  sim::Network network;
  sim::Params params;     // dt, lookahead, vehicle types
  sim::State initial;     // vehicles placed, derived fields refreshed
  int32_t warmup_steps = 0;   // simulated with every vehicle driven as an HV, never returned
  int32_t horizon_steps = 0;  // RL steps after the warm-up
};

}  // namespace mtc::scenarios

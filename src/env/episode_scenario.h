#pragma once
// From a config to the scenario of one episode (kept apart from env/config so that the config
// parser, fuzzed on its own, does not pull in the scenario builders).
#include <cstdint>

#include "env/config.h"
#include "scenarios/scenario.h"

namespace mtc::env {

// The scenario of one episode of c on a network of the given size (the environment draws it
// per reset; the commands pass c's fixed network.length_m / network.radius_m), with c's demand,
// noise and timing. The one path from a config to a scenario (train, eval, simulate, baseline,
// bench, render), so an edit of configs/<env>.yaml reaches every command.
scenarios::Scenario episode_scenario(const EnvConfig& c, double ring_length_m, double radius_m,
                                     uint64_t seed);
inline scenarios::Scenario episode_scenario(const EnvConfig& c, uint64_t seed) {
  return episode_scenario(c, c.ring_length_m, c.radius_m, seed);
}

}  // namespace mtc::env

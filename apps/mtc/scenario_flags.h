#pragma once
// The scenario flags shared by simulate, render and bench: the network size, demand, noise
// and ring warm-up of one episode, written into the command's environment config.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "env/config.h"
#include "scenarios/build.h"

namespace mtc::app {

struct ScenarioFlags {
  double length_m = 0, radius_m = 0, inflow_vph = 0, ramp_inflow_vph = 0, hv_noise = 0;
  std::string rv_warmup;
  CLI::Option *length = nullptr, *radius = nullptr, *inflow = nullptr, *ramp = nullptr,
              *noise = nullptr, *warmup = nullptr;

  void add_to(CLI::App* cmd);
  // The given flags onto c (a fixed network of that size, no randomisation); a flag the
  // environment does not have throws naming it ("--length does not apply to merge").
  void apply_to(env::EnvConfig& c) const;

 private:
  // Only the flags the user gave become overrides (checked against the environment).
  scenarios::Overrides overrides() const;
};

}  // namespace mtc::app

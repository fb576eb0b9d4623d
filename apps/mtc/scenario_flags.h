#pragma once
// The scenario flags shared by simulate, baseline and render.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "scenarios/build.h"

namespace mtc::app {

struct ScenarioFlags {
  double length_m = 0, radius_m = 0, inflow_vph = 0, ramp_inflow_vph = 0, hv_noise = 0;
  std::string rv_warmup;
  CLI::Option *length = nullptr, *radius = nullptr, *inflow = nullptr, *ramp = nullptr,
              *noise = nullptr, *warmup = nullptr;

  void add_to(CLI::App* cmd);
  // Only the flags the user gave become overrides.
  scenarios::Overrides overrides() const;
};

}  // namespace mtc::app

#pragma once
// The --engine flag shared by simulate, baseline, validate and bench: native (mtc's own
// simulator, the default) or sumo (SUMO 1.15 through libsumo, when built with it).
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "env/engine.h"

namespace mtc::app {

// Registers --engine on cmd, storing the choice in `engine` ("native" or "sumo").
CLI::Option* add_engine_flag(CLI::App* cmd, std::string& engine);
// True if this binary was built with the SUMO backend.
bool sumo_built();
// The engine called `name`; throws std::invalid_argument if it is "sumo" and this binary
// has no SUMO backend. A SUMO engine keeps its input files in `sumo_dir` if one is given.
std::unique_ptr<env::Engine> make_engine(const std::string& name, const std::string& sumo_dir = "");

}  // namespace mtc::app

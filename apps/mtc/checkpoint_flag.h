#pragma once
// --checkpoint of eval and sweep: a file of the run folder that mtc train writes
// (checkpoint.pt, best.pt, or a kept checkpoints/it<NNNN>.pt), never a path elsewhere.
#include <CLI/CLI.hpp>

namespace mtc::app {

void add_checkpoint_flag(CLI::App* cmd, std::string& checkpoint);

}  // namespace mtc::app

#pragma once
// A whole-network picture (lanes as filled 3.2 m strips, vehicles as the renderer's
// triangles / pointed boxes, HVs cyan, RVs red) so a network's geometry can be checked by
// eye. Written as gnuplot data + script, rendered to PNG like the other figures.
#include <string>

#include "sim/network.h"
#include "sim/state.h"
#include "sim/step.h"

namespace mtc::io {

// Writes <stem>.dat/<stem>.gp into dir and renders <stem>.png; returns the PNG path or ""
// (with *warning set) if gnuplot failed.
std::string write_network_plot(const std::string& dir, const std::string& stem,
                               const std::string& title, const sim::Network& net,
                               const sim::Params& params, const sim::State& s,
                               std::string* warning);

}  // namespace mtc::io

#pragma once
// FLOW-style emission CSV: one row per vehicle per step, the columns FLOW's
// emission files have, so existing FLOW analysis scripts read mtc output unchanged.
#include <cstdio>
#include <string>

#include "sim/network.h"
#include "sim/state.h"
#include "sim/step.h"

namespace mtc::io {

class EmissionWriter {
 public:
  // Throws std::runtime_error naming the path if it cannot be opened.
  explicit EmissionWriter(const std::string& path);
  ~EmissionWriter();
  EmissionWriter(const EmissionWriter&) = delete;
  EmissionWriter& operator=(const EmissionWriter&) = delete;

  // Appends one row per active vehicle at time time_s.
  void write(const sim::Network& net, const sim::Params& params, const sim::State& s,
             double time_s);

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

// "<type name>_<serial>", the id FLOW gives vehicles (human_0, rl_0, ...).
std::string vehicle_name(const sim::Params& params, const sim::State& s, int32_t id);

}  // namespace mtc::io

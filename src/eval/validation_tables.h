#pragma once
// `mtc validate`'s report: each setting's all-HV baseline on the native engine and on SUMO,
// side by side, as docs/validation.md's markdown and as JSON. Pure formatting; the command
// runs the baselines and writes the files.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "env/baseline.h"

namespace mtc::eval {

// One setting on both engines.
struct EnginePair {
  std::string env;
  bool noise0 = false;  // run with hv_noise 0 (the environment's SUMO settings say so)
  env::BaselineRow native, sumo, native_default;  // native_default: only when noise0
  double native_s = 0.0, sumo_s = 0.0;            // wall time of each engine's runs
};

struct ValidationRunInfo {
  int32_t seeds = 0;
  uint64_t seed_base = 0;
  std::vector<std::string> envs;  // as given to --env (empty: all)
  std::string git_rev, date, machine;
  double wall_s = 0.0;
};

// (native - SUMO) / |SUMO| (0 when SUMO's value is 0).
double rel_diff(double native, double sumo);

// docs/validation.md: the header, one metric table per environment, the closed loops' wave
// statistics, the intersection's queues and the wall time per environment.
std::string validation_markdown(const std::vector<EnginePair>& pairs, const ValidationRunInfo& run);
// {seeds, seed_base, git_rev, rows: [{env, setting, paper_metric, hv_noise, native, sumo, ...}]}.
nlohmann::json validation_json(const std::vector<EnginePair>& pairs, const ValidationRunInfo& run);

}  // namespace mtc::eval

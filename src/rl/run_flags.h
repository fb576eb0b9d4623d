#pragma once
// The command line's say over a run's config (mtc train). A new run is its config file, then
// --profile, --obs, --iterations, --envs, --seed, --engine, then each --set; a --set that
// contradicts one of those flags is refused rather than silently winning. A resumed run is
// its folder's config.yaml: a flag may repeat what the run already is, only --iterations may
// change it (applied, and recorded in config.yaml), anything else is refused in one line.
#include <optional>
#include <string>
#include <vector>

#include "rl/train_config.h"

namespace mtc::rl {

struct RunFlags {
  std::string env;                           // the positional environment
  std::string config, profile, obs, engine;  // "": not given
  std::optional<int> iterations, envs, seed;
  std::vector<std::string> set;
};

// The config of a new run. Throws io::ConfigError / std::invalid_argument in one line.
RunConfig new_run_config(const RunFlags& f);

// The config a resume of `stored` (the folder's config.yaml) runs with, or a one-line
// std::invalid_argument naming the flag that contradicts the stored run.
RunConfig resumed_run_config(const RunConfig& stored, const RunFlags& f);

}  // namespace mtc::rl

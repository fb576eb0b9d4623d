#pragma once
// Tiny training runs for the end-to-end tests: an environment's config with a short episode,
// trained into a fresh temporary folder.
#include <filesystem>
#include <string>
#include <utility>

#include "rl/train_config.h"
#include "rl/trainer.h"

namespace mtc {

// configs/<env>.yaml with the fast profile, one iteration, 100 warm-up and 200 RL steps.
inline rl::RunConfig tiny_config(const std::string& env, const std::string& obs) {
  rl::RunConfig c =
      rl::load_run_config(std::string(MTC_SOURCE_DIR) + "/configs/" + env + ".yaml", env);
  rl::apply_profile(c.train, "fast");
  c.env.observation = obs;
  c.train.iterations = 1;
  c.env.warmup_steps = 100;
  c.env.horizon_steps = 200;
  return c;
}

// Trains r into <temp>/name (emptied first): the folder and the weights' digest.
inline std::pair<std::filesystem::path, std::string> train_in_temp(const rl::RunConfig& r,
                                                                   int threads,
                                                                   const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  rl::TrainOptions t;
  t.out = d.string();
  t.progress = false;
  t.threads = threads;
  return {d, rl::train(r, t).weights_digest};
}

}  // namespace mtc

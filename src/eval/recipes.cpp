#include "eval/recipes.h"

#include <algorithm>
#include <filesystem>

#include "env/config.h"
#include "io/config.h"

namespace mtc::eval {
namespace fs = std::filesystem;

std::string recipes_dir() {
  return (fs::path(env::default_config_path("ring")).parent_path() / "recipes").string();
}

std::string recipe_path(const std::string& env, const std::string& obs, const std::string& dir) {
  return (fs::path(dir.empty() ? recipes_dir() : dir) / (env + "-" + obs + ".yaml")).string();
}

std::vector<std::string> apply_recipe(rl::RunConfig& cfg, const std::string& path) {
  if (!fs::exists(path)) return {};
  env::read_env_name(path, cfg.env.env);  // "is for merge, not ring" / "must start with env:"
  const rl::RunConfig before = cfg;
  const std::vector<std::string> keys = io::load_yaml(path, rl::run_schema(cfg));
  for (const char* owned :
       {"train.profile", "train.iterations", "train.seed", "observation.kind"}) {
    if (std::find(keys.begin(), keys.end(), owned) != keys.end()) {
      cfg = before;
      throw io::ConfigError(path + ": '" + owned +
                            "' is set by `mtc reproduce` (budget, seeds, file name), not by a "
                            "recipe");
    }
  }
  rl::check(cfg);
  return keys;
}

}  // namespace mtc::eval

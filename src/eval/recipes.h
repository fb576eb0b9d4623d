#pragma once
// Training recipes: configs/recipes/<env>-<obs>.yaml holds where `mtc reproduce` trains
// (env, obs) differently from the paper, each key with a comment saying why. A recipe is a
// run config (the same schema as rl::load_run_config: environment keys and `train:` keys)
// that starts with `env: <env>`; it is applied after the budget's training profile and
// before --set. A missing file means no deviation.
#include <string>
#include <vector>

#include "rl/train_config.h"

namespace mtc::eval {

// The folder of the recipes: `recipes/` beside the environment configs that
// env::default_config_path finds (configs/recipes from the source tree).
std::string recipes_dir();
// <dir>/<env>-<obs>.yaml (dir empty: recipes_dir()).
std::string recipe_path(const std::string& env, const std::string& obs,
                        const std::string& dir = "");

// Applies the recipe file at `path` to cfg (nothing when the file does not exist) and
// returns the keys it set. Unknown keys, wrong types and out-of-range values throw
// io::ConfigError with file:line:col; so do a recipe for another environment and keys the
// budget owns (train.profile, train.iterations, train.seed, observation.kind).
std::vector<std::string> apply_recipe(rl::RunConfig& cfg, const std::string& path);

}  // namespace mtc::eval

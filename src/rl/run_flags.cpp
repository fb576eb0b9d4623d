#include "rl/run_flags.h"

#include <fmt/format.h>

#include <functional>
#include <stdexcept>

#include "io/config.h"

namespace mtc::rl {
namespace {

// --set train.profile=X means --profile X (its values, not only its name).
std::string profile_of(const RunFlags& f) {
  std::string profile = f.profile;
  for (const std::string& kv : f.set) {
    if (kv.rfind("train.profile=", 0) != 0) continue;
    const std::string p = kv.substr(14);
    if (!profile.empty() && p != profile) {
      throw std::invalid_argument("--set " + kv + " contradicts --profile " + profile);
    }
    profile = p;
  }
  return profile;
}

// The flag that owns a --set key, and its value as the flag gave it ("" when not given).
std::pair<std::string, std::string> owner_of(const std::string& key, const RunFlags& f) {
  const auto num = [](const std::optional<int>& v) { return v ? std::to_string(*v) : ""; };
  if (key == "observation.kind") return {"--obs", f.obs};
  if (key == "train.engine") return {"--engine", f.engine};
  if (key == "train.iterations") return {"--iterations", num(f.iterations)};
  if (key == "train.envs") return {"--envs", num(f.envs)};
  if (key == "train.seed") return {"--seed", num(f.seed)};
  return {"", ""};
}

void refuse_set_against_flags(const RunFlags& f) {
  for (const std::string& kv : f.set) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;  // apply_key_value says what is wrong
    const auto [flag, value] = owner_of(kv.substr(0, eq), f);
    if (!flag.empty() && !value.empty() && kv.substr(eq + 1) != value) {
      throw std::invalid_argument("--set " + kv + " contradicts " + flag + " " + value);
    }
  }
}

// Each given flag as (how the user wrote it, what it does to a config), in the order a new
// run applies them.
using Step = std::pair<std::string, std::function<void(RunConfig&)>>;
std::vector<Step> steps_of(const RunFlags& f, const std::string& profile) {
  std::vector<Step> s;
  if (!profile.empty()) {
    s.push_back({"--profile " + profile, [=](RunConfig& c) { apply_profile(c.train, profile); }});
  }
  if (!f.obs.empty())
    s.push_back({"--obs " + f.obs, [=](RunConfig& c) { c.env.observation = f.obs; }});
  if (f.iterations) {
    const int n = *f.iterations;
    s.push_back(
        {"--iterations " + std::to_string(n), [=](RunConfig& c) { c.train.iterations = n; }});
  }
  if (f.envs) {
    const int n = *f.envs;
    s.push_back({"--envs " + std::to_string(n), [=](RunConfig& c) { c.train.envs = n; }});
  }
  if (f.seed) {
    const int n = *f.seed;
    s.push_back({"--seed " + std::to_string(n), [=](RunConfig& c) { c.train.seed = n; }});
  }
  if (!f.engine.empty()) {
    s.push_back({"--engine " + f.engine, [=](RunConfig& c) { c.train.engine = f.engine; }});
  }
  for (const std::string& kv : f.set) {
    if (kv.rfind("train.profile=", 0) == 0) continue;  // taken as the profile above
    s.push_back({"--set " + kv, [=](RunConfig& c) {
                   if (kv.rfind("env=", 0) == 0) {
                     throw io::ConfigError("--set cannot change the environment");
                   }
                   io::apply_key_value(kv, run_schema(c));  // checked as a whole at the end
                 }});
  }
  return s;
}

// The first key (other than train.iterations) on which two configs differ, as a message.
std::string differs(const RunConfig& stored, const RunConfig& asked) {
  const io::YamlDifference d =
      io::first_yaml_difference(to_yaml(stored), to_yaml(asked), {"train.iterations"});
  return d.key.empty() ? "" : fmt::format("{} is {} in the run, {} asked", d.key, d.a, d.b);
}

}  // namespace

RunConfig new_run_config(const RunFlags& f) {
  for (const std::string& kv : f.set) io::check_key_value(kv);  // before any message quotes it
  refuse_set_against_flags(f);
  const std::string profile = profile_of(f);
  // The profile goes beneath the file: a recipe's own lr or batch (--config) wins over the
  // profile's, as `mtc reproduce` applies recipes after the profile.
  RunConfig c = load_run_config(f.config.empty() ? env::default_config_path(f.env) : f.config,
                                f.env, profile);
  for (const auto& [flag, apply] : steps_of(f, "")) apply(c);
  check(c);
  return c;
}

RunConfig resumed_run_config(const RunConfig& stored, const RunFlags& f) {
  if (!f.env.empty() && f.env != stored.env.env) {
    throw std::invalid_argument("this run trains " + stored.env.env + ", not " + f.env);
  }
  if (!f.engine.empty() && f.engine != stored.train.engine) {
    throw std::invalid_argument("this run trains on the " + stored.train.engine + " engine, not " +
                                f.engine);
  }
  for (const std::string& kv : f.set) io::check_key_value(kv);  // before any message quotes it
  refuse_set_against_flags(f);
  const std::string profile = profile_of(f);
  const std::string how = "; a resumed run keeps its config (only --iterations may change)";
  RunConfig c = stored;
  for (const auto& [flag, apply] : steps_of(f, profile)) {
    RunConfig alone = stored;  // each flag against the run, so the message names the flag
    apply(alone);
    const std::string d = differs(stored, alone);
    if (!d.empty()) throw std::invalid_argument(flag + " contradicts the run: " + d + how);
    apply(c);
  }
  if (!f.config.empty()) {
    // The file as the command line applies it: repeating the command that made the run
    // (--obs, --profile, --set with --config) is no contradiction.
    RunFlags as_new = f;
    as_new.env = stored.env.env;
    const std::string d = differs(stored, new_run_config(as_new));
    if (!d.empty()) throw std::invalid_argument("--config " + f.config + ": " + d + how);
  }
  check(c);
  if (c.train.iterations != stored.train.iterations && stored.train.lr_schedule == "linear") {
    throw std::invalid_argument(
        "--iterations cannot change on resume with train.lr_schedule linear (the schedule "
        "runs to train.iterations = " +
        std::to_string(stored.train.iterations) + ")");
  }
  return c;
}

}  // namespace mtc::rl

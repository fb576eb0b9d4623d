#include "env/config.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scenarios/registry.h"

namespace mtc::env {

EnvConfig default_config(const std::string& env) {
  scenarios::require_environment(env);
  EnvConfig c;
  c.env = env;
  if (env == "ring") {
    c.dt_s = 0.1, c.warmup_steps = 3000, c.horizon_steps = 3000;
    c.action_range[0] = -1.0, c.action_range[1] = 1.0, c.slots = 1;
    c.camera_radius_m = 28.75;
  } else if (env == "figure_eight") {
    c.dt_s = 0.1, c.warmup_steps = 750, c.horizon_steps = 1500;
    c.action_range[0] = -3.0, c.action_range[1] = 3.0, c.slots = 1;
    c.camera_radius_m = 21.25;
    c.desired_velocity_mps = 10.0;
  } else if (env == "intersection") {
    c.dt_s = 0.1, c.warmup_steps = 0, c.horizon_steps = 400;
    c.action_range[0] = -7.0, c.action_range[1] = 7.0, c.slots = 5;
    c.camera_radius_m = 25.0, c.camera_mask = false, c.camera_fixed = true;
    c.randomize_network = false;
  } else if (env == "merge") {
    c.dt_s = 0.5, c.warmup_steps = 0, c.horizon_steps = 750;
    c.action_range[0] = -1.5, c.action_range[1] = 1.5, c.slots = 5;
    c.camera_radius_m = 41.25;
    c.inflow_vph = 1500.0, c.ramp_inflow_vph = 200.0;
    c.desired_velocity_mps = 20.0;
    c.randomize_network = false;
  } else if (env == "bottleneck") {
    c.dt_s = 0.5, c.warmup_steps = 40, c.horizon_steps = 1000;
    c.action_kind = "speed_cap";
    c.action_range[0] = 0.01, c.action_range[1] = 23.0, c.slots = 15;
    c.camera_radius_m = 25.0;
    c.inflow_vph = 2500.0;
    c.randomize_network = false;
  }
  return c;
}

std::vector<io::ConfigField> config_schema(EnvConfig& c) {
  using T = io::ConfigField::Type;
  std::vector<io::ConfigField> s;
  auto add = [&](std::string key, T type, void* target, double lo, double hi, std::string help,
                 std::vector<std::string> choices = {}) {
    s.push_back({std::move(key), type, target, lo, hi, std::move(choices), std::move(help)});
  };
  const std::string& e = c.env;
  add("env", T::kChoice, &c.env, 0, 0, "environment name",
      {"ring", "figure_eight", "intersection", "merge", "bottleneck"});
  if (e == "ring") {
    add("network.length_m", T::kDouble, &c.ring_length_m, 120, 10000,
        "circumference when not randomised");
    add("network.length_range_m", T::kIntRange, c.ring_length_range_m, 120, 10000,
        "L ~ U{low..high} per reset");
  }
  if (e == "figure_eight") {
    add("network.radius_m", T::kDouble, &c.radius_m, 8, 1000, "loop radius when not randomised");
    add("network.radius_range_m", T::kDoubleRange, c.radius_range_m, 8, 1000,
        "r ~ U on a 0.1 m grid per reset");
  }
  if (e == "ring" || e == "figure_eight") {
    add("network.randomize", T::kBool, &c.randomize_network, 0, 0,
        "draw the network size per reset");
  }
  if (e == "merge" || e == "bottleneck") {
    add("network.inflow_vph", T::kDouble, &c.inflow_vph, 0, 20000, "main inflow F (veh/h)");
  }
  if (e == "merge")
    add("network.ramp_inflow_vph", T::kDouble, &c.ramp_inflow_vph, 0, 20000, "each ramp M (veh/h)");
  add("network.all_hv", T::kBool, &c.all_hv, 0, 0, "replace RVs by HVs (baselines)");
  add("sim.dt_s", T::kDouble, &c.dt_s, 1e-3, 10, "simulation step (s)");
  add("sim.warmup_steps", T::kInt, &c.warmup_steps, 0, 1e7,
      "steps with every vehicle an HV, never returned");
  add("sim.horizon_steps", T::kInt, &c.horizon_steps, 1, 1e7, "RL steps per episode");
  add("sim.hv_noise", T::kDouble, &c.hv_noise, 0, 10,
      "std of the HV acceleration noise (0: reference)");
  if (e == "ring") {
    add("sim.rv_warmup", T::kChoice, &c.rv_warmup, 0, 0, "how the RV drives during warm-up",
        {"paper", "reference"});
  }
  add("action.kind", T::kChoice, &c.action_kind, 0, 0, "accel (m/s^2) or speed_cap (m/s)",
      {"accel", "speed_cap"});
  add("action.range", T::kDoubleRange, c.action_range, -100, 100, "bounds of each slot's action");
  add("action.slots", T::kInt, &c.slots, 1, 64, "controlled RVs (FIFO)");
  add("action.repeat", T::kInt, &c.action_repeat, 1, 1000,
      "simulation steps each action holds for; their rewards add up (1: the paper)");
  add("observation.kind", T::kChoice, &c.observation, 0, 0, "image, precise or position",
      e == "ring" ? std::vector<std::string>{"image", "precise", "position"}
                  : std::vector<std::string>{"image", "precise"});
  add("observation.camera.radius_m", T::kDouble, &c.camera_radius_m, 1, 1000,
      "mask radius (m); fixed view: half side");
  add("observation.camera.mask", T::kBool, &c.camera_mask, 0, 0, "zero pixels outside the circle");
  add("observation.camera.fixed", T::kBool, &c.camera_fixed, 0, 0,
      "fixed view at the junction centre");
  add("observation.camera.anchor", T::kChoice, &c.camera_anchor, 0, 0,
      "centre the view on the RV's centre or its front bumper (reference)", {"center", "front"});
  add("observation.history_frames", T::kInt, &c.history_frames, 1, 16,
      "each view as its last K frames, newest first (paper: 1)");
  add("observation.history_stride_steps", T::kInt, &c.history_stride_steps, 1, 1000,
      "steps between the frames of the history");
  if (e == "figure_eight") {
    add("observation.precise_layout", T::kChoice, &c.precise_layout, 0, 0,
        "precise observation: paper (every vehicle's speed and lap position) or ego (the RV's "
        "next crossing and the foes approaching it; a switch for learning's sake)",
        {"paper", "ego"});
  }
  if (e == "bottleneck") {
    add("observation.precise_outflow_window_s", T::kDouble, &c.precise_outflow_window_s, 0.1, 10000,
        "precise observation's outflow window: paper 20 s, reference 10 s");
  }
  if (e == "ring") {
    add("reward.speed_weight", T::kDouble, &c.reward_speed_weight, 0, 100,
        "paper 1, reference 0.2");
    add("reward.accel_penalty", T::kDouble, &c.reward_accel_penalty, 0, 100,
        "weight of mean |a_RV|");
  }
  if (e == "figure_eight" || e == "merge") {
    add("reward.kind", T::kChoice, &c.reward_kind, 0, 0,
        e == "merge" ? "desired_velocity (paper: with the headway term below) or mean_speed (the "
                       "paper's metric / v_des; a switch for learning's sake)"
                     : "desired_velocity (paper) or mean_speed (the paper's metric / v_des, "
                       "FLOW's evaluate reward)",
        {"desired_velocity", "mean_speed"});
  }
  if (e == "figure_eight" || e == "merge") {
    add("reward.desired_velocity_mps", T::kDouble, &c.desired_velocity_mps, 0.1, 100,
        "figure eight: paper 10, reference 20; merge 20");
  }
  if (e == "merge") {
    add("reward.headway_weight", T::kDouble, &c.headway_weight, 0, 100,
        "alpha of the headway term");
    add("reward.headway_max_s", T::kDouble, &c.headway_max_s, 0, 100, "h_max of the headway term");
    add("reward.clip_at_zero", T::kBool, &c.reward_clip_at_zero, 0, 0,
        "reward = max(r, 0) (reference)");
  }
  if (e == "intersection") {
    add("reward.stop_penalty", T::kDouble, &c.stop_penalty, 0, 100, "per vehicle at a standstill");
  }
  if (e == "bottleneck") {
    add("reward.outflow_window_s", T::kDouble, &c.outflow_window_s, 0.1, 10000,
        "paper 10 s, reference 5 s");
    add("reward.outflow_scale_vph", T::kDouble, &c.outflow_scale_vph, 1, 1e6,
        "reward = outflow / scale");
  }
  return s;
}

void check(const EnvConfig& c) {
  if (c.observation == "position" && c.env != "ring") {
    throw std::invalid_argument("observation 'position' exists only for the ring");
  }
  if (c.env == "bottleneck" && c.action_kind != "speed_cap") {
    throw std::invalid_argument("the bottleneck's action is a speed cap (action.kind: speed_cap)");
  }
  // The ring's reward penalises the commanded acceleration, so its action must be one. The
  // other environments' rewards do not read the action: a speed cap there is a deviation
  // for learning's sake (docs/paper-vs-reference.md), the driver model then drives the RV.
  if (c.env == "ring" && c.action_kind != "accel") {
    throw std::invalid_argument(
        "the ring's action is an acceleration (its reward penalises it): action.kind accel");
  }
  if (c.action_kind == "speed_cap" && c.action_range[0] <= 0.0) {
    throw std::invalid_argument("a speed cap range must be positive");
  }
  if (c.precise_layout != "paper" && c.observation != "precise") {
    throw std::invalid_argument("observation.precise_layout applies to precise observations only");
  }
  if (c.observation != "image" && (c.history_frames != 1 || c.history_stride_steps != 1)) {
    throw std::invalid_argument(
        "observation.history_frames and history_stride_steps apply to image observations only");
  }
  if (c.ring_length_range_m[0] * 1.0 / 22 <= 5.0) {
    throw std::invalid_argument("ring length range too short for 22 vehicles");
  }
}

std::string read_env_name(const std::string& path, const std::string& expected_env) {
  // The environment decides which keys exist, so read the top-level 'env' key first (YAML
  // itself: quoting, a byte-order mark and CRLF line ends are what the loader sees too).
  const std::string env = io::top_level_scalar(io::read_config_text(path), path, "env");
  if (env.empty())
    throw io::ConfigError(path + ": the config must name its environment ('env: <name>')");
  if (!expected_env.empty() && env != expected_env) {
    throw io::ConfigError("config '" + path + "' is for " + env + ", not " + expected_env);
  }
  return env;
}

EnvConfig load_config(const std::string& path, const std::string& expected_env) {
  const std::string env = read_env_name(path, expected_env);
  EnvConfig c;
  try {
    c = default_config(env);
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(path + ": " + e.what());
  }
  io::load_yaml(path, config_schema(c));
  if (c.env != env) throw io::ConfigError(path + ": 'env' given twice with different values");
  check(c);
  return c;
}

void apply_overrides(EnvConfig& c, const std::vector<std::string>& key_values,
                     const std::string& source) {
  for (const std::string& kv : key_values) {
    if (kv.rfind("env=", 0) == 0) throw io::ConfigError(source + " cannot change the environment");
    io::apply_key_value(kv, config_schema(c), source);
  }
  check(c);
}

std::string to_yaml(EnvConfig c) {
  return io::dump_yaml(config_schema(c), "# mtc environment config (resolved)\n");
}

scenarios::Overrides scenario_overrides(const EnvConfig& c, double ring_length_m, double radius_m) {
  scenarios::Overrides o;
  o.hv_noise = c.hv_noise;
  o.all_hv = c.all_hv;
  if (c.env == "ring") {
    o.ring_length_m = ring_length_m;
    o.rv_warmup = c.rv_warmup == "reference" ? scenarios::RvWarmup::kReferenceSumoIdm
                                             : scenarios::RvWarmup::kHuman;
  }
  if (c.env == "figure_eight") o.radius_m = radius_m;
  if (c.env == "merge" || c.env == "bottleneck") o.inflow_vph = c.inflow_vph;
  if (c.env == "merge") o.ramp_inflow_vph = c.ramp_inflow_vph;
  return o;
}

std::string default_config_path(const std::string& env) {
  namespace fs = std::filesystem;
  const fs::path local = fs::path("configs") / (env + ".yaml");
  if (fs::exists(local)) return local.string();
#ifdef MTC_CONFIG_DIR
  const fs::path installed = fs::path(MTC_CONFIG_DIR) / (env + ".yaml");
  if (fs::exists(installed)) return installed.string();
#endif
  return local.string();
}

}  // namespace mtc::env

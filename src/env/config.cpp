#include "env/config.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "env/env_spec.h"
#include "scenarios/registry.h"

namespace mtc::env {

EnvConfig default_config(const std::string& env) {
  const ConfigDefaults& d = environment_spec(env).defaults;
  EnvConfig c;
  c.env = env;
  c.dt_s = d.dt_s, c.warmup_steps = d.warmup_steps, c.horizon_steps = d.horizon_steps;
  c.action_kind = d.action_kind;
  c.action_range[0] = d.action_range[0], c.action_range[1] = d.action_range[1];
  c.slots = d.slots;
  c.camera_radius_m = d.camera_radius_m, c.camera_mask = d.camera_mask;
  c.camera_fixed = d.camera_fixed;
  c.randomize_network = d.randomize_network;
  c.inflow_vph = d.inflow_vph, c.ramp_inflow_vph = d.ramp_inflow_vph;
  c.desired_velocity_mps = d.desired_velocity_mps;
  return c;
}

namespace {

using T = io::ConfigField::Type;

// Collects a schema's fields in the order they are added (to_yaml writes them so).
struct Schema {
  std::vector<io::ConfigField> fields;
  void add(std::string key, T type, void* target, double lo, double hi, std::string help,
           std::vector<std::string> choices = {}) {
    fields.push_back({std::move(key), type, target, lo, hi, std::move(choices), std::move(help)});
  }
};

// network.*: the scenario parameters the environment has (scenarios/registry.h).
void network_keys(Schema& s, EnvConfig& c, const scenarios::ScenarioParams& p) {
  if (p.length) {
    s.add("network.length_m", T::kDouble, &c.ring_length_m, 120, 10000,
          "circumference when not randomised");
    s.add("network.length_range_m", T::kIntRange, c.ring_length_range_m, 120, 10000,
          "L ~ U{low..high} per reset");
  }
  if (p.radius) {
    s.add("network.radius_m", T::kDouble, &c.radius_m, 8, 1000, "loop radius when not randomised");
    s.add("network.radius_range_m", T::kDoubleRange, c.radius_range_m, 8, 1000,
          "r ~ U on a 0.1 m grid per reset");
  }
  if (p.length || p.radius || p.inflow) {
    s.add("network.randomize", T::kBool, &c.randomize_network, 0, 0,
          p.length || p.radius
              ? "draw the network size per reset"
              : "draw the inflow per reset from the paper's evaluation grid (not the paper)");
  }
  if (p.inflow) {
    s.add("network.inflow_vph", T::kDouble, &c.inflow_vph, 0, 20000, "main inflow F (veh/h)");
  }
  if (p.ramp_inflow) {
    s.add("network.ramp_inflow_vph", T::kDouble, &c.ramp_inflow_vph, 0, 20000,
          "each ramp M (veh/h)");
  }
  s.add("network.all_hv", T::kBool, &c.all_hv, 0, 0, "replace RVs by HVs (baselines)");
}

void sim_and_action_keys(Schema& s, EnvConfig& c, const scenarios::ScenarioParams& p) {
  s.add("sim.dt_s", T::kDouble, &c.dt_s, 1e-3, 10, "simulation step (s)");
  s.add("sim.warmup_steps", T::kInt, &c.warmup_steps, 0, 1e7,
        "steps with every vehicle an HV, never returned");
  s.add("sim.horizon_steps", T::kInt, &c.horizon_steps, 1, 1e7, "RL steps per episode");
  s.add("sim.hv_noise", T::kDouble, &c.hv_noise, 0, 10,
        "std of the HV acceleration noise (0: reference)");
  if (p.length) {  // the ring: its RV's warm-up driver goes with its length
    s.add("sim.rv_warmup", T::kChoice, &c.rv_warmup, 0, 0, "how the RV drives during warm-up",
          {"paper", "reference"});
  }
  s.add("action.kind", T::kChoice, &c.action_kind, 0, 0, "accel (m/s^2) or speed_cap (m/s)",
        {"accel", "speed_cap"});
  s.add("action.range", T::kDoubleRange, c.action_range, -100, 100, "bounds of each slot's action");
  s.add("action.slots", T::kInt, &c.slots, 1, 64, "controlled RVs (FIFO)");
  s.add("action.repeat", T::kInt, &c.action_repeat, 1, 1000,
        "simulation steps each action holds for; their rewards add up (1: the paper)");
}

void observation_keys(Schema& s, EnvConfig& c, const EnvironmentSpec& spec) {
  s.add("observation.kind", T::kChoice, &c.observation, 0, 0, "image, precise or position",
        spec.position_observation ? std::vector<std::string>{"image", "precise", "position"}
                                  : std::vector<std::string>{"image", "precise"});
  s.add("observation.camera.radius_m", T::kDouble, &c.camera_radius_m, 1, 1000,
        "mask radius (m); fixed view: half side");
  s.add("observation.camera.mask", T::kBool, &c.camera_mask, 0, 0,
        "zero pixels outside the circle");
  s.add("observation.camera.fixed", T::kBool, &c.camera_fixed, 0, 0,
        "fixed view at the junction centre");
  s.add("observation.camera.anchor", T::kChoice, &c.camera_anchor, 0, 0,
        "centre the view on the RV's centre or its front bumper (reference)", {"center", "front"});
  s.add("observation.history_frames", T::kInt, &c.history_frames, 1, 16,
        "each view as its last K frames, newest first (paper: 1)");
  s.add("observation.history_stride_steps", T::kInt, &c.history_stride_steps, 1, 1000,
        "steps between the frames of the history");
  s.add("observation.speedometer_mps", T::kDouble, &c.speedometer_mps, 0, 1000,
        "the RV's speed as the gray level of its view's top-left 8x8 corner, white at this "
        "speed (0: off, paper)");
  s.add("observation.speedometer_area", T::kChoice, &c.speedometer_area, 0, 0,
        "where the speedometer's gray is drawn: corner (the top-left 8x8) or mask (every pixel "
        "the circle mask leaves black)",
        {"corner", "mask"});
  if (spec.precise_layout_choice) {
    s.add("observation.precise_layout", T::kChoice, &c.precise_layout, 0, 0,
          std::string(spec.precise_layout_help), {"paper", "ego"});
  }
  if (spec.precise == PreciseKind::kLaneSegments) {  // the layout with an outflow entry
    s.add("observation.precise_outflow_window_s", T::kDouble, &c.precise_outflow_window_s, 0.1,
          10000, "precise observation's outflow window: paper 20 s, reference 10 s");
  }
}

// reward.*: the weights of the environment's reward kind.
void reward_keys(Schema& s, EnvConfig& c, const EnvironmentSpec& spec) {
  const RewardKind r = spec.reward;
  if (r == RewardKind::kWave) {
    s.add("reward.speed_weight", T::kDouble, &c.reward_speed_weight, 0, 100,
          "paper 1, reference 0.2");
    s.add("reward.accel_penalty", T::kDouble, &c.reward_accel_penalty, 0, 100,
          "weight of mean |a_RV|");
  }
  if (!spec.reward_kind_help.empty()) {
    s.add("reward.kind", T::kChoice, &c.reward_kind, 0, 0, std::string(spec.reward_kind_help),
          {"desired_velocity", "mean_speed"});
  }
  if (r == RewardKind::kDesiredVelocity || r == RewardKind::kMergeHeadway) {
    s.add("reward.desired_velocity_mps", T::kDouble, &c.desired_velocity_mps, 0.1, 100,
          "figure eight: paper 10, reference 20; merge 20");
  }
  if (r == RewardKind::kMergeHeadway) {
    s.add("reward.headway_weight", T::kDouble, &c.headway_weight, 0, 100,
          "alpha of the headway term");
    s.add("reward.headway_max_s", T::kDouble, &c.headway_max_s, 0, 100,
          "h_max of the headway term");
    s.add("reward.clip_at_zero", T::kBool, &c.reward_clip_at_zero, 0, 0,
          "reward = max(r, 0) (reference)");
  }
  if (r == RewardKind::kDelay) {
    s.add("reward.stop_penalty", T::kDouble, &c.stop_penalty, 0, 100,
          "per vehicle at a standstill");
  }
  if (r == RewardKind::kOutflow) {
    s.add("reward.outflow_window_s", T::kDouble, &c.outflow_window_s, 0.1, 10000,
          "paper 10 s, reference 5 s");
    s.add("reward.outflow_scale_vph", T::kDouble, &c.outflow_scale_vph, 1, 1e6,
          "reward = outflow / scale");
  }
}

// An unknown name's schema: no environment's own keys (loading it fails on the name).
const EnvironmentSpec& no_environment() {
  static const EnvironmentSpec s = [] {
    EnvironmentSpec e{};
    e.reward = RewardKind::kMeanSpeed;  // no environment's own reward: no reward.* keys
    return e;
  }();
  return s;
}

}  // namespace

std::vector<io::ConfigField> config_schema(EnvConfig& c) {
  const EnvironmentSpec* found = find_environment_spec(c.env);
  const EnvironmentSpec& spec = found ? *found : no_environment();
  const scenarios::ScenarioParams p =
      found ? scenarios::environment(spec.id).params : scenarios::ScenarioParams{};
  Schema s;
  std::vector<std::string> names;
  for (const scenarios::EnvironmentInfo& e : scenarios::environments()) names.emplace_back(e.name);
  s.add("env", T::kChoice, &c.env, 0, 0, "environment name", std::move(names));
  network_keys(s, c, p);
  sim_and_action_keys(s, c, p);
  observation_keys(s, c, spec);
  reward_keys(s, c, spec);
  return std::move(s.fields);
}

void check(const EnvConfig& c) {
  const EnvironmentSpec* spec = find_environment_spec(c.env);
  if (c.observation == "position" && !(spec && spec->position_observation)) {
    throw std::invalid_argument("observation 'position' exists only for the ring");
  }
  // The ring's reward penalises the commanded acceleration, so its action must be one; the
  // bottleneck's is a speed cap. The other environments' rewards do not read the action: a
  // speed cap there is a deviation for learning's sake (docs/paper-vs-reference.md), the
  // driver model then drives the RV.
  if (spec && !spec->required_action.empty() && c.action_kind != spec->required_action) {
    throw std::invalid_argument(std::string(spec->required_action_error));
  }
  if (c.action_kind == "speed_cap" && c.action_range[0] <= 0.0) {
    throw std::invalid_argument("a speed cap range must be positive");
  }
  // An image run carries the precise state too, for a precise critic or a teacher.
  if (c.precise_layout != "paper" && c.observation != "precise" && c.observation != "image") {
    throw std::invalid_argument(
        "observation.precise_layout applies to precise observations and to the precise state "
        "beside image ones only");
  }
  if (c.observation != "image" && (c.history_frames != 1 || c.history_stride_steps != 1)) {
    throw std::invalid_argument(
        "observation.history_frames and history_stride_steps apply to image observations only");
  }
  if (c.speedometer_mps > 0.0 && (c.observation != "image" || c.camera_fixed || !c.camera_mask)) {
    throw std::invalid_argument(
        "observation.speedometer_mps needs an image observation centred on the RV with the "
        "circle mask (it draws into the corner the mask leaves black)");
  }
  if (c.speedometer_area != "corner" && c.speedometer_mps <= 0.0) {
    throw std::invalid_argument(
        "observation.speedometer_area applies with observation.speedometer_mps > 0");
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

EnvConfig resolve_config(const std::string& env, const std::string& path,
                         const std::vector<std::string>& key_values) {
  scenarios::require_environment(env);  // "unknown environment 'rnig' (did you mean 'ring'?)"
  EnvConfig c = load_config(path.empty() ? default_config_path(env) : path, env);
  apply_overrides(c, key_values);
  return c;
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

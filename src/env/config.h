#pragma once
// The RL environment's configuration: one struct for all five environments, filled from
// the per-environment defaults (the paper's values; the reference code's where the paper is
// silent) and then from configs/<env>.yaml. docs/paper-vs-reference.md names the lines that
// switch to the reference code's values.
#include <string>
#include <vector>

#include "io/config.h"
#include "scenarios/build.h"

namespace mtc::env {

struct EnvConfig {
  std::string env = "ring";

  // --- network / demand (per environment; the schema admits only the env's own keys) ---
  double ring_length_m = 260.0;             // evaluation length (randomize off)
  int ring_length_range_m[2] = {220, 270};  // training: L ~ U{low..high} per reset
  double radius_m = 25.0;
  double radius_range_m[2] = {20.0, 30.0};  // training: r ~ U on a 0.1 m grid per reset
  bool randomize_network = true;
  double inflow_vph = 0.0;       // merge F, bottleneck F
  double ramp_inflow_vph = 0.0;  // merge M
  bool all_hv = false;           // RVs replaced by HVs (baselines)

  // --- simulation ---
  double dt_s = 0.1;
  int warmup_steps = 0;
  int horizon_steps = 0;
  double hv_noise = 0.2;
  std::string rv_warmup = "paper";  // ring: paper | reference

  // --- actions, per slot ---
  std::string action_kind = "accel";  // accel (m/s^2) | speed_cap (m/s)
  double action_range[2] = {-1.0, 1.0};
  int slots = 1;  // controlled RVs (FIFO); an RV beyond this drives and looks like an HV
  // Simulation steps each action holds for (1: the paper); the horizon stays in simulation
  // steps, so an episode has ceil(horizon / repeat) RL steps.
  int action_repeat = 1;

  // --- observations ---
  std::string observation = "image";  // image | precise | position (ring only)
  double camera_radius_m = 28.75;     // metres per pixel = 2 r / 84 (fixed view: half side)
  bool camera_mask = true;
  bool camera_fixed = false;             // intersection: a fixed square at the junction centre
  std::string camera_anchor = "center";  // center of the RV | front bumper (reference crops)
  // Frame history: each view as its last K frames, `history_stride_steps` steps apart (newest
  // first). The paper's observation is one frame (K = 1); a still frame does not show the RV's
  // own speed, the change between frames does (issue 13).
  int history_frames = 1;
  int history_stride_steps = 1;
  // Speedometer: the RV's own speed as the gray level of the 8 x 8 pixels in its view's
  // top-left corner, which the circle mask leaves black (white at this speed, 0: off, the
  // paper). Without it a stopped RV with nothing in view sees what a moving one sees, and
  // its mean action can hold it still for good (results/selection/README.md; issue 13).
  double speedometer_mps = 0.0;
  // Where the speedometer's gray goes: "corner" (those 8 x 8 pixels) or "mask" (every pixel
  // the circle mask blackens, about a fifth of the view: a signal the CNN cannot miss, where
  // the corner is one window of its first layer; results/ring_seeds/README.md).
  std::string speedometer_area = "corner";

  // Training only, set by the trainer from train.standstill_start_share / _s (not a config
  // key, so evaluations never have it): the share of episodes whose RVs brake at 1 m/s^2 and
  // hold still from standstill_start_s before the end of the warm-up.
  double standstill_start_share = 0.0;
  double standstill_start_s = 0.0;

  // --- rewards ---
  double reward_speed_weight = 1.0;  // ring: w mean(v) - c mean|a|  (reference w = 0.2)
  double reward_accel_penalty = 4.0;
  double desired_velocity_mps = 10.0;  // figure eight (paper 10, reference 20), merge 20
  // Figure eight: "desired_velocity" (the paper's) or "mean_speed" (mean(v) / v_des). The
  // paper's reward is highest for equal speeds, so it does not rank controllers by the mean
  // speed the paper reports (results/learning/README.md); the mean speed does.
  std::string reward_kind = "desired_velocity";
  double headway_weight = 0.1;  // merge: + alpha sum_slots min(h_i - h_max, 0)
  double headway_max_s = 1.0;
  bool reward_clip_at_zero = true;  // merge
  double stop_penalty = 0.2;        // intersection: - 0.2 x (vehicles at a standstill)
  double outflow_window_s = 10.0;   // bottleneck: outflow over the last 10 s (ref. 5 s) / 2000
  double outflow_scale_vph = 2000.0;
  // Figure eight's precise layout: "paper" (every vehicle's speed and lap position, id order)
  // or "ego" (the RV's own view of its next crossing; a deviation for learning's sake).
  std::string precise_layout = "paper";
  double precise_outflow_window_s = 20.0;  // bottleneck precise observation (ref. 10 s)
};

// The defaults of an environment (throws std::invalid_argument for unknown names).
EnvConfig default_config(const std::string& env);

// The schema of the keys an environment's config may hold, bound to c's fields.
std::vector<io::ConfigField> config_schema(EnvConfig& c);

// default_config(env of the file) overridden by the file. The file must name its env
// (and be for expected_env when one is given).
// Throws io::ConfigError with file:line:col on any problem, std::invalid_argument for
// inconsistent values (e.g. an image observation with a zero camera radius).
EnvConfig load_config(const std::string& path, const std::string& expected_env = "");
// The file's top-level `env:` value (checked against expected_env when one is given).
std::string read_env_name(const std::string& path, const std::string& expected_env = "");
// Applies "key=value" overrides (the CLI's --set) on top of c; `source` labels errors.
void apply_overrides(EnvConfig& c, const std::vector<std::string>& key_values,
                     const std::string& source = "--set");
void check(const EnvConfig& c);
// RL steps (decisions) in an episode: the horizon over the action repeat, rounded up.
inline int decisions_per_episode(const EnvConfig& c) {
  return (c.horizon_steps + c.action_repeat - 1) / c.action_repeat;
}

// The resolved config as YAML (saved into run folders; loads back to the same config).
std::string to_yaml(EnvConfig c);

// A command's config: `path` (default configs/<env>.yaml) over the environment's defaults,
// then the "key=value" overrides of --set. Throws for an unknown environment name.
EnvConfig resolve_config(const std::string& env, const std::string& path,
                         const std::vector<std::string>& key_values);

// configs/<env>.yaml relative to the source tree (MTC_CONFIG_DIR) or the working directory.
std::string default_config_path(const std::string& env);

}  // namespace mtc::env

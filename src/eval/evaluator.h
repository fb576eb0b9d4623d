#pragma once
// Evaluation with the paper's protocol: R rollouts of one episode each (network
// randomisation off, distinct seeds), the paper's metric per rollout, mean and population
// std across rollouts. The policy acts with its mean action unless stochastic. The header
// is torch-free (the policy is opaque), so the CLI and the sweeps compile without libtorch.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "env/baseline.h"
#include "env/engine.h"
#include "eval/recording_engine.h"
#include "io/time_space.h"
#include "rl/train_config.h"

namespace mtc::eval {

// A trained policy (the actor-critic with the run's weights).
class Policy;
struct PolicyInfo {
  std::string model;  // cnn | mlp
  int64_t iteration = 0, env_steps = 0;
  std::string weights_digest;
};

// Loads RUN/<checkpoint> (the last iteration's checkpoint.pt, or best.pt: the best
// deterministic evaluation during training) for the run config `cfg` (RUN/config.yaml).
// Throws std::runtime_error naming the path when the folder or checkpoint is missing.
std::shared_ptr<const Policy> load_policy(const std::string& run_dir, const rl::RunConfig& cfg,
                                          const std::string& checkpoint = "checkpoint.pt");
PolicyInfo policy_info(const Policy& p);

// RUN/config.yaml, with a clear error when RUN is not a run folder.
rl::RunConfig load_run(const std::string& run_dir);

struct EvalOptions {
  int32_t rollouts = 10;
  bool stochastic = false;  // sample actions instead of the policy mean
  uint64_t seed = 0;        // rollout k's env seed = rollout_seed(seed, k)
  int32_t threads = 1;      // results do not depend on it
  // Engine per rollout (null: native). one_per_process engines (SUMO) run the rollouts one
  // after another, each with its own engine.
  std::function<std::unique_ptr<env::Engine>()> engine_factory;
  bool one_per_process = false;
  bool record_time_space = false;   // rollout 0: every vehicle along the main route
  bool record_final_frame = false;  // rollout 0: the state at the episode's last step
  double sample_every_s = 0.5;      // time-space sampling period
  // The share of rollouts (a per-rollout draw) whose RVs are held still for the warm-up's
  // last run.train.standstill_start_s, as training's standstill starts: does the mean
  // action drive off again from a stop (mtc eval --standstill-starts)? 0: the paper's.
  double standstill_start_share = 0.0;
};

// A rollout whose mean speed over the metric's window is below this stalled: the RV held
// traffic still (a deterministic policy's fixed point; results/training/README.md).
inline constexpr double kStalledMps = 0.5;

struct RolloutResult {
  uint64_t seed = 0;
  double metric = 0.0, mean_speed_mps = 0.0, outflow_vph = 0.0, episode_return = 0.0;
  int32_t length = 0;  // RL steps
  bool terminated = false;
  int64_t collisions = 0;
  // Inflow networks: vehicles put in, and due but still waiting to go in at the end. A
  // policy that holds traffic back at an entry raises the in-network mean speed while the
  // backlog grows, so the backlog belongs beside the speed.
  int64_t inserted = 0, backlog = 0;
  double mean_speed_with_backlog_mps = 0.0;              // the backlog counted at speed 0
  std::vector<std::pair<std::string, int32_t>> stopped;  // per lane group, last step
};

// How many of the rollouts stalled (mean speed below kStalledMps).
int32_t count_stalled(const std::vector<RolloutResult>& rollouts);

struct EvalResult {
  std::string env, observation, paper_metric;
  bool all_hv = false, stochastic = false;
  int32_t vehicles = 0;             // at the start of the RL period of rollout 0 (ring 22)
  double network_length_m = 0.0;    // one lap (ring, figure eight), else route 0's length
  double density_veh_per_km = 0.0;  // vehicles / lap (ring, figure eight), else 0
  double speed_window_s = 0.0, outflow_window_s = 0.0;
  std::vector<RolloutResult> rollouts;
  env::Moments metric, mean_speed, outflow, episode_return, backlog, mean_speed_with_backlog;
  std::vector<std::pair<std::string, env::Moments>> stopped;
  int32_t terminated = 0;
  int32_t stalled = 0;  // rollouts whose mean speed stayed below kStalledMps (e.g. a stopped ring)
  int64_t collisions = 0;
  // rollout 0, when recorded
  std::vector<io::TimeSpaceSample> time_space;
  double time_space_road_m = 0.0;
  std::optional<FinalFrame> final_frame;
};

// Evaluates `policy` (null: every RV replaced by an HV, the all-HV baseline under the same
// protocol and seeds) on env config `c` (taken as given: callers switch randomisation off
// with eval::at_setting). A pure function of (policy, c, options minus threads).
EvalResult evaluate(const rl::RunConfig& run, const env::EnvConfig& c, const Policy* policy,
                    const EvalOptions& o);

}  // namespace mtc::eval

#pragma once
// One RL environment: episodes of warm-up + horizon steps over a scenario, the RV slots,
// observations (image frames / precise vectors), rewards, termination and the paper's
// per-episode metric. Allocation happens at construction and at reset (a new network for
// the ring and figure eight), never in step.
#include <cstdint>
#include <memory>
#include <vector>

#include "env/config.h"
#include "env/engine.h"
#include "env/episode_metrics.h"
#include "env/precise_obs.h"
#include "env/reward.h"
#include "env/slots.h"
#include "render/bev.h"
#include "scenarios/scenario.h"

namespace mtc::env {

inline constexpr int32_t kImageSize = 84;

struct StepResult {
  float reward = 0.0f;
  bool terminated = false;  // an RV crashed, or a non-finite action arrived
  bool truncated = false;   // the horizon was reached
  int32_t nonfinite_actions = 0;
  bool crashed = false;
};

class Env {
 public:
  Env(EnvConfig config, uint64_t seed);
  ~Env();
  Env(Env&&) noexcept;
  Env& operator=(Env&&) noexcept;

  const EnvConfig& config() const { return cfg_; }
  bool image_observation() const { return cfg_.observation == "image"; }
  int32_t num_slots() const { return cfg_.slots; }
  // Image: channels of 84x84 bytes: per view (one per slot; one for the fixed junction
  // view) its observation.history_frames frames, newest first.
  int32_t image_channels() const;
  int32_t image_bytes() const { return image_channels() * kImageSize * kImageSize; }
  int32_t vector_dim() const { return vector_dim_; }

  // Starts the next episode (its network size and seed are drawn from the env's seed and
  // the episode counter), runs the warm-up and writes the first observation into whichever
  // of image / vec the observation kind uses (the other may be null). An image env given a
  // vec writes its precise state there as well (vector_dim() floats).
  void reset(uint8_t* image, float* vec);
  // actions: num_slots values in the action's units; slots without an RV ignore theirs.
  StepResult step(const float* actions, uint8_t* image, float* vec);

  // Metrics of the episode so far (the final ones once step returned done).
  EpisodeMetrics metrics() const;
  int64_t episodes_started() const { return episode_; }
  // The episode the next reset() starts (episodes are numbered per env seed).
  void set_next_episode(int64_t episode) { episode_ = episode; }
  int32_t rl_step() const { return t_; }

  // The engine that steps the simulation (native unless replaced, e.g. by SUMO); takes
  // effect at the next reset.
  void set_engine(std::unique_ptr<Engine> engine) { engine_ = std::move(engine); }
  const Engine& engine() const { return *engine_; }

  const scenarios::Scenario& scenario() const { return *sc_; }
  const sim::State& state() const { return s_; }
  const RvSlots& slots() const { return *slots_; }

  // Writes the current observation (used by reset/step; public for the renderer CLI). With
  // a frame history, each call also records the current frames as the newest.
  void observe(uint8_t* image, float* vec);

 private:
  double outflow_vph(double window_s) const;
  // One simulation step under the clipped actions of the slots' RVs; returns its reward.
  float sim_step();
  // Whether the last simulation step's collisions involved a controlled RV.
  bool last_step_crashed() const;
  int32_t views() const { return cfg_.camera_fixed ? 1 : cfg_.slots; }
  // Renders view k (slot k's RV, or the fixed view) into out.
  void render_view(int32_t k, uint8_t* out);
  // observation.speedometer_mps: the RV's speed as the gray level of the view's corner.
  void draw_speedometer(double speed_mps, uint8_t* out) const;
  // A standstill start's warm-up steps (standstill_start_share): every RV brakes to a stop.
  void hold_rvs_still();
  // observe() with observation.history_frames > 1: records the current frames in the
  // history ring and writes each view's last K frames.
  void observe_history(uint8_t* image);
  // Builds episode `episode`'s scenario, slots, renderer and recorder (no simulation).
  void start_episode(int64_t episode);

  EnvConfig cfg_;
  uint64_t seed_;
  int64_t episode_ = 0;
  int32_t t_ = 0;  // RL steps taken in this episode
  std::unique_ptr<Engine> engine_ = make_native_engine();
  std::unique_ptr<scenarios::Scenario> sc_;
  sim::State s_;
  std::unique_ptr<RvSlots> slots_;
  std::unique_ptr<render::BevRenderer> renderer_;
  double renderer_network_key_ = -1.0;
  std::unique_ptr<EpisodeRecorder> recorder_;
  PreciseKind precise_kind_;
  RewardKind reward_kind_;
  // The config's kinds resolved once, so the step path compares no strings.
  sim::Control slot_control_;  // how the slots' commands drive their RVs
  bool camera_front_;          // views centred on the RV's front bumper (else its centre)
  int32_t vector_dim_ = 0;
  PreciseScratch scratch_;
  std::vector<int64_t> arrivals_;  // cumulative arrivals of the last steps (ring buffer)
  std::vector<float> clipped_;
  // Frame history: depth = (K - 1) x stride + 1 frames per view in a ring; a view whose
  // vehicle changed (and every view after a reset) starts with its current frame repeated.
  std::vector<uint8_t> history_;
  int32_t history_depth_ = 1;
  int32_t standstill_from_step_ = INT32_MAX;  // warm-up steps after this one hold the RVs still
  int32_t history_newest_ = 0;
  std::vector<int32_t> history_vehicle_;  // per view: whose frames the ring holds (-2: none)
};

}  // namespace mtc::env

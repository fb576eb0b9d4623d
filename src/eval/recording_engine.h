#pragma once
// An engine wrapper that watches one episode of one environment: the (position, speed) of
// every vehicle along the main route for a time-space diagram (warm-up included, which
// Env runs inside reset) and a copy of the state at the episode's last step (the
// intersection figure). It delegates the simulation to the engine it wraps, so results are
// bit-identical with or without it.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "env/engine.h"
#include "io/time_space.h"

namespace mtc::eval {

struct FinalFrame {
  sim::Network network;
  sim::Params params;
  sim::State state;
};

class RecordingEngine final : public env::Engine {
 public:
  // total_steps: warm-up + horizon; sample_every: steps between time-space samples.
  RecordingEngine(std::unique_ptr<env::Engine> inner, int64_t total_steps, int64_t sample_every);
  std::string_view name() const override { return inner_->name(); }
  void reset(const scenarios::Scenario& sc, sim::State& s) override;
  void step(const scenarios::Scenario& sc, sim::State& s) override;

  // Filled during the first episode only (later episodes run unrecorded).
  std::vector<io::TimeSpaceSample> samples;
  std::optional<FinalFrame> final_frame;
  double road_length_m = 0.0;

 private:
  std::unique_ptr<env::Engine> inner_;
  int64_t total_steps_, sample_every_;
  int64_t episode_ = 0, step_ = 0;
  std::vector<double> offsets_;  // distance along route 0 per lane (-1: not on it)
  double loop_ = 0.0;
};

}  // namespace mtc::eval

#pragma once
// What advances a scenario's State by one step: the native simulator (the default) or an
// optional backend such as SUMO (src/backends/sumo). Env and the baselines hold one, so
// observations, rewards and metrics come from the same code whichever engine ran.
//
// The native engine is sim::step itself; the interface costs one virtual call per
// environment step and keeps the native path bit-identical.
#include <memory>
#include <string_view>

#include "scenarios/scenario.h"
#include "sim/state.h"
#include "sim/step.h"

namespace mtc::env {

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string_view name() const = 0;
  // Starts an episode of `sc`. On entry `s` is sc.initial; on return it is the engine's
  // state at step 0 (the native engine leaves it as it is).
  virtual void reset(const scenarios::Scenario& sc, sim::State& s) = 0;
  // Advances `s` by sc.params.dt_s, honouring s.control / s.command of every vehicle.
  virtual void step(const scenarios::Scenario& sc, sim::State& s) = 0;
};

class NativeEngine final : public Engine {
 public:
  std::string_view name() const override { return "native"; }
  void reset(const scenarios::Scenario&, sim::State&) override {}
  void step(const scenarios::Scenario& sc, sim::State& s) override {
    sim::step(sc.network, sc.params, s);
  }
};

inline std::unique_ptr<Engine> make_native_engine() { return std::make_unique<NativeEngine>(); }

}  // namespace mtc::env

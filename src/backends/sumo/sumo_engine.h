#pragma once
// SumoEngine: the same State advanced by SUMO (libsumo, in this process) instead of
// sim::step, so every environment can run on the reference engine and the native engine
// can be checked against it (docs/architecture.md, "SUMO backend").
//
// Per episode the scenario is exported (network_export, demand_export), built with
// netconvert and loaded with the reference's options. Each step applies mtc's commands the
// way FLOW did (accelerations via slowDown(v + a dt, 1 ms), speed caps via setMaxSpeed,
// FLOW-IDM HVs driven by mtc's IDM + noise through slowDown), runs one SUMO step and
// mirrors every vehicle's lane, position, speed, acceleration and leader into the State.
// libsumo types never leave this library. libsumo runs one simulation per process: only
// one SumoEngine may exist at a time.
#include <cstdint>
#include <memory>
#include <string>

#include "env/engine.h"

namespace mtc::sumo {

struct SumoOptions {
  std::string run_dir;      // where inputs go; empty: a temporary folder, removed afterwards
  bool keep_files = false;  // keep the temporary folder
  int64_t sumo_seed = -1;   // SUMO's --seed; -1: derived from the scenario's seed
};

// What SUMO reported during the current episode (and in total).
struct SumoCounters {
  int64_t collisions = 0;  // colliding vehicles (SUMO's collision check, junctions included)
  int64_t teleports = 0;   // starting teleports (FLOW's crash signal)
  int64_t steps = 0;
};

class SumoEngine final : public env::Engine {
 public:
  // Throws std::runtime_error if another SumoEngine is alive in this process.
  explicit SumoEngine(SumoOptions options = {});
  ~SumoEngine() override;
  SumoEngine(const SumoEngine&) = delete;
  SumoEngine& operator=(const SumoEngine&) = delete;

  std::string_view name() const override { return "sumo"; }
  void reset(const scenarios::Scenario& sc, sim::State& s) override;
  void step(const scenarios::Scenario& sc, sim::State& s) override;

  const SumoCounters& episode_counters() const;
  const std::string& net_file() const;  // the .net.xml of the current episode
  const std::string& run_dir() const;
  // Largest |SUMO - mtc| lane length (internal lane chains included) of the loaded network.
  double max_lane_length_difference_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mtc::sumo

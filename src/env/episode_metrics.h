#pragma once
// The paper's per-episode metrics, recorded step by step: mean speed over a trailing
// window (ring: last 100 s; figure eight, intersection, merge: the RL period), outflow over
// a trailing window (bottleneck: last 500 s), stopped vehicles per lane group at the end.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "env/speed_stats.h"
#include "scenarios/scenario.h"

namespace mtc::env {

struct EpisodeMetrics {
  double mean_speed_mps = 0.0;  // mean over the window's steps of the mean vehicle speed
  // The same with the vehicles waiting to enter (the inflow backlog) counted at speed 0: a
  // queue held outside the network counts like one inside it (equal on loops).
  double mean_speed_with_backlog_mps = 0.0;
  double speed_std_mps = 0.0;  // over all (vehicle, step) samples of the window
  double min_speed_mps = 0.0;
  double max_speed_mps = 0.0;
  double outflow_vph = 0.0;  // arrivals in the outflow window, per hour
  double speed_window_s = 0.0;
  double outflow_window_s = 0.0;
  std::vector<std::pair<std::string, int32_t>> stopped;  // per lane group, at the last step
  int64_t collisions = 0;
  int64_t inserted = 0;
  int64_t arrivals = 0;
  int64_t backlog = 0;
  int32_t in_network = 0;
  double wave_onset_s = -1.0;

  // The value the paper reports for this environment.
  double paper_value(const std::string& metric) const {
    return metric == "outflow" ? outflow_vph : mean_speed_mps;
  }
  // paper_value, or the backlog-inclusive mean speed for "mean_speed_with_backlog".
  double value(const std::string& metric) const {
    return metric == "mean_speed_with_backlog" ? mean_speed_with_backlog_mps : paper_value(metric);
  }
};

// Stopped = slower than this (m/s): SUMO's halting threshold.
inline constexpr double kStoppedMps = 0.1;

class EpisodeRecorder {
 public:
  // total_steps: the steps the episode will run after the initial state.
  EpisodeRecorder(const scenarios::Scenario& sc, int64_t total_steps);
  // Call after every step; `step` counts from 1.
  void add(const sim::State& s, int64_t step);
  EpisodeMetrics result(const sim::State& final_state) const;

 private:
  const scenarios::Scenario& sc_;
  int64_t total_steps_;
  int64_t speed_from_, outflow_from_;  // first step inside each window
  SpeedAccumulator speeds_;
  WaveOnset onset_;
  double step_mean_sum_ = 0.0;
  double with_backlog_sum_ = 0.0;
  int64_t step_means_ = 0;
  int64_t arrivals_at_window_start_ = -1;
};

}  // namespace mtc::env

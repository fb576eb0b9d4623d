#include "env/episode_metrics.h"

#include <algorithm>
#include <cmath>

namespace mtc::env {

EpisodeRecorder::EpisodeRecorder(const scenarios::Scenario& sc, int64_t total_steps)
    : sc_(sc), total_steps_(total_steps) {
  const double dt = sc.params.dt_s;
  const auto window = [&](double w_s) {
    const int64_t n = w_s > 0.0 ? std::llround(w_s / dt) : total_steps;
    return std::max<int64_t>(1, total_steps - std::min(n, total_steps) + 1);
  };
  speed_from_ = window(sc.speed_window_s);
  outflow_from_ = window(sc.outflow_window_s);
  if (outflow_from_ == 1) arrivals_at_window_start_ = sc.initial.arrivals;
}

void EpisodeRecorder::add(const sim::State& s, int64_t step) {
  onset_.add(s, static_cast<double>(step) * sc_.params.dt_s);
  if (step + 1 == outflow_from_) arrivals_at_window_start_ = s.arrivals;
  if (step < speed_from_) return;
  speeds_.add(s);
  if (s.num_active > 0) {
    double sum = 0.0;
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (s.active[id]) sum += s.speed_mps[id];
    }
    step_mean_sum_ += sum / s.num_active;
    ++step_means_;
    with_backlog_sum_ += sum / static_cast<double>(s.num_active + s.backlog);
  }
}

EpisodeMetrics EpisodeRecorder::result(const sim::State& s) const {
  EpisodeMetrics m;
  const SpeedStats st = speeds_.result();
  m.mean_speed_mps = step_means_ > 0 ? step_mean_sum_ / static_cast<double>(step_means_) : 0.0;
  m.mean_speed_with_backlog_mps =
      step_means_ > 0 ? with_backlog_sum_ / static_cast<double>(step_means_) : 0.0;
  m.speed_std_mps = st.std_mps;
  m.min_speed_mps = st.min_mps;
  m.max_speed_mps = st.max_mps;
  const double dt = sc_.params.dt_s;
  m.speed_window_s = static_cast<double>(total_steps_ - speed_from_ + 1) * dt;
  m.outflow_window_s = static_cast<double>(total_steps_ - outflow_from_ + 1) * dt;
  const int64_t base = arrivals_at_window_start_ >= 0 ? arrivals_at_window_start_ : 0;
  m.outflow_vph = m.outflow_window_s > 0.0
                      ? 3600.0 * static_cast<double>(s.arrivals - base) / m.outflow_window_s
                      : 0.0;
  for (const scenarios::LaneGroup& g : sc_.lane_groups) {
    if (g.name.rfind("obs_", 0) == 0) continue;  // observation layout, not a metric
    int32_t stopped = 0;
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (!s.active[id] || s.speed_mps[id] >= kStoppedMps) continue;
      if (std::find(g.lanes.begin(), g.lanes.end(), s.lane[id]) != g.lanes.end()) ++stopped;
    }
    m.stopped.emplace_back(g.name, stopped);
  }
  m.collisions = s.collisions;
  m.inserted = s.inserted;
  m.arrivals = s.arrivals;
  m.backlog = s.backlog;
  m.in_network = s.num_active;
  m.wave_onset_s = onset_.onset_s();
  return m;
}

}  // namespace mtc::env

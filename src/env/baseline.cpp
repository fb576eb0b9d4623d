#include "env/baseline.h"

#include <fmt/format.h>

#include <cmath>

#include "env/env_spec.h"
#include "env/episode_scenario.h"
#include "sim/step.h"

namespace mtc::env {

Moments moments(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  double sum = 0.0;
  for (double x : v) sum += x;
  m.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(ss / static_cast<double>(v.size()));
  return m;
}

std::vector<BaselineSetting> grid_settings(const GridSpec& g) {
  std::vector<BaselineSetting> out;
  for (const auto& [v, m] : g.points) {
    BaselineSetting s;
    switch (g.axis) {
      case GridAxis::kRingLength:  // x: the density of the ring's 22 vehicles (veh/km)
        s = {fmt::format("L={:.0f}", v), 1000.0 * 22 / v, {}};
        s.overrides.ring_length_m = v;
        break;
      case GridAxis::kRadius:
        s = {fmt::format("r={:.0f}", v), v, {}};
        s.overrides.radius_m = v;
        break;
      case GridAxis::kSingle:
        s = {"paper", 0.0, {}};
        break;
      case GridAxis::kInflowPair:
        s = {fmt::format("F={:.0f}/M={:.0f}", v, m), v, {}};
        s.overrides.inflow_vph = v;
        s.overrides.ramp_inflow_vph = m;
        break;
      case GridAxis::kInflow:
        s = {fmt::format("F={:.0f}", v), v, {}};
        s.overrides.inflow_vph = v;
        break;
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<BaselineSetting>>> paper_grids(
    std::string_view env, const scenarios::Overrides& common) {
  std::vector<std::pair<std::string, std::vector<BaselineSetting>>> grids;
  const EnvironmentSpec* spec = find_environment_spec(env);
  if (!spec) return {{"eval", {}}};
  for (const GridSpec& g : spec->grids) {
    if (g.name == "sweep") continue;  // sweep_settings' own grid (eval/protocol.h)
    std::vector<BaselineSetting> settings = grid_settings(g);
    for (BaselineSetting& s : settings) {
      s.overrides.hv_noise = common.hv_noise;
      s.overrides.all_hv = true;
    }
    grids.emplace_back(std::string(g.name), std::move(settings));
  }
  return grids;
}

EnvConfig at_setting(EnvConfig c, const BaselineSetting& s) {
  c.randomize_network = false;
  const scenarios::Overrides& o = s.overrides;
  if (o.ring_length_m) c.ring_length_m = *o.ring_length_m;
  if (o.radius_m) c.radius_m = *o.radius_m;
  if (o.inflow_vph) c.inflow_vph = *o.inflow_vph;
  if (o.ramp_inflow_vph) c.ramp_inflow_vph = *o.ramp_inflow_vph;
  return c;
}

BaselineRow run_baseline(const EnvConfig& base, const std::string& grid,
                         const BaselineSetting& setting, int32_t seeds, uint64_t base_seed,
                         Engine* engine) {
  NativeEngine native;
  Engine& eng = engine ? *engine : native;
  EnvConfig c = at_setting(base, setting);
  if (setting.overrides.hv_noise) c.hv_noise = *setting.overrides.hv_noise;
  c.all_hv = c.all_hv || setting.overrides.all_hv;
  BaselineRow row;
  row.env = c.env;
  row.grid = grid;
  row.label = setting.label;
  row.x = setting.x;
  row.seeds = seeds;
  std::vector<double> metric, speed, outflow, onset, spread, min_speed, with_backlog;
  std::vector<std::vector<double>> stopped;
  for (int32_t k = 0; k < seeds; ++k) {
    const scenarios::Scenario sc = episode_scenario(c, base_seed + static_cast<uint64_t>(k));
    row.paper_metric = sc.paper_metric;
    sim::State s = sc.initial;
    eng.reset(sc, s);
    const int64_t steps = sc.warmup_steps + sc.horizon_steps;
    EpisodeRecorder rec(sc, steps);
    for (int64_t t = 1; t <= steps; ++t) {
      eng.step(sc, s);
      rec.add(s, t);
      row.max_backlog = std::max(row.max_backlog, static_cast<double>(s.backlog));
    }
    const EpisodeMetrics m = rec.result(s);
    metric.push_back(m.paper_value(sc.paper_metric));
    speed.push_back(m.mean_speed_mps);
    with_backlog.push_back(m.mean_speed_with_backlog_mps);
    outflow.push_back(m.outflow_vph);
    onset.push_back(m.wave_onset_s);
    spread.push_back(m.speed_std_mps);
    min_speed.push_back(m.min_speed_mps);
    stopped.resize(m.stopped.size());
    for (size_t g = 0; g < m.stopped.size(); ++g) {
      stopped[g].push_back(m.stopped[g].second);
      if (row.stopped.size() < m.stopped.size())
        row.stopped.emplace_back(m.stopped[g].first, Moments{});
    }
    row.collisions += m.collisions;
  }
  row.metric = moments(metric);
  row.mean_speed = moments(speed);
  row.mean_speed_with_backlog = moments(with_backlog);
  row.outflow = moments(outflow);
  row.wave_onset_s = moments(onset);
  row.speed_spread_mps = moments(spread);
  row.min_speed_mps = moments(min_speed);
  for (size_t g = 0; g < row.stopped.size(); ++g) row.stopped[g].second = moments(stopped[g]);
  return row;
}

}  // namespace mtc::env

#include "env/baseline.h"

#include <fmt/format.h>

#include <cmath>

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

std::vector<std::pair<std::string, std::vector<BaselineSetting>>> paper_grids(
    std::string_view env, const scenarios::Overrides& common) {
  std::vector<std::pair<std::string, std::vector<BaselineSetting>>> grids;
  std::vector<BaselineSetting> eval;
  auto with = [&](BaselineSetting s) {
    s.overrides.hv_noise = common.hv_noise;
    s.overrides.all_hv = true;
    return s;
  };
  if (env == "ring") {
    for (int l = 290; l >= 210; l -= 10) {  // densities 75.9 .. 104.8 veh/km
      BaselineSetting s{fmt::format("L={}", l), 22000.0 / l, {}};
      s.overrides.ring_length_m = l;
      eval.push_back(with(s));
    }
  } else if (env == "figure_eight") {
    for (int r = 18; r <= 32; r += 2) {
      BaselineSetting s{fmt::format("r={}", r), static_cast<double>(r), {}};
      s.overrides.radius_m = r;
      eval.push_back(with(s));
    }
  } else if (env == "intersection") {
    eval.push_back(with({"paper", 0.0, {}}));
  } else if (env == "merge") {
    const std::pair<int, int> pairs[] = {
        {1100, 200}, {1300, 100}, {1300, 200}, {1500, 200}, {1500, 300}};
    for (auto [f, m] : pairs) {
      BaselineSetting s{fmt::format("F={}/M={}", f, m), static_cast<double>(f), {}};
      s.overrides.inflow_vph = f;
      s.overrides.ramp_inflow_vph = m;
      eval.push_back(with(s));
    }
  } else if (env == "bottleneck") {
    for (int f : {2300, 2500}) {
      BaselineSetting s{fmt::format("F={}", f), static_cast<double>(f), {}};
      s.overrides.inflow_vph = f;
      eval.push_back(with(s));
    }
    std::vector<BaselineSetting> curve;
    for (int f = 1000; f <= 3500; f += 250) {
      BaselineSetting s{fmt::format("F={}", f), static_cast<double>(f), {}};
      s.overrides.inflow_vph = f;
      curve.push_back(with(s));
    }
    grids.emplace_back("eval", std::move(eval));
    grids.emplace_back("inflow_curve", std::move(curve));
    return grids;
  }
  grids.emplace_back("eval", std::move(eval));
  return grids;
}

BaselineRow run_baseline(std::string_view env, const std::string& grid,
                         const BaselineSetting& setting, int32_t seeds, uint64_t base_seed,
                         Engine* engine) {
  NativeEngine native;
  Engine& eng = engine ? *engine : native;
  BaselineRow row;
  row.env = std::string(env);
  row.grid = grid;
  row.label = setting.label;
  row.x = setting.x;
  row.seeds = seeds;
  std::vector<double> metric, speed, outflow, onset, spread, min_speed;
  std::vector<std::vector<double>> stopped;
  for (int32_t k = 0; k < seeds; ++k) {
    const scenarios::Scenario sc =
        scenarios::build_scenario(env, setting.overrides, base_seed + static_cast<uint64_t>(k));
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
  row.outflow = moments(outflow);
  row.wave_onset_s = moments(onset);
  row.speed_spread_mps = moments(spread);
  row.min_speed_mps = moments(min_speed);
  for (size_t g = 0; g < row.stopped.size(); ++g) row.stopped[g].second = moments(stopped[g]);
  return row;
}

}  // namespace mtc::env

// Cross-validation of the native engine against SUMO 1.15 (issue 7): all-HV, noise-free runs
// of the merge, bottleneck and intersection against numbers stored from SUMO.
//
// SUMO numbers: `SUMO_HOME=/usr/share/sumo /usr/bin/python3 tools/sumo_reference/run_all.py`
// (FLOW's networks, vTypes, flows and speed modes, SUMO's noise-free IDM, seeds 1-3; the
// per-seed values are in tools/sumo_reference/results.jsonl). mtc: the same as
// `mtc baseline <env> --seeds 10 --threads 1 --hv-noise 0`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "env/baseline.h"

namespace mtc {
namespace {

env::BaselineRow run(const std::string& env, double f, double m) {
  env::BaselineSetting s;
  s.label = "test";
  s.overrides.all_hv = true;
  s.overrides.hv_noise = 0.0;
  if (f > 0.0) s.overrides.inflow_vph = f;
  if (m > 0.0) s.overrides.ramp_inflow_vph = m;
  return env::run_baseline(env, "eval", s, 10, 0);
}

double rel(double a, double b) { return std::abs(a - b) / b; }

struct MergePair {
  double f, m, sumo_mean_speed;
};
// SUMO 1.15 mean speed over the 375 s episode (mean of seeds 1-3).
constexpr MergePair kMergeSumo[] = {{1100, 200, 11.070},
                                    {1300, 100, 14.644},
                                    {1300, 200, 8.842},
                                    {1500, 200, 7.597},
                                    {1500, 300, 5.230}};

TEST(Fidelity, MergeMeanSpeedWithinFivePercentOfSumo) {
  for (const MergePair& p : kMergeSumo) {
    if (p.f == 1100) continue;  // known gap, see the next test
    const double v = run("merge", p.f, p.m).mean_speed.mean;
    EXPECT_LT(rel(v, p.sumo_mean_speed), 0.05)
        << p.f << "/" << p.m << ": mtc " << v << " SUMO " << p.sumo_mean_speed;
  }
}

// Known remaining gap (docs/baselines.md): at 1100/200 mtc is 6 % faster than SUMO.
// Guards the improvement from 57 % (before SUMO's merge acceptance) until it is closed.
TEST(Fidelity, MergeLowInflowNearSumo) {
  const MergePair& p = kMergeSumo[0];
  const double v = run("merge", p.f, p.m).mean_speed.mean;
  EXPECT_LT(rel(v, p.sumo_mean_speed), 0.08) << "mtc " << v << " SUMO " << p.sumo_mean_speed;
}

// SUMO 1.15 outflow over the last 500 s (mean of seeds 1-3): 1656.0 (F 2300), 1648.8 (2500).
// Known remaining gap: mtc is 6 % below (was 19 % before the zipper look-ahead fix).
TEST(Fidelity, BottleneckOutflowNearSumo) {
  const std::pair<double, double> cases[] = {{2300, 1656.0}, {2500, 1648.8}};
  for (auto [f, sumo] : cases) {
    const double q = run("bottleneck", f, 0).outflow.mean;
    EXPECT_LT(rel(q, sumo), 0.08) << f << ": mtc " << q << " SUMO " << sumo;
  }
}

// SUMO 1.15: mean speed 10.69 m/s over the 40 s episode, 5 vehicles stopped on each
// east/west approach at the end (all 3 seeds alike).
TEST(Fidelity, IntersectionWithinTenPercentAndOneVehicleOfSumo) {
  const env::BaselineRow r = run("intersection", 0, 0);
  EXPECT_LT(rel(r.mean_speed.mean, 10.694), 0.10) << r.mean_speed.mean;
  for (const auto& [group, stopped] : r.stopped) {
    if (group == "eastbound_approach" || group == "westbound_approach") {
      EXPECT_LE(std::abs(stopped.mean - 5.0), 1.0) << group;
    }
  }
}

}  // namespace
}  // namespace mtc

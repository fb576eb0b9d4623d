// Cross-validation of the native engine against SUMO 1.15 (issue 7): all-HV, noise-free runs
// of the merge, bottleneck and intersection against numbers stored from SUMO.
//
// SUMO numbers: merge and bottleneck from `mtc validate --seeds 10` (the SUMO backend,
// seeds 0-9, docs/validation.md), the intersection from
// `SUMO_HOME=/usr/share/sumo /usr/bin/python3 tools/sumo_reference/run_all.py` (seeds 1-3,
// tools/sumo_reference/results.jsonl; all seeds alike). The python reference's 3-seed merge
// means differ from the backend's 10-seed ones by up to 5 % (1300/100: 14.64 vs 15.39 m/s,
// SUMO's seed spread 0.49), too much to test 5 % against. mtc: the same as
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
  return env::run_baseline(env::default_config(env), "eval", s, 10, 0);
}

double rel(double a, double b) { return std::abs(a - b) / b; }

struct MergePair {
  double f, m, sumo_mean_speed;
};
// SUMO 1.15 mean speed over the 375 s episode (mean of seeds 0-9).
constexpr MergePair kMergeSumo[] = {{1100, 200, 11.328},
                                    {1300, 100, 15.389},
                                    {1300, 200, 9.079},
                                    {1500, 200, 7.539},
                                    {1500, 300, 5.215}};

// All five pairs since SUMO's approach registration, blind approach and internal junction
// (docs/dynamics.md); 1100/200 was 6 % off before and tested at 8 %.
TEST(Fidelity, MergeMeanSpeedWithinFivePercentOfSumo) {
  for (const MergePair& p : kMergeSumo) {
    const double v = run("merge", p.f, p.m).mean_speed.mean;
    EXPECT_LT(rel(v, p.sumo_mean_speed), 0.05)
        << p.f << "/" << p.m << ": mtc " << v << " SUMO " << p.sumo_mean_speed;
  }
}

// SUMO 1.15 outflow over the last 500 s (mean of seeds 0-9): 1661.0 (F 2300), 1670.4
// (2500). Within 5 % since SUMO's zipper foe selection (was 6-7 % below, tested at 8 %).
TEST(Fidelity, BottleneckOutflowWithinFivePercentOfSumo) {
  const std::pair<double, double> cases[] = {{2300, 1661.0}, {2500, 1670.4}};
  for (auto [f, sumo] : cases) {
    const double q = run("bottleneck", f, 0).outflow.mean;
    EXPECT_LT(rel(q, sumo), 0.05) << f << ": mtc " << q << " SUMO " << sumo;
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

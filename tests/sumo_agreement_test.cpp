// Issue 7's agreement checks that the native engine does not meet yet (ctest label
// sumo_agreement; `ctest --preset sumo-agreement` runs them). They fail because of the
// native model (docs/validation.md), not the SUMO backend; the tolerances are the issue's.
#include <gtest/gtest.h>

#include <cmath>

#include "backends/sumo/sumo_engine.h"
#include "env/baseline.h"

namespace mtc {
namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// With 10 seeds every pair agrees within 2.7 % (docs/validation.md); with these 2 seeds
// F=1500/M=300 does not (native 5.40 vs SUMO 5.06: SUMO's seeds 0 and 1 lie 3 % below its
// 10-seed mean, whose spread is 3x the native one).
TEST(SumoAgreementOpen, MergeMeanSpeedWithinFivePercent) {
  sumo::SumoEngine engine;
  scenarios::Overrides common;
  common.hv_noise = 0.0;
  const auto grids = env::paper_grids("merge", common);  // (kept alive for the loop)
  for (const env::BaselineSetting& s : grids[0].second) {
    const env::BaselineRow native = env::run_baseline("merge", "eval", s, 2, 0);
    const env::BaselineRow ref = env::run_baseline("merge", "eval", s, 2, 0, &engine);
    EXPECT_LT(rel(native.metric.mean, ref.metric.mean), 0.05)
        << s.label << ": native " << native.metric.mean << " vs SUMO " << ref.metric.mean;
  }
}

// The default radius agrees (sumo_test.cpp); the sweep's ends do not.
TEST(SumoAgreementOpen, FigureEightMeanSpeedWithinFivePercentOverTheSweep) {
  sumo::SumoEngine engine;
  const auto grids = env::paper_grids("figure_eight", {});  // (kept alive for the loop)
  for (const env::BaselineSetting& s : grids[0].second) {
    const env::BaselineRow native = env::run_baseline("figure_eight", "eval", s, 1, 0);
    const env::BaselineRow ref = env::run_baseline("figure_eight", "eval", s, 1, 0, &engine);
    EXPECT_LT(rel(native.metric.mean, ref.metric.mean), 0.05)
        << s.label << ": native " << native.metric.mean << " vs SUMO " << ref.metric.mean;
  }
}

}  // namespace
}  // namespace mtc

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

TEST(SumoAgreementOpen, BottleneckOutflowWithinFivePercent) {
  sumo::SumoEngine engine;
  scenarios::Overrides common;
  common.hv_noise = 0.0;
  const auto grids = env::paper_grids("bottleneck", common);  // (kept alive for the loop)
  for (const env::BaselineSetting& s : grids[0].second) {
    const env::BaselineRow native = env::run_baseline("bottleneck", "eval", s, 2, 0);
    const env::BaselineRow ref = env::run_baseline("bottleneck", "eval", s, 2, 0, &engine);
    EXPECT_LT(rel(native.metric.mean, ref.metric.mean), 0.05)
        << s.label << ": native " << native.metric.mean << " vs SUMO " << ref.metric.mean;
  }
}

}  // namespace
}  // namespace mtc

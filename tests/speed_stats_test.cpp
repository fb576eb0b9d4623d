#include "env/speed_stats.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/ring.h"

namespace mtc {
namespace {

TEST(SpeedAccumulator, MeanStdMinOverAllSamples) {
  scenarios::Scenario sc = scenarios::build_ring(scenarios::RingDef{}, 0);
  sim::State s = sc.initial;
  env::SpeedAccumulator acc;
  for (int32_t id = 0; id < 22; ++id) s.speed_mps[id] = id;  // 0..21
  acc.add(s);
  for (int32_t id = 0; id < 22; ++id) s.speed_mps[id] = 1.0;
  s.active[3] = 0;  // inactive vehicles are not sampled
  acc.add(s);
  const env::SpeedStats st = acc.result();
  EXPECT_EQ(st.samples, 43);
  const double mean = (231.0 + 21.0) / 43.0;
  EXPECT_NEAR(st.mean_mps, mean, 1e-12);
  double ss = 0;
  for (int v = 0; v < 22; ++v) ss += (v - mean) * (v - mean);
  ss += 21 * (1 - mean) * (1 - mean);
  EXPECT_NEAR(st.std_mps, std::sqrt(ss / 43.0), 1e-9);
  EXPECT_EQ(st.min_mps, 0.0);
  EXPECT_EQ(st.max_mps, 21.0);
}

TEST(WaveOnset, IgnoresTheStartFromRest) {
  scenarios::Scenario sc = scenarios::build_ring(scenarios::RingDef{}, 0);
  sim::State s = sc.initial;
  env::WaveOnset onset;
  onset.add(s, 0.1);  // all at rest: not a wave
  EXPECT_LT(onset.onset_s(), 0);
  for (int32_t id = 0; id < 22; ++id) s.speed_mps[id] = 3.0;
  onset.add(s, 10.0);
  EXPECT_LT(onset.onset_s(), 0);
  s.speed_mps[7] = 0.2;
  onset.add(s, 42.0);
  EXPECT_EQ(onset.onset_s(), 42.0);
}

}  // namespace
}  // namespace mtc

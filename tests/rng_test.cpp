#include "sim/rng.h"

#include <cmath>

#include <gtest/gtest.h>

namespace mtc::sim {
namespace {

// Known-answer vectors of Philox4x32-10 from the Random123 distribution (kat_vectors).
TEST(Philox, KnownAnswerZero) {
  uint32_t out[4];
  Philox4x32::generate(0, 0, 0, 0, 0, 0, out);
  EXPECT_EQ(out[0], 0x6627e8d5u);
  EXPECT_EQ(out[1], 0xe169c58du);
  EXPECT_EQ(out[2], 0xbc57ac4cu);
  EXPECT_EQ(out[3], 0x9b00dbd8u);
}

TEST(Philox, KnownAnswerOnes) {
  uint32_t out[4];
  const uint32_t f = 0xffffffffu;
  Philox4x32::generate(f, f, f, f, f, f, out);
  EXPECT_EQ(out[0], 0x408f276du);
  EXPECT_EQ(out[1], 0x41c83b0eu);
  EXPECT_EQ(out[2], 0xa20bc7c6u);
  EXPECT_EQ(out[3], 0x6d5451fdu);
}

TEST(CounterRng, PureFunctionOfCounter) {
  const CounterRng a(42), b(42), c(43);
  EXPECT_EQ(a.normal(Stream::kDriverNoise, 7, 3), b.normal(Stream::kDriverNoise, 7, 3));
  EXPECT_NE(a.normal(Stream::kDriverNoise, 7, 3), c.normal(Stream::kDriverNoise, 7, 3));
  EXPECT_NE(a.normal(Stream::kDriverNoise, 7, 3), a.normal(Stream::kDriverNoise, 7, 4));
  EXPECT_NE(a.normal(Stream::kDriverNoise, 7, 3), a.normal(Stream::kSpeedFactor, 7, 3));
}

TEST(CounterRng, NormalMoments) {
  const CounterRng rng(1);
  const int n = 400000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond3 = 0;
  for (int k = 0; k < n; ++k) {
    const double z = rng.normal(Stream::kDriverNoise, static_cast<uint64_t>(k), 0);
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    beyond3 += std::abs(z) > 3.0;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);      // 6 standard errors
  EXPECT_NEAR(var, 1.0, 0.015);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);   // kurtosis of a Gaussian
  EXPECT_NEAR(beyond3 / double(n), 0.0027, 0.0006);
}

TEST(CounterRng, Normal4MomentsAndIndependentLanes) {
  const CounterRng rng(2);
  const int n = 100000;
  double sum[4] = {0, 0, 0, 0}, sum2[4] = {0, 0, 0, 0}, cross = 0;
  for (int k = 0; k < n; ++k) {
    double z[4];
    rng.normal4(Stream::kDriverNoise, static_cast<uint64_t>(k), 0, z);
    for (int j = 0; j < 4; ++j) {
      sum[j] += z[j];
      sum2[j] += z[j] * z[j];
    }
    cross += z[0] * z[1];  // the two outputs of one Box-Muller pair are uncorrelated
  }
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(sum[j] / n, 0.0, 0.02) << j;
    EXPECT_NEAR(sum2[j] / n, 1.0, 0.03) << j;
  }
  EXPECT_NEAR(cross / n, 0.0, 0.02);
}

TEST(CounterRng, UniformInOpenInterval) {
  const CounterRng rng(9);
  double lo = 1, hi = 0, sum = 0;
  for (int k = 0; k < 100000; ++k) {
    const double u = rng.uniform(Stream::kDemand, static_cast<uint64_t>(k), 1);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

}  // namespace
}  // namespace mtc::sim

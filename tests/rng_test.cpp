#include "sim/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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
  EXPECT_NEAR(mean, 0.0, 0.01);  // 6 standard errors
  EXPECT_NEAR(var, 1.0, 0.015);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // kurtosis of a Gaussian
  EXPECT_NEAR(beyond3 / double(n), 0.0027, 0.0006);
}

// The ziggurat normals against the Gaussian CDF: moments, tails (which exercise the
// slow path beyond r = 3.44) and a Kolmogorov-Smirnov distance on a fine grid.
TEST(CounterRng, Normal4IsGaussian) {
  const CounterRng rng(2);
  const int n = 1 << 20;
  double sum = 0, sum2 = 0, sum4 = 0, cross = 0;
  int beyond3 = 0, beyond_r = 0;
  std::vector<int> hist(801, 0);  // bins of 0.01 on [-4, 4]
  for (int k = 0; k < n / 4; ++k) {
    double z[4];
    rng.normal4(Stream::kDriverNoise, static_cast<uint64_t>(k), 7, z);
    cross += z[0] * z[1];
    for (double v : z) {
      sum += v;
      sum2 += v * v;
      sum4 += v * v * v * v;
      beyond3 += std::abs(v) > 3.0;
      beyond_r += std::abs(v) > 3.442619855899;
      const int bin = static_cast<int>(std::floor((v + 4.0) * 100.0));
      if (bin >= 0 && bin < 801) ++hist[bin];
    }
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(sum2 / n, 1.0, 0.007);
  EXPECT_NEAR(sum4 / n, 3.0, 0.05);
  EXPECT_NEAR(cross / (n / 4), 0.0, 0.01);
  EXPECT_NEAR(beyond3 / double(n), 0.0026998, 0.0003);
  EXPECT_NEAR(beyond_r / double(n), 0.000576, 0.0001);
  double cdf = 0, ks = 0;
  for (int b = 0; b < 800; ++b) {
    cdf += hist[b];
    const double x = -4.0 + (b + 1) * 0.01;
    const double exact = 0.5 * std::erfc(-x / std::sqrt(2.0));
    ks = std::max(ks, std::abs(cdf / n - (exact - 0.5 * std::erfc(4.0 / std::sqrt(2.0)))));
  }
  EXPECT_LT(ks, 1.5 / std::sqrt(n));  // ~99.99 % quantile of the KS statistic is 2.0/sqrt(n)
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

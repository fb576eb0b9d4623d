// GAE against a sequence computed by hand, and the adaptive KL coefficient.
#include "rl/advantage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rl/kl_controller.h"

namespace mtc {
namespace {

TEST(Gae, MatchesAHandComputedSequence) {
  // Four steps, the episode cut by the horizon after step 2 (bootstrap from V = 0.5), then a
  // new episode that crashes at step 3 (no bootstrap). gamma 0.9, lambda 0.8.
  const float r[4] = {1.0f, 0.0f, 2.0f, 1.0f};
  const float v[4] = {0.5f, 1.0f, 1.5f, 0.2f};
  const float next_v[4] = {1.0f, 1.5f, 0.5f, 9.0f};  // next_v[3] must be ignored (crash)
  const uint8_t term[4] = {0, 0, 0, 1};
  const uint8_t trunc[4] = {0, 0, 1, 0};
  float adv[4], targets[4];
  rl::compute_gae({r, v, term, trunc, next_v, 4}, 0.9f, 0.8f, adv, targets);
  // By hand, backwards:
  //   t=3: delta = 1 + 0 - 0.2 = 0.8; A3 = 0.8 (episode end)
  //   t=2: delta = 2 + 0.9*0.5 - 1.5 = 0.95; A2 = 0.95 (truncation ends the recursion)
  //   t=1: delta = 0 + 0.9*1.5 - 1.0 = 0.35; A1 = 0.35 + 0.72*0.95 = 1.034
  //   t=0: delta = 1 + 0.9*1.0 - 0.5 = 1.4;  A0 = 1.4 + 0.72*1.034 = 2.14448
  EXPECT_NEAR(adv[3], 0.8, 1e-6);
  EXPECT_NEAR(adv[2], 0.95, 1e-6);
  EXPECT_NEAR(adv[1], 1.034, 1e-6);
  EXPECT_NEAR(adv[0], 2.14448, 1e-5);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(targets[k], adv[k] + v[k], 1e-6);
}

TEST(Gae, LambdaOneIsTheDiscountedReturnMinusValue) {
  const int n = 50;
  std::vector<float> r(n), v(n, 0.3f), nv(n, 0.3f);
  std::vector<uint8_t> term(n, 0), trunc(n, 0);
  for (int k = 0; k < n; ++k) r[k] = std::sin(0.3f * k);
  term[n - 1] = 1;
  std::vector<float> adv(n), tgt(n);
  rl::compute_gae(
      {r.data(), v.data(), term.data(), trunc.data(), nv.data(), static_cast<size_t>(n)}, 0.99f,
      1.0f, adv.data(), tgt.data());
  double ret = 0.0;
  for (int k = n - 1; k >= 0; --k) {
    ret = r[k] + 0.99 * ret;
    EXPECT_NEAR(tgt[k], ret, 1e-4) << k;  // Monte Carlo return
  }
}

TEST(Gae, StandardizeGivesZeroMeanUnitStd) {
  std::vector<float> x = {1, 2, 3, 4, 10};
  rl::standardize(x.data(), x.size());
  double m = 0, s = 0;
  for (float a : x) m += a;
  m /= x.size();
  for (float a : x) s += (a - m) * (a - m);
  EXPECT_NEAR(m, 0.0, 1e-6);
  EXPECT_NEAR(std::sqrt(s / x.size()), 1.0, 1e-5);
}

TEST(KlController, AdaptsAsRllibDoes) {
  rl::KlController kl(0.2, 0.02);
  EXPECT_DOUBLE_EQ(kl.update(0.05), 0.3);  // > 2 x target: x1.5
  EXPECT_DOUBLE_EQ(kl.update(0.02), 0.3);  // in band: unchanged
  EXPECT_DOUBLE_EQ(kl.update(0.041), 0.45);
  EXPECT_DOUBLE_EQ(kl.update(0.009), 0.225);  // < target / 2: x0.5
  EXPECT_DOUBLE_EQ(kl.update(0.01), 0.225);   // exactly target / 2 is in band
}

}  // namespace
}  // namespace mtc

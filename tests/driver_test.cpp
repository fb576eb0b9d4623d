#include "sim/driver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/rng.h"

namespace mtc::sim {
namespace {

const IdmParams kFlowIdm{.v0_mps = 30,
                         .time_headway_s = 1,
                         .accel_mps2 = 1,
                         .decel_mps2 = 1.5,
                         .delta = 4,
                         .min_gap_m = 2};

TEST(Idm, MatchesHandComputation) {
  // s* = 2 + 10 + 10*2/(2 sqrt(1.5)) = 20.16497; a = 1 - (1/3)^4 - (20.16497/20)^2
  EXPECT_NEAR(idm_accel(kFlowIdm, 30, 10, 8, 20, true), -0.0289103, 1e-6);
  // Free road: a (1 - (v/v0)^4) = 1 - (1/2)^4
  EXPECT_NEAR(idm_accel(kFlowIdm, 30, 15, 0, 1e9, false), 0.9375, 1e-12);
  // At rest behind a stopped leader 2 m away the interaction term is exactly 1.
  EXPECT_NEAR(idm_accel(kFlowIdm, 30, 0, 0, 2.0, true), 0.0, 1e-12);
  // A gap of 0 is clamped to 1 mm (FLOW), giving a large but finite braking.
  const double a0 = idm_accel(kFlowIdm, 30, 1, 1, 0.0, true);
  EXPECT_TRUE(std::isfinite(a0));
  EXPECT_LT(a0, -1e5);
}

TEST(Idm, NonIntegerDeltaUsesPow) {
  IdmParams p = kFlowIdm;
  p.delta = 3.5;
  EXPECT_NEAR(idm_accel(p, 30, 15, 0, 1e9, false), 1 - std::pow(0.5, 3.5), 1e-12);
}

// Both vehicles brake from the next step on with their decelerations under the Euler
// update; true if the follower ever runs into the leader.
bool collides(double gap, double v_follow, double v_lead, double b, double b_lead, double dt) {
  double xf = 0.0, xl = gap;  // xl: leader's rear bumper
  double vf = v_follow, vl = std::max(0.0, v_lead - b_lead * dt);
  for (int k = 0; k < 100000 && (vf > 0 || vl > 0); ++k) {
    xf += vf * dt;
    xl += vl * dt;
    if (xf > xl + 1e-9) return true;
    vf = std::max(0.0, vf - b * dt);
    vl = std::max(0.0, vl - b_lead * dt);
  }
  return xf > xl + 1e-9;
}

TEST(SafeSpeed, NeverCollidesAndIsNearlyTheLargestSafeSpeed) {
  const CounterRng rng(5);
  const double decels[] = {1.5, 4.5, 7.5, 9.0};
  for (uint32_t k = 0; k < 4000; ++k) {
    const double gap = 60.0 * rng.uniform(Stream::kScenario, k, 0);
    const double v_lead = 30.0 * rng.uniform(Stream::kScenario, k, 1);
    const double b = decels[k % 4], b_lead = decels[(k / 4) % 4];
    const double dt = (k % 3 == 0) ? 0.5 : 0.1;
    const double v = safe_speed(gap, v_lead, b, b_lead, dt);
    ASSERT_GE(v, 0.0);
    // The follower may brake with its own b; safety must hold with the planning decel
    // min(b, b_lead) too, which is the harder case.
    const double b_plan = std::min(b, b_lead);
    ASSERT_FALSE(collides(gap, v, v_lead, b_plan, b_lead, dt))
        << "gap " << gap << " v_lead " << v_lead << " b " << b << " b_lead " << b_lead;
    // Tightness: the brute-force maximum is at most 2 % + a few cm/s above ours.
    double lo = v, hi = v + 40.0;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (collides(gap, mid, v_lead, b_plan, b_lead, dt) ? hi : lo) = mid;
    }
    EXPECT_LE(lo, v * 1.02 + 0.6 * b_lead * dt) << "gap " << gap << " v_lead " << v_lead;
  }
}

TEST(SafeSpeed, ZeroWhenTouching) {
  EXPECT_EQ(safe_speed(0.0, 0.0, 4.5, 4.5, 0.1), 0.0);
  EXPECT_GT(safe_speed(-1.0, 10.0, 4.5, 4.5, 0.1), 0.0);  // a fast leader opens the gap
}

}  // namespace
}  // namespace mtc::sim

// The ring's dynamics against closed forms and the paper's qualitative facts.
#include "scenarios/ring.h"

#include <gtest/gtest.h>

#include <cmath>

#include "env/speed_stats.h"
#include "sim/step.h"

namespace mtc {
namespace {

using scenarios::RingDef;

// IDM uniform-flow speed for gap s: solves 1 - (v/v0)^4 - ((s0 + v T)/s)^2 = 0 by bisection,
// independently of sim::idm_accel.
double idm_equilibrium_speed(double gap_m) {
  double lo = 0.0, hi = 30.0;
  for (int k = 0; k < 200; ++k) {
    const double v = 0.5 * (lo + hi);
    const double f = 1.0 - std::pow(v / 30.0, 4) - std::pow((2.0 + v * 1.0) / gap_m, 2);
    (f > 0 ? lo : hi) = v;
  }
  return lo;
}

TEST(Ring, PlacementFollowsTheReferenceOrder) {
  const scenarios::Scenario sc = scenarios::build_ring(RingDef{}, 0);
  const sim::State& s = sc.initial;
  ASSERT_EQ(s.num_active, 22);
  for (int32_t id = 0; id < 21; ++id) {
    EXPECT_FALSE(s.is_rv[id]);
    EXPECT_EQ(s.leader[id], id + 1);  // human_k follows human_{k+1}
    EXPECT_EQ(s.speed_mps[id], 0.0);
  }
  EXPECT_TRUE(s.is_rv[21]);
  EXPECT_EQ(s.leader[21], 0);  // human_0 is the RV's leader
  // Uniform spacing L/22 along the normal lanes; internal lanes add 0.1 m where crossed.
  double total_gap = 0;
  for (int32_t id = 0; id < 22; ++id) total_gap += s.gap_m[id];
  EXPECT_NEAR(total_gap, 260.4 - 22 * 5.0, 1e-9);
}

TEST(Ring, NoiseFreeRingConvergesToIdmUniformFlow) {
  RingDef def;
  def.length_m = 260;
  def.hv_noise = 0.0;
  scenarios::Scenario sc = scenarios::build_ring(def, 0);
  sim::State s = sc.initial;
  const double gap = (sc.network.routes[0].loop_length_m - 22 * 5.0) / 22.0;  // 6.836 m
  const double v_eq = idm_equilibrium_speed(gap);
  EXPECT_NEAR(v_eq, 4.83, 0.01);
  env::SpeedAccumulator last;
  for (int k = 0; k < 6000; ++k) {
    sim::step(sc.network, sc.params, s);
    if (k >= 5000) last.add(s);
  }
  const env::SpeedStats st = last.result();
  EXPECT_NEAR(st.mean_mps, v_eq, 0.01);
  EXPECT_LT(st.std_mps, 0.05);
  EXPECT_EQ(s.collisions, 0);
}

TEST(Ring, NoiseMakesStopAndGoWavesWithinTheWarmup) {
  // The paper: during the 300 s warm-up, noise amplifies into stop-and-go waves.
  // With the RV driving as an HV (the paper's setup) waves have brought vehicles to a
  // near standstill by 300 s in most seeds and are clearly growing in the others
  // (docs/dynamics.md has the numbers, and the reference-code variant where the RV runs
  // SUMO's IDM during warm-up, whose waves come about 50 s earlier).
  RingDef def;
  def.length_m = 230;
  int stopped_seeds = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    scenarios::Scenario sc = scenarios::build_ring(def, seed);
    sim::State s = sc.initial;
    env::SpeedAccumulator late;  // 250-300 s, the end of the warm-up
    for (int k = 1; k <= sc.warmup_steps; ++k) {
      sim::step(sc.network, sc.params, s);
      if (k > 2500) late.add(s);
    }
    const env::SpeedStats st = late.result();
    stopped_seeds += st.min_mps < 0.5;
    EXPECT_GT(st.std_mps, 0.5) << "seed " << seed;  // a clear speed spread everywhere
    EXPECT_GT(st.max_mps - st.min_mps, 3.0) << "seed " << seed;
    EXPECT_EQ(s.collisions, 0);
  }
  EXPECT_GE(stopped_seeds, 7);
}

TEST(Ring, WavesAreFullyFormedStopAndGoAfterTheWarmup) {
  RingDef def;
  def.length_m = 230;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    scenarios::Scenario sc = scenarios::build_ring(def, seed);
    sim::State s = sc.initial;
    env::SpeedAccumulator last;
    env::WaveOnset onset;
    for (int k = 1; k <= 6000; ++k) {
      sim::step(sc.network, sc.params, s);
      onset.add(s, k * 0.1);
      if (k > 5000) last.add(s);
    }
    EXPECT_EQ(last.result().min_mps, 0.0) << "seed " << seed;
    EXPECT_GT(last.result().std_mps, 2.0) << "seed " << seed;
    EXPECT_GT(onset.onset_s(), 100.0) << "seed " << seed;
    EXPECT_LT(onset.onset_s(), 400.0) << "seed " << seed;
  }
}

TEST(Ring, ReferenceWarmupRobotStartsWavesEarlier) {
  // Reference code: during warm-up SUMO drives the RV with its own IDM (a 2.6, b 4.5,
  // s0 2.5, no noise); that heterogeneity seeds the waves sooner.
  RingDef paper, reference;
  paper.length_m = reference.length_m = 230;
  reference.rv_warmup = scenarios::RvWarmup::kReferenceSumoIdm;
  const int seeds = 20;
  double onset_paper = 0, onset_reference = 0;
  for (uint64_t seed = 0; seed < seeds; ++seed) {
    for (int variant = 0; variant < 2; ++variant) {
      scenarios::Scenario sc = scenarios::build_ring(variant ? reference : paper, seed);
      sim::State s = sc.initial;
      env::WaveOnset onset;
      for (int k = 1; k <= 6000 && onset.onset_s() < 0; ++k) {
        sim::step(sc.network, sc.params, s);
        onset.add(s, k * 0.1);
      }
      (variant ? onset_reference : onset_paper) += onset.onset_s() / seeds;
    }
  }
  EXPECT_LT(onset_reference, onset_paper - 10.0);  // 246 s vs 213 s when written
  EXPECT_LT(onset_reference, 235.0);
}

TEST(Ring, NoHumanCollisionsInAMillionVehicleSteps) {
  int64_t vehicle_steps = 0;
  for (int length = 210; length <= 290; length += 10) {
    RingDef def;
    def.length_m = length;
    scenarios::Scenario sc = scenarios::build_ring(def, static_cast<uint64_t>(length));
    sim::State s = sc.initial;
    for (int k = 0; k < 6000; ++k) {
      sim::step(sc.network, sc.params, s);
      vehicle_steps += s.num_active;
      ASSERT_EQ(s.last_step_collisions, 0) << "L " << length << " step " << k;
      for (int32_t id = 0; id < s.capacity(); ++id) ASSERT_GE(s.gap_m[id], 0.0);
    }
  }
  EXPECT_GE(vehicle_steps, 1000000);
}

TEST(Ring, RobotCommandsAreCappedByTheSafeSpeed) {
  scenarios::Scenario sc = scenarios::build_ring(RingDef{}, 3);
  sim::State s = sc.initial;
  const int32_t rv = 21;
  s.control[rv] = static_cast<uint8_t>(sim::Control::kAccel);
  s.command[rv] = 50.0;  // far beyond anything safe
  double min_gap = 1e9;
  for (int k = 0; k < 3000; ++k) {
    sim::step(sc.network, sc.params, s);
    min_gap = std::min(min_gap, s.gap_m[rv]);
  }
  EXPECT_EQ(s.collisions, 0);
  EXPECT_GE(min_gap, 0.0);
  EXPECT_LT(min_gap, 2.0);  // it did press right up against its leader

  // And a full brake stops it: speeds never go negative (Euler with max(0, .)).
  s.command[rv] = -50.0;
  sim::step(sc.network, sc.params, s);
  EXPECT_EQ(s.speed_mps[rv], 0.0);
}

TEST(Ring, RejectsRingsTooShortForTheirVehicles) {
  RingDef def;
  def.length_m = 100;  // 22 x 5 m = 110 m of vehicles
  EXPECT_THROW(scenarios::build_ring(def, 0), std::invalid_argument);
}

TEST(Ring, OdometerAndPositionsAdvanceConsistently) {
  RingDef def;
  def.hv_noise = 0.0;
  scenarios::Scenario sc = scenarios::build_ring(def, 0);
  sim::State s = sc.initial;
  const double lap = sc.network.routes[0].loop_length_m;
  const double start = sc.network.route_offset(0, s.route_pos[5]) + s.pos_m[5];
  for (int k = 0; k < 3000; ++k) sim::step(sc.network, sc.params, s);
  const double now = sc.network.route_offset(0, s.route_pos[5]) + s.pos_m[5];
  EXPECT_NEAR(std::fmod(start + s.odometer_m[5], lap), now, 1e-6);
  EXPECT_GT(s.odometer_m[5], lap);  // it has gone round at least once
}

}  // namespace
}  // namespace mtc

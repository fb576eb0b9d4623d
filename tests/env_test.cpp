// RL environment layer: slots, rewards and precise observations against hand computations,
// episode logic, and VecEnv determinism across thread counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "env/environment.h"
#include "env/precise_obs.h"
#include "env/reward.h"
#include "env/slots.h"
#include "env/vec_env.h"
#include "scenarios/build.h"
#include "sim/state.h"

namespace mtc {
namespace {

// A straight one-lane road for hand-made states.
sim::Network straight_road() {
  sim::NetworkBuilder b;
  const int32_t l = b.add_lane("road", 0, 1000, 30, {{0, 0}, {1000, 0}});
  b.add_route("road", {l});
  return b.build();
}

TEST(Slots, FifoFillsShiftsAndIgnoresExtraRvs) {
  const sim::Network net = straight_road();
  sim::State s = sim::make_state(net, 1, 10, 0);
  env::RvSlots slots(2, 10);
  const int32_t hv = sim::add_vehicle(net, s, {.type = 0, .is_rv = false, .pos_m = 900});
  const int32_t a = sim::add_vehicle(net, s, {.type = 0, .is_rv = true, .pos_m = 800});
  const int32_t b = sim::add_vehicle(net, s, {.type = 0, .is_rv = true, .pos_m = 700});
  const int32_t c = sim::add_vehicle(net, s, {.type = 0, .is_rv = true, .pos_m = 600});
  slots.update(s);
  EXPECT_EQ(slots.vehicle(0), a);
  EXPECT_EQ(slots.vehicle(1), b);
  EXPECT_EQ(slots.queued(), 3);         // c waits: more RVs than slots
  EXPECT_FALSE(slots.controlled()[c]);  // and drives / looks like an HV
  EXPECT_FALSE(slots.controlled()[hv]);
  s.active[a] = 0;  // a leaves: b moves up, c gets a slot
  slots.update(s);
  EXPECT_EQ(slots.vehicle(0), b);
  EXPECT_EQ(slots.vehicle(1), c);
  EXPECT_FALSE(slots.controlled()[a]);
  // A new RV taking a's old id joins at the back, not at its old place.
  const int32_t d = sim::add_vehicle(net, s, {.type = 0, .is_rv = true, .pos_m = 10});
  EXPECT_EQ(d, a);
  slots.update(s);
  EXPECT_EQ(slots.vehicle(0), b);
  EXPECT_EQ(slots.vehicle(1), c);
  EXPECT_EQ(slots.queued(), 3);
  s.active[b] = s.active[c] = s.active[d] = 0;
  slots.update(s);
  EXPECT_EQ(slots.vehicle(0), -1);
  EXPECT_EQ(slots.vehicle(1), -1);
}

TEST(Rewards, MatchHandComputations) {
  const sim::Network net = straight_road();
  scenarios::Scenario sc;
  sc.network = net;
  sc.params.types = {sim::VehicleType{}};
  sim::State s = sim::make_state(net, 1, 4, 0);
  const double speeds[3] = {4.0, 6.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    const int32_t id =
        sim::add_vehicle(net, s, {.type = 0, .is_rv = k == 1, .pos_m = 500.0 - 20 * k});
    s.speed_mps[id] = speeds[k];
  }
  sim::refresh(net, sc.params, s);
  env::RvSlots slots(1, 4);
  slots.update(s);
  const float action[1] = {-0.5f};
  // Ring: mean(v) - 4 mean|a| = 10/3 - 2.
  env::EnvConfig ring = env::default_config("ring");
  EXPECT_NEAR(env::compute_reward(env::RewardKind::kWave, ring, sc, s, slots, action, 0),
              10.0 / 3 - 2.0, 1e-9);
  ring.reward_speed_weight = 0.2;  // reference
  EXPECT_NEAR(env::compute_reward(env::RewardKind::kWave, ring, sc, s, slots, action, 0),
              0.2 * 10 / 3 - 2.0, 1e-9);
  // Desired velocity 10: (sqrt(300) - sqrt(36 + 16 + 100)) / sqrt(300).
  const double dv = (std::sqrt(300.0) - std::sqrt(152.0)) / std::sqrt(300.0);
  EXPECT_NEAR(env::desired_velocity(s, 10.0), dv, 1e-6);
  // Intersection: -dt sum (25 - v)/25 / n - 0.2 x stopped = -0.1 (21 + 19 + 25)/25/3 - 0.2.
  env::EnvConfig ix = env::default_config("intersection");
  sc.network.lanes[0].speed_limit_mps = 25;
  EXPECT_NEAR(env::compute_reward(env::RewardKind::kDelay, ix, sc, s, slots, action, 0),
              -0.1 * (65.0 / 25.0) / (3 + 1e-5) - 0.2, 1e-9);
  // Merge: desired velocity (20) + 0.1 min(gap/v - 1, 0) for the RV (gap 15 m at 6 m/s:
  // headway 2.5 s, no penalty), clipped at 0.
  env::EnvConfig merge = env::default_config("merge");
  const double dv20 =
      std::max(0.0, (std::sqrt(1200.0) - std::sqrt(256.0 + 196.0 + 400.0)) / std::sqrt(1200.0));
  EXPECT_NEAR(env::compute_reward(env::RewardKind::kMergeHeadway, merge, sc, s, slots, action, 0),
              dv20, 1e-6);
  s.speed_mps[1] = 30.0;  // headway 0.5 s: penalty 0.1 x (0.5 - 1)
  const double dv20b =
      std::max(0.0, (std::sqrt(1200.0) - std::sqrt(256.0 + 100.0 + 400.0)) / std::sqrt(1200.0));
  EXPECT_NEAR(env::compute_reward(env::RewardKind::kMergeHeadway, merge, sc, s, slots, action, 0),
              std::max(0.0, dv20b - 0.05), 1e-6);
  // Bottleneck: outflow / 2000.
  env::EnvConfig bn = env::default_config("bottleneck");
  EXPECT_NEAR(env::compute_reward(env::RewardKind::kOutflow, bn, sc, s, slots, action, 1440), 0.72,
              1e-12);
}

TEST(PreciseObservation, RingAndPositionOnly) {
  const scenarios::Scenario sc = scenarios::build_scenario("ring", {}, 0);
  sim::State s = sc.initial;
  s.speed_mps[21] = 3.0;  // the RV
  s.speed_mps[0] = 4.5;   // its leader
  env::RvSlots slots(1, s.capacity());
  slots.update(s);
  env::PreciseScratch scratch;
  float obs[3];
  const env::EnvConfig c = env::default_config("ring");
  env::precise_observation(env::PreciseKind::kRingHeadway, c, sc, s, slots, 0, scratch, obs);
  const double headway = s.gap_m[21] + 5.0;  // front to front: L_net / 22 for uniform spacing
  EXPECT_NEAR(obs[0], 3.0 / 15, 1e-6);
  EXPECT_NEAR(obs[1], 1.5 / 15, 1e-6);
  EXPECT_NEAR(obs[2], headway / 270, 1e-6);
  float pos[1];
  env::precise_observation(env::PreciseKind::kRingPosition, c, sc, s, slots, 0, scratch, pos);
  EXPECT_FLOAT_EQ(pos[0], obs[2]);
}

TEST(PreciseObservation, FigureEightAllVehiclesAndIntersectionApproaches) {
  // Figure eight: [v_i / 30] then [x_i / L], vehicle id order.
  const scenarios::Scenario f8 = scenarios::build_scenario("figure_eight", {}, 0);
  sim::State s = f8.initial;
  for (int32_t id = 0; id < 14; ++id) s.speed_mps[id] = 0.5 * id;
  env::RvSlots slots(1, 14);
  slots.update(s);
  env::PreciseScratch scratch;
  std::vector<float> obs(28);
  env::precise_observation(env::PreciseKind::kAllVehicles, env::default_config("figure_eight"), f8,
                           s, slots, 0, scratch, obs.data());
  const double lap = f8.loop_length_m;                      // 4r + 3 pi r + 19.2 at r = 25
  const double spacing = (100.0 + 3.0 * M_PI * 25.0) / 14;  // uniform over the normal lanes
  EXPECT_NEAR(obs[3], 1.5 / 30, 1e-7);
  EXPECT_NEAR(obs[14], 0.0, 1e-7);                        // vehicle 0 at the start of "bottom"
  EXPECT_NEAR(obs[15], spacing / lap, 1e-6);              // vehicle 1 still on "bottom" (25 m)
  EXPECT_NEAR(obs[16], (2 * spacing + 9.4) / lap, 1e-6);  // past the 9.4 m crossing lane

  // Intersection: one HV 6 m into each approach, at rest.
  const scenarios::Scenario ix = scenarios::build_scenario("intersection", {}, 0);
  env::RvSlots none(5, ix.initial.capacity());
  none.update(ix.initial);
  std::vector<float> o(40);
  env::precise_observation(env::PreciseKind::kApproaches, env::default_config("intersection"), ix,
                           ix.initial, none, 0, scratch, o.data());
  for (int e = 0; e < 4; ++e) {
    EXPECT_FLOAT_EQ(o[6 * e + 0], 0.0f);                         // speed / 25
    EXPECT_FLOAT_EQ(o[6 * e + 1], 0.94f);                        // (100 - 6) / 100 to the junction
    EXPECT_FLOAT_EQ(o[6 * e + 2], static_cast<float>(e / 7.0));  // edge index / 7
    EXPECT_FLOAT_EQ(o[6 * e + 3] + o[6 * e + 4] + o[6 * e + 5], 0.0f);  // no second vehicle
  }
  for (int e = 0; e < 8; ++e) {
    EXPECT_FLOAT_EQ(o[24 + 2 * e], e < 4 ? 0.05f : 0.0f);  // 5 n / length
    EXPECT_FLOAT_EQ(o[25 + 2 * e], 0.0f);
  }
}

// env's default config with the precise observation in its ego layout
// (observation.precise_layout: ego).
env::EnvConfig ego_config(const std::string& env) {
  env::EnvConfig c = env::default_config(env);
  c.observation = "precise";
  c.precise_layout = "ego";
  return c;
}

// The figure eight's ego layout: the RV's distance to the crossing it drives to, the foes
// approaching that crossing from the other side, its leader and the lap length, computed from
// the route's conflicts, not from lane names.
TEST(PreciseObservation, FigureEightEgoSeesItsNextCrossingAndItsFoes) {
  const scenarios::Scenario f8 = scenarios::build_scenario("figure_eight", {}, 0);
  const env::EnvConfig c = ego_config("figure_eight");
  EXPECT_EQ(env::precise_kind(c), env::PreciseKind::kCrossingEgo);
  EXPECT_EQ(env::precise_dim(env::PreciseKind::kCrossingEgo, c, f8), env::kCrossingEgoDim);
  sim::State s = f8.initial;
  for (int32_t id = 0; id < 14; ++id) s.speed_mps[id] = 0.5 * id;
  env::RvSlots slots(1, 14);
  slots.update(s);
  const int32_t rv = slots.vehicle(0);
  ASSERT_GE(rv, 0);
  env::PreciseScratch scratch;
  std::vector<float> o(env::kCrossingEgoDim);
  env::precise_observation(env::PreciseKind::kCrossingEgo, c, f8, s, slots, 0, scratch, o.data());
  const double lap = f8.loop_length_m;
  EXPECT_NEAR(o[0], 0.5 * rv / 30.0, 1e-6);
  // The crossing points: half way along the 9.4 m crossing lanes, after "bottom" (25 m) and
  // after "right" half a lap later.
  const sim::Network& net = f8.network;
  const double x = net.route_offset(s.route[rv], s.route_pos[rv]) + s.pos_m[rv];
  const double c1 = 25.0 + 4.7, c2 = net.route_offset(0, 7) + 4.7;
  EXPECT_NEAR(c2 - c1, lap / 2.0, 1e-6);
  auto ahead = [&](double from, double to) { return std::fmod(to - from + 2 * lap, lap); };
  EXPECT_NEAR(o[1] * lap, std::min(ahead(x, c1), ahead(x, c2)), 1e-3);
  // Foes: the nearest is nearer than half a lap, and within 30 m there is at most the fleet.
  EXPECT_GT(o[2], 0.0f);
  EXPECT_LT(o[2], 0.5f);
  EXPECT_GE(o[4], 0.0f);
  EXPECT_LE(o[4], 1.0f);
  EXPECT_NEAR(o[8], lap / 500.0, 1e-6);
  // Moving the RV 10 m closer to its crossing shortens that distance by 10 m.
  sim::State t = s;
  t.pos_m[rv] += 10.0;
  std::vector<float> o2(env::kCrossingEgoDim);
  env::precise_observation(env::PreciseKind::kCrossingEgo, c, f8, t, slots, 0, scratch, o2.data());
  EXPECT_NEAR((o[1] - o2[1]) * lap, 10.0, 1e-3);
  // An image run takes the layout for the precise state beside its frames (its teacher's or
  // precise critic's input).
  env::EnvConfig image = c;
  image.observation = "image";
  EXPECT_NO_THROW(env::check(image));
  EXPECT_EQ(env::precise_kind(image), env::PreciseKind::kCrossingEgo);
  EXPECT_EQ(env::precise_dim(env::precise_kind(image), image, f8), env::kCrossingEgoDim);
}

// The merge's ego layout (observation.precise_layout: ego): the paper's five floats per RV,
// then where the RV is, its next merge and the ramp vehicle nearest that merge, found from the
// network's merge conflicts.
TEST(PreciseObservation, MergeEgoSeesItsPositionTheNextMergeAndItsRampVehicle) {
  const scenarios::Scenario mg = scenarios::build_scenario("merge", {}, 0);
  const env::EnvConfig c = ego_config("merge");
  ASSERT_EQ(env::precise_kind(c), env::PreciseKind::kMergeEgo);
  EXPECT_EQ(env::precise_dim(env::PreciseKind::kMergeEgo, c, mg), env::kMergeEgoDim * 5);
  const sim::Network& net = mg.network;
  // Highway lanes: inflow_highway, :left_0, left, :top_merge_0, top_merge, :center_0, center;
  // the initial top-ramp HV is 37 m into "top", the bottom-ramp one 7 m into "bottom".
  sim::State s = mg.initial;
  sim::VehicleSpec rv_spec;
  rv_spec.type = 1, rv_spec.is_rv = true, rv_spec.route = 0, rv_spec.route_pos = 2;
  rv_spec.pos_m = 100.0, rv_spec.speed_mps = 12.0;
  const int32_t rv = sim::add_vehicle(net, s, rv_spec);
  ASSERT_GE(rv, 0);
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (s.active[id] && id != rv) s.speed_mps[id] = 4.0;
  }
  auto observe = [&](sim::State& st) {
    sim::refresh(net, mg.params, st);
    env::RvSlots slots(5, st.capacity());
    slots.update(st);
    EXPECT_EQ(slots.vehicle(0), rv);
    env::PreciseScratch scratch;
    std::vector<float> ego(env::kMergeEgoDim * 5), paper(5 * 5);
    env::precise_observation(env::PreciseKind::kMergeEgo, c, mg, st, slots, 0, scratch, ego.data());
    env::precise_observation(env::PreciseKind::kSlotNeighbours, c, mg, st, slots, 0, scratch,
                             paper.data());
    for (int32_t j = 0; j < 5; ++j) EXPECT_EQ(ego[j], paper[j]) << j;  // the paper's floats first
    for (int32_t j = env::kMergeEgoDim; j < env::kMergeEgoDim * 5; ++j) EXPECT_EQ(ego[j], 0.0f);
    return ego;
  };
  const double route_len = net.route_length_m(0);
  std::vector<float> o = observe(s);
  EXPECT_NEAR(o[5] * route_len, 100.0 + 0.1 + 100.0, 1e-3);
  EXPECT_NEAR(o[6] * 200.0, 50.0 + 24.5, 1e-3);         // to the end of :top_merge_0
  EXPECT_NEAR(o[7] * 200.0, 50.0 - 37.0 + 23.3, 1e-3);  // the top-ramp HV to its end of the merge
  EXPECT_NEAR(o[8], 4.0 / 30.0, 1e-6);
  auto place = [&](int32_t route_pos, double pos) {
    s.route_pos[rv] = route_pos, s.lane[rv] = net.route_lane(0, route_pos), s.pos_m[rv] = pos;
  };
  // 10 m into top_merge the next merge (center) is 214.5 m ahead: none within 200 m.
  place(4, 10.0);
  o = observe(s);
  EXPECT_FLOAT_EQ(o[6], 1.0f);
  EXPECT_FLOAT_EQ(o[7], 1.0f);
  EXPECT_FLOAT_EQ(o[8], 0.0f);
  // 100 m in, the center merge is 124.5 m ahead and the bottom-ramp HV 66.3 m from it.
  place(4, 100.0);
  o = observe(s);
  EXPECT_NEAR(o[6] * 200.0, 124.5, 1e-3);
  EXPECT_NEAR(o[7] * 200.0, 50.0 - 7.0 + 23.3, 1e-3);
  EXPECT_NEAR(o[8], 4.0 / 30.0, 1e-6);
  // Inside the center's junction lane the RV still sees that merge ahead.
  place(5, 4.5);
  o = observe(s);
  EXPECT_NEAR(o[6] * 200.0, 20.0, 1e-3);
  // Every float lies within the layout's bounds.
  std::vector<float> lo(o.size()), hi(o.size());
  env::precise_bounds(env::PreciseKind::kMergeEgo, c, mg, lo.data(), hi.data());
  for (size_t j = 0; j < o.size(); ++j) {
    EXPECT_GE(o[j], lo[j]) << j;
    EXPECT_LE(o[j], hi[j]) << j;
  }
}

TEST(PreciseObservation, DimensionsPerEnvironment) {
  const int expected[5] = {3, 28, 40, 25, 141};
  const char* envs[5] = {"ring", "figure_eight", "intersection", "merge", "bottleneck"};
  for (int k = 0; k < 5; ++k) {
    env::EnvConfig c = env::default_config(envs[k]);
    c.observation = "precise";
    env::Env e(c, 1);
    EXPECT_EQ(e.vector_dim(), expected[k]) << envs[k];
  }
}

TEST(PreciseObservation, MergeSlotNeighboursAndBottleneckSegments) {
  env::EnvConfig c = env::default_config("merge");
  c.observation = "precise";
  env::Env e(c, 3);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  std::vector<float> act(e.num_slots(), 0.0f);
  for (int k = 0; k < 200; ++k) e.step(act.data(), nullptr, obs.data());
  const sim::State& s = e.state();
  const int32_t rv = e.slots().vehicle(0);
  ASSERT_GE(rv, 0);
  EXPECT_NEAR(obs[0], s.speed_mps[rv] / 30.0, 1e-6);
  const int32_t lead = s.leader[rv];
  if (lead >= 0) {
    EXPECT_NEAR(obs[1], (s.speed_mps[lead] - s.speed_mps[rv]) / 30.0, 1e-6);
  }

  env::EnvConfig b = env::default_config("bottleneck");
  b.observation = "precise";
  env::Env eb(b, 3);
  std::vector<float> ob(eb.vector_dim());
  eb.reset(nullptr, ob.data());
  std::vector<float> cap(eb.num_slots(), 23.0f);
  for (int k = 0; k < 300; ++k) eb.step(cap.data(), nullptr, ob.data());
  // The HV and RV counts over all segments add up to the vehicles on the segmented lanes.
  double counted = 0;
  for (int k = 0; k < 2 * 35; ++k) counted += ob[k] * 20.0;
  int32_t on_segments = 0;
  for (int32_t lane : eb.scenario().group("obs_segments")->lanes) {
    on_segments += eb.state().lane_start[lane + 1] - eb.state().lane_start[lane];
  }
  EXPECT_NEAR(counted, on_segments, 1e-3);
  EXPECT_GT(on_segments, 20);
}

TEST(Env, EpisodeLogicWarmupHorizonAndNonFiniteActions) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.warmup_steps = 100;
  c.horizon_steps = 50;
  env::Env e(c, 7);
  float obs[3];
  e.reset(nullptr, obs);
  EXPECT_EQ(e.state().step, 100);  // warm-up simulated, not returned
  EXPECT_EQ(e.rl_step(), 0);
  const float a[1] = {0.5f};
  env::StepResult r;
  for (int k = 0; k < 50; ++k) {
    r = e.step(a, nullptr, obs);
    ASSERT_FALSE(r.terminated);
    ASSERT_EQ(r.truncated, k == 49);
  }
  EXPECT_GT(e.metrics().mean_speed_mps, 0.0);
  // The RV's realised acceleration follows the clipped command (unless capped for safety).
  e.reset(nullptr, obs);
  const float big[1] = {5.0f};  // clipped to 1
  const double v0 = e.state().speed_mps[e.slots().vehicle(0)];
  e.step(big, nullptr, obs);
  EXPECT_LE(e.state().speed_mps[e.slots().vehicle(0)], v0 + 0.1 + 1e-9);
  // NaN and inf never reach the simulator: the episode is terminated and counted.
  const int64_t step_before = e.state().step;
  const float nan[1] = {std::numeric_limits<float>::quiet_NaN()};
  r = e.step(nan, nullptr, obs);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.nonfinite_actions, 1);
  EXPECT_EQ(e.state().step, step_before);
}

// observation.history_frames K, stride S: each view's last K frames, S steps apart, newest
// first; a new episode starts with its first frame repeated; K = 1 is the plain frame.
TEST(Env, FrameHistoryHoldsTheLastFramesNewestFirst) {
  env::EnvConfig c = env::default_config("ring");
  c.warmup_steps = 50;
  c.horizon_steps = 40;
  env::EnvConfig h = c;
  h.history_frames = 3;
  h.history_stride_steps = 2;
  env::Env plain(c, 3), hist(h, 3);
  const size_t frame = 84 * 84;
  ASSERT_EQ(hist.image_channels(), 3);
  ASSERT_EQ(static_cast<size_t>(hist.image_bytes()), 3 * frame);
  std::vector<uint8_t> p(frame), o(3 * frame);
  std::vector<std::vector<uint8_t>> seen;  // the plain env's frames, step by step
  plain.reset(p.data(), nullptr);
  hist.reset(o.data(), nullptr);
  seen.push_back(p);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(0, std::memcmp(o.data() + j * frame, p.data(), frame)) << "reset, frame " << j;
  }
  const float a[1] = {0.8f};
  for (int t = 1; t <= 6; ++t) {
    plain.step(a, p.data(), nullptr);
    hist.step(a, o.data(), nullptr);
    seen.push_back(p);
    for (int j = 0; j < 3; ++j) {
      const int at = std::max(0, t - 2 * j);  // before the episode's start: its first frame
      EXPECT_EQ(0, std::memcmp(o.data() + j * frame, seen[at].data(), frame))
          << "step " << t << ", frame " << j;
    }
  }
  // The RV moved: the history's frames differ from each other by now.
  EXPECT_NE(0, std::memcmp(o.data(), o.data() + 2 * frame, frame));
  // A reset starts the history afresh.
  hist.reset(o.data(), nullptr);
  EXPECT_EQ(0, std::memcmp(o.data(), o.data() + 2 * frame, frame));
  // Only image observations have a history.
  env::EnvConfig bad = h;
  bad.observation = "precise";
  EXPECT_THROW(env::check(bad), std::invalid_argument);
}

// A short ring episode twice from the same seed: plain (c) and with a speedometer white at
// 4 m/s drawn into `area` (m), both reset, their first views in p and o.
struct SpeedometerPair {
  env::EnvConfig c = env::default_config("ring"), m;
  std::unique_ptr<env::Env> plain_env, meter_env;
  std::vector<uint8_t> p = std::vector<uint8_t>(84 * 84), o = std::vector<uint8_t>(84 * 84);
  explicit SpeedometerPair(const std::string& area) {
    c.warmup_steps = 50;
    c.horizon_steps = 40;
    m = c;
    m.speedometer_mps = 4.0;
    m.speedometer_area = area;
    env::check(m);
    plain_env = std::make_unique<env::Env>(c, 5);
    meter_env = std::make_unique<env::Env>(m, 5);
    plain_env->reset(p.data(), nullptr);
    meter_env->reset(o.data(), nullptr);
  }
};

// An image env given a vec also writes its precise state there (a precise critic's input,
// train.critic_obs): the floats a precise env of the same config and seed observes, at
// reset and at every step, while the frames stay those of an image env given none.
TEST(Env, ImageEnvWritesThePreciseStateWhereAsked) {
  env::EnvConfig img = env::default_config("ring");
  img.warmup_steps = 50;
  img.horizon_steps = 40;
  env::EnvConfig pre = img;
  pre.observation = "precise";
  env::Env both(img, 9), frames_only(img, 9), precise(pre, 9);
  ASSERT_EQ(both.vector_dim(), 3);
  std::vector<uint8_t> a(84 * 84), b(84 * 84);
  std::vector<float> va(3, -7.0f), vp(3, 7.0f);
  both.reset(a.data(), va.data());
  frames_only.reset(b.data(), nullptr);
  precise.reset(nullptr, vp.data());
  int moving = 0;
  for (int t = 0; t < 20; ++t) {
    ASSERT_EQ(va, vp) << "step " << t;
    ASSERT_EQ(a, b) << "step " << t;
    moving += vp[0] > 0.0f;
    const float act[1] = {t < 10 ? 1.0f : -0.5f};
    both.step(act, a.data(), va.data());
    frames_only.step(act, b.data(), nullptr);
    precise.step(act, nullptr, vp.data());
  }
  EXPECT_GT(moving, 0);  // the floats are a state, not untouched zeros
}

// observation.speedometer_mps: the view is the paper's but for its top-left 8 x 8 corner (black
// under the mask), which shows the RV's own speed as a gray level, white at the given speed.
TEST(Env, SpeedometerShowsTheRvSpeedInTheMaskedCorner) {
  SpeedometerPair pair("corner");
  env::Env &plain = *pair.plain_env, &meter = *pair.meter_env;
  std::vector<uint8_t>&p = pair.p, &o = pair.o;
  const env::EnvConfig& m = pair.m;
  const int n = 84;
  int saturated = 0, partial = 0;
  for (int t = 0; t < 30; ++t) {
    const float a[1] = {t < 15 ? 1.0f : -1.0f};  // speed up past 4 m/s, then brake
    plain.step(a, p.data(), nullptr);
    meter.step(a, o.data(), nullptr);
    const double v = meter.state().speed_mps[meter.slots().vehicle(0)];
    const long want = std::lround(255.0 * std::min(v / 4.0, 1.0));
    for (int r = 0; r < n; ++r) {
      for (int col = 0; col < n; ++col) {
        const size_t i = static_cast<size_t>(r) * n + col;
        if (r < 8 && col < 8) {
          ASSERT_EQ(p[i], 0) << "the mask leaves the corner black";
          ASSERT_EQ(o[i], want) << "step " << t << " v " << v;
        } else {
          ASSERT_EQ(o[i], p[i]) << "step " << t << " pixel " << r << "," << col;
        }
      }
    }
    saturated += want == 255;
    partial += want > 0 && want < 255;
  }
  EXPECT_GT(saturated, 0);
  EXPECT_GT(partial, 0);
  // It draws where the mask is black, so it needs a masked view centred on the RV.
  for (auto bad : {&env::EnvConfig::camera_mask, &env::EnvConfig::camera_fixed}) {
    env::EnvConfig b = m;
    b.*bad = !(b.*bad);
    EXPECT_THROW(env::check(b), std::invalid_argument);
  }
  env::EnvConfig precise = m;
  precise.observation = "precise";
  EXPECT_THROW(env::check(precise), std::invalid_argument);
}

// observation.speedometer_area: mask paints the speed's gray into every pixel the circle mask
// blackens (tested here at pixel centres, as the renderer's mask is defined), and nothing else.
TEST(Env, SpeedometerMaskAreaFillsEveryMaskedPixel) {
  SpeedometerPair pair("mask");
  env::Env &plain = *pair.plain_env, &meter = *pair.meter_env;
  std::vector<uint8_t>&p = pair.p, &o = pair.o;
  const env::EnvConfig& c = pair.c;
  const int n = 84;
  int outside = 0, lit = 0;
  for (int t = 0; t < 10; ++t) {
    const float a[1] = {1.0f};
    plain.step(a, p.data(), nullptr);
    meter.step(a, o.data(), nullptr);
    const double v = meter.state().speed_mps[meter.slots().vehicle(0)];
    const long want = std::lround(255.0 * std::min(v / 4.0, 1.0));
    lit += want > 0;
    outside = 0;
    for (int r = 0; r < n; ++r) {
      for (int col = 0; col < n; ++col) {
        const size_t i = static_cast<size_t>(r) * n + col;
        const double dx = col + 0.5 - 42.0, dy = r + 0.5 - 42.0;
        if (dx * dx + dy * dy > 42.0 * 42.0) {
          ++outside;
          ASSERT_EQ(p[i], 0) << "the mask blackens " << r << "," << col;
          ASSERT_EQ(o[i], want) << "step " << t << " pixel " << r << "," << col;
        } else {
          ASSERT_EQ(o[i], p[i]) << "step " << t << " pixel " << r << "," << col;
        }
      }
    }
  }
  EXPECT_GT(outside, 1000);  // about a fifth of the 7056 pixels, not the corner's 64
  EXPECT_GT(lit, 0);
  env::EnvConfig off = c;
  off.speedometer_area = "mask";  // without a speedometer there is nothing to draw
  EXPECT_THROW(env::check(off), std::invalid_argument);
}

// standstill_start_share (the trainer's train.standstill_start_share): that share of the
// episodes start the RL period with the RV braked to a stop during the warm-up's last
// standstill_start_s; the others are the paper's. Which episodes is a function of the seed.
TEST(Env, StandstillStartsStopTheRvForTheirShareOfEpisodes) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.warmup_steps = 600;
  c.horizon_steps = 10;
  auto rv_speeds = [&](double share) {
    env::EnvConfig e = c;
    e.standstill_start_share = share;
    e.standstill_start_s = 20.0;
    env::Env env(e, 11);
    std::vector<float> obs(static_cast<size_t>(env.vector_dim()));
    std::vector<double> v;
    for (int ep = 0; ep < 12; ++ep) {
      env.reset(nullptr, obs.data());
      v.push_back(env.state().speed_mps[env.slots().vehicle(0)]);
    }
    return v;
  };
  const std::vector<double> none = rv_speeds(0.0), all = rv_speeds(1.0), half = rv_speeds(0.5);
  int stopped = 0;
  for (size_t ep = 0; ep < none.size(); ++ep) {
    EXPECT_GT(none[ep], 0.5) << ep;  // after 60 s of warm-up every RV drives
    EXPECT_EQ(all[ep], 0.0) << ep;
    if (half[ep] == 0.0) {
      ++stopped;
    } else {
      EXPECT_EQ(half[ep], none[ep]) << ep;  // an episode not stopped is the paper's
    }
  }
  EXPECT_GT(stopped, 2);
  EXPECT_LT(stopped, 10);
  EXPECT_EQ(rv_speeds(0.5), half);
}

TEST(Env, RingLengthIsDrawnPerResetFromTheTrainingRange) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.warmup_steps = 1;
  env::Env e(c, 11);
  float obs[3];
  std::vector<double> lengths;
  for (int k = 0; k < 30; ++k) {
    e.reset(nullptr, obs);
    const double l = e.scenario().network.total_length_m();
    EXPECT_GE(l, 220);
    EXPECT_LE(l, 270);
    EXPECT_EQ(l, std::floor(l));
    lengths.push_back(l);
  }
  std::sort(lengths.begin(), lengths.end());
  EXPECT_GT(lengths.back() - lengths.front(), 20);  // it does vary
}

// network.randomize on the merge: each reset's inflow pair is one of the paper's five
// (F + 2 M = 1500, 1500, 1700, 1900, 2100 veh/h in all), drawn anew; off, the config's.
TEST(Env, MergeInflowIsDrawnPerResetFromTheEvaluationGrid) {
  auto totals = [](bool randomize) {
    env::EnvConfig c = env::default_config("merge");
    c.observation = "precise";
    c.warmup_steps = 0;
    env::apply_overrides(c, {std::string("network.randomize=") + (randomize ? "true" : "false")});
    env::Env e(c, 11);
    std::vector<float> obs(e.vector_dim());
    std::set<double> seen;
    for (int k = 0; k < 30; ++k) {
      e.reset(nullptr, obs.data());
      double total = 0;
      for (const sim::Flow& f : e.scenario().params.demand.flows) total += f.vehs_per_hour;
      seen.insert(std::round(total));
    }
    return seen;
  };
  EXPECT_EQ(totals(false), (std::set<double>{1900}));  // the config's 1500 + 2 x 200
  const std::set<double> drawn = totals(true);
  EXPECT_EQ(drawn, (std::set<double>{1500, 1700, 1900, 2100}));
}

uint64_t fnv(const void* p, size_t n, uint64_t h) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  return h;
}

uint64_t run_vec(const char* env_name, const char* obs, int threads, uint64_t seed, int steps) {
  env::EnvConfig c = env::default_config(env_name);
  c.observation = obs;
  c.warmup_steps = std::min(c.warmup_steps, 50);
  c.horizon_steps = 60;  // several auto-resets within the run
  env::VecEnv v(c, 4, seed, threads);
  std::vector<uint8_t> images(v.image_observation() ? 4 * v.image_bytes() : 0);
  std::vector<float> vecs(v.image_observation() ? 0 : 4 * v.vector_dim());
  std::vector<float> rewards(4);
  std::vector<uint8_t> term(4), trunc(4);
  env::Batch batch{images.empty() ? nullptr : images.data(), vecs.empty() ? nullptr : vecs.data(),
                   rewards.data(), term.data(), trunc.data()};
  v.reset(batch);
  std::vector<float> actions(4 * v.num_slots());
  uint64_t h = 1469598103934665603ull;
  for (int t = 0; t < steps; ++t) {
    for (size_t k = 0; k < actions.size(); ++k)
      actions[k] = static_cast<float>(std::sin(0.1 * t + k));
    v.step(actions.data(), batch);
    h = fnv(rewards.data(), rewards.size() * 4, h);
    h = fnv(term.data(), 4, h);
    h = fnv(trunc.data(), 4, h);
    if (!images.empty()) h = fnv(images.data(), images.size(), h);
    if (!vecs.empty()) h = fnv(vecs.data(), vecs.size() * 4, h);
  }
  for (const auto& f : v.take_finished()) h = fnv(&f.episode_return, sizeof f.episode_return, h);
  return h;
}

TEST(VecEnv, BitIdenticalForAnyThreadCountAndSeedMatters) {
  for (const char* env_name : {"ring", "merge"}) {
    for (const char* obs : {"precise", "image"}) {
      const uint64_t one = run_vec(env_name, obs, 1, 5, 150);
      EXPECT_EQ(one, run_vec(env_name, obs, 2, 5, 150)) << env_name << " " << obs;
      EXPECT_EQ(one, run_vec(env_name, obs, 3, 5, 150)) << env_name << " " << obs;
      EXPECT_NE(one, run_vec(env_name, obs, 1, 6, 150)) << env_name << " " << obs;
    }
  }
}

TEST(VecEnv, AutoResetReportsFinishedEpisodes) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.warmup_steps = 10;
  c.horizon_steps = 20;
  env::VecEnv v(c, 2, 1, 2);
  std::vector<float> vecs(2 * 3), rewards(2);
  std::vector<uint8_t> term(2), trunc(2);
  env::Batch batch{nullptr, vecs.data(), rewards.data(), term.data(), trunc.data()};
  v.reset(batch);
  std::vector<float> actions(2, 0.0f);
  int truncations = 0;
  for (int t = 0; t < 45; ++t) {
    v.step(actions.data(), batch);
    truncations += trunc[0] + trunc[1];
  }
  EXPECT_EQ(truncations, 4);  // steps 20 and 40 in both envs
  const auto finished = v.take_finished();
  ASSERT_EQ(finished.size(), 4u);
  EXPECT_EQ(finished[0].env, 0);
  EXPECT_EQ(finished[0].length, 20);
  EXPECT_EQ(finished[1].episode, 1);
  EXPECT_TRUE(v.take_finished().empty());
  EXPECT_EQ(v.env(0).rl_step(), 5);  // the new episodes are running
}

TEST(VecEnv, NextStepAutoresetKeepsTheFinalObservationThenResets) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.warmup_steps = 10;
  c.horizon_steps = 20;
  auto make_batch = [](std::vector<float>& vecs, std::vector<float>& rewards,
                       std::vector<uint8_t>& term, std::vector<uint8_t>& trunc) {
    return env::Batch{nullptr, vecs.data(), rewards.data(), term.data(), trunc.data()};
  };
  std::vector<float> va(3), ra(1), vb(3), rb(1), first(3);
  std::vector<uint8_t> ta(1), ua(1), tb(1), ub(1);
  env::VecEnv same(c, 1, 3, 1), next(c, 1, 3, 1);
  next.set_autoreset(env::Autoreset::kNextStep);
  const env::Batch a = make_batch(va, ra, ta, ua), b = make_batch(vb, rb, tb, ub);
  same.reset(a);
  next.reset(b);
  std::vector<float> actions(1, 0.5f);
  for (int t = 1; t <= 20; ++t) {
    same.step(actions.data(), a);
    next.step(actions.data(), b);
    if (t < 20) {
      EXPECT_EQ(va, vb) << t;
    }
  }
  ASSERT_TRUE(ua[0] && ub[0]);
  EXPECT_EQ(ra, rb);
  EXPECT_NE(va, vb);  // same-step: the next episode's first observation; next-step: the last
  first = va;
  ASSERT_EQ(next.take_finished().size(), 1u);
  next.step(actions.data(), b);  // the reset step: actions ignored, nothing reported
  EXPECT_EQ(vb, first);
  EXPECT_EQ(rb[0], 0.0f);
  EXPECT_FALSE(tb[0] || ub[0]);
  EXPECT_EQ(next.env(0).rl_step(), 0);
  EXPECT_TRUE(next.take_finished().empty());
  same.step(actions.data(), a);
  next.step(actions.data(), b);
  EXPECT_EQ(va, vb);  // then both run the same second episode
  EXPECT_EQ(ra, rb);
}

TEST(PreciseBounds, EveryObservationOfEveryEnvironmentLiesWithin) {
  for (const char* name :
       {"ring", "figure_eight", "figure_eight_ego", "intersection", "merge", "bottleneck"}) {
    const bool ego = std::string(name) == "figure_eight_ego";
    env::EnvConfig c = env::default_config(ego ? "figure_eight" : name);
    c.observation = "precise";
    if (ego) c.precise_layout = "ego";
    c.horizon_steps = std::min(c.horizon_steps, 300);
    env::Env e(c, 11);
    const int32_t d = e.vector_dim();
    std::vector<float> obs(d), lo(d), hi(d);
    env::precise_bounds(env::precise_kind(c), c, e.scenario(), lo.data(), hi.data());
    std::vector<float> actions(c.slots);
    e.reset(nullptr, obs.data());
    for (int t = 0; t < c.horizon_steps; ++t) {
      for (int32_t k = 0; k < c.slots; ++k)  // bang-bang actions push speeds and gaps around
        actions[k] = static_cast<float>((t / 25 + k) % 2 ? c.action_range[1] : c.action_range[0]);
      const env::StepResult r = e.step(actions.data(), nullptr, obs.data());
      for (int32_t k = 0; k < d; ++k) {
        ASSERT_LE(lo[k], obs[k]) << name << " entry " << k << " step " << t;
        ASSERT_GE(hi[k], obs[k]) << name << " entry " << k << " step " << t;
      }
      if (r.terminated || r.truncated) break;
    }
    for (int32_t k = 0; k < d; ++k) EXPECT_LT(lo[k], hi[k]) << name << " entry " << k;
  }
}

}  // namespace
}  // namespace mtc

namespace mtc {
namespace {

// The figure eight with precise observations on its evaluation network (r = 25).
env::EnvConfig figure_eight_precise() {
  env::EnvConfig c = env::default_config("figure_eight");
  c.observation = "precise";
  c.randomize_network = false;
  return c;
}

// A speed-cap action (a deviation for learning's sake outside the bottleneck): the driver
// model drives the RV under the commanded cap, so a cap near 0 stops it and a high cap
// lets it drive on; the ring refuses it (its reward penalises the commanded acceleration).
TEST(SpeedCapAction, StopsAndReleasesTheFigureEightRv) {
  env::EnvConfig c = figure_eight_precise();
  c.action_kind = "speed_cap";
  c.action_range[0] = 0.01;
  c.action_range[1] = 15.0;
  env::check(c);
  env::Env e(c, 7);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  const int32_t rv = e.slots().vehicle(0);
  ASSERT_GE(rv, 0);
  const float stop = 0.0f, go = 15.0f;  // 0 is clipped to the range's 0.01
  for (int i = 0; i < 200; ++i) e.step(&stop, nullptr, obs.data());
  EXPECT_LT(e.state().speed_mps[rv], 0.05);
  double fastest = 0.0;
  for (int i = 0; i < 300; ++i) {
    e.step(&go, nullptr, obs.data());
    fastest = std::max(fastest, e.state().speed_mps[rv]);
  }
  EXPECT_GT(fastest, 2.0);
  EXPECT_LE(fastest, 15.0 + 1e-9);

  env::EnvConfig ring = env::default_config("ring");
  ring.action_kind = "speed_cap";
  ring.action_range[0] = 0.01;
  EXPECT_THROW(env::check(ring), std::invalid_argument);
}

// action.repeat K: one RL step is K simulation steps under the same action, with their
// rewards summed, and the episode still ends at the horizon (ceil(horizon / K) RL steps).
TEST(ActionRepeat, IsKStepsOfTheSameActionWithTheirRewardsSummed) {
  env::EnvConfig c = figure_eight_precise();
  c.warmup_steps = 20;
  c.horizon_steps = 95;
  env::EnvConfig c4 = c;
  c4.action_repeat = 4;
  env::Env one(c, 11), four(c4, 11);
  std::vector<float> o1(one.vector_dim()), o4(four.vector_dim());
  one.reset(nullptr, o1.data());
  four.reset(nullptr, o4.data());
  int decisions = 0;
  env::StepResult r4;
  do {
    const float a = decisions % 2 ? 2.0f : -1.5f;
    r4 = four.step(&a, nullptr, o4.data());
    double sum = 0.0;
    env::StepResult r1;
    for (int k = 0; k < 4 && !r1.truncated; ++k) {
      r1 = one.step(&a, nullptr, o1.data());
      sum += r1.reward;
    }
    ++decisions;
    EXPECT_NEAR(r4.reward, sum, 1e-5);
    EXPECT_EQ(r4.truncated, r1.truncated);
    EXPECT_EQ(o4, o1);
  } while (!r4.truncated && decisions < 100);
  EXPECT_EQ(decisions, env::decisions_per_episode(c4));
  EXPECT_EQ(decisions, 24);  // 95 steps: 23 x 4 + 3
  EXPECT_EQ(four.metrics().mean_speed_mps, one.metrics().mean_speed_mps);
}

// reward.kind mean_speed (figure eight): the paper's metric per step, over v_des.
TEST(Reward, FigureEightMeanSpeedIsTheMeanSpeedOverVdes) {
  env::EnvConfig c = figure_eight_precise();
  c.reward_kind = "mean_speed";
  env::Env e(c, 3);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  const float a = 0.5f;
  const env::StepResult r = e.step(&a, nullptr, obs.data());
  double v = 0.0;
  int n = 0;
  for (int32_t id = 0; id < e.state().capacity(); ++id) {
    if (e.state().active[id]) v += e.state().speed_mps[id], ++n;
  }
  ASSERT_EQ(n, 14);
  EXPECT_NEAR(r.reward, v / n / 10.0, 1e-6);
  EXPECT_NE(r.reward, env::desired_velocity(e.state(), 10.0));
}

// Merge with reward.kind mean_speed: vehicles still waiting to enter count at speed 0, so
// holding traffic out of the network does not raise the reward.
TEST(Reward, MergeMeanSpeedCountsTheBacklogAtZero) {
  env::EnvConfig c = env::default_config("merge");
  c.observation = "precise";
  c.reward_kind = "mean_speed";
  const scenarios::Scenario sc = scenarios::build_scenario("merge", {}, 0);
  sim::State s = sc.initial;
  env::RvSlots slots(c.slots, s.capacity());
  double v = 0.0;
  int n = 0;
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (s.active[id]) s.speed_mps[id] = 10.0, v += 10.0, ++n;
  }
  ASSERT_GT(n, 0);  // the merge starts with five HVs at rest
  s.backlog = 0;
  const std::vector<float> actions(c.slots, 0.0f);
  const double none = env::compute_reward(env::reward_kind(c), c, sc, s, slots, actions.data(), 0);
  s.backlog = 7;
  const double seven = env::compute_reward(env::reward_kind(c), c, sc, s, slots, actions.data(), 0);
  EXPECT_NEAR(none, 10.0 / c.desired_velocity_mps, 1e-12);
  EXPECT_NEAR(seven, v / (n + 7) / c.desired_velocity_mps, 1e-12);
  EXPECT_LT(seven, none);
}

}  // namespace
}  // namespace mtc

namespace mtc {
namespace {

// The mean speed with the inflow backlog counted at 0: below the in-network mean once
// vehicles wait to enter (a merge fed beyond its capacity), equal to it on a loop.
double run_episode_metrics(env::EnvConfig c, env::EpisodeMetrics* out) {
  c.observation = "precise";
  c.all_hv = true;
  env::Env e(c, 5);
  std::vector<float> obs(e.vector_dim()), act(c.slots, 0.0f);
  e.reset(nullptr, obs.data());
  env::StepResult r;
  do r = e.step(act.data(), nullptr, obs.data());
  while (!r.terminated && !r.truncated);
  *out = e.metrics();
  return out->mean_speed_mps;
}

TEST(EpisodeMetrics, MeanSpeedWithBacklogCountsTheWaitingVehiclesAtZero) {
  env::EnvConfig merge = env::default_config("merge");
  merge.inflow_vph = 2500;  // far beyond what the entry takes
  merge.horizon_steps = 400;
  env::EpisodeMetrics m;
  run_episode_metrics(merge, &m);
  ASSERT_GT(m.backlog, 0);
  EXPECT_GT(m.mean_speed_with_backlog_mps, 0.0);
  EXPECT_LT(m.mean_speed_with_backlog_mps, m.mean_speed_mps);
  env::EnvConfig f8 = env::default_config("figure_eight");
  f8.horizon_steps = 300;
  run_episode_metrics(f8, &m);
  EXPECT_EQ(m.backlog, 0);
  EXPECT_DOUBLE_EQ(m.mean_speed_with_backlog_mps, m.mean_speed_mps);
}

}  // namespace
}  // namespace mtc

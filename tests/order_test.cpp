// The step does not depend on the order in which its phases visit vehicles: a state whose
// vehicles sit in other slots (sim::permute_vehicles) gives every vehicle the same
// trajectory, bit for bit. Vehicles are matched by name (type, serial), not by slot, since
// inflows put new vehicles into whatever slot is free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "scenarios/build.h"
#include "scenarios/registry.h"
#include "sim/step.h"

namespace mtc {
namespace {

// One vehicle after a step, keyed by its name.
struct Sample {
  int32_t type, serial, lane, route_pos;
  double pos_m, speed_mps, accel_mps2, stop_dist_m, speed_cap_mps, gap_m;
  auto key() const { return std::tie(type, serial); }
  bool operator==(const Sample&) const = default;
};

std::string describe(const Sample& v) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "(type %d serial %d lane %d pos %.17g speed %.17g accel %.17g stop %.17g cap "
                "%.17g gap %.17g)",
                v.type, v.serial, v.lane, v.pos_m, v.speed_mps, v.accel_mps2, v.stop_dist_m,
                v.speed_cap_mps, v.gap_m);
  return buf;
}

std::vector<Sample> samples(const sim::State& s) {
  std::vector<Sample> out;
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    out.push_back({s.type[id], s.serial[id], s.lane[id], s.route_pos[id], s.pos_m[id],
                   s.speed_mps[id], s.accel_mps2[id], s.stop_dist_m[id], s.speed_cap_mps[id],
                   s.gap_m[id]});
  }
  std::sort(out.begin(), out.end(),
            [](const Sample& a, const Sample& b) { return a.key() < b.key(); });
  return out;
}

// Slot i moves to capacity-1-i: every visit order within a phase is reversed.
std::vector<int32_t> reversal(int32_t capacity) {
  std::vector<int32_t> p(capacity);
  for (int32_t i = 0; i < capacity; ++i) p[i] = capacity - 1 - i;
  return p;
}

// Steps the scenario `warmup` steps, then it and its permuted copy `steps` more, and
// returns the first step at which some vehicle differs (-1 if none); `vehicles` counts the
// vehicle-steps compared, so a test can check that there was traffic to compare.
int first_difference(const std::string& env, const scenarios::Overrides& o, int warmup, int steps,
                     int64_t* vehicles, std::string* what) {
  scenarios::Scenario sc = scenarios::build_scenario(env, o, 7);
  sim::State a = sc.initial;
  for (int t = 0; t < warmup; ++t) sim::step(sc.network, sc.params, a);
  sim::State b = sim::permute_vehicles(a, reversal(a.capacity()));
  *vehicles = 0;
  for (int t = 0; t < steps; ++t) {
    sim::step(sc.network, sc.params, a);
    sim::step(sc.network, sc.params, b);
    const std::vector<Sample> sa = samples(a), sb = samples(b);
    *vehicles += static_cast<int64_t>(sa.size());
    if (sa != sb || a.arrivals != b.arrivals || a.collisions != b.collisions ||
        a.inserted != b.inserted) {
      for (size_t k = 0; k < std::min(sa.size(), sb.size()); ++k) {
        if (!(sa[k] == sb[k])) *what = describe(sa[k]) + " vs " + describe(sb[k]);
        if (!what->empty()) break;
      }
      return t;
    }
  }
  return -1;
}

std::vector<std::string> environments() {
  std::vector<std::string> names;
  for (const auto& e : scenarios::environments()) {
    if (e.implemented) names.emplace_back(e.name);
  }
  return names;
}

// 300 warm-up steps fill the inflow networks up to their junctions and zippers; the next
// 1500 (150 s) are compared step by step.
constexpr int kWarmup = 300, kSteps = 1500;

void expect_order_independent(const scenarios::Overrides& o) {
  for (const std::string& env : environments()) {
    int64_t vehicles = 0;
    std::string what;
    const int t = first_difference(env, o, kWarmup, kSteps, &vehicles, &what);
    EXPECT_EQ(t, -1) << env << ": the permuted state differs " << t + 1
                     << " steps after the permutation, " << what;
    if (t == -1) {
      EXPECT_GT(vehicles, 10 * kSteps) << env << ": too little traffic to compare";
    }
  }
}

TEST(OrderIndependence, PermutedSlotsGiveTheSameTrajectories) { expect_order_independent({}); }

// Without driver noise: the phases alone (junctions, zippers, insertion, the lane index).
TEST(OrderIndependence, PermutedSlotsGiveTheSameTrajectoriesWithoutNoise) {
  scenarios::Overrides o;
  o.hv_noise = 0.0;
  expect_order_independent(o);
}

TEST(OrderIndependence, PermutingBackRestoresTheState) {
  // A permuted state is the same set of vehicles: permuting back restores every bit.
  scenarios::Scenario sc = scenarios::build_scenario("merge", {}, 3);
  sim::State s = sc.initial;
  for (int t = 0; t < 400; ++t) sim::step(sc.network, sc.params, s);
  const std::vector<int32_t> p = reversal(s.capacity());
  const sim::State q = sim::permute_vehicles(s, p);
  EXPECT_NE(sim::hash(q), sim::hash(s));
  EXPECT_EQ(sim::hash(sim::permute_vehicles(q, p)), sim::hash(s));  // reversal is its own inverse
}

}  // namespace
}  // namespace mtc

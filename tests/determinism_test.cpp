// A run is a pure function of (config, seed): same seed, same bits, on any thread.
#include <gtest/gtest.h>

#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "scenarios/ring.h"
#include "sim/state_fields.h"
#include "sim/step.h"

namespace mtc {
namespace {

uint64_t run(uint64_t seed, int steps, double length = 250) {
  scenarios::RingDef def;
  def.length_m = length;
  scenarios::Scenario sc = scenarios::build_ring(def, seed);
  sim::State s = sc.initial;
  for (int k = 0; k < steps; ++k) sim::step(sc.network, sc.params, s);
  return sim::hash(s);
}

TEST(Determinism, SameSeedSameHashDifferentSeedDifferent) {
  const uint64_t a = run(11, 4000), b = run(11, 4000), c = run(12, 4000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Determinism, ManyEnvsOnTwoThreadsMatchSequential) {
  const int n_envs = 8;
  std::vector<uint64_t> sequential(n_envs), threaded(n_envs);
  for (int e = 0; e < n_envs; ++e) sequential[e] = run(100 + e, 3000, 220 + 5 * e);
  // Two threads, each taking every other env, interleaved with each other.
  std::vector<std::thread> pool;
  for (int t = 0; t < 2; ++t) {
    pool.emplace_back([&, t] {
      for (int e = t; e < n_envs; e += 2) threaded[e] = run(100 + e, 3000, 220 + 5 * e);
    });
  }
  for (auto& th : pool) th.join();
  EXPECT_EQ(sequential, threaded);
}

TEST(Determinism, SnapshotCopyResumesIdentically) {
  scenarios::Scenario sc = scenarios::build_ring(scenarios::RingDef{}, 4);
  sim::State s = sc.initial;
  for (int k = 0; k < 1000; ++k) sim::step(sc.network, sc.params, s);
  sim::State snapshot = s;  // a State copy is a snapshot
  EXPECT_EQ(sim::hash(snapshot), sim::hash(s));
  for (int k = 0; k < 500; ++k) {
    sim::step(sc.network, sc.params, s);
    sim::step(sc.network, sc.params, snapshot);
  }
  EXPECT_EQ(sim::hash(snapshot), sim::hash(s));
  sim::step(sc.network, sc.params, s);
  EXPECT_NE(sim::hash(snapshot), sim::hash(s));  // the hash sees one step of difference
}

// State's fields are listed once: the per-vehicle arrays in sim/state_fields.h, the rest in
// hash(). Every listed array is hashed and moves with permute_vehicles, and a field added to State
// changes its size, so this test fails until the new field is listed (and the size below updated).
TEST(StateLayout, EveryPerVehicleFieldIsHashedAndPermuted) {
  EXPECT_EQ(sizeof(sim::State), 872u)
      << "State changed: list a per-vehicle array in sim/state_fields.h, any other value field "
         "in sim::hash(), then update this size";
  const scenarios::Scenario sc = scenarios::build_ring({}, 1);
  const sim::State base = sc.initial;
  const std::vector<int32_t> swap01 = [&] {
    std::vector<int32_t> p(base.capacity());
    for (int32_t i = 0; i < base.capacity(); ++i) p[i] = i;
    std::swap(p[0], p[1]);
    return p;
  }();
  int fields = 0;
  for (int k = 0;; ++k) {
    sim::State s = base;
    int visited = 0;
    bool changed = false;
    double value = 0.0;
    sim::for_each_vehicle_field(s, [&](auto& field, auto) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      if (visited++ != k) return;
      field[0] = field[0] == T{1} ? T{2} : T{1};
      value = static_cast<double>(field[0]);
      changed = true;
    });
    if (!changed) break;
    ++fields;
    EXPECT_NE(sim::hash(s), sim::hash(base)) << "field " << k << " is not hashed";
    const sim::State p = sim::permute_vehicles(s, swap01);
    int seen = 0;
    sim::for_each_vehicle_field(p, [&](const auto& field, auto) {
      if (seen++ != k) return;
      // Leader ids are vehicle ids: they are renamed with the vehicles.
      const bool ids = static_cast<const void*>(&field) == static_cast<const void*>(&p.leader);
      const double expected = ids ? swap01[static_cast<size_t>(value)] : value;
      EXPECT_EQ(static_cast<double>(field[1]), expected) << "field " << k;
    });
  }
  EXPECT_EQ(fields, 21);
}

}  // namespace
}  // namespace mtc

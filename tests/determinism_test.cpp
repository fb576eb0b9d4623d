// A run is a pure function of (config, seed): same seed, same bits, on any thread.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "scenarios/ring.h"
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

}  // namespace
}  // namespace mtc

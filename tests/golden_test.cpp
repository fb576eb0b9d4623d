// Golden hashes: the simulator's state and every observation, pinned in
// tests/data/golden_hashes.tsv, so that a change of behaviour fails here instead of passing
// silently (two runs agreeing with each other says nothing about both having changed).
//
//   state@500     sim::hash(State) after 500 sim::step calls from the scenario's initial
//                 state (scenarios::build_scenario(env, {}, seed), no warm-up), for each
//                 registered environment and seed;
//   <obs>@reset   FNV-1a of the observation bytes that env::VecEnv::reset writes, for each
//                 observation kind (image everywhere, precise everywhere, position on the
//                 ring), with a warm-up of kObsWarmup steps;
//   <obs>@step50  FNV-1a chained over the observation bytes of the next 50 VecEnv steps
//                 with fixed actions (fixed_action).
//
// Every value is computed at 1, 2 and 4 threads (the simulations spread over a pool of
// threads the way `mtc baseline --threads` does, the VecEnv's own thread count) and must
// equal the table's. After an intended change of behaviour, regenerate the table with
//   MTC_UPDATE_GOLDEN=1 build/release/tests/mtc_golden_tests
// (it refuses to write when the thread counts disagree) and commit it with the change.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "env/config.h"
#include "env/vec_env.h"
#include "scenarios/build.h"
#include "scenarios/registry.h"
#include "sim/fnv.h"
#include "sim/step.h"

namespace mtc {
namespace {

constexpr int kSimSteps = 500;
// Every env warms up this many steps: the ring's 3000 would take most of the time, and the
// intersection's and merge's 0 would make the first observation the same for every seed.
constexpr int kObsWarmup = 100;
constexpr int kObsSteps = 50;
constexpr uint64_t kSeeds[] = {1, 2, 3};
constexpr int kThreadCounts[] = {1, 2, 4};
const std::string kTablePath = std::string(MTC_TEST_DATA_DIR) + "/golden_hashes.tsv";

struct Key {
  std::string env;
  uint64_t seed = 0;
  std::string kind;
  bool operator<(const Key& o) const {
    return std::tie(env, seed, kind) < std::tie(o.env, o.seed, o.kind);
  }
  bool operator==(const Key&) const = default;
};
using Table = std::map<Key, uint64_t>;

std::string hex(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string describe(const Key& k) {
  return "(env " + k.env + ", seed " + std::to_string(k.seed) + ", kind " + k.kind + ")";
}

std::vector<std::string> environments() {
  std::vector<std::string> names;
  for (const auto& e : scenarios::environments()) {
    if (e.implemented) names.emplace_back(e.name);
  }
  return names;
}

// Runs jobs 0..n-1 on `threads` threads, each taking the next unclaimed job.
void fan_out(size_t n, int threads, const std::function<void(size_t)>& job) {
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      for (size_t k; (k = next++) < n;) job(k);
    });
  }
  for (auto& t : pool) t.join();
}

Table sim_hashes(int threads) {
  std::vector<Key> keys;
  for (const std::string& env : environments()) {
    for (uint64_t seed : kSeeds) keys.push_back({env, seed, "state@" + std::to_string(kSimSteps)});
  }
  std::vector<uint64_t> hashes(keys.size());
  fan_out(keys.size(), threads, [&](size_t k) {
    scenarios::Scenario sc = scenarios::build_scenario(keys[k].env, {}, keys[k].seed);
    sim::State s = sc.initial;
    for (int t = 0; t < kSimSteps; ++t) sim::step(sc.network, sc.params, s);
    hashes[k] = sim::hash(s);
  });
  Table out;
  for (size_t k = 0; k < keys.size(); ++k) out[keys[k]] = hashes[k];
  return out;
}

// Slot k's action at RL step t: a fraction of the action range from a fixed 7-step cycle,
// different per slot (exact arithmetic, no libm, so the table holds on any machine).
float fixed_action(const env::EnvConfig& c, int32_t slot, int t) {
  const double frac = static_cast<double>((3 * slot + t) % 7) / 6.0;
  return static_cast<float>(c.action_range[0] + frac * (c.action_range[1] - c.action_range[0]));
}

std::vector<std::string> observation_kinds(const std::string& env) {
  // "position" exists only for the ring (env::check rejects it elsewhere). "image-h3s2": the
  // image with a frame history (observation.history_frames 3, history_stride_steps 2), on the
  // ring (one slot) and the bottleneck (15 slots whose RVs come and go).
  if (env == "ring") return {"image", "image-h3s2", "precise", "position"};
  if (env == "bottleneck") return {"image", "image-h3s2", "precise"};
  return {"image", "precise"};
}

// One VecEnv per (env, kind) holding every seed twice: the copies must agree with each other
// (no state shared between envs) and there are enough envs for 4 threads to be 4.
Table obs_hashes(int threads, std::vector<std::string>* copy_mismatches) {
  Table out;
  for (const std::string& env : environments()) {
    for (const std::string& kind : observation_kinds(env)) {
      env::EnvConfig c = env::default_config(env);
      c.observation = kind;
      if (kind == "image-h3s2") {
        c.observation = "image";
        c.history_frames = 3;
        c.history_stride_steps = 2;
      }
      c.warmup_steps = kObsWarmup;
      std::vector<uint64_t> seeds(std::begin(kSeeds), std::end(kSeeds));
      seeds.insert(seeds.end(), std::begin(kSeeds), std::end(kSeeds));
      const auto n = static_cast<int32_t>(seeds.size());
      env::VecEnv v(c, seeds, threads);
      const bool image = v.image_observation();
      const size_t bytes = image ? static_cast<size_t>(v.image_bytes())
                                 : static_cast<size_t>(v.vector_dim()) * sizeof(float);
      std::vector<uint8_t> images(image ? n * bytes : 0);
      std::vector<float> vectors(image ? 0 : n * v.vector_dim());
      std::vector<float> rewards(n);
      std::vector<uint8_t> terminated(n), truncated(n);
      const env::Batch batch{image ? images.data() : nullptr, image ? nullptr : vectors.data(),
                             rewards.data(), terminated.data(), truncated.data()};
      auto slice = [&](int32_t i) -> const void* {
        return image ? static_cast<const void*>(images.data() + i * bytes)
                     : static_cast<const void*>(reinterpret_cast<const uint8_t*>(vectors.data()) +
                                                i * bytes);
      };

      v.reset(batch);
      std::vector<uint64_t> at_reset(n), stepped(n, sim::kFnvOffsetBasis);
      for (int32_t i = 0; i < n; ++i) at_reset[i] = sim::fnv1a(slice(i), bytes);
      std::vector<float> actions(static_cast<size_t>(n) * v.num_slots());
      for (int t = 0; t < kObsSteps; ++t) {
        for (int32_t i = 0; i < n; ++i) {
          for (int32_t k = 0; k < v.num_slots(); ++k)
            actions[static_cast<size_t>(i) * v.num_slots() + k] = fixed_action(c, k, t);
        }
        v.step(actions.data(), batch);
        for (int32_t i = 0; i < n; ++i) stepped[i] = sim::fnv1a(slice(i), bytes, stepped[i]);
      }

      const int32_t half = n / 2;
      for (int32_t i = 0; i < half; ++i) {
        const Key r{env, seeds[i], kind + "@reset"};
        const Key s{env, seeds[i], kind + "@step" + std::to_string(kObsSteps)};
        out[r] = at_reset[i];
        out[s] = stepped[i];
        for (const auto& [key, a, b] : {std::tuple{r, at_reset[i], at_reset[i + half]},
                                        std::tuple{s, stepped[i], stepped[i + half]}}) {
          if (a != b) {
            copy_mismatches->push_back(describe(key) + " at " + std::to_string(threads) +
                                       " threads: env " + std::to_string(i) + " " + hex(a) +
                                       ", its copy env " + std::to_string(i + half) + " " + hex(b));
          }
        }
      }
    }
  }
  return out;
}

// The table file: '#' comment lines, then "env<TAB>seed<TAB>kind<TAB>hash" rows.
Table read_table() {
  Table t;
  std::ifstream in(kTablePath);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    Key k;
    std::string hash;
    if (!(row >> k.env >> k.seed >> k.kind >> hash)) {
      ADD_FAILURE() << kTablePath << ": malformed row '" << line << "'";
      continue;
    }
    t[k] = std::stoull(hash, nullptr, 16);
  }
  return t;
}

void write_table(const Table& t) {
  std::ofstream out(kTablePath);
  out << "# Golden hashes of tests/golden_test.cpp (which says what each kind hashes).\n"
         "# Regenerate after an intended change: MTC_UPDATE_GOLDEN=1 "
         "build/release/tests/mtc_golden_tests\n"
         "# env\tseed\tkind\thash\n";
  for (const auto& [k, h] : t)
    out << k.env << '\t' << k.seed << '\t' << k.kind << '\t' << hex(h) << '\n';
}

bool updating() {
  const char* u = std::getenv("MTC_UPDATE_GOLDEN");
  return u != nullptr && std::string(u) == "1";
}

// The rows of `got` that differ from (or are missing in) `want`, one line each.
std::string differences(const Table& got, const Table& want, const std::string& want_name,
                        int* count) {
  std::string lines;
  for (const auto& [k, h] : got) {
    const auto it = want.find(k);
    if (it == want.end()) {
      lines += "\n  " + describe(k) + ": missing from " + want_name + " (computed " + hex(h) + ")";
      ++*count;
    } else if (it->second != h) {
      lines += "\n  " + describe(k) + ": computed " + hex(h) + ", " + want_name + " has " +
               hex(it->second);
      ++*count;
    }
  }
  return lines;
}

// Checks `compute` at every thread count against the table rows of the kinds `owns` picks;
// with MTC_UPDATE_GOLDEN=1 rewrites those rows instead (only when all thread counts agree).
void check_against_table(const std::function<Table(int)>& compute,
                         const std::function<bool(const std::string&)>& owns) {
  std::map<int, Table> by_threads;
  for (int threads : kThreadCounts) by_threads[threads] = compute(threads);
  const Table& one = by_threads.at(1);

  // Thread counts disagreeing is a determinism bug, whatever the table says.
  bool deterministic = true;
  for (const auto& [threads, computed] : by_threads) {
    int count = 0;
    const std::string lines = differences(computed, one, "the 1-thread run", &count);
    if (count > 0) {
      deterministic = false;
      ADD_FAILURE() << count << " hashes at " << threads
                    << " threads differ from 1 thread (a determinism bug):" << lines;
    }
  }

  Table table = read_table();
  if (updating()) {
    ASSERT_TRUE(deterministic) << kTablePath << " is not rewritten";
    std::erase_if(table, [&](const auto& row) { return owns(row.first.kind); });
    table.insert(one.begin(), one.end());
    write_table(table);
    std::cout << "wrote " << one.size() << " rows into " << kTablePath << "\n";
    return;
  }

  const std::string hint =
      "\n(after an intended change of behaviour, MTC_UPDATE_GOLDEN=1 "
      "build/release/tests/mtc_golden_tests rewrites the table)";
  for (const auto& [threads, computed] : by_threads) {
    int count = 0;
    const std::string lines = differences(computed, table, "the table", &count);
    if (count > 0) {
      ADD_FAILURE() << count << " of " << computed.size() << " hashes with " << threads
                    << " thread(s) do not match " << kTablePath << ":" << lines << hint;
    }
  }
  // A row nothing computes any more is a table out of date (or a lost case).
  for (const auto& [k, h] : table) {
    if (owns(k.kind) && !one.contains(k)) {
      ADD_FAILURE() << describe(k) << ": in " << kTablePath << " (" << hex(h)
                    << ") but no longer computed" << hint;
    }
  }
}

bool is_state_kind(const std::string& kind) { return kind.starts_with("state@"); }

TEST(GoldenHashes, SimStateAfter500Steps) { check_against_table(sim_hashes, is_state_kind); }

TEST(GoldenHashes, ObservationsAfterResetAndSteps) {
  std::vector<std::string> copy_mismatches;
  check_against_table([&](int threads) { return obs_hashes(threads, &copy_mismatches); },
                      [](const std::string& kind) { return !is_state_kind(kind); });
  for (const std::string& m : copy_mismatches) ADD_FAILURE() << "same seed, different bits: " << m;
}

}  // namespace
}  // namespace mtc

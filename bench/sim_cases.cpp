#include "sim_cases.h"

#include <benchmark/benchmark.h>

#include "env/config.h"
#include "env/episode_scenario.h"
#include "scenarios/build.h"
#include "scenarios/ring.h"
#include "sim/driver.h"
#include "sim/step.h"

namespace mtc::bench {
namespace {

// One environment, one thread: the number the paper's users compare with SUMO/TraCI.
void ring_step(benchmark::State& bs, double noise) {
  scenarios::RingDef def;
  def.hv_noise = noise;
  const scenarios::Scenario sc = scenarios::build_ring(def, 1);
  sim::State s = sc.initial;
  // Start from a state with waves, not from rest, so the timed regime is the RL one.
  for (int k = 0; k < sc.warmup_steps; ++k) sim::step(sc.network, sc.params, s);
  for (auto _ : bs) {
    sim::step(sc.network, sc.params, s);
    benchmark::DoNotOptimize(s.pos_m.data());
  }
  bs.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(bs.iterations()), benchmark::Counter::kIsRate);
  bs.counters["vehicle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(bs.iterations()) * s.num_active, benchmark::Counter::kIsRate);
}

void idm_and_safe_speed(benchmark::State& bs) {
  const sim::VehicleType t = scenarios::ring_human_type(0.2);
  double v = 5.0, acc = 0.0;
  for (auto _ : bs) {
    const double a = sim::idm_accel(t.idm, 30.0, v, 4.9, 7.0, true);
    acc += std::min(v + a * 0.1, sim::safe_speed(7.0, 4.9, 4.5, 4.5, 0.1));
    benchmark::DoNotOptimize(acc);
    v = 5.0 + 1e-9 * acc;
  }
  bs.counters["vehicle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(bs.iterations()), benchmark::Counter::kIsRate);
}

// Whole all-HV episodes (warm-up + horizon) of each environment: the unit SUMO is timed
// in too (tools/sumo_reference/time_bottleneck.sh), so the ratio compares like with like.
void episode(benchmark::State& bs, const char* env, double inflow) {
  env::EnvConfig c = env::resolve_config(env, "", {});  // configs/<env>.yaml
  c.all_hv = true;
  if (inflow > 0) c.inflow_vph = inflow;
  const scenarios::Scenario sc = env::episode_scenario(c, 1);
  const int64_t steps = sc.warmup_steps + sc.horizon_steps;
  int64_t vehicle_steps = 0;
  for (auto _ : bs) {
    sim::State s = sc.initial;
    for (int64_t k = 0; k < steps; ++k) {
      sim::step(sc.network, sc.params, s);
      vehicle_steps += s.num_active;
    }
    benchmark::DoNotOptimize(s.pos_m.data());
  }
  bs.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(bs.iterations() * steps), benchmark::Counter::kIsRate);
  bs.counters["vehicle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(vehicle_steps), benchmark::Counter::kIsRate);
}

}  // namespace

void register_sim_cases() {
  benchmark::RegisterBenchmark("episode/ring", episode, "ring", 0.0);
  benchmark::RegisterBenchmark("episode/figure_eight", episode, "figure_eight", 0.0);
  benchmark::RegisterBenchmark("episode/intersection", episode, "intersection", 0.0);
  benchmark::RegisterBenchmark("episode/merge_1500_200", episode, "merge", 0.0);
  benchmark::RegisterBenchmark("episode/bottleneck_2300", episode, "bottleneck", 2300.0);
  benchmark::RegisterBenchmark("episode/bottleneck_2500", episode, "bottleneck", 2500.0);
  benchmark::RegisterBenchmark("ring_step", ring_step, 0.2);
  benchmark::RegisterBenchmark("ring_step_noise0", ring_step, 0.0);
  benchmark::RegisterBenchmark("idm_and_safe_speed", idm_and_safe_speed);
}

}  // namespace mtc::bench

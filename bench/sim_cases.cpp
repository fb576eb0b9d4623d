#include "sim_cases.h"

#include <benchmark/benchmark.h>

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
  bs.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(bs.iterations()),
                                                  benchmark::Counter::kIsRate);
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

}  // namespace

void register_sim_cases() {
  benchmark::RegisterBenchmark("ring_step", ring_step, 0.2);
  benchmark::RegisterBenchmark("ring_step_noise0", ring_step, 0.0);
  benchmark::RegisterBenchmark("idm_and_safe_speed", idm_and_safe_speed);
}

}  // namespace mtc::bench

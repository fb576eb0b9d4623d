#pragma once
// Benchmark cases of the simulator, registered with google-benchmark. Shared by the
// standalone `mtc_benchmarks` binary and `mtc bench`, so both time the same code.
namespace mtc::bench {

// Registers ring_step (noise 0.2, the default), ring_step_noise0 and the per-vehicle
// kernels. Each case reports steps_per_s and vehicle_steps_per_s counters.
void register_sim_cases();

}  // namespace mtc::bench

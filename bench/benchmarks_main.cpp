// Standalone google-benchmark binary with every mtc case (`mtc bench` runs the same cases
// and writes bench/results/<machine>/*.csv).
#include <benchmark/benchmark.h>

#include "env_cases.h"
#include "render_cases.h"
#include "sim_cases.h"

int main(int argc, char** argv) {
  mtc::bench::register_sim_cases();
  mtc::bench::register_render_cases();
  mtc::bench::register_env_cases();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

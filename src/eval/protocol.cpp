#include "eval/protocol.h"

#include <cmath>

#include "env/env_spec.h"
#include "sim/splitmix.h"

namespace mtc::eval {

double density_veh_per_km(int vehicles, double length_m) {
  return length_m > 0.0 ? 1000.0 * vehicles / length_m : 0.0;
}

const std::vector<double>& paper_ring_densities() {
  static const std::vector<double> d = {76, 80, 85, 90, 95, 100, 104.5};
  return d;
}

std::vector<double> paper_ring_lengths_m() {
  // The notebook's lengths for those densities (22 / L gives 75.9 ... 104.8 veh/km): the
  // ring spec's "sweep" grid (env/env_spec.cpp), the one place they are written.
  std::vector<double> lengths;
  const env::GridSpec* g = env::find_grid(env::environment_spec(scenarios::EnvId::kRing), "sweep");
  if (g) {
    for (const auto& [length, unused] : g->points) lengths.push_back(length);
  }
  return lengths;
}

uint64_t rollout_seed(uint64_t eval_seed, int32_t k) {
  // SplitMix64 over (salt, seed, k).
  return sim::splitmix64_finalize((eval_seed ^ 0x5EEDE7A1C0FFEEull) * sim::kGoldenGamma +
                                  static_cast<uint64_t>(k) * 0xD1B54A32D192ED03ull + 1);
}

std::vector<env::BaselineSetting> sweep_settings(std::string_view env) {
  // A spec's "sweep" grid (the ring's Fig. 3 densities) as it is; otherwise the "eval" grid.
  const env::EnvironmentSpec* spec = env::find_environment_spec(env);
  if (const env::GridSpec* g = spec ? env::find_grid(*spec, "sweep") : nullptr) {
    return env::grid_settings(*g);
  }
  for (auto& [grid, settings] : env::paper_grids(env, {})) {
    if (grid == "eval") return settings;
  }
  return {};
}

env::Moments across_rollouts(const std::vector<double>& values) { return env::moments(values); }

}  // namespace mtc::eval

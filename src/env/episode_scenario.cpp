#include "env/episode_scenario.h"

#include "env/env_spec.h"
#include "scenarios/build.h"

namespace mtc::env {

scenarios::Scenario episode_scenario(const EnvConfig& c, double ring_length_m, double radius_m,
                                     uint64_t seed) {
  scenarios::Scenario sc =
      scenarios::build_scenario(c.env, scenario_overrides(c, ring_length_m, radius_m), seed);
  // The config's timing wins over the builder's; windows that span the RL period follow it.
  sc.params.dt_s = c.dt_s;
  sc.warmup_steps = c.warmup_steps;
  sc.horizon_steps = c.horizon_steps;
  if (environment_spec(c.env).metric_windows_span_rl_period) {
    sc.speed_window_s = sc.outflow_window_s = c.horizon_steps * c.dt_s;
  }
  return sc;
}

}  // namespace mtc::env

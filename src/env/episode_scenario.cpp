#include "env/episode_scenario.h"

#include "env/env_spec.h"
#include "scenarios/build.h"
#include "scenarios/registry.h"

namespace mtc::env {
namespace {

// The scenario overrides c implies for one episode on a network of the given size.
scenarios::Overrides scenario_overrides(const EnvConfig& c, double ring_length_m, double radius_m) {
  scenarios::Overrides o;
  o.hv_noise = c.hv_noise;
  o.all_hv = c.all_hv;
  const scenarios::EnvironmentInfo* e = scenarios::find_environment(c.env);
  const scenarios::ScenarioParams p = e ? e->params : scenarios::ScenarioParams{};
  if (p.length) {
    o.ring_length_m = ring_length_m;
    o.rv_warmup = c.rv_warmup == "reference" ? scenarios::RvWarmup::kReferenceSumoIdm
                                             : scenarios::RvWarmup::kHuman;
  }
  if (p.radius) o.radius_m = radius_m;
  if (p.inflow) o.inflow_vph = c.inflow_vph;
  if (p.ramp_inflow) o.ramp_inflow_vph = c.ramp_inflow_vph;
  return o;
}

}  // namespace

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

#include "scenarios/build.h"

#include <array>
#include <stdexcept>
#include <string>

#include "scenarios/bottleneck.h"
#include "scenarios/figure_eight.h"
#include "scenarios/intersection.h"
#include "scenarios/merge.h"
#include "scenarios/registry.h"

namespace mtc::scenarios {
namespace {

// Each override belongs to the environments that have that parameter; a flag given for
// another environment is an error naming the flag, not silently ignored.
void reject_foreign_overrides(std::string_view env, const Overrides& o) {
  struct Rule {
    const char* flag;
    bool given;
    std::array<std::string_view, 2> envs;
  };
  const Rule rules[] = {
      {"--length", o.ring_length_m.has_value(), {"ring", ""}},
      {"--rv-warmup", o.rv_warmup.has_value(), {"ring", ""}},
      {"--radius", o.radius_m.has_value(), {"figure_eight", ""}},
      {"--inflow", o.inflow_vph.has_value(), {"merge", "bottleneck"}},
      {"--ramp-inflow", o.ramp_inflow_vph.has_value(), {"merge", ""}},
  };
  for (const Rule& r : rules) {
    if (r.given && r.envs[0] != env && r.envs[1] != env) {
      throw std::invalid_argument(std::string(r.flag) + " does not apply to " + std::string(env));
    }
  }
}

}  // namespace

Scenario build_scenario(std::string_view env, const Overrides& o, uint64_t seed) {
  require_environment(env);
  reject_foreign_overrides(env, o);
  if (env == "ring") {
    RingDef d;
    if (o.ring_length_m) d.length_m = *o.ring_length_m;
    if (o.hv_noise) d.hv_noise = *o.hv_noise;
    if (o.rv_warmup) d.rv_warmup = *o.rv_warmup;
    if (o.all_hv) d.rv_warmup = RvWarmup::kHuman;  // the RV drives as an HV throughout
    d.all_hv = o.all_hv;
    return build_ring(d, seed);
  }
  if (env == "figure_eight") {
    FigureEightDef d;
    if (o.radius_m) d.radius_m = *o.radius_m;
    if (o.hv_noise) d.hv_noise = *o.hv_noise;
    d.all_hv = o.all_hv;
    return build_figure_eight(d, seed);
  }
  if (env == "intersection") {
    IntersectionDef d;
    if (o.hv_noise) d.hv_noise = *o.hv_noise;
    d.all_hv = o.all_hv;
    return build_intersection(d, seed);
  }
  if (env == "merge") {
    MergeDef d;
    if (o.inflow_vph) d.highway_inflow_vph = *o.inflow_vph;
    if (o.ramp_inflow_vph) d.ramp_inflow_vph = *o.ramp_inflow_vph;
    if (o.hv_noise) d.hv_noise = *o.hv_noise;
    d.all_hv = o.all_hv;
    return build_merge(d, seed);
  }
  BottleneckDef d;
  if (o.inflow_vph) d.inflow_vph = *o.inflow_vph;
  if (o.hv_noise) d.hv_noise = *o.hv_noise;
  d.all_hv = o.all_hv;
  return build_bottleneck(d, seed);
}

}  // namespace mtc::scenarios

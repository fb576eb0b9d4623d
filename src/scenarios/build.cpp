#include "scenarios/build.h"

#include <stdexcept>
#include <string>

#include "scenarios/bottleneck.h"
#include "scenarios/figure_eight.h"
#include "scenarios/intersection.h"
#include "scenarios/merge.h"
#include "scenarios/registry.h"

namespace mtc::scenarios {
namespace {

// Each override belongs to the environments that have that parameter (the registry's
// ScenarioParams); a flag given for another environment is an error naming the flag, not
// silently ignored.
void reject_foreign_overrides(const EnvironmentInfo& env, const Overrides& o) {
  struct Rule {
    const char* flag;
    bool given;
    bool applies;
  };
  const ScenarioParams& p = env.params;
  const Rule rules[] = {
      {"--length", o.ring_length_m.has_value(), p.length},
      {"--rv-warmup", o.rv_warmup.has_value(), p.length},
      {"--radius", o.radius_m.has_value(), p.radius},
      {"--inflow", o.inflow_vph.has_value(), p.inflow},
      {"--ramp-inflow", o.ramp_inflow_vph.has_value(), p.ramp_inflow},
  };
  for (const Rule& r : rules) {
    if (r.given && !r.applies) {
      throw std::invalid_argument(std::string(r.flag) + " does not apply to " +
                                  std::string(env.name));
    }
  }
}

Scenario ring_with(const Overrides& o, uint64_t seed) {
  RingDef d;
  if (o.ring_length_m) d.length_m = *o.ring_length_m;
  if (o.hv_noise) d.hv_noise = *o.hv_noise;
  if (o.rv_warmup) d.rv_warmup = *o.rv_warmup;
  if (o.all_hv) d.rv_warmup = RvWarmup::kHuman;  // the RV drives as an HV throughout
  d.all_hv = o.all_hv;
  return build_ring(d, seed);
}

Scenario figure_eight_with(const Overrides& o, uint64_t seed) {
  FigureEightDef d;
  if (o.radius_m) d.radius_m = *o.radius_m;
  if (o.hv_noise) d.hv_noise = *o.hv_noise;
  d.all_hv = o.all_hv;
  return build_figure_eight(d, seed);
}

Scenario intersection_with(const Overrides& o, uint64_t seed) {
  IntersectionDef d;
  if (o.hv_noise) d.hv_noise = *o.hv_noise;
  d.all_hv = o.all_hv;
  return build_intersection(d, seed);
}

Scenario merge_with(const Overrides& o, uint64_t seed) {
  MergeDef d;
  if (o.inflow_vph) d.highway_inflow_vph = *o.inflow_vph;
  if (o.ramp_inflow_vph) d.ramp_inflow_vph = *o.ramp_inflow_vph;
  if (o.hv_noise) d.hv_noise = *o.hv_noise;
  d.all_hv = o.all_hv;
  return build_merge(d, seed);
}

Scenario bottleneck_with(const Overrides& o, uint64_t seed) {
  BottleneckDef d;
  if (o.inflow_vph) d.inflow_vph = *o.inflow_vph;
  if (o.hv_noise) d.hv_noise = *o.hv_noise;
  d.all_hv = o.all_hv;
  return build_bottleneck(d, seed);
}

}  // namespace

void check_overrides(std::string_view env, const Overrides& o) {
  reject_foreign_overrides(require_environment(env), o);
}

Scenario build_scenario(std::string_view env, const Overrides& o, uint64_t seed) {
  const EnvironmentInfo& info = require_environment(env);
  reject_foreign_overrides(info, o);
  switch (info.id) {
    case EnvId::kRing:
      return ring_with(o, seed);
    case EnvId::kFigureEight:
      return figure_eight_with(o, seed);
    case EnvId::kIntersection:
      return intersection_with(o, seed);
    case EnvId::kMerge:
      return merge_with(o, seed);
    case EnvId::kBottleneck:
      break;
  }
  return bottleneck_with(o, seed);
}

}  // namespace mtc::scenarios

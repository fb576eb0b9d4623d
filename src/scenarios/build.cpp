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

void reject(bool present, std::string_view flag, std::string_view env) {
  if (present) {
    throw std::invalid_argument(std::string(flag) + " does not apply to " + std::string(env));
  }
}

}  // namespace

Scenario build_scenario(std::string_view env, const Overrides& o, uint64_t seed) {
  require_environment(env);
  if (env == "ring") {
    reject(o.radius_m.has_value(), "--radius", env);
    reject(o.inflow_vph.has_value(), "--inflow", env);
    reject(o.ramp_inflow_vph.has_value(), "--ramp-inflow", env);
    RingDef d;
    if (o.ring_length_m) d.length_m = *o.ring_length_m;
    if (o.hv_noise) d.hv_noise = *o.hv_noise;
    if (o.rv_warmup) d.rv_warmup = *o.rv_warmup;
    if (o.all_hv) d.rv_warmup = RvWarmup::kHuman;  // the RV drives as an HV throughout
    return build_ring(d, seed);
  }
  reject(o.ring_length_m.has_value(), "--length", env);
  reject(o.rv_warmup.has_value(), "--rv-warmup", env);
  if (env == "figure_eight") {
    reject(o.inflow_vph.has_value(), "--inflow", env);
    reject(o.ramp_inflow_vph.has_value(), "--ramp-inflow", env);
    FigureEightDef d;
    if (o.radius_m) d.radius_m = *o.radius_m;
    if (o.hv_noise) d.hv_noise = *o.hv_noise;
    d.all_hv = o.all_hv;
    return build_figure_eight(d, seed);
  }
  reject(o.radius_m.has_value(), "--radius", env);
  if (env == "intersection") {
    reject(o.inflow_vph.has_value(), "--inflow", env);
    reject(o.ramp_inflow_vph.has_value(), "--ramp-inflow", env);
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
  reject(o.ramp_inflow_vph.has_value(), "--ramp-inflow", env);
  BottleneckDef d;
  if (o.inflow_vph) d.inflow_vph = *o.inflow_vph;
  if (o.hv_noise) d.hv_noise = *o.hv_noise;
  d.all_hv = o.all_hv;
  return build_bottleneck(d, seed);
}

}  // namespace mtc::scenarios

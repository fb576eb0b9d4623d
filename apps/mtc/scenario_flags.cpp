#include "scenario_flags.h"

namespace mtc::app {

void ScenarioFlags::add_to(CLI::App* cmd) {
  length = cmd->add_option("--length", length_m, "Ring circumference (m; ring)")
               ->check(CLI::Range(20.0, 100000.0));
  radius = cmd->add_option("--radius", radius_m, "Loop radius (m; figure_eight)")
               ->check(CLI::Range(6.0, 10000.0));
  inflow = cmd->add_option("--inflow", inflow_vph, "Main inflow F (veh/h; merge, bottleneck)")
               ->check(CLI::Range(0.0, 20000.0));
  ramp = cmd->add_option("--ramp-inflow", ramp_inflow_vph, "Inflow of each ramp M (veh/h; merge)")
             ->check(CLI::Range(0.0, 20000.0));
  noise =
      cmd->add_option("--hv-noise", hv_noise, "Std of the HV acceleration noise (0 = reference)")
          ->check(CLI::Range(0.0, 10.0));
  warmup = cmd->add_option("--rv-warmup", rv_warmup,
                           "How the ring RV drives before a policy does: paper (as an HV) or "
                           "reference (SUMO's IDM, as the authors' code)")
               ->check(CLI::IsMember({"paper", "reference"}));
}

scenarios::Overrides ScenarioFlags::overrides() const {
  scenarios::Overrides o;
  if (length->count()) o.ring_length_m = length_m;
  if (radius->count()) o.radius_m = radius_m;
  if (inflow->count()) o.inflow_vph = inflow_vph;
  if (ramp->count()) o.ramp_inflow_vph = ramp_inflow_vph;
  if (noise->count()) o.hv_noise = hv_noise;
  if (warmup->count()) {
    o.rv_warmup = rv_warmup == "reference" ? scenarios::RvWarmup::kReferenceSumoIdm
                                           : scenarios::RvWarmup::kHuman;
  }
  return o;
}

void ScenarioFlags::apply_to(env::EnvConfig& c) const {
  scenarios::check_overrides(c.env, overrides());
  if (length->count()) c.ring_length_m = length_m, c.randomize_network = false;
  if (radius->count()) c.radius_m = radius_m, c.randomize_network = false;
  if (inflow->count()) c.inflow_vph = inflow_vph;
  if (ramp->count()) c.ramp_inflow_vph = ramp_inflow_vph;
  if (noise->count()) c.hv_noise = hv_noise;
  if (warmup->count()) c.rv_warmup = rv_warmup;
  env::check(c);
}

}  // namespace mtc::app

#include <vector>

#include "env/config.h"
#include "env/environment.h"
#include "probes.h"

namespace mtc::probes {

ProbeResult bottleneck_cap(double inflow_vph, double cap_mps, uint64_t seed) {
  env::EnvConfig c = env::default_config("bottleneck");
  c.observation = "precise";
  c.inflow_vph = inflow_vph;
  c.all_hv = cap_mps < 0.0;
  env::Env e(c, seed);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  const std::vector<float> act(e.num_slots(), static_cast<float>(cap_mps));
  env::StepResult r;
  do {
    r = e.step(act.data(), nullptr, obs.data());
  } while (!r.terminated && !r.truncated);
  const env::EpisodeMetrics m = e.metrics();
  ProbeResult out{m.outflow_vph, 0, m.collisions};
  out.backlog = m.backlog;
  return out;
}

}  // namespace mtc::probes

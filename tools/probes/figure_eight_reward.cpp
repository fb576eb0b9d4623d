#include <algorithm>
#include <vector>

#include "env/config.h"
#include "env/environment.h"
#include "probes.h"
#include "sim/rng.h"

namespace mtc::probes {

ProbeResult figure_eight_random_caps(double radius_m, double mean, double std, uint64_t seed) {
  env::EnvConfig c = env::default_config("figure_eight");
  c.observation = "precise";
  c.randomize_network = false;
  c.radius_m = radius_m;
  c.action_kind = "speed_cap";
  c.action_range[0] = 0.01;
  c.action_range[1] = 15.0;
  c.action_repeat = 10;
  env::Env e(c, seed);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  const sim::CounterRng rng(seed);
  double ret = 0.0;
  env::StepResult r;
  for (uint64_t t = 0; !r.terminated && !r.truncated; ++t) {
    // A normalised draw in [-1, 1] onto the cap range, as the trainer maps its actions.
    const double u =
        std::clamp(mean + std * rng.normal(sim::Stream::kPolicyAction, t, 0), -1.0, 1.0);
    const float cap = static_cast<float>(0.01 + (u + 1.0) * 0.5 * (15.0 - 0.01));
    r = e.step(&cap, nullptr, obs.data());
    ret += r.reward;
  }
  const env::EpisodeMetrics m = e.metrics();
  return {m.mean_speed_mps, 0, m.collisions, ret};
}

}  // namespace mtc::probes

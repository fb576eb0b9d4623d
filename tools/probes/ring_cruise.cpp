#include <algorithm>
#include <vector>

#include "env/config.h"
#include "env/environment.h"
#include "probes.h"

namespace mtc::probes {

ProbeResult ring_cruise(double length_m, double target_mps, uint64_t seed, bool all_hv) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.randomize_network = false;
  c.ring_length_m = length_m;
  c.all_hv = all_hv;
  env::Env e(c, seed);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  const double a_max = c.action_range[1];
  std::vector<float> act(std::max(1, e.num_slots()), 0.0f);
  env::StepResult r;
  double ret = 0.0;
  do {
    for (int32_t k = 0; k < e.num_slots(); ++k) {
      act[k] = 0.0f;  // target < 0: keep the speed (the safe speed brakes it behind a leader)
      const int32_t id = e.slots().vehicle(k);
      if (id < 0 || target_mps < 0.0) continue;
      // Steer the speed to the target within one step, as far as the action range allows.
      const double a = (target_mps - e.state().speed_mps[id]) / c.dt_s;
      act[k] = static_cast<float>(std::clamp(a, -a_max, a_max));
    }
    r = e.step(act.data(), nullptr, obs.data());
    ret += r.reward;
  } while (!r.terminated && !r.truncated);
  const env::EpisodeMetrics m = e.metrics();
  return {m.mean_speed_mps, 0, m.collisions, ret};
}

}  // namespace mtc::probes

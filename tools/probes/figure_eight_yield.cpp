#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "env/config.h"
#include "env/crossing_yield.h"
#include "env/environment.h"
#include "probes.h"

namespace mtc::probes {

ProbeResult figure_eight_yield(double radius_m, double foe_m, double decide_m, double stop_m,
                               uint64_t seed, double yield_prob, double noise_mps2,
                               int action_repeat) {
  env::EnvConfig c = env::default_config("figure_eight");
  c.observation = "precise";  // [v_i / 30] + [x_i / L], vehicle id order
  c.randomize_network = false;
  c.radius_m = radius_m;
  c.action_repeat = action_repeat;
  env::Env e(c, seed);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  const int32_t n = e.vector_dim() / 2, me = e.slots().vehicle(0);
  const double lap = e.scenario().loop_length_m;
  // The crossing's centre on the route: after "bottom" (r) and half the 9.4 m crossing lane,
  // and half a lap later on the other approach.
  const double c1 = radius_m + 4.7, c2 = c1 + lap / 2.0;
  auto ahead = [&](double from, double to) {
    const double d = std::fmod(to - from, lap);
    return d < 0.0 ? d + lap : d;
  };
  const env::CrossingYield rule{decide_m, stop_m, 3.0};
  env::StepResult r;
  double ret = 0.0;
  // The controller's own randomness (yield coin per approach, exploration noise), seeded
  // apart from the environment's.
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  bool yields_here = coin(rng) < yield_prob;
  double last_to_mine = 1e300;
  do {
    const double x = obs[n + me] * lap, v = obs[me] * 30.0;
    const double d1 = ahead(x, c1), d2 = ahead(x, c2);
    const double to_mine = std::min(d1, d2), other = d1 < d2 ? c2 : c1;
    bool foe = false;
    for (int32_t j = 0; j < n; ++j) {
      if (j == me) continue;
      const double dj = ahead(obs[n + j] * lap, other);
      foe = foe || dj < foe_m || dj > lap - 8.0;  // approaching, or still on the crossing
    }
    // A new approach begins when the distance to the next crossing jumps up: toss its coin.
    if (to_mine > last_to_mine + 1.0) yields_here = coin(rng) < yield_prob;
    last_to_mine = to_mine;
    double a = env::crossing_yield_accel(rule, v, to_mine, yields_here && foe_m > 0.0 && foe);
    if (noise_mps2 > 0.0) a += noise_mps2 * noise(rng);
    const float act = static_cast<float>(std::clamp(a, -3.0, 3.0));
    r = e.step(&act, nullptr, obs.data());
    ret += r.reward;
  } while (!r.terminated && !r.truncated);
  const env::EpisodeMetrics m = e.metrics();
  return {m.mean_speed_mps, 0, m.collisions, ret};
}

}  // namespace mtc::probes

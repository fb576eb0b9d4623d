#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "env/config.h"
#include "env/environment.h"
#include "probes.h"

namespace mtc::probes {

ProbeResult intersection_hold(double stop_m, double hold_s, uint64_t seed) {
  env::EnvConfig c = env::default_config("intersection");
  c.observation = "precise";
  env::Env e(c, seed);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  const sim::Network& net = e.scenario().network;
  std::map<int64_t, double> held;  // per RV (type, serial): seconds stood at the hold point
  std::vector<float> act(e.num_slots());
  env::StepResult r;
  do {
    const sim::State& s = e.state();
    for (int32_t k = 0; k < e.num_slots(); ++k) {
      act[k] = 0.0f;
      const int32_t id = e.slots().vehicle(k);
      if (id < 0) continue;
      const sim::Lane& lane = net.lanes[s.lane[id]];
      const bool north_south = lane.edge_id == "right0_0" || lane.edge_id == "left1_0";
      const double v = s.speed_mps[id], to_line = lane.length_m - s.pos_m[id];
      const int64_t key = static_cast<int64_t>(s.serial[id]) * 16 + s.type[id];
      double a = 2.6;
      // Far enough back that the E/W driver's gap test no longer sees this RV arriving.
      if (north_south && hold_s > 0.0 && to_line < stop_m + 40.0 && held[key] < hold_s) {
        const double rest = to_line - stop_m;
        a = rest > 0.5 ? -v * v / (2.0 * rest) : -7.0;
        if (v < 0.1 && rest < 3.0) held[key] += c.dt_s;
      }
      act[k] = static_cast<float>(std::clamp(a, -7.0, 7.0));
    }
    r = e.step(act.data(), nullptr, obs.data());
  } while (!r.terminated && !r.truncated);
  const env::EpisodeMetrics m = e.metrics();
  int32_t ew = 0;
  for (const auto& [group, count] : m.stopped) {
    if (group == "east_west_approaches") ew = count;
  }
  return {m.mean_speed_mps, ew, m.collisions};
}

}  // namespace mtc::probes

#include <algorithm>
#include <vector>

#include "env/config.h"
#include "env/environment.h"
#include "probes.h"

namespace mtc::probes {
namespace {

env::EnvConfig merge_config(double inflow_vph, double ramp_vph) {
  env::EnvConfig c = env::default_config("merge");
  c.observation = "precise";
  c.inflow_vph = inflow_vph;
  c.ramp_inflow_vph = ramp_vph;
  return c;
}

// One episode of c with each slot's action from act_of(env, slot, vehicle id), 0 for an
// empty slot; the episode's metrics and summed reward.
template <class ActOf>
ProbeResult run_merge(const env::EnvConfig& c, uint64_t seed, ActOf act_of) {
  env::Env e(c, seed);
  std::vector<float> obs(e.vector_dim());
  e.reset(nullptr, obs.data());
  std::vector<float> act(e.num_slots());
  env::StepResult r;
  double ret = 0.0;
  do {
    for (int32_t k = 0; k < e.num_slots(); ++k) {
      const int32_t id = e.slots().vehicle(k);
      act[k] = id < 0 ? 0.0f : static_cast<float>(act_of(e, id));
    }
    r = e.step(act.data(), nullptr, obs.data());
    ret += r.reward;
  } while (!r.terminated && !r.truncated);
  const env::EpisodeMetrics m = e.metrics();
  return {m.mean_speed_mps, 0, m.collisions, ret, m.backlog, m.mean_speed_with_backlog_mps};
}

}  // namespace

ProbeResult merge_slow(double inflow_vph, double ramp_vph, double zone_m, double target_mps,
                       uint64_t seed) {
  const env::EnvConfig c = merge_config(inflow_vph, ramp_vph);
  const double a_max = c.action_range[1];
  return run_merge(c, seed, [&](const env::Env& e, int32_t id) {
    const sim::State& s = e.state();
    const sim::Lane& lane = e.scenario().network.lanes[s.lane[id]];
    // The highway lanes that end at a merge junction: "left" (the top ramp joins after it)
    // and "top_merge" (the bottom ramp joins after it).
    const bool before_merge = lane.edge_id == "left" || lane.edge_id == "top_merge";
    const double v = s.speed_mps[id], to_merge = lane.length_m - s.pos_m[id];
    double a = a_max;           // otherwise: full acceleration (the safe speed caps it)
    if (zone_m < 0.0) a = 0.0;  // keeps the speed it entered with (the safe speed caps it)
    if (zone_m > 0.0 && before_merge && to_merge < zone_m) a = (target_mps - v) / c.dt_s;
    return std::clamp(a, -a_max, a_max);
  });
}

ProbeResult merge_cruise(double inflow_vph, double ramp_vph, double target_mps,
                         double accel_cap_mps2, uint64_t seed, bool all_hv) {
  env::EnvConfig c = merge_config(inflow_vph, ramp_vph);
  c.all_hv = all_hv;
  const bool cap = accel_cap_mps2 <= 0.0;
  if (cap) c.action_kind = "speed_cap", c.action_range[0] = 0.01, c.action_range[1] = 30.0;
  const double a_min = c.action_range[0], a_max = std::min(c.action_range[1], accel_cap_mps2);
  return run_merge(c, seed, [&](const env::Env& e, int32_t id) {
    const double a = (target_mps - e.state().speed_mps[id]) / c.dt_s;
    return cap ? target_mps : std::clamp(a, a_min, a_max);
  });
}

}  // namespace mtc::probes

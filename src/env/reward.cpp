#include "env/reward.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "env/env_spec.h"

namespace mtc::env {

RewardKind reward_kind(const EnvConfig& c) {
  const EnvironmentSpec* spec = find_environment_spec(c.env);
  if (!spec) return RewardKind::kOutflow;
  // reward.kind exists where the spec documents it: mean_speed replaces the paper's reward.
  if (!spec->reward_kind_help.empty() && c.reward_kind == "mean_speed") {
    return RewardKind::kMeanSpeed;
  }
  return spec->reward;
}

double desired_velocity(const sim::State& s, double v_des) {
  double dev2 = 0.0;
  int32_t n = 0;
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    const double d = s.speed_mps[id] - v_des;
    dev2 += d * d;
    ++n;
  }
  if (n == 0) return 0.0;
  const double norm = v_des * std::sqrt(static_cast<double>(n));
  return std::max(norm - std::sqrt(dev2), 0.0) / (norm + std::numeric_limits<float>::epsilon());
}

double compute_reward(RewardKind kind, const EnvConfig& c, const scenarios::Scenario& sc,
                      const sim::State& s, const RvSlots& slots, const float* actions,
                      double outflow_vph) {
  switch (kind) {
    case RewardKind::kWave: {
      // mean(v_all) - 4 mean(|a_RV|) (paper); the reference scales the speed term by 0.2.
      double v = 0.0;
      int32_t n = 0;
      for (int32_t id = 0; id < s.capacity(); ++id) {
        if (s.active[id]) v += s.speed_mps[id], ++n;
      }
      double a = 0.0;
      int32_t m = 0;
      for (int32_t k = 0; k < slots.num_slots(); ++k) {
        if (slots.vehicle(k) >= 0) a += std::abs(actions[k]), ++m;
      }
      return c.reward_speed_weight * (n ? v / n : 0.0) - c.reward_accel_penalty * (m ? a / m : 0.0);
    }
    case RewardKind::kDesiredVelocity:
      return desired_velocity(s, c.desired_velocity_mps);
    case RewardKind::kMeanSpeed: {
      // The paper's metric, on the desired-velocity reward's scale (1 = everyone at v_des),
      // with the vehicles still waiting to enter (the inflow backlog) counted at speed 0:
      // otherwise RVs that hold traffic back at an entry raise the in-network mean while
      // the queue outside grows (merge: +66 % mean speed at an unchanged outflow with 49
      // vehicles held out, results/learning/README.md). Loops have no backlog.
      double v = 0.0;
      int64_t n = s.backlog;
      for (int32_t id = 0; id < s.capacity(); ++id) {
        if (s.active[id]) v += s.speed_mps[id], ++n;
      }
      return n ? v / static_cast<double>(n) / c.desired_velocity_mps : 0.0;
    }
    case RewardKind::kDelay: {
      // -dt sum_i (Vmax - v_i)/Vmax / (n + eps) - 0.2 x (vehicles at a standstill).
      double vmax = 0.0;
      for (const sim::Lane& l : sc.network.lanes) vmax = std::max(vmax, l.speed_limit_mps);
      double delay = 0.0;
      int32_t n = 0, stopped = 0;
      for (int32_t id = 0; id < s.capacity(); ++id) {
        if (!s.active[id]) continue;
        delay += (vmax - s.speed_mps[id]) / vmax;
        stopped += s.speed_mps[id] == 0.0;
        ++n;
      }
      constexpr double kEps = 1e-5;
      return -c.dt_s * delay / (n + kEps) - c.stop_penalty * stopped;
    }
    case RewardKind::kMergeHeadway: {
      double r = desired_velocity(s, c.desired_velocity_mps);
      double cost = 0.0;
      for (int32_t k = 0; k < slots.num_slots(); ++k) {
        const int32_t id = slots.vehicle(k);
        if (id < 0 || s.leader[id] < 0 || s.speed_mps[id] <= 0.0) continue;
        const double headway_s = std::max(s.gap_m[id] / s.speed_mps[id], 0.0);
        cost += std::min((headway_s - c.headway_max_s) / c.headway_max_s, 0.0);
      }
      r += c.headway_weight * cost;
      return c.reward_clip_at_zero ? std::max(r, 0.0) : r;
    }
    case RewardKind::kOutflow:
      return outflow_vph / c.outflow_scale_vph;
  }
  return 0.0;
}

}  // namespace mtc::env

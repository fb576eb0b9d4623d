#pragma once
// The per-vehicle laws: IDM car following and the collision-free safe speed.
// Header-only and branch-light because they run once per vehicle per step.
#include <algorithm>
#include <cmath>

#include "sim/vehicle_type.h"

namespace mtc::sim {

// FLOW's IDMController: gap clamped to >= 1 mm, and with no leader s* = 0 (free road).
inline double idm_accel(const IdmParams& p, double v0_mps, double v_mps, double v_lead_mps,
                        double gap_m, bool has_leader) {
  const double ratio = v_mps / v0_mps;
  // delta = 4 is every environment's value; the multiply avoids pow() in the hot loop.
  const double free_term =
      p.delta == 4.0 ? (ratio * ratio) * (ratio * ratio) : std::pow(ratio, p.delta);
  double interaction = 0.0;
  if (has_leader) {
    const double s_star =
        p.min_gap_m + std::max(0.0, v_mps * p.time_headway_s +
                                        v_mps * (v_mps - v_lead_mps) /
                                            (2.0 * std::sqrt(p.accel_mps2 * p.decel_mps2)));
    const double h = std::max(gap_m, 0.001);
    interaction = (s_star / h) * (s_star / h);
  }
  return p.accel_mps2 * (1.0 - free_term - interaction);
}

// SUMO's IDM speed update, re-derived from its documented behaviour (MSCFModel_IDM): the
// step is split into n sub-steps; each adds the IDM acceleration for dt/n and then shrinks
// the gap by the distance closed on the leader (held at constant speed) in that sub-step.
// with_min_gap = false is SUMO's stop speed: a stop line is approached without s0.
// Without a leader it is the free-road update.
inline int sumo_idm_substeps(double dt_s) {
  return std::max(1, static_cast<int>(dt_s / 0.25 + 0.5));
}
inline double sumo_idm_speed(const IdmParams& p, double v0_mps, double v_mps, double v_lead_mps,
                             double gap_m, bool has_leader, bool with_min_gap, double dt_s,
                             int substeps) {
  const double h = dt_s / substeps;
  const double inv_v0 = 1.0 / v0_mps;
  const double ah = p.accel_mps2 * h;
  const bool delta4 = p.delta == 4.0;
  double v = v_mps;
  if (!has_leader) {
    for (int i = 0; i < substeps; ++i) {
      const double r = v * inv_v0;
      const double free_term = delta4 ? (r * r) * (r * r) : std::pow(r, p.delta);
      v = std::max(0.0, v + ah * (1.0 - free_term));
    }
    return v;
  }
  const double inv_2sqrt_ab = 0.5 / std::sqrt(p.accel_mps2 * p.decel_mps2);
  const double s0 = with_min_gap ? p.min_gap_m : 0.0;
  double gap = gap_m;
  for (int i = 0; i < substeps; ++i) {
    const double r = v * inv_v0;
    const double free_term = delta4 ? (r * r) * (r * r) : std::pow(r, p.delta);
    const double s_star =
        s0 + std::max(0.0, v * p.time_headway_s + v * (v - v_lead_mps) * inv_2sqrt_ab);
    const double q = s_star / std::max(gap, 1e-6);
    v = std::max(0.0, v + ah * (1.0 - free_term - q * q));
    gap -= std::max(0.0, (v - v_lead_mps) * h);
  }
  return v;
}

// The largest speed v for the coming step such that the follower can still stop behind
// its leader if, from the next step on, both brake at their safe decelerations under the
// Euler update (x' = x + v' dt). Derivation (docs/dynamics.md): with braking b per step,
// the follower covers at most v^2/(2b) + v dt/2 + b dt^2/8 in total, the leader at least
// v_l^2/(2 b_l) - v_l dt/2; requiring the first <= gap + the second gives a quadratic in v.
// This is the role SUMO's safe speed plays in speed modes 1/25/31 (bit 0).
//
// The follower plans with b = min(its decel, the leader's): braking no harder than the
// leader keeps the gap concave-then-shrinking in time, so the smallest gap is at one of the
// ends and the stopping-distance test is enough (with a harder-braking follower the
// closest approach would be mid-way and the test would not be).
inline double safe_speed(double gap_m, double v_lead_mps, double decel_mps2, double lead_decel_mps2,
                         double dt_s) {
  const double b = std::min(decel_mps2, lead_decel_mps2);
  const double lead_stop =
      std::max(0.0, v_lead_mps * v_lead_mps / (2.0 * lead_decel_mps2) - 0.5 * v_lead_mps * dt_s);
  const double budget = gap_m - 0.125 * b * dt_s * dt_s + lead_stop;
  if (budget <= 0.0) return 0.0;
  const double bdt = b * dt_s;
  return 0.5 * (-bdt + std::sqrt(bdt * bdt + 8.0 * b * budget));
}

// SUMO's IDM stop speed: the IDM towards a standing obstacle without the minimum gap, 0
// closer than 1 cm, and the plain safe stopping speed when the IDM would not start moving.
inline double sumo_idm_stop_speed(const IdmParams& p, double v0_mps, double v_mps, double gap_m,
                                  double decel_mps2, double dt_s, int substeps) {
  if (gap_m < 0.01) return 0.0;
  const double v = sumo_idm_speed(p, v0_mps, v_mps, 0.0, gap_m, true, false, dt_s, substeps);
  if (v_mps < 1e-6 && v < 1e-6) return safe_speed(gap_m, 0.0, decel_mps2, decel_mps2, dt_s);
  return v;
}

}  // namespace mtc::sim

// SUMO's zipper model: the foes that block an ego's zipper link and the speed cap they
// impose (see zipper.h; the rest of the junction phase is in junction.cpp).
#include "sim/zipper.h"

#include <algorithm>
#include <cmath>

#include "sim/driver.h"

namespace mtc::sim::detail {
namespace {

Approach link_approach(const Ctx& c, int32_t id, double to_link_m, double link_m) {
  const double dt = c.params.dt_s;
  const VehicleType& t = c.params.types[c.s.type[id]];
  const double v = c.s.speed_mps[id], vmax = c.max_speed(id);
  const double a = t.idm.accel_mps2, b = t.idm.decel_mps2;
  const double v0 = t.v0_from_lane ? vmax : t.idm.v0_mps;
  const int substeps = sumo_idm_substeps(dt);
  // Only a route leader whose back is still on the ego's lane counts (the others lie beyond
  // the link, where SUMO looks only after registering the approach). leader/gap_m are
  // find_leaders' until the junction phase commits, for the ego and every foe alike.
  const int32_t ld = c.s.leader[id];
  const bool lane_leader =
      ld >= 0 && (c.s.lane[ld] == c.s.lane[id] ||
                  (c.successor(c.s.lane[id]) == c.s.lane[ld] && c.s.pos_m[ld] < c.length(ld)));
  double vp = sumo_idm_speed(t.idm, v0, v, lane_leader ? c.s.speed_mps[ld] : 0.0,
                             lane_leader ? c.s.gap_m[id] : kNoGap, lane_leader, true, dt, substeps);
  vp = std::min({vp, vmax, v + a * dt});
  Approach r;
  r.v = vp;
  r.v_arr = std::min(vmax, std::sqrt(vp * vp + 2.0 * a * to_link_m));
  if (lane_leader) r.v_arr = std::min(r.v_arr, vp);
  // SUMO's minimal arrival time: reach the arrival speed as early (or, braking, as late)
  // as possible and hold it.
  const double acc = r.v_arr >= vp ? a : -b;
  const double t_acc = (r.v_arr - vp) / acc;
  const double d_acc = t_acc * 0.5 * (r.v_arr + vp);
  if (to_link_m <= 0.0) {
    r.t_arr = 0.0;
  } else if (to_link_m >= d_acc) {
    r.t_arr = t_acc + (to_link_m - d_acc) / std::max({vp, r.v_arr, 0.1});
  } else {
    r.t_arr = (-vp + std::sqrt(std::max(0.0, vp * vp + 2.0 * acc * to_link_m))) / acc;
  }
  r.v_leave = std::max(r.v_arr, std::min(vmax, std::sqrt(r.v_arr * r.v_arr + 2.0 * a * link_m)));
  r.t_leave = r.t_arr + (link_m + t.length_m) / std::max(0.5 * (r.v_arr + r.v_leave), 1e-6);
  return r;
}

// SUMO's blocked-by-foe test at a zipper link (4 s look-ahead, both links target the same
// lane): behind a foe the ego needs 4 s after the foe has left and must not arrive faster
// than the foe leaves; ahead of it the foe must arrive 4 s after the ego has left and,
// braking, no faster than the ego leaves. An impatient ego assumes that a foe arriving after
// it brakes by that fraction of its deceleration from the ego's arrival on.
bool zipper_blocked(const Ctx& c, int32_t id, const Approach& e, double imp, int32_t foe,
                    const Approach& f, double foe_to_link_m) {
  const double dt = c.params.dt_s;
  constexpr double kLookaheadS = 4.0;
  const double b = c.params.types[c.s.type[id]].idm.decel_mps2;
  const double fb = c.params.types[c.s.type[foe]].idm.decel_mps2;
  const double u = c.s.speed_mps[foe];
  auto unsafe = [](double lead_v, double follow_v, double lead_b, double follow_b) {
    return lead_v * lead_v / lead_b <= follow_v * follow_v / follow_b;
  };
  if (f.t_leave < e.t_arr) {
    return e.t_arr - f.t_leave < kLookaheadS || unsafe(f.v_leave, e.v_arr, fb, b);
  }
  double f_arr = f.t_arr;
  double u_brake =
      u * u > 2.0 * fb * foe_to_link_m ? std::sqrt(u * u - 2.0 * fb * foe_to_link_m) : 0.0;
  if (imp > 0.0 && e.t_arr < f.t_arr && std::floor(e.t_arr / dt) != std::floor(f.t_arr / dt)) {
    // The foe, at its average speed until its arrival, brakes by imp * fb from the ego's
    // arrival on (one that can stop counts as 30 s late).
    const double m = fb * imp;
    const double span = f.t_arr - e.t_arr;
    const double dm = span * m;
    const double vf = foe_to_link_m / (f.t_arr + dt);
    const double rest = foe_to_link_m - vf * e.t_arr;
    double fatb = f.t_arr + 30.0;
    u_brake = 0.0;
    if (0.5 * vf * vf / m > rest) {
      const double disc = std::max(0.0, 4.0 * (vf - dm) * (vf - dm) - 4.0 * m * span * dm);
      const double x = (-0.5 * std::sqrt(disc) - dm + vf) / m;
      fatb = f.t_arr + x;
      u_brake = vf - (span + x) * m;
    }
    f_arr = (1.0 - imp) * f.t_arr + imp * fatb;
  }
  if (f_arr > e.t_leave + kLookaheadS) return unsafe(e.v_leave, u_brake, b, fb);
  return true;
}

// SUMO's zipper speed for one foe still on its approach (its idea re-derived): the ego does
// not have to follow the foe at full distance yet, only once the foe reaches the link. It
// plans the acceleration that opens the secure gap by then and blends it with plain
// following by its own time to the link (w = t/10 s), never braking harder for the foe than
// comfortable far away or than an emergency stop close by. End speeds are extrapolated by
// accelerating over the distance to the link (the ego's no faster than the foe's), times
// are rounded up to whole steps (at least 1 s), the gaps are net of the minimum gap.
double zipper_cap(const Ctx& c, int32_t id, double to_link_m, int32_t foe, double foe_to_link_m) {
  const double dt = c.params.dt_s;
  const VehicleType& t = c.params.types[c.s.type[id]];
  const VehicleType& ft = c.params.types[c.s.type[foe]];
  const double v = c.s.speed_mps[id], u = c.s.speed_mps[foe];
  const double vmax = c.max_speed(id), umax = c.max_speed(foe);
  const double bumper_gap = to_link_m - foe_to_link_m - ft.length_m;
  const double gap = bumper_gap - t.idm.min_gap_m;
  auto whole_steps = [dt](double x) { return std::max(1.0, std::ceil(x / dt) * dt); };
  const double u_end = std::min(umax, std::sqrt(u * u + 2.0 * ft.idm.accel_mps2 * foe_to_link_m));
  const double u_avg = 0.5 * (u + u_end);
  const double t_f = whole_steps(foe_to_link_m / std::max(1e-6, u_avg));
  const double v_end =
      std::min({vmax, u_end, std::sqrt(v * v + 2.0 * t.idm.accel_mps2 * to_link_m)});
  const double v_avg = 0.5 * (v + v_end);
  const double t_e = whole_steps(to_link_m / std::max(1e-6, v_avg));
  // IDM's secure gap at the end speeds (the minimum gap is already out of `gap`).
  const double safe_gap = std::max(
      0.0, v_end * t.idm.time_headway_s +
               v_end * (v_end - u_end) / (2.0 * std::sqrt(t.idm.accel_mps2 * t.idm.decel_mps2)));
  // gap + u_avg t_f - (v_avg t_f + a t_f^2 / 2) = safe_gap at the foe's arrival.
  const double delta = gap + t_f * u_avg - safe_gap - v_avg * t_f;
  const double v_plan = v + 2.0 * delta / (t_f * t_f) * dt;
  const double v0 = t.v0_from_lane ? vmax : t.idm.v0_mps;
  double v_follow = 0.0;
  if (t.sumo_idm) {
    v_follow = sumo_idm_speed(t.idm, v0, v, u, bumper_gap, true, true, dt, sumo_idm_substeps(dt));
  } else {
    v_follow = std::max(0.0, v + idm_accel(t.idm, v0, v, u, bumper_gap, true) * dt);
    v_follow =
        std::min(v_follow, safe_speed(bumper_gap, u, t.safe_decel_mps2, ft.safe_decel_mps2, dt));
  }
  const double w = std::min(1.0, t_e / 10.0);
  constexpr double kEmergencyDecel = 9.0;
  const double max_decel = w * t.idm.decel_mps2 + (1.0 - w) * kEmergencyDecel;
  return std::max({v_follow, v - max_decel * dt, w * v_plan + (1.0 - w) * v_follow});
}

}  // namespace

void begin_approaches(State& s) { ++s.approach_generation; }

Approach approach_of(const Ctx& c, int32_t id, double to_link_m, double link_m) {
  ApproachMemoEntry& e = c.s.approach_memo[id];
  if (e.generation != c.s.approach_generation || e.to_link_m != to_link_m || e.link_m != link_m) {
    e.generation = c.s.approach_generation;
    e.to_link_m = to_link_m;
    e.link_m = link_m;
    e.approach = link_approach(c, id, to_link_m, link_m);
  }
  return e.approach;
}

// The zipper speed cap of an ego still on its approach (SUMO's zipper model): every foe
// approaching the other link that blocks the ego's link (zipper_blocked) and is ahead of it
// by distance to the link (or behind but too fast to brake for it) caps the speed by
// zipper_cap; foes that arrive after the ego are skipped unless the ego could easily brake
// for them. Ties go to the higher lane index.
double zipper_speed(const Ctx& c, int32_t id, double d0, const Conflict& cf, double foe_range_m) {
  const VehicleType& t = c.params.types[c.s.type[id]];
  const double v = c.s.speed_mps[id], b = t.idm.decel_mps2;
  const Approach e = approach_of(c, id, d0, cf.distance_m);
  const double brake_gap = v * v / (2.0 * b);
  const bool can_brake = d0 > brake_gap || v < b * c.params.dt_s;
  const double imp = can_brake ? std::min(1.0, t.impatience + c.s.waiting_s[id] / 180.0) : 1.0;
  // SUMO's rough test whether `follow` (at fd from the link) can brake for `lead` (at ld).
  auto could_brake = [&](double fd, double ld, int32_t follow, int32_t lead) {
    const double fb = c.params.types[c.s.type[follow]].idm.decel_mps2;
    return fd > ld && fd - ld > c.s.speed_mps[follow] - fb - c.s.speed_mps[lead];
  };
  double cap = kNoGap;
  for_each_approaching_foe(
      c, cf.other_link, cf.other_distance_m, foe_range_m, true, [&](int32_t foe, double d) {
        const double fd = d - cf.other_distance_m;
        if (fd <= 0.0) return false;  // inside the junction: a merge leader, not a zipper foe
        if (could_brake(fd, d0, foe, id)) return false;
        const Approach f = approach_of(c, foe, fd, cf.other_distance_m);
        if (f.t_arr > e.t_arr && !could_brake(d0, fd, id, foe)) return false;
        if (f.t_arr == e.t_arr && fd == d0 &&
            c.net.lanes[c.s.lane[id]].lane_number < c.net.lanes[c.s.lane[foe]].lane_number) {
          return false;
        }
        if (!zipper_blocked(c, id, e, imp, foe, f, fd)) return false;
        cap = std::min(cap, zipper_cap(c, id, d0, foe, fd));
        return false;
      });
  return cap;
}

}  // namespace mtc::sim::detail

// Phase: junction right of way, after the leaders are known.
//
// Three rules, all driven by the network's conflict records (no scenario names here):
//  - merges: a foe closer to the merge point is a (virtual) leader, by distance to that
//    point. Zipper links order both approaches this way within zipper_range_m, which makes
//    them alternate; at priority merges only foes already inside the junction count.
//  - crossings: nobody enters a conflict area while a foe's body is inside it.
//  - minor links: a yielding vehicle enters only if no major vehicle's occupation of the
//    conflict point [earliest arrival, latest clearing] comes within junction_gap_s of its
//    own [arrival, clearing] (SUMO's arrival/leave-time test); otherwise it stops at the
//    stop line (or, already inside, before the conflict area).
// Types with sumo_caps (FLOW's speed mode 1) replace the last two by SUMO's link leaders:
// at a crossing, whoever is on the junction first goes first (link_leader_cap).
// Outputs: leader/gap replaced by closer merge foes, and stop_dist_m.
#include <algorithm>
#include <cmath>

#include "sim/driver.h"
#include "sim/phases.h"

namespace mtc::sim::detail {
namespace {

// Time to cover d metres from speed v accelerating at a up to vmax (the earliest arrival).
double travel_time(double d, double v, double a, double vmax) {
  if (d <= 0.0) return 0.0;
  v = std::min(v, vmax);
  const double t_acc = (vmax - v) / a;
  const double d_acc = v * t_acc + 0.5 * a * t_acc * t_acc;
  if (d <= d_acc) return (-v + std::sqrt(v * v + 2.0 * a * d)) / a;
  return t_acc + (d - d_acc) / vmax;
}

// Slowest speed assumed for a foe's clearing time: a standing foe "clears" very late.
constexpr double kCrawlMps = 0.5;

struct Ctx {
  const Network& net;
  const Params& params;
  State& s;

  double max_speed(int32_t id) const {
    const VehicleType& t = params.types[s.type[id]];
    return std::min(t.max_speed_mps, s.speed_factor[id] * net.lanes[s.lane[id]].speed_limit_mps);
  }
  double length(int32_t id) const { return params.types[s.type[id]].length_m; }
  int32_t lane_begin(int32_t lane) const { return s.lane_start[lane]; }
  int32_t lane_end(int32_t lane) const { return s.lane_start[lane + 1]; }
  int32_t successor(int32_t lane) const {
    const Lane& l = net.lanes[lane];
    return l.links.count > 0 ? net.links[l.links.begin].to_lane : -1;
  }
};

// Calls fn(foe_id, distance from the foe's front to the conflict point) for every vehicle
// heading for the conflict point on link `foe_link` at `point_m` along its to_lane: on the
// internal lane before the point, on its approach lane and upstream up to `range_m`.
// Lanes are visited rear to front (distances decreasing); fn returns true to skip the rest
// of the current lane, which makes "closest foe ahead of me" searches stop early.
// Foes farther than max_d_m from the point are skipped (found by bisection, not visited).
template <class Fn>
void for_each_approaching_foe(const Ctx& c, int32_t foe_link, double point_m, double range_m,
                              bool include_upstream, Fn&& fn, double max_d_m = kNoGap) {
  const Link& fl = c.net.links[foe_link];
  // First index of a lane whose vehicles have d = to_point_m + len - pos <= max_d_m.
  auto first_within = [&](int32_t lane, double front_at_point_m) {
    const int32_t b = c.lane_begin(lane), e = c.lane_end(lane);
    if (max_d_m >= kNoGap) return b;
    const double min_pos = front_at_point_m - max_d_m;
    const int32_t* order = c.s.lane_order.data();
    return static_cast<int32_t>(
        std::lower_bound(order + b, order + e, min_pos,
                         [&](int32_t id, double x) { return c.s.pos_m[id] < x; }) -
        order);
  };
  for (int32_t k = first_within(fl.to_lane, point_m); k < c.lane_end(fl.to_lane); ++k) {
    const int32_t id = c.s.lane_order[k];
    const double d = point_m - c.s.pos_m[id];
    if (d <= 0.0) break;  // this one and those ahead of it have passed the point
    if (fn(id, d)) break;
  }
  if (!include_upstream) return;
  // Upstream walk: (lane, distance from that lane's end to the conflict point).
  struct Item {
    int32_t lane;
    double to_point_m;
  };
  Item stack[16];
  int top = 0;
  stack[top++] = {fl.from_lane, point_m};
  while (top > 0) {
    const Item it = stack[--top];
    const double len = c.net.lanes[it.lane].length_m;
    for (int32_t k = first_within(it.lane, it.to_point_m + len); k < c.lane_end(it.lane); ++k) {
      const int32_t id = c.s.lane_order[k];
      const double d = it.to_point_m + len - c.s.pos_m[id];
      if (d <= range_m && fn(id, d)) break;
    }
    const double further = it.to_point_m + len;
    if (further >= range_m) continue;
    const Range in = c.net.lanes[it.lane].in_links;
    for (int32_t k = in.begin; k < in.end() && top < 16; ++k) {
      stack[top++] = {c.net.links[c.net.in_links[k]].from_lane, further};
    }
  }
}

// True if a body on the foe link's path overlaps [point - half, point + half].
bool crossing_occupied(const Ctx& c, int32_t foe_link, double point_m, double half_m) {
  const int32_t lane = c.net.links[foe_link].to_lane;
  for (int32_t k = c.lane_begin(lane); k < c.lane_end(lane); ++k) {
    const int32_t id = c.s.lane_order[k];
    const double front = c.s.pos_m[id];
    if (front >= point_m - half_m && front - c.length(id) <= point_m + half_m) return true;
  }
  // Vehicles whose front has left the internal lane but whose rear is still in the area.
  const int32_t next = c.successor(lane);
  if (next < 0) return false;
  const double offset = c.net.lanes[lane].length_m;
  constexpr double kLongestVehicleM = 30.0;  // beyond this no rear can reach back
  for (int32_t k = c.lane_begin(next); k < c.lane_end(next); ++k) {
    const int32_t id = c.s.lane_order[k];
    const double front = offset + c.s.pos_m[id];
    if (front - kLongestVehicleM > point_m + half_m) break;  // ascending positions
    if (front - c.length(id) <= point_m + half_m) return true;
  }
  return false;
}

// The arrival/leave-time test of a minor vehicle against every major foe of a conflict.
bool gap_accepted(const Ctx& c, int32_t id, double to_point_m, double half_m, const Conflict& cf) {
  const VehicleType& t = c.params.types[c.s.type[id]];
  const double v = c.s.speed_mps[id], vmax = c.max_speed(id);
  const double g = c.params.junction_gap_s;
  const double t_arr = travel_time(to_point_m - half_m, v, t.idm.accel_mps2, vmax);
  const double t_clear = travel_time(to_point_m + half_m + t.length_m, v, t.idm.accel_mps2, vmax);
  bool ok = true;
  for_each_approaching_foe(
      c, cf.other_link, cf.other_distance_m, c.params.junction_lookahead_m,
      /*include_upstream=*/true, [&](int32_t foe, double d) {
        if (!ok) return true;
        const VehicleType& ft = c.params.types[c.s.type[foe]];
        const double fv = c.s.speed_mps[foe];
        const double half_f = cf.other_half_length_m;
        if (d - half_f <= 0.0) {  // already in the area
          ok = false;
          return true;
        }
        const double f_arr = travel_time(d - half_f, fv, ft.idm.accel_mps2, c.max_speed(foe));
        const double f_clear = (d + half_f + ft.length_m) / std::max(fv, kCrawlMps);
        if (f_arr < t_clear + g && t_arr - g < f_clear) ok = false;
        return !ok;
      });
  return ok;
}

// SUMO's acceptance test at a priority merge, re-derived from its junction model (MSLink's
// blocked-by-foe rule): the yielding ego compares its [arrival, leave] times at the link
// with each major foe's. Behind a foe it needs 1 s after the foe has left and must not
// arrive faster than the foe leaves; ahead of a foe, the foe must arrive 1 s after the ego
// has left and, braking, must be able to reach the merge no faster than the ego leaves it.
// An impatient ego (impatience + waiting / 180 s) assumes the foe brakes by that fraction
// of its deceleration from the ego's arrival on. Foes count once within SUMO's approach
// registration range (one step plus braking distance, at least 25 m).
bool sumo_merge_accepted(const Ctx& c, int32_t id, double d0, const Conflict& cf) {
  const double dt = c.params.dt_s;
  const VehicleType& t = c.params.types[c.s.type[id]];
  const double v = c.s.speed_mps[id], vmax = c.max_speed(id);
  const double a = t.idm.accel_mps2, b = t.idm.decel_mps2;
  const double link_m = cf.distance_m;  // from the link to the merge point
  const double d_in = std::max(0.0, d0);
  const double v_arr = std::min(vmax, std::sqrt(v * v + 2.0 * a * d_in));
  const double t_arr = travel_time(d_in, v, a, vmax);
  const double v_leave = std::min(vmax, std::sqrt(v_arr * v_arr + 2.0 * a * link_m));
  const double t_leave =
      t_arr + (link_m + t.length_m) / std::max(0.5 * (v_arr + v_leave), kCrawlMps);
  const double imp = std::min(1.0, t.impatience + c.s.waiting_s[id] / 180.0);
  constexpr double kHeadwayS = 1.0;  // SUMO's look-ahead time at priority links
  bool ok = true;
  for_each_approaching_foe(
      c, cf.other_link, cf.other_distance_m, c.params.junction_lookahead_m,
      /*include_upstream=*/true, [&](int32_t foe, double d) {
        const VehicleType& ft = c.params.types[c.s.type[foe]];
        const double u = c.s.speed_mps[foe], umax = c.max_speed(foe);
        const double fa = ft.idm.accel_mps2, fb = ft.idm.decel_mps2;
        const double fd0 = d - cf.other_distance_m;  // to its link; <= 0 inside the junction
        double f_arr = 0.0, f_leave = 0.0, u_leave = u, u_brake = u;
        if (fd0 <= 0.0) {
          f_leave = (d + ft.length_m) / std::max(u, kCrawlMps);
        } else {
          const double un = std::min(umax, u + fa * dt);
          if (fd0 > std::max(25.0, un * dt + un * un / (2.0 * fb))) return false;  // unseen
          const double u_arr = std::min(umax, std::sqrt(u * u + 2.0 * fa * fd0));
          f_arr = travel_time(fd0, u, fa, umax);
          u_leave = std::min(umax, std::sqrt(u_arr * u_arr + 2.0 * fa * cf.other_distance_m));
          f_leave = f_arr + (cf.other_distance_m + ft.length_m) /
                                std::max(0.5 * (u_arr + u_leave), kCrawlMps);
          u_brake = std::sqrt(std::max(0.0, u * u - 2.0 * fb * fd0));
        }
        if (f_leave < t_arr) {  // the ego would follow this foe
          if (t_arr - f_leave < kHeadwayS || u_leave * u_leave / fb <= v_arr * v_arr / b) {
            ok = false;
          }
          return !ok;
        }
        double f_arr_eff = f_arr;
        if (imp > 0.0 && fd0 > 0.0 && t_arr < f_arr) {
          // The foe, at its average speed so far, brakes by imp * fb from the ego's arrival.
          const double m = fb * imp;
          const double vf = fd0 / (f_arr + dt);
          const double rest = fd0 - vf * t_arr;
          double f_arr_brake = f_arr + 30.0;  // it can stop: "arbitrarily late"
          u_brake = 0.0;
          if (vf * vf > 2.0 * m * rest) {
            const double root = std::sqrt(vf * vf - 2.0 * m * rest);
            f_arr_brake = t_arr + (vf - root) / m;
            u_brake = root;
          }
          f_arr_eff = (1.0 - imp) * f_arr + imp * f_arr_brake;
        }
        if (f_arr_eff > t_leave + kHeadwayS) {  // the ego would lead this foe
          if (v_leave * v_leave / b <= u_brake * u_brake / fb) ok = false;
        } else {
          ok = false;
        }
        return !ok;
      });
  return ok;
}

// Zipper anticipation (the idea of SUMO's zipper model, re-derived): a foe still on its
// approach does not have to be followed at full distance yet, only once it reaches the
// merge. The ego plans the acceleration that opens the secure gap by then and blends it
// with plain following by its own time to the merge (w = t/10 s), never braking harder for
// the foe than comfortable far away or than an emergency stop close by. As in SUMO, both
// vehicles' end speeds are extrapolated by accelerating to their top speeds (the ego's is
// not capped by the foe's), times are rounded up to whole steps (at least 1 s), and the
// gaps are net of the minimum gap.
double zipper_cap(const Ctx& c, int32_t id, double to_point_m, int32_t foe, double foe_to_point_m) {
  const double dt = c.params.dt_s;
  const VehicleType& t = c.params.types[c.s.type[id]];
  const VehicleType& ft = c.params.types[c.s.type[foe]];
  const double v = c.s.speed_mps[id], u = c.s.speed_mps[foe];
  const double vmax = c.max_speed(id), umax = c.max_speed(foe);
  const double bumper_gap = to_point_m - foe_to_point_m - ft.length_m;
  const double gap = bumper_gap - t.idm.min_gap_m;
  auto whole_steps = [dt](double x) { return std::max(1.0, std::ceil(x / dt) * dt); };
  const double u_end = std::min(umax, std::sqrt(u * u + 2.0 * ft.idm.accel_mps2 * foe_to_point_m));
  const double u_avg = 0.5 * (u + u_end);
  const double t_f = whole_steps(foe_to_point_m / std::max(1e-6, u_avg));
  const double v_end = std::min(vmax, std::sqrt(v * v + 2.0 * t.idm.accel_mps2 * to_point_m));
  const double v_avg = 0.5 * (v + v_end);
  const double t_e = whole_steps(to_point_m / std::max(1e-6, v_avg));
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

// At a merge, a foe closer to the merge point is a leader by distance to that point:
// inside the junction (on its internal lane) it replaces the route leader if closer; at a
// zipper, the closest foe still on its approach caps the speed by anticipation.
void merge_leader(const Ctx& c, int32_t id, const Link& link, double to_point_m,
                  const Conflict& cf) {
  const Link& foe_link = c.net.links[cf.other_link];
  const bool zipper = link.rule == LinkRule::kZipper && foe_link.rule == LinkRule::kZipper;
  // A zipper's range counts from the junction entry (SUMO's zipper look-ahead), a
  // priority merge's from the merge point.
  const double range = zipper ? c.params.zipper_range_m : c.params.junction_lookahead_m;
  if (to_point_m - (zipper ? cf.distance_m : 0.0) > range) return;
  const double foe_range = range + (zipper ? cf.other_distance_m : 0.0);
  const double inside_m = cf.other_distance_m;  // foes closer than this are in the junction
  int32_t hard = -1, soft = -1;
  double hard_d = -1.0, soft_d = -1.0;
  for_each_approaching_foe(
      c, cf.other_link, cf.other_distance_m, foe_range, zipper,
      [&](int32_t foe, double d) {
        const bool ahead = d < to_point_m || (d == to_point_m && foe < id);
        if (!ahead) return false;
        if (d <= inside_m) {
          if (d > hard_d) hard_d = d, hard = foe;
        } else if (d > soft_d) {
          soft_d = d, soft = foe;
        }
        return true;  // the rest of this lane is further ahead: not the closest
      },
      to_point_m);
  if (hard >= 0) {
    const double gap = to_point_m - hard_d - c.length(hard);
    if (gap < c.s.gap_m[id]) {
      // The route leader it replaces still bounds the speed (its safe speed becomes a cap):
      // a moving merge foe must not let the ego creep into a standing vehicle ahead.
      const int32_t old = c.s.leader[id];
      if (old >= 0) {
        c.s.speed_cap_mps[id] =
            std::min(c.s.speed_cap_mps[id],
                     safe_speed(c.s.gap_m[id], c.s.speed_mps[old],
                                c.params.types[c.s.type[id]].safe_decel_mps2,
                                c.params.types[c.s.type[old]].safe_decel_mps2, c.params.dt_s));
      }
      c.s.leader[id] = hard;
      c.s.gap_m[id] = gap;
    }
  }
  if (soft >= 0) {
    c.s.speed_cap_mps[id] =
        std::min(c.s.speed_cap_mps[id], zipper_cap(c, id, to_point_m, soft, soft_d));
  }
}

// SUMO's link leader at a crossing, as getLeader reports it to FLOW's IDM: a foe whose
// back is on the crossing's other junction lane and not yet past the conflict area
// (conflict start + width) is superimposed on the ego's path with the conflict starts
// aligned; the gap is the ego's distance to its conflict start less the foe's back's
// distance to its own and the width, floored at SUMO's minimum gap. Only while nothing
// is ahead of the ego up to the end of its own junction lane (SUMO looks no further).
void crossing_leader(const Ctx& c, int32_t id, const Link& link, double d0, const Conflict& cf) {
  const VehicleType& t = c.params.types[c.s.type[id]];
  if (c.s.gap_m[id] < d0 + c.net.lanes[link.to_lane].length_m) return;
  const double w = c.params.crossing_width_m;
  const double foe_end = cf.other_distance_m + 0.5 * w;  // a back beyond it has passed
  const double base = d0 + cf.distance_m - cf.other_distance_m - w;
  int32_t best = -1;
  double best_gap = kNoGap;
  auto consider = [&](int32_t foe, double back) {
    if (back > foe_end) return;
    const double g = std::max(base + back, t.sumo_min_gap_m);
    if (g < best_gap) best_gap = g, best = foe;
  };
  const int32_t lane = c.net.links[cf.other_link].to_lane;
  for (int32_t k = c.lane_begin(lane); k < c.lane_end(lane); ++k) {
    const int32_t foe = c.s.lane_order[k];
    consider(foe, c.s.pos_m[foe] - c.length(foe));
  }
  // Fronts already past the junction lane whose backs are still on it.
  const int32_t next = c.successor(lane);
  if (next >= 0) {
    const double len = c.net.lanes[lane].length_m;
    for (int32_t k = c.lane_begin(next); k < c.lane_end(next); ++k) {
      const int32_t foe = c.s.lane_order[k];
      const double back = len + c.s.pos_m[foe] - c.length(foe);
      if (back >= len) break;  // ascending positions
      consider(foe, back);
    }
  }
  if (best < 0 || best_gap >= c.s.gap_m[id]) return;
  // The route leader it replaces still bounds the speed.
  const int32_t old = c.s.leader[id];
  if (old >= 0) {
    c.s.speed_cap_mps[id] =
        std::min(c.s.speed_cap_mps[id],
                 safe_speed(c.s.gap_m[id], c.s.speed_mps[old], t.safe_decel_mps2,
                            c.params.types[c.s.type[old]].safe_decel_mps2, c.params.dt_s));
  }
  c.s.leader[id] = best;
  c.s.gap_m[id] = best_gap;
}

// The foe entered the junction before the ego: SUMO keeps whoever first saw the other as
// its link leader, i.e. whoever came onto the junction first, as the leader until it has
// left (same step: the major approach, then the lower id, first).
bool entered_first(const Ctx& c, int32_t foe, int32_t id, const Link& link, const Conflict& cf) {
  if (c.s.lane_since[foe] != c.s.lane_since[id]) return c.s.lane_since[foe] < c.s.lane_since[id];
  const bool foe_major = c.net.links[cf.other_link].rule == LinkRule::kMajor;
  const bool ego_major = link.rule == LinkRule::kMajor;
  return foe_major != ego_major ? foe_major : foe < id;
}

// SUMO's link leaders at a crossing for FLOW's speed mode 1 (no right of way): a foe with
// its back on the crossing's other junction lane, not past the conflict area, and on the
// junction before the ego, caps the ego's speed at the larger of SUMO's follow speed
// behind it (paths superimposed at the conflict starts, as for crossing_leader) and
// SUMO's stop speed for a point the minimum gap before the ego's conflict start (SUMO
// 1.15's emission fits it to the centimetre): the ego may always drive up to there, so a
// car waiting for a foe creeps on instead of standing. Once in its conflict area the
// ego ignores foes. mtc's safe speeds bound both terms (no collision either way).
void link_leader_cap(const Ctx& c, int32_t id, const Link& link, double d0, const Conflict& cf) {
  const VehicleType& t = c.params.types[c.s.type[id]];
  const double w = c.params.crossing_width_m;
  const double to_area = d0 + cf.distance_m - 0.5 * w;  // SUMO's distance to the crossing
  if (to_area < 0.0) return;
  const double dt = c.params.dt_s;
  const int n = sumo_idm_substeps(dt);
  const double v = c.s.speed_mps[id], v0 = std::max(c.max_speed(id), 1e-3);
  const double b = t.safe_decel_mps2;
  const bool on_junction = d0 <= 0.0;
  const double foe_start = cf.other_distance_m - 0.5 * w;
  double stop_v = -1.0;  // computed on the first foe
  auto consider = [&](int32_t foe, double back, bool front_on_lane) {
    const double back_to_start = foe_start - back;
    if (foe == id || back_to_start + w < 0.0) return;  // itself (a far link) or past the area
    if (on_junction && front_on_lane && !entered_first(c, foe, id, link, cf)) return;
    if (stop_v < 0.0) {
      const double to_stop = std::max(0.0, to_area - t.sumo_cf.min_gap_m);
      stop_v = std::min(sumo_idm_stop_speed(t.sumo_cf, v0, v, to_stop, b, dt, n),
                        safe_speed(to_stop, 0.0, b, b, dt));
    }
    const double gap = to_area - back_to_start - w;
    const double u = c.s.speed_mps[foe];
    const double fb = c.params.types[c.s.type[foe]].safe_decel_mps2;
    const double follow =
        gap <= 0.0 ? 0.0
                   : std::min(sumo_idm_speed(t.sumo_cf, v0, v, u, gap, true, true, dt, n),
                              safe_speed(gap, u, b, fb, dt));
    c.s.speed_cap_mps[id] = std::min(c.s.speed_cap_mps[id], std::max(follow, stop_v));
  };
  const int32_t lane = c.net.links[cf.other_link].to_lane;
  for (int32_t k = c.lane_begin(lane); k < c.lane_end(lane); ++k) {
    const int32_t foe = c.s.lane_order[k];
    consider(foe, c.s.pos_m[foe] - c.length(foe), true);
  }
  const int32_t next = c.successor(lane);  // fronts past the junction lane, backs on it
  if (next < 0) return;
  const double len = c.net.lanes[lane].length_m;
  for (int32_t k = c.lane_begin(next); k < c.lane_end(next); ++k) {
    const int32_t foe = c.s.lane_order[k];
    const double back = len + c.s.pos_m[foe] - c.length(foe);
    if (back >= len) break;  // ascending positions
    consider(foe, back, false);
  }
}

// SUMO's follow speed behind the route leader caps FLOW's command (speed mode bit 0).
double sumo_follow_cap(const Ctx& c, int32_t id) {
  const VehicleType& t = c.params.types[c.s.type[id]];
  const int32_t leader = c.s.leader[id];
  if (!t.sumo_caps || leader < 0 || c.net.lanes[c.s.lane[id]].internal) return kNoGap;
  const double dt = c.params.dt_s;
  return sumo_idm_speed(t.sumo_cf, std::max(c.max_speed(id), 1e-3), c.s.speed_mps[id],
                        c.s.speed_mps[leader], c.s.gap_m[id], true, true, dt,
                        sumo_idm_substeps(dt));
}

// Applies the conflicts of one link on vehicle id's path; d0 = distance from the front
// bumper to the start of the link's internal lane (negative once inside it).
void apply_link(const Ctx& c, int32_t id, int32_t link_id, double d0, double& stop) {
  const Link& link = c.net.links[link_id];
  const VehicleType& t = c.params.types[c.s.type[id]];
  const bool committed = d0 <= 0.0;
  for (int32_t k = link.conflicts.begin; k < link.conflicts.end(); ++k) {
    const Conflict& cf = c.net.conflicts[k];
    const double to_point = d0 + cf.distance_m;
    const bool must_yield = link.rule == LinkRule::kMinor &&
                            c.net.links[cf.other_link].rule == LinkRule::kMajor && t.yields;
    // Too far from the stop line to see the major road: keep a speed from which it could
    // still stop there (SUMO caps the speed; it does not brake for the line as for a car).
    const bool blind = must_yield && !committed && d0 > c.params.minor_visibility_m &&
                       c.params.minor_visibility_m > 0.0;
    if (blind) {
      const double b = t.safe_decel_mps2;
      c.s.speed_cap_mps[id] =
          std::min(c.s.speed_cap_mps[id], safe_speed(d0, 0.0, b, b, c.params.dt_s));
    }
    if (cf.merge) {
      merge_leader(c, id, link, to_point, cf);
      if (must_yield && !committed && !blind &&
          !(t.sumo_idm ? sumo_merge_accepted(c, id, d0, cf)
                       : gap_accepted(c, id, to_point, 0.0, cf))) {
        stop = std::min(stop, d0);
      }
      continue;
    }
    if (t.crossing_leaders && !committed) crossing_leader(c, id, link, d0, cf);
    if (t.sumo_caps) {  // SUMO's link leaders instead of the occupancy stop and yielding
      link_leader_cap(c, id, link, d0, cf);
      continue;
    }
    const double half = cf.half_length_m;
    if (to_point - half <= 0.0) continue;  // inside the area or past it: drive on
    if (crossing_occupied(c, cf.other_link, cf.other_distance_m, cf.other_half_length_m)) {
      stop = std::min(stop, to_point - half);
      // A yielding vehicle waits at its stop line, not inside the junction.
      if (must_yield && !committed && !blind) stop = std::min(stop, d0);
      continue;
    }
    if (!must_yield || blind) continue;
    bool go = gap_accepted(c, id, to_point, half, cf);
    if (go && !committed) {
      // Do not enter if a standing queue beyond the junction would leave us in the area.
      const int32_t leader = c.s.leader[id];
      if (leader >= 0 && c.s.speed_mps[leader] < 1.0 &&
          c.s.gap_m[id] < to_point + half + t.length_m + t.idm.min_gap_m) {
        go = false;
      }
    }
    if (!go) stop = std::min(stop, committed ? to_point - half : d0);
  }
}

}  // namespace

void resolve_junctions(const Network& net, const Params& params, State& s) {
  if (!net.has_conflicts()) return;
  const Ctx c{net, params, s};
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    double stop = kNoGap;
    s.speed_cap_mps[id] = sumo_follow_cap(c, id);  // before crossing leaders replace the leader
    const int32_t route = s.route[id];
    const int32_t lane = s.lane[id];
    // Inside a junction: the link that led onto this internal lane.
    if (net.lanes[lane].internal) {
      const int32_t prev = prev_route_pos(net, route, s.route_pos[id]);
      const int32_t link = prev >= 0 ? net.route_link(route, prev) : -1;
      if (link >= 0 && net.links[link].conflicts.count > 0) {
        apply_link(c, id, link, -s.pos_m[id], stop);
      }
    }
    // Links ahead within the look-ahead.
    double d = net.lanes[lane].length_m - s.pos_m[id];
    int32_t pos = s.route_pos[id];
    while (d <= params.junction_lookahead_m) {
      const int32_t link = net.route_link(route, pos);
      if (link < 0) break;
      if (net.links[link].conflicts.count > 0) apply_link(c, id, link, d, stop);
      const NextLane next = next_on_route(net, route, pos);
      if (next.lane < 0) break;
      d += net.lanes[next.lane].length_m;
      pos = next.route_pos;
    }
    s.stop_dist_m[id] = stop;
  }
}

}  // namespace mtc::sim::detail

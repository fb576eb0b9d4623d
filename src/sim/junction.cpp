// Phase: junction right of way, after the leaders are known.
//
// Three rules, all driven by the network's conflict records (no scenario names here):
//  - merges: a foe inside the junction closer to the merge point is a (virtual) leader, by
//    distance to that point. At zipper links, foes still on their approach cap the speed by
//    SUMO's zipper model (within zipper_range_m of the link), which makes them alternate.
//  - crossings: nobody enters a conflict area while a foe's body is inside it.
//  - minor links: a yielding vehicle enters only if no major vehicle's occupation of the
//    conflict point [earliest arrival, latest clearing] comes within junction_gap_s of its
//    own [arrival, clearing] (SUMO's arrival/leave-time test); otherwise it stops at the
//    stop line (or, already inside, before the conflict area).
// Types with sumo_caps (FLOW's speed mode 1) replace the last two by SUMO's link leaders:
// at a crossing, whoever is on the junction first goes first (link_leader_cap).
// Outputs: leader/gap replaced by closer merge foes, speed_cap_mps and stop_dist_m; the
// phase computes them all from the state before it, then commits (resolve_junctions).
// The zipper model is in zipper.cpp, the context and foe walk both use in junction_ctx.h.
#include <algorithm>
#include <cmath>

#include "sim/driver.h"
#include "sim/junction_ctx.h"
#include "sim/zipper.h"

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

// How far upstream SUMO's merge acceptance searches for foes; approach_registered decides
// which of them count (SUMO registers vehicles hundreds of metres before short links).
constexpr double kRegistrationSearchM = 300.0;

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

// Whether SUMO has a vehicle registered as approaching the link that leaves `link_from`
// (MSVehicle's look-ahead, re-derived): a vehicle registers at every link up to the first
// one after which it has both seen more than its step plus braking distance and passed
// more than max(5 lengths, length + internal length) of normal lanes beyond its own.
bool approach_registered(const Ctx& c, int32_t foe, int32_t link_from) {
  int32_t lane = c.s.lane[foe];
  if (lane == link_from) return true;
  const VehicleType& ft = c.params.types[c.s.type[foe]];
  const double dt = c.params.dt_s, u = c.s.speed_mps[foe];
  const double un = std::min(c.max_speed(foe), u + ft.idm.accel_mps2 * dt);
  const double dist = un * dt + un * un / (2.0 * ft.idm.decel_mps2);
  const double len = ft.length_m;
  double seen = c.net.lanes[lane].length_m - c.s.pos_m[foe];
  double seen_normal = 0.0, seen_internal = c.net.lanes[lane].internal ? seen : 0.0;
  bool had_normal = false;
  int32_t pos = c.s.route_pos[foe];
  for (int k = 0; k < 16; ++k) {
    const NextLane next = next_on_route(c.net, c.s.route[foe], pos);
    if (next.lane < 0) return false;
    had_normal = had_normal || !c.net.lanes[next.lane].internal;
    if ((seen > dist || un <= 0.0) && had_normal &&
        seen_normal > std::max(5.0 * len, len + seen_internal)) {
      return false;
    }
    lane = next.lane;
    pos = next.route_pos;
    if (lane == link_from) return true;
    const double l = c.net.lanes[lane].length_m;
    (c.net.lanes[lane].internal ? seen_internal : seen_normal) += l;
    seen += l;
  }
  return false;
}

// SUMO's acceptance test at a priority merge, re-derived from its junction model (MSLink's
// blocked-by-foe rule): the yielding ego compares its [arrival, leave] times at the link
// with each major foe's. Behind a foe it needs 1 s after the foe has left and must not
// arrive faster than the foe leaves; ahead of a foe, the foe must arrive 1 s after the ego
// has left and, braking, must be able to reach the merge no faster than the ego leaves it.
// An impatient ego (impatience + waiting / 180 s) assumes the foe brakes by that fraction
// of its deceleration from the ego's arrival on. Foes count once SUMO has registered their
// approach (approach_registered). An ego too far from the stop line to see the major road
// (`blind`) plans SUMO's slow arrival for it.
bool sumo_merge_accepted(const Ctx& c, int32_t id, double d0, const Conflict& cf, bool blind,
                         double wait_m) {
  const double dt = c.params.dt_s;
  const VehicleType& t = c.params.types[c.s.type[id]];
  const double v = c.s.speed_mps[id], vmax = c.max_speed(id);
  const double a = t.idm.accel_mps2, b = t.idm.decel_mps2;
  const double link_m = cf.distance_m - wait_m;  // from the wait point to the merge point
  const double d_in = std::max(0.0, d0);
  double v_arr = std::min(vmax, std::sqrt(v * v + 2.0 * a * d_in));
  double t_arr = travel_time(d_in, v, a, vmax);
  if (blind) {
    // Not seeing the major road yet, SUMO plans to arrive no faster than it could
    // accelerate to over the visibility distance from a speed that can stop within it,
    // braking to that as late as possible.
    const double vis = c.params.minor_visibility_m;
    const double v_vis = safe_speed(vis, 0.0, b, b, dt);
    v_arr = std::min(v_arr, std::sqrt(v_vis * v_vis + 2.0 * a * vis));
    if (v_arr < v) {
      const double t_dec = (v - v_arr) / b, d_dec = t_dec * 0.5 * (v + v_arr);
      t_arr = d_in >= d_dec ? t_dec + (d_in - d_dec) / v
                            : (v - std::sqrt(std::max(0.0, v * v - 2.0 * b * d_in))) / b;
    }
  }
  const double v_leave = std::min(vmax, std::sqrt(v_arr * v_arr + 2.0 * a * link_m));
  const double t_leave =
      t_arr + (link_m + t.length_m) / std::max(0.5 * (v_arr + v_leave), kCrawlMps);
  const double imp = std::min(1.0, t.impatience + c.s.waiting_s[id] / 180.0);
  constexpr double kHeadwayS = 1.0;  // SUMO's look-ahead time at priority links
  bool ok = true;
  for_each_approaching_foe(
      c, cf.other_link, cf.other_distance_m, kRegistrationSearchM,
      /*include_upstream=*/true, [&](int32_t foe, double d) {
        const VehicleType& ft = c.params.types[c.s.type[foe]];
        const double u = c.s.speed_mps[foe], umax = c.max_speed(foe);
        const double fa = ft.idm.accel_mps2, fb = ft.idm.decel_mps2;
        const double fd0 = d - cf.other_distance_m;  // to its link; <= 0 inside the junction
        double f_arr = 0.0, f_leave = 0.0, u_leave = u, u_brake = u;
        if (fd0 <= 0.0) {
          f_leave = (d + ft.length_m) / std::max(u, kCrawlMps);
        } else {
          if (!approach_registered(c, foe, c.net.links[cf.other_link].from_lane)) return false;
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
  int32_t hard = -1;
  double hard_d = -1.0;
  for_each_approaching_foe(
      c, cf.other_link, cf.other_distance_m, inside_m, false,
      [&](int32_t foe, double d) {
        // A foe still before its link's internal junction is not on SUMO's foe lane yet.
        if (c.s.pos_m[foe] < foe_link.wait_m) return false;
        const bool ahead =
            d < to_point_m || (d == to_point_m && c.s.ordinal[foe] < c.s.ordinal[id]);
        if (!ahead) return false;
        if (d <= inside_m && d > hard_d) hard_d = d, hard = foe;
        return true;  // the rest of this lane is further ahead: not the closest
      },
      to_point_m);
  if (hard >= 0) {
    const double gap = to_point_m - hard_d - c.length(hard);
    if (gap < c.s.junction_gap_m[id]) {
      // The leader it replaces still bounds the speed (its safe speed becomes a cap): a
      // moving merge foe must not let the ego creep into a standing vehicle ahead.
      const int32_t old = c.s.junction_leader[id];
      if (old >= 0) {
        c.s.speed_cap_mps[id] =
            std::min(c.s.speed_cap_mps[id],
                     safe_speed(c.s.junction_gap_m[id], c.s.speed_mps[old],
                                c.params.types[c.s.type[id]].safe_decel_mps2,
                                c.params.types[c.s.type[old]].safe_decel_mps2, c.params.dt_s));
      }
      c.s.junction_leader[id] = hard;
      c.s.junction_gap_m[id] = gap;
    }
  }
  const double d0 = to_point_m - cf.distance_m;
  if (zipper && d0 > 0.0) {
    c.s.speed_cap_mps[id] = std::min(c.s.speed_cap_mps[id], zipper_speed(c, id, d0, cf, foe_range));
  }
}

// Calls fn(foe, back, front_on_lane) for every vehicle whose back is on junction lane
// `lane`: those on it (front_on_lane), then those whose front has already passed onto its
// successor; `back` is the back's position along `lane`.
template <class Fn>
void for_each_back_on_lane(const Ctx& c, int32_t lane, Fn&& fn) {
  for (int32_t k = c.lane_begin(lane); k < c.lane_end(lane); ++k) {
    const int32_t foe = c.s.lane_order[k];
    fn(foe, c.s.pos_m[foe] - c.length(foe), true);
  }
  const int32_t next = c.successor(lane);
  if (next < 0) return;
  const double len = c.net.lanes[lane].length_m;
  for (int32_t k = c.lane_begin(next); k < c.lane_end(next); ++k) {
    const int32_t foe = c.s.lane_order[k];
    const double back = len + c.s.pos_m[foe] - c.length(foe);
    if (back >= len) break;  // ascending positions
    fn(foe, back, false);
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
  if (c.s.junction_gap_m[id] < d0 + c.net.lanes[link.to_lane].length_m) return;
  const double w = c.params.crossing_width_m;
  const double foe_end = cf.other_distance_m + 0.5 * w;  // a back beyond it has passed
  const double base = d0 + cf.distance_m - cf.other_distance_m - w;
  int32_t best = -1;
  double best_gap = kNoGap;
  for_each_back_on_lane(c, c.net.links[cf.other_link].to_lane,
                        [&](int32_t foe, double back, bool /*front_on_lane*/) {
                          if (back > foe_end) return;
                          const double g = std::max(base + back, t.sumo_cf.min_gap_m);
                          if (g < best_gap) best_gap = g, best = foe;
                        });
  if (best < 0 || best_gap >= c.s.junction_gap_m[id]) return;
  // The leader it replaces still bounds the speed.
  const int32_t old = c.s.junction_leader[id];
  if (old >= 0) {
    c.s.speed_cap_mps[id] =
        std::min(c.s.speed_cap_mps[id],
                 safe_speed(c.s.junction_gap_m[id], c.s.speed_mps[old], t.safe_decel_mps2,
                            c.params.types[c.s.type[old]].safe_decel_mps2, c.params.dt_s));
  }
  c.s.junction_leader[id] = best;
  c.s.junction_gap_m[id] = best_gap;
}

// The foe entered the junction before the ego: SUMO keeps whoever first saw the other as
// its link leader, i.e. whoever came onto the junction first, as the leader until it has
// left (same step: the major approach, then the vehicle added first, first).
bool entered_first(const Ctx& c, int32_t foe, int32_t id, const Link& link, const Conflict& cf) {
  if (c.s.lane_since[foe] != c.s.lane_since[id]) return c.s.lane_since[foe] < c.s.lane_since[id];
  const bool foe_major = c.net.links[cf.other_link].rule == LinkRule::kMajor;
  const bool ego_major = link.rule == LinkRule::kMajor;
  return foe_major != ego_major ? foe_major : c.s.ordinal[foe] < c.s.ordinal[id];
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
  for_each_back_on_lane(
      c, c.net.links[cf.other_link].to_lane, [&](int32_t foe, double back, bool front_on_lane) {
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
      });
}

// SUMO's follow speed behind the route leader (find_leaders') caps FLOW's command (speed
// mode bit 0).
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
  // A yielding vehicle decides, and waits, at the link's wait point (the stop line, or the
  // internal junction of a "cont" link); past it, it is committed.
  const double dw = d0 + link.wait_m;
  const bool committed = dw <= 0.0;
  for (int32_t k = link.conflicts.begin; k < link.conflicts.end(); ++k) {
    const Conflict& cf = c.net.conflicts[k];
    const double to_point = d0 + cf.distance_m;
    const bool must_yield = link.rule == LinkRule::kMinor &&
                            c.net.links[cf.other_link].rule == LinkRule::kMajor && t.yields;
    // Too far from the stop line to see the major road: keep a speed from which it could
    // still stop there (SUMO caps the speed; it does not brake for the line as for a car).
    // SUMO-driven vehicles at merges instead run SUMO's acceptance test with the slow
    // arrival not seeing implies: they drive on when it lets them in, else brake for the
    // stop line (SUMO's link-wait speed). Without major foes they do not slow down at all.
    const bool blind = must_yield && !committed && dw > c.params.minor_visibility_m &&
                       c.params.minor_visibility_m > 0.0;
    const bool sumo_merge = cf.merge && must_yield && t.sumo_idm;
    if (blind && !sumo_merge) {
      const double b = t.safe_decel_mps2;
      c.s.speed_cap_mps[id] =
          std::min(c.s.speed_cap_mps[id], safe_speed(dw, 0.0, b, b, c.params.dt_s));
    }
    if (cf.merge) {
      merge_leader(c, id, link, to_point, cf);
      if (must_yield && !committed && (sumo_merge || !blind) &&
          !(t.sumo_idm ? sumo_merge_accepted(c, id, dw, cf, blind, link.wait_m)
                       : gap_accepted(c, id, to_point, 0.0, cf))) {
        stop = std::min(stop, dw);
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
      if (must_yield && !committed && !blind) stop = std::min(stop, dw);
      continue;
    }
    if (!must_yield || blind) continue;
    bool go = gap_accepted(c, id, to_point, half, cf);
    if (go && !committed) {
      // Do not enter if a standing queue beyond the junction would leave us in the area.
      const int32_t leader = c.s.junction_leader[id];
      if (leader >= 0 && c.s.speed_mps[leader] < 1.0 &&
          c.s.junction_gap_m[id] < to_point + half + t.length_m + t.idm.min_gap_m) {
        go = false;
      }
    }
    if (!go) stop = std::min(stop, committed ? to_point - half : dw);
  }
}

}  // namespace

// Compute, then commit: every rule reads leader/gap_m as find_leaders left them (for foes
// as for the ego) and writes the ego's result to junction_leader/junction_gap_m, which
// start as copies; the end of the phase commits them. Results do not depend on the order
// in which vehicles are resolved.
void resolve_junctions(const Network& net, const Params& params, State& s) {
  if (!net.has_conflicts()) return;
  std::copy(s.leader.begin(), s.leader.end(), s.junction_leader.begin());
  std::copy(s.gap_m.begin(), s.gap_m.end(), s.junction_gap_m.begin());
  begin_approaches(s);
  const Ctx c{net, params, s};
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    double stop = kNoGap;
    s.speed_cap_mps[id] = sumo_follow_cap(c, id);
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
  s.leader.swap(s.junction_leader);  // commit (the old route leaders become work space)
  s.gap_m.swap(s.junction_gap_m);
}

}  // namespace mtc::sim::detail

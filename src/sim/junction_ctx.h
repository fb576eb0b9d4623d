#pragma once
// Shared by the junction phase's files (junction.cpp, zipper.cpp): the context they work
// on and the walk over the vehicles approaching a conflict point.
#include <algorithm>

#include "sim/phases.h"

namespace mtc::sim::detail {

// What the junction rules read and write: the network, parameters and state. They read
// the state as the phases before left it (leader and gap_m included) and write only the
// resolved vehicle's outputs: junction_leader/junction_gap_m (committed to leader/gap_m at
// the end of the phase), stop_dist_m, speed_cap_mps, and the approach memo (zipper.h).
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

}  // namespace mtc::sim::detail

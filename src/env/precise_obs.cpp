#include "env/precise_obs.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "env/env_spec.h"

namespace mtc::env {
namespace {

double route_position(const sim::Network& net, const sim::State& s, int32_t id, double lap) {
  const double x = net.route_offset(s.route[id], s.route_pos[id]) + s.pos_m[id];
  return lap > 0 ? std::fmod(x, lap) : x;
}

double total_lane_length(const sim::Network& net) {
  double t = 0.0;
  for (const sim::Lane& l : net.lanes) t += l.length_m;
  return t;
}

const scenarios::LaneGroup& group(const scenarios::Scenario& sc, std::string_view name) {
  const scenarios::LaneGroup* g = sc.group(name);
  if (!g) throw std::invalid_argument("scenario lacks lane group " + std::string(name));
  return *g;
}

// Distance from a to b going forward along a lap.
double ahead(double a, double b, double lap) {
  const double d = std::fmod(b - a, lap);
  return d < 0.0 ? d + lap : d;
}

// The RV's view of the crossing it drives to next, per slot (kCrossingEgoDim floats):
// [v / 30, distance to the crossing / L, nearest foe's distance to it / L, that foe's speed
// / 30, foes within 30 m of it / fleet, 1 if a foe is still on it, leader gap / L, leader
// speed / 30, lap length / 500 m]. Foes are the vehicles approaching the same crossing from the
// other side. The crossing points are where the looping route's links have conflicts (the figure
// eight's centre, passed twice a lap), so no lane is looked up by name.
void crossing_ego(const sim::Network& net, const scenarios::Scenario& sc, const sim::State& s,
                  const RvSlots& slots, int32_t num_slots, float* out) {
  const double lap = sc.loop_length_m;
  const int32_t route = 0;
  double points[2];
  int32_t np = 0;
  const int32_t nlanes = net.routes[route].lanes.count;
  for (int32_t p = 0; p < nlanes && np < 2; ++p) {
    const int32_t link = net.route_link(route, p);
    if (link < 0 || net.links[link].conflicts.count == 0) continue;
    const sim::Conflict& cf = net.conflicts[net.links[link].conflicts.begin];
    points[np++] = std::fmod(net.route_offset(route, (p + 1) % nlanes) + cf.distance_m, lap);
  }
  if (np != 2)
    throw std::invalid_argument("the ego crossing layout needs a route crossing itself once");
  const int32_t n = s.capacity();
  const double foe_window_m = 30.0, on_crossing_m = 8.0;
  for (int32_t k = 0; k < num_slots; ++k) {
    const int32_t rv = slots.vehicle(k);
    if (rv < 0) continue;
    float* o = out + kCrossingEgoDim * k;
    const double x = route_position(net, s, rv, lap);
    const double d0 = ahead(x, points[0], lap), d1 = ahead(x, points[1], lap);
    const double mine = std::min(d0, d1), other = d0 < d1 ? points[1] : points[0];
    double nearest = lap, nearest_v = 0.0;
    int32_t close = 0;
    bool occupied = false;
    for (int32_t j = 0; j < n; ++j) {
      if (j == rv || !s.active[j]) continue;
      const double dj = ahead(route_position(net, s, j, lap), other, lap);
      if (dj > lap - on_crossing_m) occupied = true;
      if (dj < lap / 2.0 && dj < nearest) nearest = dj, nearest_v = s.speed_mps[j];
      if (dj < foe_window_m) ++close;
    }
    const int32_t lead = s.leader[rv];
    o[0] = static_cast<float>(s.speed_mps[rv] / 30.0);
    o[1] = static_cast<float>(mine / lap);
    o[2] = static_cast<float>(nearest / lap);
    o[3] = static_cast<float>(nearest_v / 30.0);
    o[4] = static_cast<float>(static_cast<double>(close) / n);
    o[5] = occupied ? 1.0f : 0.0f;
    o[6] = static_cast<float>((lead >= 0 ? s.gap_m[rv] : lap) / lap);
    o[7] = static_cast<float>((lead >= 0 ? s.speed_mps[lead] : 0.0) / 30.0);
    // The lap sets the mean speed the traffic settles at; without it the value function
    // cannot tell a small figure eight's returns from a large one's.
    o[8] = static_cast<float>(lap / 500.0);
  }
}

}  // namespace

PreciseKind precise_kind(const EnvConfig& c) {
  const EnvironmentSpec* spec = find_environment_spec(c.env);
  if (!spec) return PreciseKind::kLaneSegments;
  // The spec's switches to the layouts beside the paper's: the ring's position-only
  // observation and the figure eight's and the merge's ego views.
  if (spec->position_observation && c.observation == "position") return PreciseKind::kRingPosition;
  if (spec->precise_layout_choice && c.precise_layout == "ego") return spec->ego_precise;
  return spec->precise;
}

int32_t precise_dim(PreciseKind kind, const EnvConfig& c, const scenarios::Scenario& sc) {
  switch (kind) {
    case PreciseKind::kRingHeadway:
      return 3;
    case PreciseKind::kRingPosition:
      return 1;
    case PreciseKind::kAllVehicles:
      return 2 * sc.initial.capacity();
    case PreciseKind::kCrossingEgo:
      return kCrossingEgoDim * c.slots;
    case PreciseKind::kApproaches: {
      const auto& in = group(sc, scenarios::kObsIncoming);
      const auto& all = group(sc, scenarios::kObsEdges);
      return static_cast<int32_t>(in.lanes.size() * 2 * 3 + all.lanes.size() * 2);
    }
    case PreciseKind::kSlotNeighbours:
      return 5 * c.slots;
    case PreciseKind::kMergeEgo:
      return kMergeEgoDim * c.slots;
    case PreciseKind::kLaneSegments: {
      int32_t n = 0;
      for (int32_t k : group(sc, scenarios::kObsSegments).segments) n += k;
      return 4 * n + 1;
    }
  }
  return 0;
}

namespace {

// Speeds over 30 m/s, distances over the lap, the foe count over the fleet size.
void crossing_ego_bounds(const scenarios::Scenario& sc, int32_t dim, double vmax, float* lo,
                         float* hi) {
  for (int32_t k = 0; k < dim; k += kCrossingEgoDim) {
    const float b[kCrossingEgoDim][2] = {
        {0.0f, static_cast<float>(vmax / 30.0)},
        {0.0f, 1.0f},
        {0.0f, 1.0f},
        {0.0f, static_cast<float>(vmax / 30.0)},
        {0.0f, 1.0f},
        {0.0f, 1.0f},
        {-1.0f, 1.0f},
        {0.0f, static_cast<float>(vmax / 30.0)},
        {0.0f, static_cast<float>(std::max(1.0, 2.0 * sc.loop_length_m / 500.0))}};
    for (int32_t j = 0; j < kCrossingEgoDim; ++j) lo[k + j] = b[j][0], hi[k + j] = b[j][1];
  }
}

void approaches_bounds(const scenarios::Scenario& sc, int32_t dim, double vmax, float* lo,
                       float* hi) {
  auto set = [&](int32_t from, int32_t to, double a, double b) {
    for (int32_t k = from; k < to; ++k)
      lo[k] = static_cast<float>(a), hi[k] = static_cast<float>(b);
  };
  const double capacity = sc.initial.capacity();
  const auto& in = group(sc, scenarios::kObsIncoming);
  double longest = 0.0, shortest = 1e300;
  for (const sim::Lane& l : sc.network.lanes) {
    longest = std::max(longest, l.length_m), shortest = std::min(shortest, l.length_m);
  }
  int32_t k = 0;
  for (size_t lane = 0; lane < in.lanes.size(); ++lane) {
    for (int32_t j = 0; j < 2; ++j, k += 3) {
      set(k, k + 1, 0.0, vmax / 25.0);
      set(k + 1, k + 2, 0.0, longest / 100.0);
      set(k + 2, k + 3, 0.0, 1.0);
    }
  }
  for (; k < dim; k += 2) {
    set(k, k + 1, 0.0, 5.0 * capacity / shortest);
    set(k + 1, k + 2, 0.0, vmax / 25.0);
  }
}

// Speeds over 30 m/s; a missing leader reads as one at 30 m/s; gaps over the total lane
// length, which no gap along a route exceeds.
// The merge's ego floats 5-8 are shares of the route and of 200 m, and a speed over 30 m/s.
void slot_neighbours_bounds(const EnvConfig& c, double vmax, int32_t stride, float* lo, float* hi) {
  const double v = vmax / 30.0;
  for (int32_t k = 0; k < c.slots; ++k) {
    float* l = lo + stride * k;
    float* h = hi + stride * k;
    const float b[kMergeEgoDim][2] = {
        {0.0f, static_cast<float>(v)},
        {static_cast<float>(-v), static_cast<float>(std::max(v, 1.0))},
        {-1.0f, 1.0f},
        {static_cast<float>(-v), static_cast<float>(v)},
        {-1.0f, 1.0f},
        {0.0f, 1.0f},
        {0.0f, 1.0f},
        {0.0f, 1.0f},
        {0.0f, static_cast<float>(v)}};
    for (int32_t j = 0; j < stride; ++j) l[j] = b[j][0], h[j] = b[j][1];
  }
}

}  // namespace

void precise_bounds(PreciseKind kind, const EnvConfig& c, const scenarios::Scenario& sc, float* lo,
                    float* hi) {
  const int32_t dim = precise_dim(kind, c, sc);
  double vmax = 0.0;
  for (const sim::VehicleType& t : sc.params.types) vmax = std::max(vmax, t.max_speed_mps);
  const double capacity = sc.initial.capacity();
  auto set = [&](int32_t from, int32_t to, double a, double b) {
    for (int32_t k = from; k < to; ++k)
      lo[k] = static_cast<float>(a), hi[k] = static_cast<float>(b);
  };
  switch (kind) {
    case PreciseKind::kRingHeadway:
    case PreciseKind::kRingPosition: {
      // A headway is at most one lap; the longest lap is the larger of the fixed length and
      // the top of the training range.
      const double norm = c.ring_length_range_m[1];
      const double lap = std::max<double>(c.ring_length_m, c.ring_length_range_m[1]) / norm;
      if (kind == PreciseKind::kRingPosition) {
        set(0, 1, -lap, lap);
        return;
      }
      set(0, 1, 0.0, vmax / 15.0);
      set(1, 2, -vmax / 15.0, vmax / 15.0);
      set(2, 3, -lap, lap);
      return;
    }
    case PreciseKind::kAllVehicles: {
      const int32_t n = sc.initial.capacity();
      set(0, n, 0.0, vmax / 30.0);
      set(n, 2 * n, 0.0, 1.0);  // position along the lap / lap length
      return;
    }
    case PreciseKind::kCrossingEgo:
      crossing_ego_bounds(sc, dim, vmax, lo, hi);
      return;
    case PreciseKind::kApproaches:
      approaches_bounds(sc, dim, vmax, lo, hi);
      return;
    case PreciseKind::kSlotNeighbours:
      slot_neighbours_bounds(c, vmax, 5, lo, hi);
      return;
    case PreciseKind::kMergeEgo:
      slot_neighbours_bounds(c, vmax, kMergeEgoDim, lo, hi);
      return;
    case PreciseKind::kLaneSegments: {
      const int32_t nseg = (dim - 1) / 4;
      set(0, 2 * nseg, 0.0, capacity / 20.0);
      set(2 * nseg, 4 * nseg, 0.0, vmax / 50.0);
      // At most every vehicle arrives in one step.
      set(4 * nseg, dim, 0.0, 3600.0 * capacity / (c.dt_s * c.outflow_scale_vph));
      return;
    }
  }
}

namespace {

// Reference: [v/15, (v_lead - v)/15, headway/270], headway = front-to-front distance normalised
// by the largest training length; the position observation is the headway alone.
void ring_observation(PreciseKind kind, const EnvConfig& c, const scenarios::Scenario& sc,
                      const sim::State& s, const RvSlots& slots, float* out) {
  const int32_t rv = slots.vehicle(0);
  if (rv < 0) return;
  const int32_t lead = s.leader[rv];
  const double headway = lead >= 0 ? s.gap_m[rv] + sc.params.types[s.type[lead]].length_m : 0.0;
  const double norm = c.ring_length_range_m[1];
  if (kind == PreciseKind::kRingPosition) {
    out[0] = static_cast<float>(headway / norm);
    return;
  }
  const double v = s.speed_mps[rv];
  out[0] = static_cast<float>(v / 15.0);
  out[1] = static_cast<float>(((lead >= 0 ? s.speed_mps[lead] : v) - v) / 15.0);
  out[2] = static_cast<float>(headway / norm);
}

// [v_i / 30 for every vehicle] + [x_i / L for every vehicle], vehicle id order.
void all_vehicles_observation(const scenarios::Scenario& sc, const sim::State& s, float* out) {
  const int32_t n = s.capacity();
  const double lap = sc.loop_length_m;
  for (int32_t id = 0; id < n; ++id) {
    if (!s.active[id]) continue;
    out[id] = static_cast<float>(s.speed_mps[id] / 30.0);
    out[n + id] = static_cast<float>(route_position(sc.network, s, id, lap) / lap);
  }
}

// The two vehicles closest to the junction on each incoming lane (speed, distance, edge), then
// every observed lane's density and mean speed.
void approaches_observation(const scenarios::Scenario& sc, const sim::State& s, float* out) {
  const sim::Network& net = sc.network;
  const auto& in = group(sc, scenarios::kObsIncoming);
  const auto& all = group(sc, scenarios::kObsEdges);
  const double vnorm = 25.0, dnorm = 100.0;
  const double edge_norm = std::max<double>(1, all.lanes.size() - 1);
  int32_t k = 0;
  for (int32_t lane : in.lanes) {
    // The two vehicles closest to the junction: the front of the lane's ascending order.
    const int32_t b = s.lane_start[lane], e = s.lane_start[lane + 1];
    const auto edge_index = std::find(all.lanes.begin(), all.lanes.end(), lane) - all.lanes.begin();
    for (int32_t j = 0; j < 2; ++j, k += 3) {
      if (e - 1 - j < b) continue;
      const int32_t id = s.lane_order[e - 1 - j];
      out[k] = static_cast<float>(s.speed_mps[id] / vnorm);
      out[k + 1] = static_cast<float>((net.lanes[lane].length_m - s.pos_m[id]) / dnorm);
      out[k + 2] = static_cast<float>(edge_index / edge_norm);
    }
  }
  for (int32_t lane : all.lanes) {
    const int32_t b = s.lane_start[lane], e = s.lane_start[lane + 1];
    double speed = 0.0;
    for (int32_t j = b; j < e; ++j) speed += s.speed_mps[s.lane_order[j]];
    out[k++] = static_cast<float>(5.0 * (e - b) / net.lanes[lane].length_m);
    out[k++] = static_cast<float>(e > b ? speed / (e - b) / vnorm : 0.0);
  }
}

// Per slot: [v, v_lead - v, lead gap, v - v_follow, follow gap] / (30, 30, L, 30, L), the
// slot's floats starting at out + stride * slot.
void slot_neighbours_observation(const EnvConfig& c, const scenarios::Scenario& sc,
                                 const sim::State& s, const RvSlots& slots, PreciseScratch& scratch,
                                 int32_t stride, float* out) {
  scratch.follower.assign(s.capacity(), -1);
  scratch.follower_gap.assign(s.capacity(), 0.0);
  for (int32_t id = 0; id < s.capacity(); ++id) {
    const int32_t l = s.active[id] ? s.leader[id] : -1;
    if (l < 0) continue;
    if (scratch.follower[l] < 0 || s.gap_m[id] < scratch.follower_gap[l]) {
      scratch.follower[l] = id;
      scratch.follower_gap[l] = s.gap_m[id];
    }
  }
  const double vmax = 30.0, lnet = total_lane_length(sc.network);
  for (int32_t k = 0; k < c.slots; ++k) {
    const int32_t id = slots.vehicle(k);
    if (id < 0) continue;
    const double v = s.speed_mps[id];
    const int32_t lead = s.leader[id], fol = scratch.follower[id];
    float* o = out + stride * k;
    o[0] = static_cast<float>(v / vmax);
    o[1] = static_cast<float>(((lead >= 0 ? s.speed_mps[lead] : vmax) - v) / vmax);
    o[2] = static_cast<float>((lead >= 0 ? s.gap_m[id] : lnet) / lnet);
    o[3] = static_cast<float>((v - (fol >= 0 ? s.speed_mps[fol] : 0.0)) / vmax);
    o[4] = static_cast<float>((fol >= 0 ? scratch.follower_gap[id] : lnet) / lnet);
  }
}

// Distance along vehicle id's route from its front to the point `along` metres into its route.
double to_point(const sim::Network& net, const sim::State& s, int32_t id, double along) {
  return along - route_position(net, s, id, 0.0);
}

// The merge's ego layout: the slot neighbours, then per slot [x / route length, distance to
// the next merge / 200 m, the nearest vehicle approaching that merge on the other link: its
// distance to it / 200 m, its speed / 30]; 1, 1, 0 where there is none within 200 m. A merge
// is a link pair whose lanes end in one lane (Conflict::merge), at the end of the link's
// junction lane, so no lane is looked up by name. The x and the merge tell the RV where it is
// (which merge yields to whom), as its image does.
void merge_ego_observation(const EnvConfig& c, const scenarios::Scenario& sc, const sim::State& s,
                           const RvSlots& slots, PreciseScratch& scratch, float* out) {
  slot_neighbours_observation(c, sc, s, slots, scratch, kMergeEgoDim, out);
  const sim::Network& net = sc.network;
  const double window_m = 200.0;
  for (int32_t k = 0; k < c.slots; ++k) {
    const int32_t rv = slots.vehicle(k);
    if (rv < 0) continue;
    float* o = out + kMergeEgoDim * k;
    const int32_t r = s.route[rv];
    o[5] = static_cast<float>(route_position(net, s, rv, 0.0) / net.route_length_m(r));
    // The next merge point ahead, starting at the link into the RV's lane (it may be on the
    // junction lane before the point).
    double next = window_m, foe_along = 0.0;
    int32_t foe_link = -1;
    const int32_t nlanes = net.routes[r].lanes.count;
    for (int32_t p = std::max(0, s.route_pos[rv] - 1); p + 1 < nlanes && foe_link < 0; ++p) {
      const int32_t link = net.route_link(r, p);
      if (link < 0) continue;
      const sim::Range cfs = net.links[link].conflicts;
      for (int32_t j = cfs.begin; j < cfs.end(); ++j) {
        const sim::Conflict& cf = net.conflicts[j];
        const double d = to_point(net, s, rv, net.route_offset(r, p + 1) + cf.distance_m);
        if (!cf.merge || d < 0.0 || d >= next) continue;
        next = d, foe_link = cf.other_link, foe_along = cf.other_distance_m;
      }
    }
    double foe_d = window_m, foe_v = 0.0;
    if (foe_link >= 0) {
      for (int32_t id = 0; id < s.capacity(); ++id) {
        if (id == rv || !s.active[id]) continue;
        const int32_t rj = s.route[id], nj = net.routes[rj].lanes.count;
        for (int32_t q = 0; q + 1 < nj; ++q) {
          if (net.route_link(rj, q) != foe_link) continue;
          const double d = to_point(net, s, id, net.route_offset(rj, q + 1) + foe_along);
          if (d >= 0.0 && d < foe_d) foe_d = d, foe_v = s.speed_mps[id];
          break;
        }
      }
    }
    o[6] = static_cast<float>(next / window_m);
    o[7] = static_cast<float>(foe_d / window_m);
    o[8] = static_cast<float>(foe_v / 30.0);
  }
}

// 4 blocks over the lane segments: #HV/20, #RV/20, mean HV speed/50, mean RV speed/50; then
// the outflow / 2000.
void lane_segments_observation(const EnvConfig& c, const scenarios::Scenario& sc,
                               const sim::State& s, double outflow_vph, float* out) {
  const auto& g = group(sc, scenarios::kObsSegments);
  int32_t nseg = 0;
  for (int32_t k : g.segments) nseg += k;
  int32_t base = 0;
  for (size_t li = 0; li < g.lanes.size(); ++li) {
    const int32_t lane = g.lanes[li], segs = g.segments[li];
    const double len = sc.network.lanes[lane].length_m;
    for (int32_t j = s.lane_start[lane]; j < s.lane_start[lane + 1]; ++j) {
      const int32_t id = s.lane_order[j];
      const int32_t seg = std::min(segs - 1, static_cast<int32_t>(s.pos_m[id] / len * segs));
      const int32_t cell = base + seg;
      const int32_t block = s.is_rv[id] ? 1 : 0;
      out[block * nseg + cell] += 1.0f;
      out[(2 + block) * nseg + cell] += static_cast<float>(s.speed_mps[id]);
    }
    base += segs;
  }
  for (int32_t cell = 0; cell < nseg; ++cell) {
    for (int32_t block = 0; block < 2; ++block) {
      const float n = out[block * nseg + cell];
      float& speed = out[(2 + block) * nseg + cell];
      speed = n > 0 ? speed / n / 50.0f : 0.0f;
      out[block * nseg + cell] = n / 20.0f;
    }
  }
  out[4 * nseg] = static_cast<float>(outflow_vph / c.outflow_scale_vph);
}

}  // namespace

void precise_observation(PreciseKind kind, const EnvConfig& c, const scenarios::Scenario& sc,
                         const sim::State& s, const RvSlots& slots, double outflow_vph,
                         PreciseScratch& scratch, float* out) {
  const int32_t dim = precise_dim(kind, c, sc);
  std::fill(out, out + dim, 0.0f);
  switch (kind) {
    case PreciseKind::kRingHeadway:
    case PreciseKind::kRingPosition:
      ring_observation(kind, c, sc, s, slots, out);
      return;
    case PreciseKind::kAllVehicles:
      all_vehicles_observation(sc, s, out);
      return;
    case PreciseKind::kCrossingEgo:
      crossing_ego(sc.network, sc, s, slots, c.slots, out);
      return;
    case PreciseKind::kApproaches:
      approaches_observation(sc, s, out);
      return;
    case PreciseKind::kSlotNeighbours:
      slot_neighbours_observation(c, sc, s, slots, scratch, 5, out);
      return;
    case PreciseKind::kMergeEgo:
      merge_ego_observation(c, sc, s, slots, scratch, out);
      return;
    case PreciseKind::kLaneSegments:
      lane_segments_observation(c, sc, s, outflow_vph, out);
      return;
  }
}

}  // namespace mtc::env

// Phase: inflow departures. Vehicles due by their flow wait FIFO per queue (entry edge)
// and are inserted at the start of their route when the depart speed is safe there.
#include <algorithm>
#include <cmath>

#include "sim/driver.h"
#include "sim/phases.h"
#include "sim/rng.h"

namespace mtc::sim::detail {
namespace {

struct Room {
  int32_t leader = -1;
  double gap_m = kNoGap;         // from a new vehicle's front at x0 to the leader's rear
  double free_start_m = kNoGap;  // free space from the lane start (for DepartLane::kFree)
};

// What a vehicle whose front is at x0 on the first lane of `route` would see ahead.
Room room_ahead(const Network& net, const Params& params, const State& s, int32_t route,
                double x0) {
  Room room;
  double dist = 0.0;  // distance from the route start to the start of the lane examined
  int32_t pos = 0;
  int32_t lane = net.route_lane(route, 0);
  while (lane >= 0 && dist <= params.lookahead_m) {
    const int32_t b = s.lane_start[lane], e = s.lane_start[lane + 1];
    if (e > b) {
      const int32_t id = s.lane_order[b];
      const double rear = dist + s.pos_m[id] - params.types[s.type[id]].length_m;
      room.leader = id;
      room.gap_m = rear - x0;
      room.free_start_m = rear;
      return room;
    }
    dist += net.lanes[lane].length_m;
    const NextLane next = next_on_route(net, route, pos);
    lane = next.lane;
    pos = next.route_pos;
  }
  return room;
}

double draw_speed_factor(const VehicleType& t, const CounterRng& rng, int64_t k, int32_t flow) {
  if (t.speed_factor_dev <= 0.0) return t.speed_factor_mean;
  // SUMO truncates speedFactor to [0.2, 2] by redrawing; four draws fail with p < 1e-40.
  double z[4];
  rng.normal4(Stream::kSpeedFactor, static_cast<uint64_t>(k), static_cast<uint32_t>(flow), z);
  for (double v : z) {
    const double f = t.speed_factor_mean + t.speed_factor_dev * v;
    if (f >= 0.2 && f <= 2.0) return f;
  }
  return std::clamp(t.speed_factor_mean, 0.2, 2.0);
}

}  // namespace

void insert_vehicles(const Network& net, const Params& params, State& s) {
  const Demand& demand = params.demand;
  if (demand.flows.empty()) return;
  const double now_s = static_cast<double>(s.step) * params.dt_s;
  const CounterRng rng(s.seed);
  int64_t backlog = 0;
  for (int32_t q = 0; q < demand.num_queues; ++q) {
    for (;;) {
      // The queue's head: the pending vehicle that became due first (ties: lower flow index).
      int32_t head = -1;
      double head_due = 0.0;
      for (int32_t f = 0; f < static_cast<int32_t>(demand.flows.size()); ++f) {
        const Flow& flow = demand.flows[f];
        if (flow.queue != q || due_count(flow, now_s) <= s.flow_inserted[f]) continue;
        const double due =
            flow.begin_s + static_cast<double>(s.flow_inserted[f]) * 3600.0 / flow.vehs_per_hour;
        if (head < 0 || due < head_due) {
          head = f;
          head_due = due;
        }
      }
      if (head < 0) break;
      const Flow& flow = demand.flows[head];
      const VehicleType& type = params.types[flow.type];

      int32_t route = demand.flow_routes[flow.routes.begin];
      if (flow.depart_lane == DepartLane::kRandom && flow.routes.count > 1) {
        const double u = rng.uniform(Stream::kDemand, static_cast<uint64_t>(s.step),
                                     static_cast<uint32_t>(head));
        const auto k = std::min(flow.routes.count - 1, static_cast<int32_t>(u * flow.routes.count));
        route = demand.flow_routes[flow.routes.begin + k];
      } else if (flow.depart_lane == DepartLane::kFree && flow.routes.count > 1) {
        double best = -1.0;
        for (int32_t k = 0; k < flow.routes.count; ++k) {
          const int32_t r = demand.flow_routes[flow.routes.begin + k];
          const double free = room_ahead(net, params, s, r, 0.0).free_start_m;
          if (free > best) {
            best = free;
            route = r;
          }
        }
      }
      const int32_t lane = net.route_lane(route, 0);
      if (s.lane_insert_step[lane] == s.step) break;  // one departure per lane per step

      // SUMO's departPos "base": the vehicle's rear at the lane start.
      const double x0 = std::min(type.length_m, net.lanes[lane].length_m);
      const Room room = room_ahead(net, params, s, route, x0);
      if (room.leader >= 0) {
        const VehicleType& lt = params.types[s.type[room.leader]];
        const double safe = safe_speed(room.gap_m, s.speed_mps[room.leader], type.safe_decel_mps2,
                                       lt.safe_decel_mps2, params.dt_s);
        if (room.gap_m < type.idm.min_gap_m || flow.depart_speed_mps > safe) break;
      }
      VehicleSpec spec;
      spec.type = flow.type;
      spec.is_rv = flow.is_rv;
      spec.route = route;
      spec.pos_m = x0;
      spec.speed_mps = flow.depart_speed_mps;
      spec.speed_factor = draw_speed_factor(type, rng, s.flow_inserted[head], head);
      const int32_t id = add_vehicle(net, s, spec);
      if (id < 0) break;  // state full: the vehicle stays in the backlog
      s.leader[id] = room.leader;
      s.gap_m[id] = room.gap_m;
      s.lane_insert_step[lane] = s.step;
      ++s.flow_inserted[head];
      ++s.inserted;
    }
  }
  for (int32_t f = 0; f < static_cast<int32_t>(demand.flows.size()); ++f) {
    backlog += due_count(demand.flows[f], now_s) - s.flow_inserted[f];
  }
  s.backlog = backlog;
}

}  // namespace mtc::sim::detail

#include "sim/step.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/driver.h"
#include "sim/rng.h"

namespace mtc::sim {
namespace {

// Phase: group active vehicles by lane, ascending position (ties by id).
// Feeding last step's order into a stable counting sort keeps each bucket nearly sorted,
// so the insertion sort touches only vehicles that crossed a lane boundary.
void index_lanes(const Network& net, State& s) {
  if (!s.index_dirty) return;
  s.index_dirty = false;
  const int32_t num_lanes = net.num_lanes();
  int32_t* start = s.lane_start.data();
  int32_t* cursor = s.lane_cursor.data();
  int32_t* seq = s.scratch.data();
  int32_t n = 0;
  for (int32_t k = 0; k < s.num_indexed; ++k) {
    const int32_t id = s.lane_order[k];
    if (s.active[id]) seq[n++] = id;
  }
  for (int32_t k = 0; k < s.num_pending; ++k) {
    const int32_t id = s.pending[k];
    if (s.active[id]) seq[n++] = id;
  }
  s.num_pending = 0;

  std::fill(start, start + num_lanes + 1, 0);
  for (int32_t k = 0; k < n; ++k) ++start[s.lane[seq[k]] + 1];
  for (int32_t l = 0; l < num_lanes; ++l) {
    start[l + 1] += start[l];
    cursor[l] = start[l];
  }
  for (int32_t k = 0; k < n; ++k) {
    const int32_t id = seq[k];
    s.lane_order[cursor[s.lane[id]]++] = id;
  }
  s.num_indexed = n;

  const double* pos = s.pos_m.data();
  int32_t* order = s.lane_order.data();
  for (int32_t l = 0; l < num_lanes; ++l) {
    for (int32_t k = start[l] + 1; k < start[l + 1]; ++k) {
      const int32_t id = order[k];
      int32_t j = k - 1;
      while (j >= start[l] &&
             (pos[order[j]] > pos[id] || (pos[order[j]] == pos[id] && order[j] > id))) {
        order[j + 1] = order[j];
        --j;
      }
      order[j + 1] = id;
    }
  }
}

// The lane after route position `route_pos` (looping routes wrap), or -1 at a route end.
struct NextLane {
  int32_t lane, route_pos;
};
inline NextLane next_on_route(const Network& net, int32_t route, int32_t route_pos) {
  const Route& r = net.routes[route];
  int32_t p = route_pos + 1;
  if (p >= r.lanes.count) {
    if (r.loop_to < 0) return {-1, -1};
    p = r.loop_to;
  }
  return {net.route_lanes[r.lanes.begin + p], p};
}

// Phase: the leader of every vehicle along its own route and the bumper-to-bumper gap.
// A collision is a negative gap; it is counted here, after the move that caused it.
void find_leaders(const Network& net, const Params& params, State& s) {
  const int32_t* order = s.lane_order.data();
  const int32_t* start = s.lane_start.data();
  int32_t collided = 0;
  for (int32_t l = 0; l < net.num_lanes(); ++l) {
    for (int32_t k = start[l]; k < start[l + 1]; ++k) {
      const int32_t id = order[k];
      int32_t leader = -1;
      double gap = kNoGap;
      if (k + 1 < start[l + 1]) {
        leader = order[k + 1];
        gap = s.pos_m[leader] - params.types[s.type[leader]].length_m - s.pos_m[id];
      } else {
        double dist = net.lanes[l].length_m - s.pos_m[id];
        NextLane next = next_on_route(net, s.route[id], s.route_pos[id]);
        while (next.lane >= 0 && dist <= params.lookahead_m) {
          if (start[next.lane + 1] > start[next.lane]) {
            leader = order[start[next.lane]];
            gap = dist + s.pos_m[leader] - params.types[s.type[leader]].length_m;
            break;
          }
          dist += net.lanes[next.lane].length_m;
          next = next_on_route(net, s.route[id], next.route_pos);
        }
      }
      s.leader[id] = leader;
      s.gap_m[id] = gap;
      if (gap < 0.0) ++collided;
    }
  }
  s.last_step_collisions = collided;
  s.collisions += collided;
}

// Phase: every vehicle's next speed. Reads only the old state (compute-then-commit
// needs no second buffer because nothing below reads speed_mps of another vehicle after
// it was written: the new speed goes to accel_mps2 first and is committed in `move`).
void choose_speeds(const Network& net, const Params& params, State& s) {
  const double dt = params.dt_s;
  const double sqrt_dt = std::sqrt(dt);
  const CounterRng rng(s.seed);
  // Noise of vehicle id at this step is word id % 4 of block (step, id / 4): a pure
  // function of (seed, step, id), drawn once per block of four vehicles.
  double noise[4] = {0, 0, 0, 0};
  int32_t noise_block = -1;
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    const VehicleType& vt = params.types[s.type[id]];
    const Lane& lane = net.lanes[s.lane[id]];
    const double v = s.speed_mps[id];
    const int32_t leader = s.leader[id];
    const double v_lead = leader >= 0 ? s.speed_mps[leader] : 0.0;
    const double max_speed = std::min(vt.max_speed_mps, s.speed_factor[id] * lane.speed_limit_mps);

    double a = 0.0;
    if (s.control[id] == static_cast<uint8_t>(Control::kAccel)) {
      a = s.command[id];
    } else {
      const double v0 = vt.v0_from_lane ? max_speed : vt.idm.v0_mps;
      a = idm_accel(vt.idm, v0, v, v_lead, s.gap_m[id], leader >= 0);
      if (vt.noise_sigma > 0.0) {
        if (id / 4 != noise_block) {
          noise_block = id / 4;
          rng.normal4(Stream::kDriverNoise, static_cast<uint64_t>(s.step),
                      static_cast<uint32_t>(noise_block), noise);
        }
        a += sqrt_dt * vt.noise_sigma * noise[id % 4];
      }
    }
    double v_next = std::max(0.0, v + a * dt);  // Euler, as SUMO's default integration
    v_next = std::min(v_next, max_speed);
    if (leader >= 0) {
      const double lead_decel = params.types[s.type[leader]].safe_decel_mps2;
      v_next = std::min(v_next, safe_speed(s.gap_m[id], v_lead, vt.safe_decel_mps2, lead_decel, dt));
    }
    // Stash the committed speed in accel_mps2 until `move` (no extra buffer needed).
    s.accel_mps2[id] = v_next;
  }
}

// Phase: commit speeds, advance positions along routes, retire vehicles at route ends.
void move(const Network& net, const Params& params, State& s) {
  const double dt = params.dt_s;
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    const double v_next = s.accel_mps2[id];
    s.accel_mps2[id] = (v_next - s.speed_mps[id]) / dt;
    s.speed_mps[id] = v_next;
    const double dx = v_next * dt;
    s.odometer_m[id] += dx;
    double pos = s.pos_m[id] + dx;
    int32_t lane = s.lane[id];
    int32_t route_pos = s.route_pos[id];
    while (pos > net.lanes[lane].length_m) {
      s.index_dirty = true;
      const NextLane next = next_on_route(net, s.route[id], route_pos);
      if (next.lane < 0) {  // front bumper passed the end of the route: the vehicle leaves
        s.active[id] = 0;
        lane = -1;
        --s.num_active;
        ++s.arrivals;
        break;
      }
      pos -= net.lanes[lane].length_m;
      lane = next.lane;
      route_pos = next.route_pos;
    }
    s.lane[id] = lane;
    s.route_pos[id] = route_pos;
    s.pos_m[id] = lane >= 0 ? pos : 0.0;
    if (lane < 0) {
      s.speed_mps[id] = 0.0;
      s.leader[id] = -1;
      s.gap_m[id] = kNoGap;
    }
  }
}

}  // namespace

void validate(const Network& net, const Params& params, const State& s) {
  if (!(params.dt_s > 0.0)) throw std::invalid_argument("dt must be > 0");
  if (!(params.lookahead_m > 0.0)) throw std::invalid_argument("lookahead must be > 0");
  if (static_cast<int32_t>(s.lane_start.size()) != net.num_lanes() + 1) {
    throw std::invalid_argument("state was made for a different network");
  }
  for (const VehicleType& t : params.types) {
    if (!(t.length_m > 0.0) || !(t.idm.accel_mps2 > 0.0) || !(t.idm.decel_mps2 > 0.0) ||
        !(t.idm.v0_mps > 0.0) || !(t.safe_decel_mps2 > 0.0) || !(t.noise_sigma >= 0.0)) {
      throw std::invalid_argument("vehicle type '" + t.name + "' has a non-positive parameter");
    }
  }
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    if (s.type[id] < 0 || s.type[id] >= static_cast<int32_t>(params.types.size())) {
      throw std::invalid_argument("vehicle " + std::to_string(id) + " has an unknown type");
    }
  }
}

void refresh(const Network& net, const Params& params, State& s) {
  s.index_dirty = true;  // positions may have been edited by hand
  index_lanes(net, s);
  const int64_t before = s.collisions;
  find_leaders(net, params, s);
  s.collisions = before;  // a refresh observes, it does not count collisions
  s.last_step_collisions = 0;
}

// The step is a fixed list of phases; each reads what the previous one wrote.
void step(const Network& net, const Params& params, State& s) {
  choose_speeds(net, params, s);  // IDM + noise or commands, capped by the safe speed
  move(net, params, s);           // Euler position update, lane changes along routes
  index_lanes(net, s);            // per-lane order for the new positions
  find_leaders(net, params, s);   // new leaders and gaps; negative gaps are collisions
  ++s.step;
}

}  // namespace mtc::sim

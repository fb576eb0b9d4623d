#include "sim/state.h"

#include <cstring>

#include "sim/fnv.h"
#include "sim/state_fields.h"

namespace mtc::sim {

State make_state(const Network& net, int32_t num_types, int32_t capacity, uint64_t seed,
                 int32_t num_flows) {
  State s;
  const auto n = static_cast<size_t>(capacity);
  for_each_vehicle_field(s, [n](auto& field, auto empty) { field.assign(n, empty); });
  s.flow_inserted.assign(static_cast<size_t>(num_flows), 0);
  s.lane_insert_step.assign(static_cast<size_t>(net.num_lanes()), -1);
  s.lane_order.assign(n, 0);
  s.scratch.assign(n, 0);
  s.lane_cursor.assign(static_cast<size_t>(net.num_lanes()), 0);
  s.lane_start.assign(static_cast<size_t>(net.num_lanes()) + 1, 0);
  s.pending.assign(n, 0);
  s.next_serial.assign(static_cast<size_t>(num_types), 0);
  s.junction_leader.assign(n, -1);
  s.junction_gap_m.assign(n, kNoGap);
  s.approach_memo.assign(n, {});
  s.seed = seed;
  return s;
}

int32_t add_vehicle(const Network& net, State& s, const VehicleSpec& spec) {
  int32_t id = -1;
  for (int32_t i = 0; i < s.capacity(); ++i) {
    if (!s.active[i]) {
      id = i;
      break;
    }
  }
  if (id < 0) return -1;
  for_each_vehicle_field(s, [id](auto& field, auto empty) { field[id] = empty; });
  s.active[id] = 1;
  s.type[id] = spec.type;
  s.is_rv[id] = spec.is_rv ? 1 : 0;
  s.route[id] = spec.route;
  s.route_pos[id] = spec.route_pos;
  s.lane[id] = net.route_lane(spec.route, spec.route_pos);
  s.pos_m[id] = spec.pos_m;
  s.speed_mps[id] = spec.speed_mps;
  s.lane_since[id] = s.step;
  s.speed_factor[id] = spec.speed_factor;
  // Serial numbers count vehicles of the same type ever added, for stable names.
  s.serial[id] = s.next_serial[spec.type]++;
  s.ordinal[id] = s.next_ordinal++;
  s.pending[s.num_pending++] = id;
  s.index_dirty = true;
  ++s.num_active;
  return id;
}

namespace {
template <class T>
void permute(std::vector<T>& v, const std::vector<int32_t>& new_id) {
  std::vector<T> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[new_id[i]] = v[i];
  v.swap(out);
}
}  // namespace

State permute_vehicles(const State& s, const std::vector<int32_t>& new_id) {
  State p = s;
  for_each_vehicle_field(p, [&new_id](auto& field, auto) { permute(field, new_id); });
  for (int32_t& l : p.leader) {
    if (l >= 0) l = new_id[l];
  }
  for (int32_t k = 0; k < p.num_indexed; ++k) p.lane_order[k] = new_id[p.lane_order[k]];
  for (int32_t k = 0; k < p.num_pending; ++k) p.pending[k] = new_id[p.pending[k]];
  p.index_dirty = true;  // rebuilt as the step would (it may skip an unchanged index)
  return p;
}

namespace {
struct Fnv {
  uint64_t h = kFnvOffsetBasis;
  void bytes(const void* p, size_t n) { h = fnv1a(p, n, h); }
  template <class T>
  void vec(const std::vector<T>& v) {
    const uint64_t n = v.size();
    bytes(&n, sizeof n);
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  template <class T>
  void scalar(const T& v) {
    bytes(&v, sizeof v);
  }
};
}  // namespace

uint64_t hash(const State& s) {
  Fnv f;
  for_each_vehicle_field(s, [&f](const auto& field, auto) { f.vec(field); });
  f.vec(s.flow_inserted);
  f.scalar(s.seed);
  f.scalar(s.step);
  f.scalar(s.collisions);
  f.scalar(s.last_step_collisions);
  f.scalar(s.arrivals);
  f.scalar(s.inserted);
  f.scalar(s.backlog);
  f.scalar(s.num_active);
  f.vec(s.next_serial);
  f.scalar(s.next_ordinal);
  return f.h;
}

}  // namespace mtc::sim

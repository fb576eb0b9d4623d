#include <algorithm>
#include <cmath>

#include "sim/phases.h"

namespace mtc::sim::detail {

// Phase: group active vehicles by lane, ascending position (ties by ordinal, not by slot,
// so that the order does not depend on where a vehicle is stored).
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
  const int64_t* ord = s.ordinal.data();
  int32_t* order = s.lane_order.data();
  for (int32_t l = 0; l < num_lanes; ++l) {
    for (int32_t k = start[l] + 1; k < start[l + 1]; ++k) {
      const int32_t id = order[k];
      int32_t j = k - 1;
      while (j >= start[l] &&
             (pos[order[j]] > pos[id] || (pos[order[j]] == pos[id] && ord[order[j]] > ord[id]))) {
        order[j + 1] = order[j];
        --j;
      }
      order[j + 1] = id;
    }
  }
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

}  // namespace mtc::sim::detail

#pragma once
// State's per-vehicle arrays, listed once: each with the value a free slot holds. make_state
// fills them with it, add_vehicle resets a slot to it before writing the vehicle, and
// permute_vehicles and hash() visit them in this order (the hash's order: golden hashes depend
// on it). A new per-vehicle field goes here and nowhere else; tests/determinism_test.cpp's
// StateLayout test fails until the State it was added to is acknowledged there.
#include <cstdint>

#include "sim/state.h"

namespace mtc::sim {

// f(std::vector<T>& field, T empty_value) for every per-vehicle array of s.
template <class S, class F>
void for_each_vehicle_field(S& s, F&& f) {
  f(s.active, uint8_t{0});
  f(s.type, int32_t{0});
  f(s.is_rv, uint8_t{0});
  f(s.serial, int32_t{0});
  f(s.ordinal, int64_t{0});
  f(s.route, int32_t{-1});
  f(s.route_pos, int32_t{0});
  f(s.lane, int32_t{-1});
  f(s.pos_m, 0.0);
  f(s.speed_mps, 0.0);
  f(s.accel_mps2, 0.0);
  f(s.odometer_m, 0.0);
  f(s.waiting_s, 0.0);
  f(s.lane_since, int64_t{0});
  f(s.speed_factor, 1.0);
  f(s.control, static_cast<uint8_t>(Control::kDriver));
  f(s.command, 0.0);
  f(s.leader, int32_t{-1});
  f(s.gap_m, kNoGap);
  f(s.stop_dist_m, kNoGap);
  f(s.speed_cap_mps, kNoGap);
}

}  // namespace mtc::sim

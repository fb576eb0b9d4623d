#include <algorithm>
#include <cmath>

#include "sim/driver.h"
#include "sim/phases.h"
#include "sim/rng.h"

namespace mtc::sim::detail {
namespace {

// The step's driver noise: the vehicle with ordinal k gets word k % 4 of block (step, k / 4),
// a pure function of (seed, step, vehicle) whatever slot it occupies. Blocks are cached, as
// a block serves four vehicles: slots are visited in id order, and once inflows reuse slots
// the four ordinals of a block sit in scattered slots. The active vehicles' ordinals span a
// window of recent insertions, so a direct-mapped cache (block index mod a power of two of
// about twice the blocks the active vehicles need, at most kMaxBlocks) keeps nearly every
// block for the whole step; a miss only draws it again. Sized by the vehicle count so that
// small networks do not pay for clearing tags they never use.
class NoiseBlocks {
 public:
  NoiseBlocks(const CounterRng& rng, int64_t step, int32_t num_active) : rng_(rng), step_(step) {
    while (mask_ + 1 < kMaxBlocks && mask_ + 1 < num_active / 2) mask_ = 2 * mask_ + 1;
    std::fill(tag_, tag_ + mask_ + 1, int64_t{-1});
  }
  double operator()(int64_t k) {
    const int64_t b = k / 4;
    const auto slot = static_cast<size_t>(b & mask_);
    if (tag_[slot] != b) {
      tag_[slot] = b;
      rng_.normal4(Stream::kDriverNoise, static_cast<uint64_t>(step_), static_cast<uint32_t>(b),
                   words_[slot]);
    }
    return words_[slot][k % 4];
  }

 private:
  static constexpr int kMaxBlocks = 128;  // 512 ordinals, 5 KB of stack
  const CounterRng& rng_;
  int64_t step_;
  int64_t mask_ = 3;  // blocks in use - 1 (a power of two, at least 4)
  int64_t tag_[kMaxBlocks];
  double words_[kMaxBlocks][4];
};

}  // namespace

// Phase: every vehicle's next speed. Reads only the old state (compute-then-commit
// needs no second buffer because nothing below reads speed_mps of another vehicle after
// it was written: the new speed goes to accel_mps2 first and is committed in `move`).
void choose_speeds(const Network& net, const Params& params, State& s) {
  const double dt = params.dt_s;
  const double sqrt_dt = std::sqrt(dt);
  const int substeps = sumo_idm_substeps(dt);
  const CounterRng rng(s.seed);
  NoiseBlocks noise(rng, s.step, s.num_active);
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    const VehicleType& vt = params.types[s.type[id]];
    const Lane& lane = net.lanes[s.lane[id]];
    const double v = s.speed_mps[id];
    const int32_t leader = s.leader[id];
    const double v_lead = leader >= 0 ? s.speed_mps[leader] : 0.0;
    double max_speed = std::min(vt.max_speed_mps, s.speed_factor[id] * lane.speed_limit_mps);
    if (s.control[id] == static_cast<uint8_t>(Control::kSpeedCap)) {
      max_speed = std::min(max_speed, std::max(0.0, s.command[id]));
    }

    const bool driven = s.control[id] != static_cast<uint8_t>(Control::kAccel);
    // The driver's desired speed (floored: a speed cap of 0 must not divide by zero).
    const double v0 =
        std::max(vt.v0_from_lane ? max_speed : std::min(vt.idm.v0_mps, max_speed), 1e-3);
    // A stop point ahead (stop line, occupied crossing) acts as a standing obstacle: the
    // driver model brakes for it like for a stopped leader, and the safe speed caps everyone.
    const double stop = s.stop_dist_m[id];
    const bool has_stop = stop < kNoGap;
    double v_next = 0.0;
    auto noise_of = [&]() { return sqrt_dt * vt.noise_sigma * noise(s.ordinal[id]); };
    // FLOW leaves vehicles on junction-internal lanes to SUMO: its IDM of the vType
    // drives them there, towards SUMO's desired speed and without FLOW's noise.
    const bool sumo_here = driven && vt.sumo_caps && lane.internal;
    if (driven && (vt.sumo_idm || sumo_here)) {
      // SUMO's IDM: sub-stepped speed update; its stop speed ignores the minimum gap and
      // falls back to the plain safe stopping speed when the IDM would not start moving.
      const IdmParams& p = sumo_here ? vt.sumo_cf : vt.idm;
      const double v0s = sumo_here ? std::max(max_speed, 1e-3) : v0;
      v_next = sumo_idm_speed(p, v0s, v, v_lead, s.gap_m[id], leader >= 0, true, dt, substeps);
      if (vt.noise_sigma > 0.0 && !sumo_here) v_next += noise_of() * dt;
      if (has_stop) {
        v_next = std::min(v_next,
                          sumo_idm_stop_speed(p, v0s, v, stop, vt.safe_decel_mps2, dt, substeps));
      }
      // The driver brakes at most by its safe deceleration (SUMO's IDM bound, here without
      // SUMO's emergency margin): followers' safe speeds assume no harder braking ahead.
      // Only the safe-speed caps below may brake harder.
      v_next = std::max(v_next, v - vt.safe_decel_mps2 * dt);
    } else {
      double a = 0.0;
      if (!driven) {
        a = s.command[id];
      } else {
        a = idm_accel(vt.idm, v0, v, v_lead, s.gap_m[id], leader >= 0);
        if (vt.noise_sigma > 0.0) a += noise_of();
      }
      if (has_stop && driven) a = std::min(a, idm_accel(vt.idm, v0, v, 0.0, stop, true));
      v_next = v + a * dt;  // Euler, as SUMO's default integration
    }
    v_next = std::max(0.0, v_next);
    v_next = std::min(v_next, max_speed);
    if (leader >= 0) {
      const double lead_decel = params.types[s.type[leader]].safe_decel_mps2;
      v_next =
          std::min(v_next, safe_speed(s.gap_m[id], v_lead, vt.safe_decel_mps2, lead_decel, dt));
    }
    if (has_stop)
      v_next = std::min(v_next, safe_speed(stop, 0.0, vt.safe_decel_mps2, vt.safe_decel_mps2, dt));
    v_next = std::min(v_next, s.speed_cap_mps[id]);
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
    s.waiting_s[id] = v_next < 0.1 ? s.waiting_s[id] + dt : 0.0;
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
    if (lane != s.lane[id]) s.lane_since[id] = s.step;  // the step in progress
    s.lane[id] = lane;
    s.route_pos[id] = route_pos;
    s.pos_m[id] = lane >= 0 ? pos : 0.0;
    if (lane < 0) {
      s.speed_mps[id] = 0.0;
      s.leader[id] = -1;
      s.gap_m[id] = kNoGap;
      s.stop_dist_m[id] = kNoGap;
      s.speed_cap_mps[id] = kNoGap;
    }
  }
}

}  // namespace mtc::sim::detail

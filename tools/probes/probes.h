#pragma once
// Hand-written RV controllers on the native engine, for bounds on what control can gain.
// Each returns the paper's metrics of one episode with the given environment seed.
#include <cstdint>

namespace mtc::probes {

struct ProbeResult {
  double mean_speed_mps = 0.0;
  int32_t ew_stopped = 0;  // intersection: east/west vehicles stopped at the end
  int64_t collisions = 0;
  double episode_return = 0.0;  // the environment's own (paper) reward, summed
  int64_t backlog = 0;          // vehicles due by the inflows but still waiting at the end
  double mean_speed_with_backlog_mps = 0.0;  // the waiting vehicles counted at speed 0
};

// Figure eight: the RV drives at full acceleration (the safe speed and crossing leaders cap
// it) except that, within `decide_m` of its next crossing, it stops `stop_m` before it while
// any vehicle is within `foe_m` of the crossing on the other approach (or on it): it lets
// the whole foe platoon through instead of alternating with it. foe_m = 0: never yields.
// yield_prob: the chance that it yields on a given approach (a coin per approach);
// noise_mps2: std of Gaussian noise added to every acceleration command (as a stochastic
// policy's exploration would); action_repeat: simulation steps per decision (the recipes'
// action.repeat; the never-yielding baseline decides every step).
ProbeResult figure_eight_yield(double radius_m, double foe_m, double decide_m, double stop_m,
                               uint64_t seed, double yield_prob = 1.0, double noise_mps2 = 0.0,
                               int action_repeat = 1);

// Figure eight: the RV's speed cap drawn anew every second (10 steps) as
// clamp(mean + std N(0, 1), -1, 1) mapped onto [0.01, 15] m/s; no feedback at all.
ProbeResult figure_eight_random_caps(double radius_m, double mean, double std, uint64_t seed);

// Intersection: each controlled RV on a north/south approach stops `stop_m` before the
// junction and holds `hold_s` seconds, then drives on; hold_s = 0: never holds. All other
// times it asks for the HV acceleration (2.6 m/s^2; the caps keep it safe).
ProbeResult intersection_hold(double stop_m, double hold_s, uint64_t seed);

// Merge: every controlled RV drives at full acceleration except within `zone_m` of a merge
// junction (the end of "left" and of "top_merge"), where it steers its speed to
// `target_mps` (opening gaps for the ramp vehicles). zone_m = 0: never slows; zone_m < 0:
// asks for zero acceleration everywhere (keeps its entry speed unless the safe speed caps it).
ProbeResult merge_slow(double inflow_vph, double ramp_vph, double zone_m, double target_mps,
                       uint64_t seed);

// Merge: every controlled RV steers its speed to `target_mps` everywhere, accelerating by at
// most `accel_cap_mps2` (the action range's bound at most; braking as the range allows). A
// gentle cap spreads the RV's speed-up from its 10 m/s entry over the highway, as the image
// policies' RVs do (results/learning/README.md, "Merge: what the image policy does").
// accel_cap_mps2 = 0: action.kind speed_cap instead, the RV's driver model (the HVs' IDM)
// with its desired speed capped at target_mps. all_hv: the same episode with the RVs HVs.
ProbeResult merge_cruise(double inflow_vph, double ramp_vph, double target_mps,
                         double accel_cap_mps2, uint64_t seed, bool all_hv = false);

// Bottleneck: every controlled RV capped at one speed for the whole episode (metering the
// inflow ahead of the zipper merges); the result's mean_speed_mps field holds the outflow
// over the paper's last 500 s (veh/h). cap_mps = 23: the lane limit, no control; cap_mps < 0:
// the all-HV baseline.
ProbeResult bottleneck_cap(double inflow_vph, double cap_mps, uint64_t seed);

// Ring (precise observation, network length fixed at length_m): the RV steers its speed to
// target_mps (as fast as the action range of +-1 m/s^2 allows; the engine's safe speed brakes
// it behind its leader), or with target_mps < 0 asks for zero acceleration throughout (keeps
// the speed the warm-up left it, braking only when the safe speed makes it). all_hv: the
// same episode with the RV an HV (the baseline).
ProbeResult ring_cruise(double length_m, double target_mps, uint64_t seed, bool all_hv = false);

}  // namespace mtc::probes

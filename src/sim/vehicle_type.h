#pragma once
// Vehicle types: geometry and the human-driver model's parameters.
#include <string>

namespace mtc::sim {

// Intelligent Driver Model (Treiber, Hennecke, Helbing 2000), in FLOW's form:
//   a = a_max [1 - (v/v0)^delta - (s*/s)^2],  s* = s0 + max(0, v T + v (v - v_lead) / (2 sqrt(a
//   b)))
struct IdmParams {
  double v0_mps = 30.0;         // desired speed
  double time_headway_s = 1.0;  // T
  double accel_mps2 = 1.0;      // a
  double decel_mps2 = 1.5;      // b (comfortable deceleration)
  double delta = 4.0;           // acceleration exponent
  double min_gap_m = 2.0;       // s0
};

struct VehicleType {
  std::string name = "human";
  double length_m = 5.0;
  double width_m = 1.8;
  IdmParams idm;
  // Std of the Gaussian acceleration noise; each step adds sqrt(dt) * N(0, sigma^2) (FLOW).
  double noise_sigma = 0.2;
  // Deceleration the safe-speed cap assumes this vehicle can brake with (SUMO vType decel).
  double safe_decel_mps2 = 4.5;
  double max_speed_mps = 30.0;
  // Desired speed is min(max speed, speed factor x lane limit); the factor is drawn per
  // vehicle from N(mean, dev) truncated to [0.2, 2] (SUMO's speedFactor/speedDev). dev 0 = fixed.
  double speed_factor_mean = 1.0;
  double speed_factor_dev = 0.0;
  // IDM v0 follows the lane limit x speed factor (SUMO-driven types) instead of idm.v0_mps.
  bool v0_from_lane = false;
  // SUMO's IDM (MSCFModel_IDM) instead of FLOW's: the speed is integrated in sub-steps of
  // at most ~0.25 s (2 at dt = 0.5, 1 at dt = 0.1) with the gap shrinking in between, and
  // stops (stop lines, blocked crossings) are approached without the minimum gap.
  bool sumo_idm = false;
  // SUMO's impatience at merges: a yielding vehicle assumes a major foe would brake by this
  // fraction of its deceleration for it, growing by waiting time / 180 s up to 1 (SUMO's
  // time-to-impatience). Used by the SUMO merge acceptance (sumo_idm types).
  double impatience = 0.0;
  // Yields at minor links (SUMO speed-mode bit 3). Occupied crossings are avoided regardless.
  bool yields = true;
  // The leader comes from SUMO's getLeader, as FLOW's IDM reads it (ring, figure eight):
  // approaching a crossing with nothing ahead up to the end of its junction lane, the
  // vehicle follows a foe on the crossing's other junction lane, superimposed on its own
  // path with the conflict points aligned, until that foe's back has left the conflict
  // area. getLeader reports gaps below the vType's minGap (sumo_cf.min_gap_m) as minGap.
  bool crossing_leaders = false;
  // FLOW's commands reach SUMO under speed mode 1 (figure eight): SUMO's own car-following
  // model (sumo_cf, the vType's IDM) caps them behind the leader, replaces mtc's
  // occupancy stop at crossings by SUMO's link-leader speed (first on the junction goes
  // first), and drives the vehicle on junction-internal lanes, where FLOW leaves it to SUMO.
  bool sumo_caps = false;
  // The vType's IDM as SUMO runs it: sumo_caps' car-following model, and the minGap of
  // crossing_leaders' gaps.
  IdmParams sumo_cf;
};

}  // namespace mtc::sim

#pragma once
// The figure eight's hand-written yielding rule (issue 13): one RV that, within decide_m of
// its next crossing, stops stop_m before it while a foe (a vehicle on the other approach
// within 30 m of the crossing, or still on it) is there, and otherwise asks for full
// acceleration (the safe speed and the crossing's leaders cap it). It lets the whole foe
// platoon through instead of alternating with it: +6.5 to +10.6 % mean speed over all-HV
// (`mtc_probe figure_eight`, results/learning/README.md). The probe drives it from the
// vehicles' positions; distillation (train.teacher_rule: crossing_yield) from the RV's ego
// view of its crossing (observation.precise_layout: ego), which holds the same inputs.

namespace mtc::env {

struct CrossingYield {
  double decide_m = 40.0;   // distance to the crossing from which the RV may yield
  double stop_m = 6.0;      // where before the crossing it stops
  double accel_mps2 = 3.0;  // the figure eight's action bound: full acceleration, full braking
};

// The rule's acceleration (m/s^2) for an RV at speed_mps, to_crossing_m before its next
// crossing, with a foe there or not: the constant deceleration that stops it stop_m before
// the crossing (full braking in the last 0.3 m), else full acceleration.
inline double crossing_yield_accel(const CrossingYield& r, double speed_mps, double to_crossing_m,
                                   bool foe) {
  if (foe && to_crossing_m < r.decide_m && to_crossing_m > r.stop_m - 2.0) {
    const double rest = to_crossing_m - r.stop_m;
    return rest > 0.3 ? -speed_mps * speed_mps / (2.0 * rest) : -r.accel_mps2;
  }
  return r.accel_mps2;
}

}  // namespace mtc::env

#pragma once
// SUMO's zipper model at zipper merges (its foe selection and speed cap), split from
// junction.cpp to keep the files small; the rest of the junction phase is there.
#include <cstdint>
#include <vector>

#include "sim/junction_ctx.h"

namespace mtc::sim::detail {

// A vehicle's approach to a zipper link as SUMO registers it (MSVehicle's link approach,
// re-derived): the speed it plans this step (accelerating, following a leader that is still
// on its lane, not yet anything beyond the link), the arrival speed (that speed extrapolated
// by accelerating, but no faster than the leader allows now), the earliest arrival with it,
// and the leave time after the link's length plus its own at the mean of arrival and leave
// speed. Times count from the start of this step.
struct Approach {
  double v = 0.0, v_arr = 0.0, v_leave = 0.0, t_arr = 0.0, t_leave = 0.0;
};

// Link approaches memoised for one junction phase. Why: every ego within zipper_range_m of
// a zipper evaluates the approach of every foe approaching the other link (zipper_speed),
// O(n^2) link_approach calls per junction, each with SUMO's IDM substeps; a foe's approach
// is the same for every ego, so it is computed once per step. An entry is reused only
// while all inputs the phase itself changes (the leader and gap, which merge and crossing
// leaders replace) and the distances are the same as when it was computed: a reuse gives
// bit-identical results to computing it again.
class ApproachMemo {
 public:
  // Starts a phase: forgets all entries (by a generation count, no clearing) and makes
  // room for `capacity` vehicles (allocating only when the capacity grows, so stepping
  // allocates only on its first step).
  void begin(int32_t capacity);
  // link_approach(c, id, to_link_m, link_m), computed at most once per input.
  Approach get(const Ctx& c, int32_t id, double to_link_m, double link_m);

 private:
  struct Entry {
    uint64_t generation = 0;
    int32_t leader = -1;
    double gap_m = 0.0, to_link_m = 0.0, link_m = 0.0;
    Approach approach;
  };
  std::vector<Entry> entries_;
  uint64_t generation_ = 0;
};

// The zipper speed cap of an ego at d0 from its link's internal lane (see zipper.cpp).
double zipper_speed(const Ctx& c, int32_t id, double d0, const Conflict& cf, double foe_range_m);

}  // namespace mtc::sim::detail

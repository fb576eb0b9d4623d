#pragma once
// A vehicle's approach to a zipper link, and the memo entry that keeps it for one junction
// phase: plain data, so that State can hold the memo as work space (state.h); zipper.cpp
// computes them.
#include <cstdint>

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

// One vehicle's memoised approach: valid while `generation` is the phase's and the
// distances are the ones it was computed for.
struct ApproachMemoEntry {
  uint64_t generation = 0;
  double to_link_m = 0.0, link_m = 0.0;
  Approach approach;
};

}  // namespace mtc::sim::detail

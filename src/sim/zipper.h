#pragma once
// SUMO's zipper model at zipper merges (its foe selection and speed cap), split from
// junction.cpp to keep the files small; the rest of the junction phase is there.
#include <cstdint>

#include "sim/junction_ctx.h"
#include "sim/zipper_approach.h"

namespace mtc::sim::detail {

// Link approaches are memoised for one junction phase, in State's work space. Why: every ego
// within zipper_range_m of a zipper evaluates the approach of every foe approaching the
// other link (zipper_speed), O(n^2) link_approach calls per junction, each with SUMO's IDM
// substeps; a foe's approach is the same for every ego, so it is computed once per step.
// Its inputs are the state before the phase (the route leader and gap, which the phase
// does not change until it commits) and the distances, which the entry records: a reuse
// gives bit-identical results to computing it again.

// Starts a phase: forgets every entry of s.approach_memo (by a generation count, no
// clearing, no allocation).
void begin_approaches(State& s);
// link_approach(c, id, to_link_m, link_m), computed at most once per phase and input.
Approach approach_of(const Ctx& c, int32_t id, double to_link_m, double link_m);

// The zipper speed cap of an ego at d0 from its link's internal lane (see zipper.cpp).
double zipper_speed(const Ctx& c, int32_t id, double d0, const Conflict& cf, double foe_range_m);

}  // namespace mtc::sim::detail

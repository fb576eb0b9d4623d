#pragma once
// The precise observations of ENVIRONMENTS.md, one layout per environment (the paper's
// point is that these must be hand-designed per environment; pixels need not be).
#include <cstdint>
#include <vector>

#include "env/config.h"
#include "env/slots.h"
#include "scenarios/scenario.h"

namespace mtc::env {

enum class PreciseKind {
  kRingHeadway,
  kRingPosition,
  kAllVehicles,
  kCrossingEgo,
  kApproaches,
  kSlotNeighbours,
  kMergeEgo,
  kLaneSegments
};

PreciseKind precise_kind(const EnvConfig& c);

// Floats per slot of the figure eight's ego layout (observation.precise_layout: ego).
inline constexpr int32_t kCrossingEgoDim = 9;
// Floats per slot of the merge's ego layout: kSlotNeighbours' 5, then 4 of the next merge.
inline constexpr int32_t kMergeEgoDim = 9;

// Number of floats of the precise observation (figure eight: 2 per initial vehicle).
int32_t precise_dim(PreciseKind kind, const EnvConfig& c, const scenarios::Scenario& sc);

// The range each of the precise_dim floats can take (lo, hi: precise_dim floats each): the
// observation space a Gymnasium wrapper declares. Bounds follow from the layouts below, the
// fastest vehicle type (speeds never exceed a type's max_speed_mps), lane lengths and the
// vehicle capacity; a crash can make a gap negative, so gaps may reach minus their scale.
void precise_bounds(PreciseKind kind, const EnvConfig& c, const scenarios::Scenario& sc, float* lo,
                    float* hi);

struct PreciseScratch {
  std::vector<int32_t> follower;  // (capacity) nearest follower of each vehicle, -1 none
  std::vector<double> follower_gap;
};

// Writes precise_dim floats. outflow_vph: the outflow over the observation's window.
void precise_observation(PreciseKind kind, const EnvConfig& c, const scenarios::Scenario& sc,
                         const sim::State& s, const RvSlots& slots, double outflow_vph,
                         PreciseScratch& scratch, float* out);

}  // namespace mtc::env

#pragma once
// The mutable simulation state: a value type, structure of arrays, vehicle ids are indices.
//
// Copying a State is a snapshot; hash() of two states is equal iff every field is
// bit-identical, which is how determinism is tested (work space excepted: the step
// rebuilds it before reading it). Arrays have shape (capacity); a slot is in use iff
// active[i]. Capacity is fixed when the state is made, so stepping never allocates.
#include <cstdint>
#include <limits>
#include <vector>

#include "sim/network.h"
#include "sim/zipper_approach.h"

namespace mtc::sim {

// Who decides a vehicle's acceleration this step.
enum class Control : uint8_t {
  kDriver = 0,    // the human-driver model of its type (IDM + noise)
  kAccel = 1,     // command[i] is an acceleration in m/s^2 (already clipped by the caller)
  kSpeedCap = 2,  // the driver model drives, with its top speed capped at command[i] m/s
                  // (the bottleneck's action: SUMO setMaxSpeed in the reference)
};

inline constexpr double kNoGap = std::numeric_limits<double>::infinity();

struct State {
  // --- per vehicle, shape (capacity) ---
  std::vector<uint8_t> active;
  std::vector<int32_t> type;    // index into Params::types
  std::vector<uint8_t> is_rv;   // robot vehicle (may still be driven by the driver model)
  std::vector<int32_t> serial;  // k in the vehicle name "<type name>_<k>"
  // The k-th vehicle ever added to this state (from 0): its identity wherever a rule needs
  // one (driver noise, ties), so that results do not depend on the slot it occupies.
  std::vector<int64_t> ordinal;
  std::vector<int32_t> route;      // index into Network::routes
  std::vector<int32_t> route_pos;  // index of the current lane within the route
  std::vector<int32_t> lane;       // current lane (= route lane at route_pos), -1 if inactive
  std::vector<double> pos_m;       // front bumper, distance from the lane start
  std::vector<double> speed_mps;
  std::vector<double> accel_mps2;    // realised acceleration of the last step
  std::vector<double> odometer_m;    // distance driven since insertion
  std::vector<double> waiting_s;     // time at < 0.1 m/s since last moving (SUMO's waiting time)
  std::vector<int64_t> lane_since;   // step at which the front entered the current lane
  std::vector<double> speed_factor;  // multiplies the lane limit for the desired speed
  std::vector<uint8_t> control;      // Control
  std::vector<double> command;       // acceleration command (m/s^2) when control == kAccel
  // Derived after every step (and by refresh): the vehicle ahead on the route and the
  // bumper-to-bumper gap to it; leader -1 and gap kNoGap when none within the lookahead.
  std::vector<int32_t> leader;
  std::vector<double> gap_m;
  // Derived by the junction phase: distance from the front bumper to the point the vehicle
  // must stop before (a stop line when yielding, an occupied crossing); kNoGap if none.
  std::vector<double> stop_dist_m;
  // Derived by the junction phase: a speed cap (m/s) from zipper foes still on their
  // approach (SUMO-style anticipation, see junction.cpp); kNoGap if none.
  std::vector<double> speed_cap_mps;

  // --- scalars ---
  uint64_t seed = 0;       // keys every random stream of this environment
  int64_t step = 0;        // steps taken since the state was made
  int64_t collisions = 0;  // cumulative (vehicle, step) pairs with a negative gap
  int32_t last_step_collisions = 0;
  int64_t arrivals = 0;  // vehicles that reached the end of their route
  int64_t inserted = 0;  // vehicles put into the network by inflows (not initial ones)
  int64_t backlog = 0;   // vehicles due by their inflow but not inserted yet
  int32_t num_active = 0;
  std::vector<int64_t> flow_inserted;  // (num_flows) vehicles each flow has inserted

  // --- lane index (derived): active vehicle ids grouped by lane, ascending position ---
  std::vector<int32_t> lane_order;  // (capacity), first num_indexed entries valid
  int32_t num_indexed = 0;
  std::vector<int32_t> scratch;      // (capacity) work space of the index
  std::vector<int32_t> lane_cursor;  // (num_lanes) work space of the index
  // Set when a vehicle entered, left or changed lane since the last index. Without that,
  // no vehicle can pass another within a lane (the safe speed forbids it), so the order
  // of the last index still holds and the rebuild is skipped.
  bool index_dirty = true;
  std::vector<int32_t> lane_start;  // (num_lanes + 1) bucket offsets into lane_order
  std::vector<int32_t> pending;  // (capacity) ids inserted since the last index, first num_pending
  int32_t num_pending = 0;
  std::vector<int32_t> next_serial;       // (num_types) serial the next vehicle of each type gets
  int64_t next_ordinal = 0;               // ordinal the next vehicle gets
  std::vector<int64_t> lane_insert_step;  // (num_lanes) last step a vehicle was inserted there

  // --- work space of the junction phase (not part of the value: hash() skips it) ---
  // The phase reads leader/gap_m as find_leaders left them, for every vehicle, and writes
  // each vehicle's result here; its end commits them to leader/gap_m. So no vehicle sees
  // another's junction leader, whatever order the phase visits them in.
  std::vector<int32_t> junction_leader;  // (capacity)
  std::vector<double> junction_gap_m;    // (capacity)
  // (capacity) zipper link approaches of the current phase (zipper.h), valid while their
  // generation is approach_generation; sized here so that stepping never allocates.
  std::vector<detail::ApproachMemoEntry> approach_memo;
  uint64_t approach_generation = 0;

  int32_t capacity() const { return static_cast<int32_t>(active.size()); }
};

// Makes an empty state with room for `capacity` vehicles on `net`.
State make_state(const Network& net, int32_t num_types, int32_t capacity, uint64_t seed,
                 int32_t num_flows = 0);

struct VehicleSpec {
  int32_t type = 0;
  bool is_rv = false;
  int32_t route = 0;
  int32_t route_pos = 0;
  double pos_m = 0.0;
  double speed_mps = 0.0;
  double speed_factor = 1.0;
};

// Puts a vehicle into the lowest free slot; returns its id, or -1 if the state is full.
// Call refresh() (or step) before reading leader/gap.
int32_t add_vehicle(const Network& net, State& s, const VehicleSpec& spec);

// The same state with every vehicle moved from slot i to slot new_id[i] (a permutation of
// 0..capacity-1): per-vehicle arrays, leader ids, the lane index and pending insertions.
// Stepping both must give every vehicle the same trajectory (tests/order_test.cpp): no
// phase may depend on the order in which it visits vehicles.
State permute_vehicles(const State& s, const std::vector<int32_t>& new_id);

// FNV-1a over every field: equal hashes <=> bit-identical states (for determinism tests).
uint64_t hash(const State& s);

}  // namespace mtc::sim

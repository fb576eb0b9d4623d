#pragma once
// Helpers shared by the scenario builders: vehicle types and polyline geometry.
#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "sim/network.h"
#include "sim/vehicle_type.h"

namespace mtc::scenarios {

// The IDM parameters SUMO's vTypes get from FLOW's SumoCarFollowingParams defaults
// (accel 2.6, decel 4.5, tau 1, minGap 2.5, IDM exponent 4).
inline constexpr sim::IdmParams kSumoDefaultIdm{.v0_mps = 30.0,
                                                .time_headway_s = 1.0,
                                                .accel_mps2 = 2.6,
                                                .decel_mps2 = 4.5,
                                                .delta = 4.0,
                                                .min_gap_m = 2.5};

// SUMO's IDM with FLOW's SumoCarFollowingParams defaults (accel 2.6, decel 4.5, tau 1,
// minGap 2.5, maxSpeed 30, speedDev 0.1): the HVs of intersection, merge and bottleneck.
// The desired speed follows the lane limit times the vehicle's speed factor.
sim::VehicleType sumo_idm_type(std::string name, double length_m, double noise_sigma);

// Points on a circle of radius r centred at c from angle a0 to a1 (radians), inclusive.
std::vector<sim::Vec2> arc(sim::Vec2 c, double r, double a0, double a1, int points);

// Lane-internal junction lanes as netconvert builds them between two edges of a plain node.
inline constexpr double kShortJunctionM = 0.1;

}  // namespace mtc::scenarios

namespace mtc::scenarios {

// Vehicle slots for a network packed with vehicles at `spacing_m` (length + gap), plus a margin.
int32_t capacity_for(const sim::Network& net, double spacing_m);

// Validates the scenario and derives the initial leaders/junction state (every builder ends so).
void finish(Scenario& sc);

// Speed factor of the k-th initial vehicle: N(mean, dev) truncated to [0.2, 2] like the
// inflow vehicles', from the scenario stream of the seed.
double initial_speed_factor(const sim::VehicleType& t, uint64_t seed, int k);

}  // namespace mtc::scenarios

#include "scenarios/common.h"

#include <cmath>

#include "sim/step.h"

namespace mtc::scenarios {

sim::VehicleType sumo_idm_type(std::string name, double length_m, double noise_sigma) {
  sim::VehicleType t;
  t.name = std::move(name);
  t.length_m = length_m;
  t.width_m = 1.8;
  t.idm = kSumoDefaultIdm;
  t.noise_sigma = noise_sigma;
  t.safe_decel_mps2 = 4.5;
  t.max_speed_mps = 30.0;
  t.speed_factor_mean = 1.0;
  t.speed_factor_dev = 0.1;
  t.v0_from_lane = true;
  t.sumo_idm = true;
  t.impatience = 0.5;
  return t;
}

std::vector<sim::Vec2> arc(sim::Vec2 c, double r, double a0, double a1, int points) {
  std::vector<sim::Vec2> p;
  for (int k = 0; k < points; ++k) {
    const double a = a0 + (a1 - a0) * k / (points - 1);
    p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return p;
}

}  // namespace mtc::scenarios

#include <algorithm>

#include "sim/rng.h"

namespace mtc::scenarios {

double initial_speed_factor(const sim::VehicleType& t, uint64_t seed, int k) {
  if (t.speed_factor_dev <= 0.0) return t.speed_factor_mean;
  double z[4];
  sim::CounterRng(seed).normal4(sim::Stream::kScenario, static_cast<uint64_t>(k), 0, z);
  for (double v : z) {
    const double f = t.speed_factor_mean + t.speed_factor_dev * v;
    if (f >= 0.2 && f <= 2.0) return f;
  }
  return std::clamp(t.speed_factor_mean, 0.2, 2.0);
}

}  // namespace mtc::scenarios

namespace mtc::scenarios {

int32_t capacity_for(const sim::Network& net, double spacing_m) {
  double total = 0.0;
  for (const sim::Lane& l : net.lanes) total += l.length_m;
  return static_cast<int32_t>(total / spacing_m) + 16;
}

void finish(Scenario& sc) {
  sim::validate(sc.network, sc.params, sc.initial);
  sim::refresh(sc.network, sc.params, sc.initial);
}

}  // namespace mtc::scenarios

#include "scenarios/ring.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/common.h"

namespace mtc::scenarios {

sim::VehicleType ring_human_type(double noise_sigma) {
  sim::VehicleType t;
  t.name = "human";
  t.length_m = 5.0;
  t.idm = {.v0_mps = 30.0,
           .time_headway_s = 1.0,
           .accel_mps2 = 1.0,
           .decel_mps2 = 1.5,
           .delta = 4.0,
           .min_gap_m = 2.0};
  t.noise_sigma = noise_sigma;
  t.safe_decel_mps2 = 4.5;  // SUMO's default vType decel (FLOW leaves it unset for the ring)
  t.max_speed_mps = 30.0;
  return t;
}

sim::VehicleType ring_robot_type(double noise_sigma, RvWarmup warmup) {
  sim::VehicleType t = ring_human_type(noise_sigma);
  t.name = "rl";
  if (warmup == RvWarmup::kReferenceSumoIdm) {
    // FLOW leaves the RV to SUMO's car following: IDM with SumoCarFollowingParams defaults.
    t.idm = kSumoDefaultIdm;
    t.noise_sigma = 0.0;
  }
  return t;
}

Scenario build_ring(const RingDef& def, uint64_t seed) {
  const int32_t n = def.num_hv + def.num_rv;
  if (!(def.length_m > 0.0)) throw std::invalid_argument("ring length must be > 0");
  if (def.num_hv < 0 || def.num_rv < 0 || n == 0) {
    throw std::invalid_argument("ring needs at least one vehicle");
  }
  if (def.length_m / n <= 5.0) {
    throw std::invalid_argument("ring of " + std::to_string(def.length_m) + " m cannot hold " +
                                std::to_string(n) + " vehicles of 5 m");
  }
  if (def.arc_points < 2) throw std::invalid_argument("ring arc_points must be >= 2");
  if (def.junction_length_m < 0.0) throw std::invalid_argument("junction length must be >= 0");

  const double r = def.length_m / (2.0 * std::numbers::pi);
  const double quarter = def.length_m / 4.0;
  // Nodes in driving order (counter-clockwise), each edge runs from node k to node k+1.
  const char* edge_names[4] = {"bottom", "right", "top", "left"};
  const char* node_names[4] = {"right", "top", "left", "bottom"};  // node at each edge's end

  sim::NetworkBuilder b;
  std::vector<int32_t> route;
  for (int e = 0; e < 4; ++e) {
    const double a0 = -std::numbers::pi / 2.0 + e * std::numbers::pi / 2.0;
    std::vector<sim::Vec2> arc;
    for (int32_t k = 0; k < def.arc_points; ++k) {
      const double a = a0 + (std::numbers::pi / 2.0) * k / (def.arc_points - 1);
      arc.push_back({r * std::cos(a), r * std::sin(a)});
    }
    route.push_back(b.add_lane(edge_names[e], 0, quarter, def.speed_limit_mps, arc));
    if (def.junction_length_m > 0.0) {
      // A short straight piece along the tangent at the node (direction of travel).
      const double a1 = a0 + std::numbers::pi / 2.0;
      const sim::Vec2 p{r * std::cos(a1), r * std::sin(a1)};
      const sim::Vec2 t{-std::sin(a1), std::cos(a1)};
      const double len = def.junction_length_m;
      route.push_back(b.add_lane(std::string(":") + node_names[e] + "_0", 0, len,
                                 def.speed_limit_mps, {p, {p.x + len * t.x, p.y + len * t.y}},
                                 /*internal=*/true));
    }
  }
  for (size_t k = 0; k < route.size(); ++k) b.connect(route[k], route[(k + 1) % route.size()]);
  b.add_route("ring", route, /*loop_to=*/0);

  Scenario sc;
  sc.name = "ring";
  sc.network = b.build();
  sc.params.dt_s = def.dt_s;
  sc.params.types = {ring_human_type(def.hv_noise), ring_robot_type(def.hv_noise, def.rv_warmup)};
  sc.warmup_steps = def.warmup_steps;
  sc.horizon_steps = def.horizon_steps;
  sc.paper_metric = "mean_speed";
  sc.speed_window_s = 100.0;
  sc.outflow_window_s = 100.0;
  sc.loop_length_m = sc.network.routes[0].loop_length_m;
  sc.initial = sim::make_state(sc.network, 2, n, seed);

  // Uniform spacing L/n over the normal edges (FLOW's "uniform" initial config).
  const int32_t lanes_per_edge = def.junction_length_m > 0.0 ? 2 : 1;
  for (int32_t k = 0; k < n; ++k) {
    const double x = k * def.length_m / n;
    const int32_t edge = std::min(3, static_cast<int32_t>(x / quarter));
    sim::VehicleSpec spec;
    spec.type = k < def.num_hv ? 0 : 1;
    spec.is_rv = k >= def.num_hv && !def.all_hv;
    spec.route = 0;
    spec.route_pos = edge * lanes_per_edge;
    spec.pos_m = x - edge * quarter;
    sim::add_vehicle(sc.network, sc.initial, spec);
  }
  sim::validate(sc.network, sc.params, sc.initial);
  sim::refresh(sc.network, sc.params, sc.initial);
  return sc;
}

}  // namespace mtc::scenarios

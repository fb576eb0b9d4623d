#include "scenarios/figure_eight.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "scenarios/common.h"
#include "scenarios/ring.h"

namespace mtc::scenarios {

namespace {

// The two loops, their crossing and the closed route; returns the route's lanes in
// driving order.
std::vector<int32_t> figure_eight_network(const FigureEightDef& def, sim::NetworkBuilder& b) {
  const double r = def.radius_m;
  const double j = def.crossing_length_m / 2.0;
  const double v = def.speed_limit_mps;
  const double pi = std::numbers::pi;
  const double arc_len = 1.5 * pi * r;
  // Driving order of the closed route; edge lengths are FLOW's explicit ones.
  const int32_t bottom = b.add_lane("bottom", 0, r, v, {{0, -r}, {0, -j}});
  const int32_t c_ns =
      b.add_lane(":center_0", 0, def.crossing_length_m, v, {{0, -j}, {0, j}}, true);
  const int32_t top = b.add_lane("top", 0, r, v, {{0, j}, {0, r}});
  const int32_t j_top = b.add_lane(":top_0", 0, kShortJunctionM, v, {{0, r}, {0, r + 0.1}}, true);
  // upper_ring: centred (r, r), clockwise from (0, r) over the top down to (r, 0).
  const int32_t upper =
      b.add_lane("upper_ring", 0, arc_len, v, arc({r, r}, r, pi, -pi / 2.0, def.arc_points));
  const int32_t j_right =
      b.add_lane(":right_0", 0, kShortJunctionM, v, {{r, 0}, {r - 0.1, 0}}, true);
  const int32_t right = b.add_lane("right", 0, r, v, {{r, 0}, {j, 0}});
  const int32_t c_ew =
      b.add_lane(":center_1", 0, def.crossing_length_m, v, {{j, 0}, {-j, 0}}, true);
  const int32_t left = b.add_lane("left", 0, r, v, {{-j, 0}, {-r, 0}});
  const int32_t j_left =
      b.add_lane(":left_0", 0, kShortJunctionM, v, {{-r, 0}, {-r - 0.1, 0}}, true);
  // lower_ring: centred (-r, -r), counter-clockwise from (-r, 0) round to (0, -r).
  const int32_t lower =
      b.add_lane("lower_ring", 0, arc_len, v, arc({-r, -r}, r, pi / 2.0, 2.0 * pi, def.arc_points));
  const int32_t j_bottom =
      b.add_lane(":bottom_0", 0, kShortJunctionM, v, {{0, -r}, {0.1, -r}}, true);

  const std::vector<int32_t> loop = {bottom, c_ns, top,  j_top,  upper, j_right,
                                     right,  c_ew, left, j_left, lower, j_bottom};
  // Northbound (edge priority 78) is major, westbound (46) minor, as netconvert decides.
  const int32_t major = b.connect(bottom, c_ns, sim::LinkRule::kMajor);
  const int32_t minor = b.connect(right, c_ew, sim::LinkRule::kMinor);
  for (size_t k = 0; k < loop.size(); ++k) {
    if (loop[k] == bottom || loop[k] == right) continue;
    b.connect(loop[k], loop[(k + 1) % loop.size()]);
  }
  // The two crossing lanes meet half way; the area is a lane width plus a car width long.
  const double half_area = 1.6 + 0.9;
  b.add_crossing(major, minor, j, j, half_area, half_area);
  b.add_route("figure_eight", loop, /*loop_to=*/0);
  // The centre node's junction area (netconvert radius 3.1 m): a square around the crossing.
  b.add_junction_shape(
      {{-j, -1.6}, {-1.6, -j}, {1.6, -j}, {j, -1.6}, {j, 1.6}, {1.6, j}, {-1.6, j}, {-j, 1.6}});
  return loop;
}

// The HV and RV types as FLOW drives them here.
std::vector<sim::VehicleType> figure_eight_types(const FigureEightDef& def) {
  sim::VehicleType hv = ring_human_type(def.hv_noise);
  hv.safe_decel_mps2 = 1.5;  // the reference's SUMO decel for these HVs
  sim::VehicleType rv = ring_robot_type(def.hv_noise, RvWarmup::kHuman);
  // Speed mode 1 (safe speed only): nobody yields by right of way; FLOW's IDM sees a foe on
  // the crossing as SUMO's getLeader reports it, SUMO's IDM of the vType (accel 2.6, the
  // type's decel, minGap 2.5) caps the commands, orders the crossing first come first
  // served and drives on the junction lanes. Against SUMO 1.15 this takes the sweep's mean
  // speed from -16.6..+12.4 % to -0.2..-0.4 % (docs/dynamics.md).
  for (sim::VehicleType* t : {&hv, &rv}) {
    t->yields = false;
    t->crossing_leaders = true;
    t->sumo_caps = true;
    t->sumo_cf = kSumoDefaultIdm;
    t->sumo_cf.decel_mps2 = t->safe_decel_mps2;
  }
  return {hv, rv};
}

// n vehicles at uniform spacing over the normal lanes, in driving order from the start of
// "bottom" (the last num_rv are the RVs).
void place_vehicles(const FigureEightDef& def, const std::vector<int32_t>& loop, int32_t n,
                    double normal_length, Scenario& sc) {
  std::vector<int32_t> normal_pos;  // route positions of non-internal lanes
  for (int32_t k = 0; k < static_cast<int32_t>(loop.size()); ++k) {
    if (!sc.network.lanes[loop[k]].internal) normal_pos.push_back(k);
  }
  for (int32_t k = 0; k < n; ++k) {
    double x = k * normal_length / n;
    int32_t p = 0;
    for (int32_t rp : normal_pos) {
      const double len = sc.network.lanes[loop[rp]].length_m;
      if (x < len) {
        p = rp;
        break;
      }
      x -= len;
    }
    sim::VehicleSpec spec;
    const bool is_rv = k >= def.num_hv && !def.all_hv;
    spec.type = is_rv ? 1 : 0;
    spec.is_rv = is_rv;
    spec.route = 0;
    spec.route_pos = p;
    spec.pos_m = x;
    sim::add_vehicle(sc.network, sc.initial, spec);
  }
}

}  // namespace

Scenario build_figure_eight(const FigureEightDef& def, uint64_t seed) {
  const double r = def.radius_m;
  const double j = def.crossing_length_m / 2.0;
  const int32_t n = def.num_hv + def.num_rv;
  if (!(r > j + 1.0)) throw std::invalid_argument("figure eight radius must exceed the junction");
  if (n <= 0) throw std::invalid_argument("figure eight needs at least one vehicle");
  const double normal_length = 4.0 * r + 1.5 * std::numbers::pi * r * 2.0;
  if (normal_length / n <= 5.0) {
    throw std::invalid_argument("figure eight of radius " + std::to_string(r) + " m cannot hold " +
                                std::to_string(n) + " vehicles");
  }
  sim::NetworkBuilder b;
  const std::vector<int32_t> loop = figure_eight_network(def, b);
  Scenario sc;
  sc.name = "figure_eight";
  sc.network = b.build();
  sc.params.dt_s = def.dt_s;
  // FLOW drives these vehicles with speed mode 1, under which SUMO's minor-road crawl does
  // not apply.
  sc.params.minor_visibility_m = 0.0;
  sc.params.types = figure_eight_types(def);
  sc.warmup_steps = def.warmup_steps;
  sc.horizon_steps = def.horizon_steps;
  sc.paper_metric = "mean_speed";
  sc.speed_window_s = def.horizon_steps * def.dt_s;
  sc.outflow_window_s = def.horizon_steps * def.dt_s;
  sc.loop_length_m = sc.network.routes[0].loop_length_m;
  sc.initial = sim::make_state(sc.network, 2, n, seed);

  place_vehicles(def, loop, n, normal_length, sc);
  finish(sc);
  return sc;
}

}  // namespace mtc::scenarios

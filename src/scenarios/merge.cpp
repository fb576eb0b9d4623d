#include "scenarios/merge.h"

#include <stdexcept>

#include "scenarios/common.h"

namespace mtc::scenarios {

namespace {

struct MergeRoutes {
  int32_t highway, top, bottom;
};

// The lanes, links and merges; the three routes.
MergeRoutes merge_network(const MergeDef& def, sim::NetworkBuilder& b) {
  const double v = def.speed_limit_mps;
  const double c45 = 0.70710678118654752;
  // Highway along y = 0; junctions of radius 10 around x = 150 and x = 350 (netconvert
  // gives 24.5 m internal lanes for the highway, 23.3 m for the ramps).
  const int32_t inflow_hw = b.add_lane("inflow_highway", 0, 100, v, {{-100, 0}, {0, 0}});
  const int32_t j_left = b.add_lane(":left_0", 0, kShortJunctionM, v, {{0, 0}, {0.1, 0}}, true);
  const int32_t left = b.add_lane("left", 0, 150, v, {{0.1, 0}, {137.75, 0}});
  const int32_t j_top_hw = b.add_lane(":top_merge_0", 0, 24.5, v, {{137.75, 0}, {162.25, 0}}, true);
  const int32_t top_merge = b.add_lane("top_merge", 0, 200, v, {{162.25, 0}, {337.75, 0}});
  const int32_t j_center_hw = b.add_lane(":center_0", 0, 24.5, v, {{337.75, 0}, {362.25, 0}}, true);
  const int32_t center = b.add_lane("center", 0, 100, v, {{362.25, 0}, {450, 0}});
  // Top ramp from the north-west, bottom ramp from the south-west, both at 45 degrees.
  const sim::Vec2 top_start{150 - 150 * c45, 150 * c45}, top_node{150 - 50 * c45, 50 * c45};
  const int32_t inflow_top = b.add_lane("inflow_merge_top", 0, 100, v, {top_start, top_node});
  const int32_t j_top = b.add_lane(":top_0", 0, kShortJunctionM, v,
                                   {top_node, {top_node.x + 0.07, top_node.y - 0.07}}, true);
  const int32_t top = b.add_lane("top", 0, 50, v, {top_node, {150 - 10 * c45, 10 * c45}});
  // netconvert limits the ramps' curved internal lanes to 15.77 m/s.
  const double v_curve = 15.77;
  const int32_t j_top_ramp =
      b.add_lane(":top_merge_1", 0, 23.3, v_curve,
                 {{150 - 10 * c45, 10 * c45}, {150, 1.5}, {162.25, 0}}, true);
  const sim::Vec2 bot_start{350 - 150 * c45, -150 * c45}, bot_node{350 - 50 * c45, -50 * c45};
  const int32_t inflow_bot = b.add_lane("inflow_merge_bottom", 0, 100, v, {bot_start, bot_node});
  const int32_t j_bot = b.add_lane(":bottom_0", 0, kShortJunctionM, v,
                                   {bot_node, {bot_node.x + 0.07, bot_node.y + 0.07}}, true);
  const int32_t bottom = b.add_lane("bottom", 0, 50, v, {bot_node, {350 - 10 * c45, -10 * c45}});
  const int32_t j_center_ramp = b.add_lane(
      ":center_1", 0, 23.3, v_curve, {{350 - 10 * c45, -10 * c45}, {350, -1.5}, {362.25, 0}}, true);

  b.connect(inflow_hw, j_left);
  b.connect(j_left, left);
  const int32_t hw_at_top = b.connect(left, j_top_hw, sim::LinkRule::kMajor);
  b.connect(j_top_hw, top_merge);
  const int32_t hw_at_center = b.connect(top_merge, j_center_hw, sim::LinkRule::kMinor);
  b.connect(j_center_hw, center);
  b.connect(inflow_top, j_top);
  b.connect(j_top, top);
  const int32_t ramp_at_top = b.connect(top, j_top_ramp, sim::LinkRule::kMinor);
  // netconvert splits the top ramp's connection at an internal junction 12.81 of its 23.27 m
  // (SUMO's lanes :top_merge_1_0 and :top_merge_2_0): ramp vehicles queue up to there.
  b.set_wait(ramp_at_top, 23.3 * 12.81 / 23.27);
  b.connect(j_top_ramp, top_merge);
  b.connect(inflow_bot, j_bot);
  b.connect(j_bot, bottom);
  const int32_t ramp_at_center = b.connect(bottom, j_center_ramp, sim::LinkRule::kMajor);
  b.connect(j_center_ramp, center);
  b.add_merge(hw_at_top, ramp_at_top);
  b.add_merge(hw_at_center, ramp_at_center);

  const int32_t r_hw =
      b.add_route("highway", {inflow_hw, j_left, left, j_top_hw, top_merge, j_center_hw, center});
  std::vector<int32_t> top_route = {inflow_top, j_top, top, j_top_ramp, top_merge};
  if (!def.top_ramp_leaves_early) top_route.insert(top_route.end(), {j_center_hw, center});
  const int32_t r_top = b.add_route("top_ramp", top_route);
  const int32_t r_bot =
      b.add_route("bottom_ramp", {inflow_bot, j_bot, bottom, j_center_ramp, center});
  return {r_hw, r_top, r_bot};
}

// The highway flow (HVs and RVs) and the two ramps' HV flows, one insertion queue each.
void merge_demand(const MergeDef& def, const MergeRoutes& r, sim::Demand& d) {
  const int32_t r_hw = r.highway, r_top = r.top, r_bot = r.bottom;
  // all_hv keeps the RV flow (and so the departure times) but drives it with HVs.
  const double rv_rate = def.rv_share * def.highway_inflow_vph;
  sim::Flow f;
  f.queue = 0;
  f.depart_lane = sim::DepartLane::kRandom;
  f.depart_speed_mps = def.highway_depart_speed_mps;
  f.name = "highway_human";
  f.vehs_per_hour = def.highway_inflow_vph - rv_rate;
  d.add_flow(f, {r_hw});
  if (rv_rate > 0.0) {
    f.name = "highway_rl";
    f.type = def.all_hv ? 0 : 1;
    f.is_rv = !def.all_hv;
    f.vehs_per_hour = rv_rate;
    d.add_flow(f, {r_hw});
  }
  f = sim::Flow{};
  f.depart_lane = sim::DepartLane::kFree;
  f.depart_speed_mps = def.ramp_depart_speed_mps;
  f.vehs_per_hour = def.ramp_inflow_vph;
  f.queue = 1;
  f.name = "bottom_ramp_human";
  d.add_flow(f, {r_bot});
  f.queue = 2;
  f.name = "top_ramp_human";
  d.add_flow(f, {r_top});
}

}  // namespace

Scenario build_merge(const MergeDef& def, uint64_t seed) {
  if (!(def.highway_inflow_vph >= 0.0) || !(def.ramp_inflow_vph >= 0.0)) {
    throw std::invalid_argument("merge inflows must be >= 0");
  }
  sim::NetworkBuilder b;
  const MergeRoutes routes = merge_network(def, b);
  const int32_t r_hw = routes.highway, r_top = routes.top, r_bot = routes.bottom;
  Scenario sc;
  sc.name = "merge";
  sc.network = b.build();
  sc.params.dt_s = def.dt_s;
  sim::VehicleType hv = sumo_idm_type("human", 5.0, def.hv_noise);
  sim::VehicleType rv = hv;
  rv.name = "rl";
  sc.params.types = {hv, rv};
  sim::Demand& d = sc.params.demand;
  merge_demand(def, routes, d);

  sc.warmup_steps = def.warmup_steps;
  sc.horizon_steps = def.horizon_steps;
  sc.paper_metric = "mean_speed";
  sc.speed_window_s = def.horizon_steps * def.dt_s;
  sc.outflow_window_s = def.horizon_steps * def.dt_s;
  const int32_t capacity = capacity_for(sc.network, 7.5);
  sc.initial = sim::make_state(sc.network, 2, capacity, seed, static_cast<int32_t>(d.flows.size()));
  // Five initial HVs at rest where FLOW's uniform placement puts them (approximately).
  const struct {
    int32_t route, route_pos;
    double pos;
  } init[5] = {{r_hw, 0, 5.0}, {r_hw, 2, 70.0}, {r_hw, 4, 67.0}, {r_top, 2, 37.0}, {r_bot, 2, 7.0}};
  for (int k = 0; k < 5; ++k) {
    sim::VehicleSpec spec;
    spec.route = init[k].route;
    spec.route_pos = init[k].route_pos;
    spec.pos_m = init[k].pos;
    spec.speed_factor = initial_speed_factor(hv, seed, k);
    sim::add_vehicle(sc.network, sc.initial, spec);
  }
  finish(sc);
  return sc;
}

}  // namespace mtc::scenarios

// The four networks against the reference tables, and their traffic invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/bottleneck.h"
#include "scenarios/bottleneck_bound.h"
#include "scenarios/build.h"
#include "scenarios/figure_eight.h"
#include "scenarios/intersection.h"
#include "scenarios/merge.h"
#include "sim/demand.h"
#include "sim/step.h"

namespace mtc {
namespace {

using scenarios::Scenario;

// (edge id) -> (lane count, length of lane 0)
std::map<std::string, std::pair<int, double>> edges_of(const sim::Network& net) {
  std::map<std::string, std::pair<int, double>> e;
  for (const sim::Lane& l : net.lanes) {
    auto& entry = e[l.edge_id];
    entry.first = std::max(entry.first, l.lane_number + 1);
    if (l.lane_number == 0) entry.second = l.length_m;
  }
  return e;
}

std::vector<std::string> route_edges(const sim::Network& net, int32_t route) {
  std::vector<std::string> out;
  for (int32_t k = 0; k < net.routes[route].lanes.count; ++k) {
    out.push_back(net.lanes[net.route_lane(route, k)].edge_id);
  }
  return out;
}

TEST(FigureEightNetwork, MatchesTheReference) {
  for (double r : {18.0, 25.0, 32.0}) {
    scenarios::FigureEightDef def;
    def.radius_m = r;
    const Scenario sc = scenarios::build_figure_eight(def, 0);
    const auto e = edges_of(sc.network);
    for (const char* name : {"bottom", "top", "right", "left"})
      EXPECT_DOUBLE_EQ(e.at(name).second, r);
    EXPECT_NEAR(e.at("upper_ring").second, 1.5 * std::numbers::pi * r, 1e-9);
    EXPECT_NEAR(e.at("lower_ring").second, 1.5 * std::numbers::pi * r, 1e-9);
    EXPECT_DOUBLE_EQ(e.at(":center_0").second, 9.4);
    // SUMO network length 4r + 3 pi r + 19.2 (e.g. 354.8 m at r = 25).
    EXPECT_NEAR(sc.loop_length_m, 4 * r + 3 * std::numbers::pi * r + 19.2, 1e-9);
    EXPECT_EQ(route_edges(sc.network, 0),
              (std::vector<std::string>{"bottom", ":center_0", "top", ":top_0", "upper_ring",
                                        ":right_0", "right", ":center_1", "left", ":left_0",
                                        "lower_ring", ":bottom_0"}));
    EXPECT_EQ(sc.initial.num_active, 14);
    ASSERT_EQ(sc.network.conflicts.size(), 2u);  // one crossing, stored on both links
    // Northbound is major.
    const sim::Link& l = sc.network.links[sc.network.find_link(0, 1)];
    EXPECT_EQ(l.rule, sim::LinkRule::kMajor);
  }
  EXPECT_NEAR(scenarios::build_figure_eight({}, 0).loop_length_m, 354.8, 0.05);
}

TEST(IntersectionNetwork, MatchesTheReference) {
  const Scenario sc = scenarios::build_intersection({}, 0);
  const auto e = edges_of(sc.network);
  for (const char* name :
       {"right0_0", "left1_0", "bot0_0", "top0_1", "right1_0", "left0_0", "bot0_1", "top0_0"}) {
    EXPECT_DOUBLE_EQ(e.at(name).second, 100.0) << name;
  }
  int internal = 0;
  for (const sim::Lane& l : sc.network.lanes) {
    if (l.internal) {
      ++internal;
      EXPECT_DOUBLE_EQ(l.length_m, 18.8);
    }
  }
  EXPECT_EQ(internal, 4);
  EXPECT_EQ(sc.network.conflicts.size(), 8u);  // 4 crossings x 2 sides
  EXPECT_EQ(route_edges(sc.network, 0),
            (std::vector<std::string>{"right0_0", ":center0_0", "right1_0"}));
  EXPECT_EQ(route_edges(sc.network, 3),
            (std::vector<std::string>{"top0_1", ":center0_3", "top0_0"}));
  for (const sim::Link& l : sc.network.links) {
    if (!sc.network.lanes[l.to_lane].internal) continue;
    const std::string& from = sc.network.lanes[l.from_lane].edge_id;
    const bool ns = from == "right0_0" || from == "left1_0";
    EXPECT_EQ(l.rule, ns ? sim::LinkRule::kMajor : sim::LinkRule::kMinor) << from;
  }
  // N/S 1333 veh/h (20 % RV), E/W 500 veh/h HVs only.
  double ns = 0, ns_rv = 0, ew = 0;
  for (const sim::Flow& f : sc.params.demand.flows) {
    const std::string& edge =
        sc.network.lanes[sc.network.route_lane(sc.params.demand.flow_routes[f.routes.begin], 0)]
            .edge_id;
    if (edge == "right0_0" || edge == "left1_0") {
      ns += f.vehs_per_hour;
      if (f.is_rv) ns_rv += f.vehs_per_hour;
    } else {
      ew += f.vehs_per_hour;
      EXPECT_FALSE(f.is_rv);
    }
  }
  EXPECT_NEAR(ns, 2 * 4000.0 / 3.0, 1e-9);
  EXPECT_NEAR(ns_rv / ns, 0.2, 1e-12);
  EXPECT_NEAR(ew, 1000.0, 1e-9);
}

TEST(MergeNetwork, MatchesTheReference) {
  const Scenario sc = scenarios::build_merge({}, 0);
  const auto e = edges_of(sc.network);
  const std::map<std::string, double> expected = {
      {"inflow_highway", 100},      {"left", 150},
      {"top_merge", 200},           {"center", 100},
      {"inflow_merge_top", 100},    {"top", 50},
      {"inflow_merge_bottom", 100}, {"bottom", 50},
      {":top_merge_0", 24.5},       {":top_merge_1", 23.3},
      {":center_0", 24.5},          {":center_1", 23.3}};
  for (const auto& [name, len] : expected) EXPECT_DOUBLE_EQ(e.at(name).second, len) << name;
  EXPECT_EQ(route_edges(sc.network, 0),
            (std::vector<std::string>{"inflow_highway", ":left_0", "left", ":top_merge_0",
                                      "top_merge", ":center_0", "center"}));
  // Top-ramp vehicles leave at the end of top_merge (reference route table).
  EXPECT_EQ(route_edges(sc.network, 1).back(), "top_merge");
  // Ramp yields at the top merge; the highway yields at the bottom merge.
  auto rule = [&](const char* from) {
    for (const sim::Link& l : sc.network.links) {
      if (sc.network.lanes[l.from_lane].edge_id == from && l.conflicts.count > 0) return l.rule;
    }
    return sim::LinkRule::kFree;
  };
  EXPECT_EQ(rule("left"), sim::LinkRule::kMajor);
  EXPECT_EQ(rule("top"), sim::LinkRule::kMinor);
  EXPECT_EQ(rule("top_merge"), sim::LinkRule::kMinor);
  EXPECT_EQ(rule("bottom"), sim::LinkRule::kMajor);
  EXPECT_EQ(sc.initial.num_active, 5);
}

TEST(BottleneckNetwork, MatchesTheReference) {
  const Scenario sc = scenarios::build_bottleneck({}, 0);
  const auto e = edges_of(sc.network);
  const std::map<std::string, std::pair<int, double>> expected = {
      {"1", {4, 100}}, {"2", {4, 310}}, {"3", {4, 140}}, {"4", {2, 280}}, {"5", {1, 155}}};
  for (const auto& [name, v] : expected) EXPECT_EQ(e.at(name), v) << name;
  // Lane drops: edge 3 lanes {0,1} -> edge 4 lane 0, {2,3} -> 1; edge 4 {0,1} -> 5 lane 0,
  // all through 40 m zipper lanes.
  for (int k = 0; k < 4; ++k) {
    const std::vector<std::string> r = route_edges(sc.network, k);
    ASSERT_EQ(r.size(), 9u);
    EXPECT_EQ(r[4], "3");
    EXPECT_EQ(sc.network.lanes[sc.network.route_lane(k, 4)].lane_number, k);
    EXPECT_EQ(sc.network.lanes[sc.network.route_lane(k, 6)].lane_number, k / 2);
    EXPECT_DOUBLE_EQ(sc.network.lanes[sc.network.route_lane(k, 5)].length_m, 40.0);
    EXPECT_EQ(r[8], "5");
  }
  int zipper = 0;
  for (const sim::Link& l : sc.network.links) zipper += l.rule == sim::LinkRule::kZipper;
  EXPECT_EQ(zipper, 6);
  // Inflow shares: 10 % RVs, HVs 70/10/10/5/5 %.
  double total = 0, rv = 0;
  for (const sim::Flow& f : sc.params.demand.flows) {
    total += f.vehs_per_hour;
    if (f.is_rv) rv += f.vehs_per_hour;
  }
  EXPECT_NEAR(total, 2500, 1e-9);
  EXPECT_NEAR(rv, 250, 1e-9);
  EXPECT_DOUBLE_EQ(sc.params.types[1].length_m, 21.9);
  EXPECT_EQ(sc.initial.num_active, 6);
}

// The bound stated beside the bottleneck's result (REPORT.md): the last lane's flow with the
// fleet at equilibrium spacing, and the engine's zippers passing such a platoon untouched.
TEST(BottleneckBound, LaneFlowIsTheFleetAtEquilibriumSpacing) {
  EXPECT_DOUBLE_EQ(scenarios::idm_equilibrium_gap_m(0.0, 23.0), 2.5);  // s0
  // Mean length: 10 % RVs of 5 m, 90 % HVs 70/10/10/5/5 % of 5, 21.9, 1.5, 8, 12.2 m.
  const double length = 0.1 * 5 + 0.9 * (0.7 * 5 + 0.1 * 21.9 + 0.1 * 1.5 + 0.05 * 8 + 0.05 * 12.2);
  const double gap = (2.5 + 15.0) / std::sqrt(1 - std::pow(15.0 / 23.0, 4));
  EXPECT_NEAR(scenarios::bottleneck_lane_flow_vph({}, 15.0), 3600 * 15.0 / (length + gap), 1e-9);
  const scenarios::LaneCeiling c = scenarios::bottleneck_lane_ceiling({});
  for (double v = 1; v < 23; v += 0.5) {
    EXPECT_LE(scenarios::bottleneck_lane_flow_vph({}, v), c.flow_vph + 1e-9) << v;
  }
  EXPECT_GT(c.speed_mps, 5.0);
  EXPECT_LT(c.speed_mps, 23.0);
  scenarios::BottleneckDef more_rvs;
  more_rvs.rv_share = 0.5;  // more 5 m cars, fewer long trucks: a higher ceiling
  EXPECT_GT(scenarios::bottleneck_lane_ceiling(more_rvs).flow_vph, c.flow_vph);
}

TEST(BottleneckBound, ZippersPassAnIdeallySpacedPlatoonWithoutBraking) {
  for (const double v : {10.0, 15.0, 20.0}) {
    for (uint64_t seed : {0u, 1u, 2u}) {
      const scenarios::IdealPlatoon p = scenarios::bottleneck_ideal_platoon(v, seed);
      EXPECT_GE(p.measured, 10) << v;
      EXPECT_GT(p.placed, p.measured) << v;
      EXPECT_NEAR(p.min_speed_mps, v, 1e-9) << v << " seed " << seed;  // nobody braked
      EXPECT_EQ(p.collisions, 0);
      EXPECT_NEAR(p.zipper_flow_vph / p.placed_flow_vph, 1.0, 0.01) << v << " seed " << seed;
    }
  }
}

TEST(Demand, DeparturesAreEquallySpaced) {
  sim::Flow f;
  f.vehs_per_hour = 1200;  // one every 3 s from t = 1 s
  f.begin_s = 1.0;
  EXPECT_EQ(sim::due_count(f, 0.5), 0);
  EXPECT_EQ(sim::due_count(f, 1.0), 1);
  EXPECT_EQ(sim::due_count(f, 3.9), 1);
  EXPECT_EQ(sim::due_count(f, 4.0), 2);
  EXPECT_EQ(sim::due_count(f, 3601.0), 1201);
}

// Runs every scenario in every variant for `steps` and calls check(sc, s) after each step.
template <class Check>
int64_t run_all_hv(const std::string& env, const scenarios::Overrides& o, int seeds,
                   Check&& check) {
  int64_t vehicle_steps = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    const Scenario sc = scenarios::build_scenario(env, o, static_cast<uint64_t>(seed));
    sim::State s = sc.initial;
    const int64_t initial = s.num_active;
    for (int k = 0; k < sc.warmup_steps + sc.horizon_steps; ++k) {
      sim::step(sc.network, sc.params, s);
      vehicle_steps += s.num_active;
      check(sc, s);
      // Conservation: every vehicle is in the network or has arrived.
      EXPECT_EQ(initial + s.inserted, s.num_active + s.arrivals);
      int64_t due = 0;
      for (const sim::Flow& f : sc.params.demand.flows) {
        due += sim::due_count(f, static_cast<double>(s.step - 1) * sc.params.dt_s);
      }
      EXPECT_EQ(due, s.inserted + s.backlog);
    }
  }
  return vehicle_steps;
}

void expect_no_collisions(const std::string& env, const scenarios::Overrides& o, int seeds,
                          int64_t at_least) {
  const int64_t n = run_all_hv(env, o, seeds, [&](const Scenario&, const sim::State& s) {
    ASSERT_EQ(s.last_step_collisions, 0) << env << " step " << s.step;
  });
  EXPECT_GE(n, at_least) << env;
}

TEST(Collisions, NoneInAMillionFigureEightVehicleSteps) {
  int64_t n = 0;
  for (double r = 18; r <= 32; r += 1) {
    scenarios::Overrides o;
    o.radius_m = r;
    o.all_hv = true;
    n += run_all_hv("figure_eight", o, 3, [&](const Scenario&, const sim::State& s) {
      ASSERT_EQ(s.last_step_collisions, 0) << "r " << r << " step " << s.step;
    });
  }
  EXPECT_GE(n, 1000000);
}

TEST(Collisions, NoneInAMillionIntersectionVehicleSteps) {
  scenarios::Overrides o;
  o.all_hv = true;
  expect_no_collisions("intersection", o, 160, 1000000);
}

TEST(Collisions, NoneInAMillionMergeVehicleSteps) {
  int64_t n = 0;
  const std::pair<double, double> pairs[] = {
      {1100, 200}, {1300, 100}, {1300, 200}, {1500, 200}, {1500, 300}};
  for (auto [f, m] : pairs) {
    scenarios::Overrides o;
    o.inflow_vph = f;
    o.ramp_inflow_vph = m;
    o.all_hv = true;
    n += run_all_hv("merge", o, 24, [&](const Scenario&, const sim::State& s) {
      ASSERT_EQ(s.last_step_collisions, 0) << f << "/" << m << " step " << s.step;
    });
  }
  EXPECT_GE(n, 1000000);
}

TEST(Collisions, NoneInAMillionBottleneckVehicleSteps) {
  int64_t n = 0;
  for (double f : {2300.0, 2500.0, 3500.0}) {
    scenarios::Overrides o;
    o.inflow_vph = f;
    o.all_hv = true;
    n += run_all_hv("bottleneck", o, 4, [&](const Scenario&, const sim::State& s) {
      ASSERT_EQ(s.last_step_collisions, 0) << f << " step " << s.step;
    });
  }
  EXPECT_GE(n, 1000000);
}

// Bodies of vehicles overlapping each link's conflict area, for the crossing test.
bool in_area(const Scenario& sc, const sim::State& s, int32_t link_id, double point, double half) {
  const sim::Network& net = sc.network;
  const sim::Link& l = net.links[link_id];
  const int32_t lane = l.to_lane;
  const int32_t next = net.links[net.lanes[lane].links.begin].to_lane;
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    double front = -1e9;
    if (s.lane[id] == lane) front = s.pos_m[id];
    if (s.lane[id] == next) front = net.lanes[lane].length_m + s.pos_m[id];
    if (s.lane[id] == l.from_lane) front = s.pos_m[id] - net.lanes[l.from_lane].length_m;
    const double rear = front - sc.params.types[s.type[id]].length_m;
    if (front >= point - half && rear <= point + half) return true;
  }
  return false;
}

void expect_exclusive_crossings(const std::string& env, scenarios::Overrides o, int seeds,
                                int min_minor_crossings) {
  int64_t minor_occupied_steps = 0;
  run_all_hv(env, o, seeds, [&](const Scenario& sc, const sim::State& s) {
    const sim::Network& net = sc.network;
    for (int32_t li = 0; li < static_cast<int32_t>(net.links.size()); ++li) {
      const sim::Link& l = net.links[li];
      if (l.rule != sim::LinkRule::kMinor) continue;
      for (int32_t k = l.conflicts.begin; k < l.conflicts.end(); ++k) {
        const sim::Conflict& c = net.conflicts[k];
        if (c.merge) continue;
        const bool minor_in = in_area(sc, s, li, c.distance_m, c.half_length_m);
        const bool major_in =
            in_area(sc, s, c.other_link, c.other_distance_m, c.other_half_length_m);
        minor_occupied_steps += minor_in;
        ASSERT_FALSE(minor_in && major_in) << env << " step " << s.step << " link " << li;
      }
    }
  });
  EXPECT_GE(minor_occupied_steps, min_minor_crossings) << "the test must see minor crossings";
}

TEST(Junctions, FigureEightMinorNeverSharesTheCrossing) {
  scenarios::Overrides o;
  o.all_hv = true;
  expect_exclusive_crossings("figure_eight", o, 10, 1000);
}

TEST(Junctions, IntersectionMinorNeverSharesTheCrossing) {
  // With the paper's 1333 veh/h N/S streams E/W vehicles hardly ever find a gap (the
  // paper's queue of five); a lighter major flow lets the test watch many minor crossings.
  scenarios::IntersectionDef def;
  def.ns_inflow_vph = 500;
  def.all_hv = true;
  int64_t minor_steps = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const Scenario sc = scenarios::build_intersection(def, seed);
    sim::State s = sc.initial;
    for (int k = 0; k < 2000; ++k) {
      sim::step(sc.network, sc.params, s);
      ASSERT_EQ(s.last_step_collisions, 0);
      for (int32_t li = 0; li < static_cast<int32_t>(sc.network.links.size()); ++li) {
        const sim::Link& l = sc.network.links[li];
        if (l.rule != sim::LinkRule::kMinor) continue;
        for (int32_t c = l.conflicts.begin; c < l.conflicts.end(); ++c) {
          const sim::Conflict& cf = sc.network.conflicts[c];
          const bool minor_in = in_area(sc, s, li, cf.distance_m, cf.half_length_m);
          const bool major_in =
              in_area(sc, s, cf.other_link, cf.other_distance_m, cf.other_half_length_m);
          minor_steps += minor_in;
          ASSERT_FALSE(minor_in && major_in) << "seed " << seed << " step " << k;
        }
      }
    }
  }
  EXPECT_GT(minor_steps, 2000);
  // And with the paper's flows an E/W queue builds (the paper reports 5 stopped vehicles).
  scenarios::IntersectionDef paper;
  paper.all_hv = true;
  const Scenario sc = scenarios::build_intersection(paper, 0);
  sim::State s = sc.initial;
  for (int k = 0; k < sc.horizon_steps; ++k) sim::step(sc.network, sc.params, s);
  int stopped_ew = 0;
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id] || s.speed_mps[id] >= 0.1) continue;
    const std::string& edge = sc.network.lanes[s.lane[id]].edge_id;
    stopped_ew += edge == "bot0_0" || edge == "top0_1";
  }
  EXPECT_GE(stopped_ew, 4);
  EXPECT_LE(stopped_ew, 14);
}

TEST(Junctions, ZipperMergesAlternate) {
  // Two queued lanes of ten cars each in front of a zipper merge.
  sim::NetworkBuilder b;
  const int32_t a = b.add_lane("a", 0, 200, 20, {{0, -1.6}, {200, -1.6}});
  const int32_t c = b.add_lane("b", 1, 200, 20, {{0, 1.6}, {200, 1.6}});
  const int32_t za = b.add_lane(":z_0", 0, 40, 20, {{200, -1.6}, {240, 0}}, true);
  const int32_t zb = b.add_lane(":z_1", 1, 40, 20, {{200, 1.6}, {240, 0}}, true);
  const int32_t out = b.add_lane("out", 0, 2000, 20, {{240, 0}, {2240, 0}});
  const int32_t la = b.connect(a, za, sim::LinkRule::kZipper);
  const int32_t lb = b.connect(c, zb, sim::LinkRule::kZipper);
  b.connect(za, out);
  b.connect(zb, out);
  b.add_merge(la, lb);
  const int32_t ra = b.add_route("a", {a, za, out});
  const int32_t rb = b.add_route("b", {c, zb, out});
  const sim::Network net = b.build();
  sim::Params params;
  params.dt_s = 0.5;
  sim::VehicleType t;
  t.idm = {.v0_mps = 20,
           .time_headway_s = 1,
           .accel_mps2 = 2.6,
           .decel_mps2 = 4.5,
           .delta = 4,
           .min_gap_m = 2.5};
  t.noise_sigma = 0.0;
  params.types = {t};
  sim::State s = sim::make_state(net, 1, 20, 0);
  for (int k = 0; k < 10; ++k) {
    // Lane a's head slightly closer to the merge: a, b, a, b, ...
    sim::add_vehicle(net, s, {.type = 0, .route = ra, .pos_m = 199.0 - 8.0 * k});
    sim::add_vehicle(net, s, {.type = 0, .route = rb, .pos_m = 198.0 - 8.0 * k});
  }
  sim::refresh(net, params, s);
  std::vector<int32_t> order;  // source route of each vehicle as it enters "out"
  std::vector<uint8_t> seen(20, 0);
  for (int k = 0; k < 400 && order.size() < 20; ++k) {
    sim::step(net, params, s);
    ASSERT_EQ(s.last_step_collisions, 0);
    for (int32_t id = 0; id < 20; ++id) {
      if (s.active[id] && s.lane[id] == out && !seen[id]) {
        seen[id] = 1;
        order.push_back(s.route[id]);
      }
    }
  }
  ASSERT_EQ(order.size(), 20u);
  int alternations = 0;
  for (size_t k = 1; k < order.size(); ++k) alternations += order[k] != order[k - 1];
  EXPECT_GE(alternations, 17);  // 19 is perfect alternation
  EXPECT_EQ(order[0], ra);
}

uint64_t final_hash(const std::string& env, uint64_t seed) {
  const Scenario sc = scenarios::build_scenario(env, {}, seed);
  sim::State s = sc.initial;
  for (int k = 0; k < sc.warmup_steps + sc.horizon_steps; ++k) sim::step(sc.network, sc.params, s);
  return sim::hash(s);
}

TEST(Determinism, EveryScenarioSameSeedSameHashOnAnyThread) {
  for (const char* env : {"figure_eight", "intersection", "merge", "bottleneck"}) {
    const uint64_t a = final_hash(env, 3);
    uint64_t b = 0, c = 0;
    std::thread t1([&] { b = final_hash(env, 3); });
    std::thread t2([&] { c = final_hash(env, 4); });
    t1.join();
    t2.join();
    EXPECT_EQ(a, b) << env;
    EXPECT_NE(a, c) << env;
  }
}

}  // namespace
}  // namespace mtc

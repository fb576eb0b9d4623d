// The SUMO backend run for real (libsumo in this process): every network builds and runs
// without teleports or collisions, the State mirror is consistent, and the agreement
// checks of issue 7: every environment's all-HV traffic within the tolerances.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "backends/sumo/network_export.h"
#include "backends/sumo/sumo_engine.h"
#include "env/baseline.h"
#include "scenarios/build.h"
#include "sim/fnv.h"

namespace mtc {
namespace {

scenarios::Overrides all_hv(double noise = -1.0) {
  scenarios::Overrides o;
  o.all_hv = true;
  if (noise >= 0.0) o.hv_noise = noise;
  return o;
}

TEST(SumoExport, NodesEdgesAndConnectionsCoverTheNetwork) {
  const scenarios::Scenario sc = scenarios::build_scenario("intersection", all_hv(), 1);
  const sumo::NetworkExport ex = sumo::export_network(sc.network);
  // Four approaches, each a chain in -> internal -> out through one shared junction.
  EXPECT_EQ(ex.chains.size(), 4u);
  EXPECT_NE(ex.nodes_xml.find("id=\"center0\""), std::string::npos);
  EXPECT_NE(ex.nodes_xml.find("shape="), std::string::npos);  // the junction polygon
  for (const char* e : {"right0_0", "left1_0", "bot0_0", "top0_1"}) {
    EXPECT_NE(ex.edges_xml.find(std::string("id=\"") + e + "\""), std::string::npos) << e;
  }
  // North/south is major: its approaches get the higher priority, east/west the lower.
  auto priority_of = [&](const std::string& edge) {
    const size_t at = ex.edges_xml.find("id=\"" + edge + "\"");
    const size_t p = ex.edges_xml.find("priority=\"", at);
    return ex.edges_xml.substr(p + 10, 1);
  };
  EXPECT_EQ(priority_of("right0_0"), "3");
  EXPECT_EQ(priority_of("left1_0"), "3");
  EXPECT_EQ(priority_of("bot0_0"), "1");
  EXPECT_EQ(priority_of("top0_1"), "1");
  const sumo::NetworkExport ring =
      sumo::export_network(scenarios::build_scenario("ring", all_hv(), 1).network);
  EXPECT_EQ(sumo::route_edges(scenarios::build_scenario("ring", all_hv(), 1).network, 0),
            (std::vector<std::string>{"bottom", "right", "top", "left"}));
  EXPECT_EQ(ring.chains.size(), 4u);
}

// One engine for the whole test (libsumo: one simulation per process).
// The exported plain XML of every network, pinned: a refactoring of the export must keep
// it byte for byte (a deliberate change updates the digests, printed on failure, and says
// why in its commit).
TEST(SumoExport, ExportedXmlIsPinned) {
  const std::vector<std::pair<std::string, std::string>> golden = {
      {"ring", "dc71fd5c853f037b"},
      {"figure_eight", "168a55e4ae9a858a"},
      {"intersection", "ff6a478ec410e836"},
      {"merge", "b7a4fcae6474c640"},
      {"bottleneck", "909317de0598ed95"}};
  for (const auto& [env, digest] : golden) {
    const sumo::NetworkExport x =
        sumo::export_network(scenarios::build_scenario(env, all_hv(), 1).network);
    const std::string all = x.nodes_xml + x.edges_xml + x.connections_xml;
    EXPECT_EQ(fmt::format("{:016x}", sim::fnv1a(all.data(), all.size())), digest) << env;
  }
}

TEST(SumoEngine, EveryNetworkRunsWithoutTeleportsOrCollisions) {
  sumo::SumoEngine engine;
  for (const char* env : {"ring", "figure_eight", "intersection", "merge", "bottleneck"}) {
    SCOPED_TRACE(env);
    const scenarios::Scenario sc = scenarios::build_scenario(env, all_hv(), 3);
    sim::State s = sc.initial;
    engine.reset(sc, s);
    // netconvert built internal lanes of mtc's lengths (to the 2 decimals it writes, plus a
    // small rounding of junction corners); the merge's curved ramp junction lanes come out
    // 2.2 m shorter than mtc's 23.3 m (positions there are scaled onto mtc's lane).
    const double tol = std::string(env) == "merge" ? 2.5 : 0.2;
    EXPECT_LT(engine.max_lane_length_difference_m(), tol);
    EXPECT_EQ(s.num_active, sc.initial.num_active);  // FLOW's reset step inserted all
    const int steps = sc.params.dt_s < 0.2 ? 600 : 200;
    int64_t max_active = 0;
    for (int k = 0; k < steps; ++k) {
      engine.step(sc, s);
      max_active = std::max<int64_t>(max_active, s.num_active);
    }
    EXPECT_EQ(s.step, steps);
    EXPECT_EQ(engine.episode_counters().teleports, 0);
    EXPECT_EQ(engine.episode_counters().collisions, 0);
    EXPECT_EQ(s.collisions, 0);
    EXPECT_GT(max_active, 0);
    if (!sc.params.demand.flows.empty()) {
      EXPECT_GT(s.inserted, 0);  // inflows reached the state as new slots
    }
  }
}

// A collision makes SUMO teleport the colliding vehicles: they leave the network, and come
// back under their names where the next edges have room (or teleport beyond the route's end
// and arrive). The mirror adopts the returning ones again as the vehicles they were (it
// stopped with "belongs to no flow" when a figure-eight policy crashed on SUMO).
TEST(SumoEngine, TeleportedVehiclesComeBackAsThemselves) {
  sumo::SumoEngine engine;
  const scenarios::Scenario sc = scenarios::build_scenario("figure_eight", all_hv(), 3);
  sim::State s = sc.initial;
  engine.reset(sc, s);
  for (int k = 0; k < 100; ++k) engine.step(sc, s);
  const std::vector<std::string> ids = libsumo::Vehicle::getIDList();
  // Every vehicle whose route has the lane onto the first one's spot.
  int moved = 0;
  for (size_t k = 1; k < ids.size(); ++k) {
    try {
      libsumo::Vehicle::moveTo(ids[k], libsumo::Vehicle::getLaneID(ids[0]),
                               libsumo::Vehicle::getLanePosition(ids[0]));
      ++moved;
    } catch (const libsumo::TraCIException&) {
    }
  }
  ASSERT_GT(moved, 1);
  int32_t fewest = s.num_active;
  for (int k = 0; k < 300; ++k) {
    engine.step(sc, s);
    fewest = std::min(fewest, s.num_active);
    ASSERT_EQ(s.num_active, static_cast<int32_t>(libsumo::Vehicle::getIDList().size()));
  }
  EXPECT_GT(engine.episode_counters().collisions, 0);
  EXPECT_GT(engine.episode_counters().teleports, 1);
  EXPECT_GT(s.num_active, fewest);  // some came back
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    EXPECT_EQ(s.type[id], sc.initial.type[0]);  // all-HV: every vehicle the one human type
    EXPECT_FALSE(s.is_rv[id]);
  }
}

// After a SUMO step the State says what SUMO says: the closed loops keep every vehicle,
// each on its route, at a position on its lane, and the mirrored leader gap is the gap
// the positions imply.
TEST(SumoEngine, ClosedLoopMirrorIsConsistent) {
  sumo::SumoEngine engine;
  for (const char* env : {"ring", "figure_eight"}) {
    SCOPED_TRACE(env);
    const scenarios::Scenario sc = scenarios::build_scenario(env, all_hv(), 5);
    const sim::Network& net = sc.network;
    sim::State s = sc.initial;
    engine.reset(sc, s);
    // The reset step puts the vehicles where mtc placed them, at rest.
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (!sc.initial.active[id]) continue;
      ASSERT_TRUE(s.active[id]);
      EXPECT_EQ(s.lane[id], sc.initial.lane[id]);
      EXPECT_NEAR(s.pos_m[id], sc.initial.pos_m[id], 0.01);
      EXPECT_EQ(s.speed_mps[id], 0.0);
    }
    for (int k = 0; k < 1500; ++k) engine.step(sc, s);
    EXPECT_EQ(s.num_active, sc.initial.num_active);
    double total_speed = 0.0;
    int foe_leaders = 0;
    const double lap = net.routes[0].loop_length_m;
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (!s.active[id]) continue;
      total_speed += s.speed_mps[id];
      ASSERT_GE(s.lane[id], 0);
      EXPECT_EQ(net.route_lane(s.route[id], s.route_pos[id]), s.lane[id]);
      EXPECT_GE(s.pos_m[id], 0.0);
      EXPECT_LE(s.pos_m[id], net.lanes[s.lane[id]].length_m);
      ASSERT_GE(s.leader[id], 0);
      const int32_t l = s.leader[id];
      const double x = net.route_offset(0, s.route_pos[id]) + s.pos_m[id];
      const double xl = net.route_offset(0, s.route_pos[l]) + s.pos_m[l];
      const double gap = std::fmod(xl - x + lap, lap) - sc.params.types[s.type[l]].length_m;
      // At the figure eight's crossing SUMO's getLeader (which FLOW's IDM used) reports a
      // vehicle on the crossing internal lane as the leader; otherwise the leader is the
      // next vehicle along the loop, at the gap the positions give (junction lanes differ
      // by millimetres).
      if (std::abs(s.gap_m[id] - gap) > 0.15) {
        EXPECT_TRUE(net.lanes[s.lane[l]].internal || net.lanes[s.lane[id]].internal)
            << "vehicle " << id << " gap " << s.gap_m[id] << " vs " << gap;
        EXPECT_EQ(std::string(env), "figure_eight");
        ++foe_leaders;
      }
    }
    EXPECT_GT(total_speed, 0.0);  // the vehicles drove
    EXPECT_LE(foe_leaders, 2);    // at most the vehicles at the crossing
  }
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Every setting of environment `name`'s paper grid: the native metric's mean over `seeds` within
// `tol` (relative) of SUMO's.
void expect_grid_agrees(const std::string& name, const scenarios::Overrides& common, int32_t seeds,
                        double tol) {
  sumo::SumoEngine engine;
  const auto grids = env::paper_grids(name, common);  // (kept alive for the loop)
  ASSERT_FALSE(grids.empty() || grids[0].second.empty()) << name << ": no paper grid";
  for (const env::BaselineSetting& s : grids[0].second) {
    const env::BaselineRow native =
        env::run_baseline(env::default_config(name), "eval", s, seeds, 0);
    const env::BaselineRow ref =
        env::run_baseline(env::default_config(name), "eval", s, seeds, 0, &engine);
    EXPECT_LT(rel(native.metric.mean, ref.metric.mean), tol)
        << name << " " << s.label << ": native " << native.metric.mean << " vs SUMO "
        << ref.metric.mean;
  }
}

scenarios::Overrides noise_free() {
  scenarios::Overrides o;
  o.hv_noise = 0.0;
  return o;
}

// Issue 7's agreement checks the native engine meets.
TEST(SumoAgreement, RingMeanSpeedWithinFivePercent) {
  sumo::SumoEngine engine;
  env::BaselineSetting s{"L=260", 0, all_hv()};
  s.overrides.ring_length_m = 260;
  const env::BaselineRow native = env::run_baseline(env::default_config("ring"), "eval", s, 2, 0);
  const env::BaselineRow ref =
      env::run_baseline(env::default_config("ring"), "eval", s, 2, 0, &engine);
  EXPECT_LT(rel(native.metric.mean, ref.metric.mean), 0.05)
      << native.metric.mean << " vs SUMO " << ref.metric.mean;
  EXPECT_EQ(ref.min_speed_mps.mean, 0.0);  // stop-and-go waves in SUMO too
  EXPECT_GT(ref.wave_onset_s.mean, 100.0);
}

TEST(SumoAgreement, FigureEightMeanSpeedWithinFivePercentAtTheDefaultRadius) {
  sumo::SumoEngine engine;
  env::BaselineSetting s{"r=25", 0, all_hv()};
  s.overrides.radius_m = 25;
  const env::BaselineRow native =
      env::run_baseline(env::default_config("figure_eight"), "eval", s, 2, 0);
  const env::BaselineRow ref =
      env::run_baseline(env::default_config("figure_eight"), "eval", s, 2, 0, &engine);
  EXPECT_LT(rel(native.metric.mean, ref.metric.mean), 0.05)
      << native.metric.mean << " vs SUMO " << ref.metric.mean;
}

// The whole sweep agrees since the native figure eight drives SUMO's speed-mode-1
// junction model (docs/dynamics.md); one seed per radius keeps the test short.
TEST(SumoAgreement, FigureEightMeanSpeedWithinFivePercentOverTheSweep) {
  expect_grid_agrees("figure_eight", {}, 1, 0.05);
}

TEST(SumoAgreement, IntersectionSpeedWithinTenPercentAndQueuesWithinOneVehicle) {
  sumo::SumoEngine engine;
  const env::BaselineSetting s{"paper", 0, all_hv(0.0)};
  const env::BaselineRow native =
      env::run_baseline(env::default_config("intersection"), "eval", s, 1, 0);
  const env::BaselineRow ref =
      env::run_baseline(env::default_config("intersection"), "eval", s, 1, 0, &engine);
  EXPECT_LT(rel(native.metric.mean, ref.metric.mean), 0.10)
      << native.metric.mean << " vs SUMO " << ref.metric.mean;
  int checked = 0;
  for (const auto& [group, m] : native.stopped) {
    if (group != "eastbound_approach" && group != "westbound_approach") continue;
    for (const auto& [g2, m2] : ref.stopped) {
      if (g2 != group) continue;
      EXPECT_LE(std::abs(m.mean - m2.mean), 1.0) << group;
      EXPECT_GT(m2.mean, 0.0) << group;  // SUMO queues the minor road, as the reference
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

// The bottleneck on the paper's grid, noise 0 as `mtc validate` runs it. It met 5 % once
// the native engine followed SUMO's zipper foe selection (docs/dynamics.md).
TEST(SumoAgreement, BottleneckOutflowWithinFivePercent) {
  expect_grid_agrees("bottleneck", noise_free(), 2, 0.05);
}

// The merge on the paper's five inflow pairs, noise 0 as `mtc validate` runs it, over 10
// seeds: SUMO's merge varies three times as much from seed to seed as the native one (its
// seeds 0 and 1 at 1500/300 lie 3 % below its 10-seed mean), so two seeds would test SUMO's
// sampling noise rather than the model. Met once the native engine followed SUMO's
// approach registration and blind approach at merges (docs/dynamics.md).
TEST(SumoAgreement, MergeMeanSpeedWithinFivePercent) {
  expect_grid_agrees("merge", noise_free(), 10, 0.05);
}

}  // namespace
}  // namespace mtc

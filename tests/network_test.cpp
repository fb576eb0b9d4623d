#include "sim/network.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenarios/ring.h"

namespace mtc {
namespace {

TEST(RingNetwork, LengthsAndLinks) {
  scenarios::RingDef def;
  def.length_m = 230;
  const scenarios::Scenario sc = scenarios::build_ring(def, 0);
  const sim::Network& net = sc.network;
  ASSERT_EQ(net.num_lanes(), 8);  // 4 edges + 4 internal junction lanes
  EXPECT_NEAR(net.total_length_m(), 230.0, 1e-9);
  EXPECT_NEAR(net.routes[0].loop_length_m, 230.4, 1e-9);
  for (int32_t l = 0; l < net.num_lanes(); ++l) {
    ASSERT_EQ(net.lanes[l].links.count, 1);
    EXPECT_EQ(net.links[net.lanes[l].links.begin].to_lane, (l + 1) % 8);
  }
  EXPECT_EQ(net.lanes[0].edge_id, "bottom");
  EXPECT_EQ(net.lanes[1].edge_id, ":right_0");
  EXPECT_TRUE(net.lanes[1].internal);
}

TEST(RingNetwork, PositionsLieOnTheCircleAndHeadingIsTangent) {
  scenarios::RingDef def;
  def.length_m = 260;
  const scenarios::Scenario sc = scenarios::build_ring(def, 0);
  const double r = 260 / (2 * std::numbers::pi);
  for (int32_t lane : {0, 2, 4, 6}) {
    for (double s = 0; s <= 65.0; s += 6.5) {
      const sim::Vec2 p = sc.network.position(lane, s);
      EXPECT_NEAR(std::hypot(p.x, p.y), r, 0.01) << "lane " << lane << " s " << s;
      // Counter-clockwise travel: heading = polar angle + 90 degrees.
      const double expected = std::atan2(p.y, p.x) + std::numbers::pi / 2;
      const double h = sc.network.heading(lane, s);
      EXPECT_NEAR(std::remainder(h - expected, 2 * std::numbers::pi), 0.0, 0.05);
    }
  }
  // The "bottom" edge starts at the bottom node and ends at the right node.
  const sim::Vec2 a = sc.network.position(0, 0.0), b = sc.network.position(0, 65.0);
  EXPECT_NEAR(a.x, 0.0, 1e-9);
  EXPECT_NEAR(a.y, -r, 1e-9);
  EXPECT_NEAR(b.x, r, 1e-9);
  EXPECT_NEAR(b.y, 0.0, 1e-9);
}

TEST(NetworkBuilder, RejectsBrokenRoutesAndLanes) {
  sim::NetworkBuilder b;
  const int32_t a = b.add_lane("a", 0, 10, 10, {{0, 0}, {10, 0}});
  const int32_t c = b.add_lane("c", 0, 10, 10, {{10, 0}, {20, 0}});
  b.add_route("a-c", {a, c});  // no link a->c
  EXPECT_THROW(b.build(), std::invalid_argument);

  sim::NetworkBuilder b2;
  EXPECT_THROW(b2.add_lane("z", 0, 0.0, 10, {{0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(b2.add_lane("z", 0, 5.0, 10, {{0, 0}}), std::invalid_argument);
}

TEST(NetworkBuilder, RouteOffsetsAccumulateLaneLengths) {
  sim::NetworkBuilder b;
  const int32_t a = b.add_lane("a", 0, 10, 10, {{0, 0}, {10, 0}});
  const int32_t c = b.add_lane("c", 0, 7.5, 10, {{10, 0}, {17.5, 0}});
  b.connect(a, c);
  b.add_route("a-c", {a, c});
  const sim::Network net = b.build();
  EXPECT_EQ(net.find_link(a, c), 0);
  EXPECT_EQ(net.find_link(c, a), -1);
  EXPECT_DOUBLE_EQ(net.route_offset(0, 1), 10.0);
  // Positions scale onto the shape when the driving length differs from the geometry.
  EXPECT_NEAR(net.position(c, 3.75).x, 13.75, 1e-12);
}

}  // namespace
}  // namespace mtc

// The bird's-eye-view renderer: vehicle shapes, the paper's picture invariants in all
// five environments, byte-exact goldens and determinism (the rasterizer: raster_test.cpp).
//
// Goldens live in tests/data/<env>.pgm; after an intended change of the renderer (or of
// the simulated trajectories) regenerate them with MTC_UPDATE_GOLDEN=1 and look at them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "io/image.h"
#include "render/bev.h"
#include "render/lane_table.h"
#include "scenarios/build.h"
#include "sim/step.h"

namespace mtc {
namespace {

// ---------------------------------------------------------------- geometry helpers

TEST(RenderLaneTable, MatchesNetworkPositionAndHeading) {
  for (const char* env : {"ring", "figure_eight", "merge"}) {
    const scenarios::Scenario sc = scenarios::build_scenario(env, {}, 1);
    const render::LaneTable table(sc.network);
    for (int32_t l = 0; l < sc.network.num_lanes(); ++l) {
      const double len = sc.network.lanes[l].length_m;
      for (double f : {-0.1, 0.0, 0.13, 0.5, 0.77, 1.0, 1.2}) {
        const render::Pose p = table.pose(l, f * len);
        const sim::Vec2 q = sc.network.position(l, f * len);
        const double hd = sc.network.heading(l, f * len);
        EXPECT_NEAR(p.p.x, q.x, 1e-9) << env << " lane " << l;
        EXPECT_NEAR(p.p.y, q.y, 1e-9) << env << " lane " << l;
        EXPECT_NEAR(p.ux, std::cos(hd), 1e-9) << env << " lane " << l;
        EXPECT_NEAR(p.uy, std::sin(hd), 1e-9) << env << " lane " << l;
      }
    }
  }
}

TEST(RenderVehicleCenter, HalfALengthBehindTheBumperAsTheBodyIsDrawn) {
  scenarios::Scenario sc = scenarios::build_scenario("ring", {}, 1);
  sim::State& s = sc.initial;
  const double half = 0.5 * sc.params.types[s.type[0]].length_m;
  const double radius = sc.network.total_length_m() / (2.0 * std::numbers::pi);
  // The centre lies on the lane (the ring's circle, up to the chords' sagitta of 8 mm)
  // half a length back from the bumper (a 2.5 m arc's chord is 0.4 mm shorter). `slack`:
  // walking back through a 0.1 m junction lane that overlaps the next lane's start.
  auto check = [&](const char* what, double slack) {
    const sim::Vec2 c = render::vehicle_center(sc.network, sc.params, s, 0);
    const sim::Vec2 f = sc.network.position(s.lane[0], s.pos_m[0]);
    EXPECT_NEAR(std::hypot(c.x, c.y), radius, 0.01) << what;
    EXPECT_LE(std::hypot(c.x - f.x, c.y - f.y), half + 0.001) << what;
    EXPECT_GE(std::hypot(c.x - f.x, c.y - f.y), half - 0.001 - slack) << what;
  };
  s.pos_m[0] = 10.0;
  check("inside its lane", 0.0);
  // 1 m into the first lane of the looping route: the centre lies back on the route's
  // last lanes, past the junction lane.
  s.route_pos[0] = 0;
  s.lane[0] = sc.network.route_lane(s.route[0], 0);
  s.pos_m[0] = 1.0;
  check("over the loop's seam", 0.1);
  EXPECT_EQ(render::vehicle_center(sc.network, sc.params, s, 1000000).x, 0.0);  // no such id

  // A straight lane whose driving length (280 m) exceeds its drawn length (240 m): the
  // centre is the drawn body's midpoint exactly, for a 21.9 m semi-truck too.
  scenarios::Scenario bn = scenarios::build_scenario("bottleneck", {}, 1);
  int32_t lane4 = -1;
  for (int32_t l = 0; l < bn.network.num_lanes(); ++l) {
    if (bn.network.lanes[l].edge_id == "4" && bn.network.lanes[l].lane_number == 0) lane4 = l;
  }
  ASSERT_GE(lane4, 0);
  ASSERT_GT(bn.network.lanes[lane4].length_m, bn.network.lanes[lane4].shape_length_m + 1.0);
  sim::State& t = bn.initial;
  int32_t rp = 0;
  while (bn.network.route_lane(0, rp) != lane4) ++rp;
  for (int32_t type = 0; type < static_cast<int32_t>(bn.params.types.size()); ++type) {
    t.active[0] = 1, t.type[0] = type, t.route[0] = 0, t.route_pos[0] = rp, t.lane[0] = lane4;
    t.pos_m[0] = 100.0;
    const sim::Vec2 c = render::vehicle_center(bn.network, bn.params, t, 0);
    const sim::Vec2 f = bn.network.position(lane4, 100.0);
    EXPECT_NEAR(c.x, f.x - 0.5 * bn.params.types[type].length_m, 1e-9);
    EXPECT_NEAR(c.y, f.y, 1e-9);
  }
  // An open route's first lane has nothing behind it: clamp at its start.
  t.route_pos[0] = 0, t.lane[0] = bn.network.route_lane(0, 0), t.pos_m[0] = 1.0;
  const sim::Vec2 start = bn.network.position(t.lane[0], 0.0);
  const sim::Vec2 c = render::vehicle_center(bn.network, bn.params, t, 0);
  EXPECT_EQ(c.x, start.x);
  EXPECT_EQ(c.y, start.y);
}

// ---------------------------------------------------------------- vehicle shapes

// One straight lane of zero width (so nothing but the vehicle has ink) through the origin
// with the given heading, and one vehicle with its bumper at the origin.
struct ShapeScene {
  sim::Network net;
  sim::Params params;
  sim::State s;
};

ShapeScene shape_scene(double length_m, double heading) {
  ShapeScene sc;
  sim::NetworkBuilder b;
  const double dx = std::cos(heading), dy = std::sin(heading);
  const int32_t lane =
      b.add_lane("e", 0, 100.0, 30.0, {{-50 * dx, -50 * dy}, {50 * dx, 50 * dy}}, false, 0.0);
  b.add_route("r", {lane});
  sc.net = b.build();
  sim::VehicleType t;
  t.length_m = length_m;
  sc.params.types = {t};
  sc.s = sim::make_state(sc.net, 1, 1, 1);
  sim::VehicleSpec spec;
  spec.pos_m = 50.0;
  sim::add_vehicle(sc.net, sc.s, spec);
  return sc;
}

struct Ink {
  double area_px2 = 0.0, cx = 0.0, cy = 0.0;  // coverage-weighted area and centroid
};

Ink ink_of(const std::vector<uint8_t>& img, int n, uint8_t gray) {
  Ink ink;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double w = (255.0 - img[r * n + c]) / (255.0 - gray);
      ink.area_px2 += w, ink.cx += w * (c + 0.5), ink.cy += w * (r + 0.5);
    }
  }
  ink.cx /= ink.area_px2, ink.cy /= ink.area_px2;
  return ink;
}

TEST(RenderShape, TriangleUnder8mPointedBoxFrom8mWithTheirAreasAndOrientation) {
  render::Camera cam;
  cam.radius_m = 15.0;  // 0.357 m per pixel: shapes are tens of pixels
  cam.circle_mask = false;
  const double mpp = cam.metres_per_pixel(), w = 1.8;
  for (double heading : {0.0, 1.5707963267948966, 2.4}) {
    for (double len : {5.0, 7.99, 8.0, 12.2}) {
      ShapeScene sc = shape_scene(len, heading);
      render::BevRenderer r(sc.net, cam);
      std::vector<uint8_t> img(84 * 84);
      r.render(sc.params, sc.s, nullptr, {0.0, 0.0}, img.data());
      const Ink ink = ink_of(img, 84, render::kHv);
      const bool box = len >= 8.0;
      // Triangle L w / 2; box 0.85 L w + nose 0.15 L w / 2.
      const double expect_m2 = box ? 0.925 * len * w : 0.5 * len * w;
      EXPECT_NEAR(ink.area_px2 * mpp * mpp, expect_m2, 0.01 * expect_m2) << len;
      // Centroid behind the bumper (at the origin = image centre): 2L/3 for the triangle.
      const double back_m =
          box ? (0.85 * len * (0.15 * len + 0.425 * len) + 0.075 * len * (0.1 * len)) /
                    (0.925 * len)
              : 2.0 * len / 3.0;
      // The view snaps to the road layer's pixel grid, so the origin sits within half a
      // pixel of the centre: where exactly follows from the layer.
      const render::RoadLayer& layer = r.road_layer();
      const double u0 = std::floor((0.0 - layer.origin_x) / mpp - 42.0 + 0.5);
      const double v0 = std::floor((layer.origin_y - 0.0) / mpp - 42.0 + 0.5);
      const double bumper_x = (0.0 - (layer.origin_x + u0 * mpp)) / mpp;
      const double bumper_y = ((layer.origin_y - v0 * mpp) - 0.0) / mpp;
      EXPECT_LE(std::fabs(bumper_x - 42.0), 0.5);
      EXPECT_LE(std::fabs(bumper_y - 42.0), 0.5);
      const double ex = bumper_x - std::cos(heading) * back_m / mpp;
      const double ey = bumper_y + std::sin(heading) * back_m / mpp;  // north up: +y world = up
      EXPECT_NEAR(ink.cx, ex, 0.05) << len << " heading " << heading;
      EXPECT_NEAR(ink.cy, ey, 0.05) << len << " heading " << heading;
    }
  }
}

// ---------------------------------------------------------------- the five environments

render::Camera camera_for(const std::string& env) {
  render::Camera cam;
  if (env == "ring") cam.radius_m = 28.75;
  if (env == "figure_eight") cam.radius_m = 21.25;
  if (env == "intersection") cam.radius_m = 25.0, cam.circle_mask = false;
  if (env == "merge") cam.radius_m = 41.25;
  if (env == "bottleneck") cam.radius_m = 25.0;
  return cam;
}

struct Scene {
  scenarios::Scenario sc;
  sim::State s;
  int32_t rv = -1;  // the vehicle drawn as the RV
  std::vector<uint8_t> draw_as_rv;
};

Scene make_scene(const std::string& env, int steps, uint64_t seed = 1) {
  Scene sn{scenarios::build_scenario(env, {}, seed), {}, -1, {}};
  sn.s = sn.sc.initial;
  for (int k = 0; k < steps; ++k) sim::step(sn.sc.network, sn.sc.params, sn.s);
  for (int32_t id = 0; id < sn.s.capacity() && sn.rv < 0; ++id) {
    if (sn.s.active[id] && sn.s.is_rv[id]) sn.rv = id;
  }
  for (int32_t id = 0; id < sn.s.capacity() && sn.rv < 0; ++id) {
    if (sn.s.active[id]) sn.rv = id;
  }
  sn.draw_as_rv.assign(sn.s.capacity(), 0);
  if (sn.rv >= 0) sn.draw_as_rv[sn.rv] = 1;
  return sn;
}

// The view the environment uses: on the RV, except the intersection's fixed junction view.
sim::Vec2 view_center(const std::string& env, const Scene& sn) {
  if (env == "intersection") return {0.0, 0.0};
  return render::vehicle_center(sn.sc.network, sn.sc.params, sn.s, sn.rv);
}

std::vector<uint8_t> frame(render::BevRenderer& r, const Scene& sn, sim::Vec2 center) {
  std::vector<uint8_t> img(static_cast<size_t>(r.camera().size) * r.camera().size);
  r.render(sn.sc.params, sn.s, sn.draw_as_rv.data(), center, img.data());
  return img;
}

bool outside_circle(int r, int c, int n) {
  const double dx = c + 0.5 - 0.5 * n, dy = r + 0.5 - 0.5 * n;
  return dx * dx + dy * dy > 0.25 * n * n;
}

class RenderEnv : public ::testing::TestWithParam<const char*> {};

TEST_P(RenderEnv, RvIsAtTheImageCentre) {
  const std::string env = GetParam();
  const Scene sn = make_scene(env, 300);
  ASSERT_GE(sn.rv, 0);
  render::BevRenderer r(sn.sc.network, camera_for(env));
  const auto img = frame(r, sn, render::vehicle_center(sn.sc.network, sn.sc.params, sn.s, sn.rv));
  // The RV is drawn on black road, so its pixels are 76 c (c = coverage): the darkest
  // vehicle gray caps them, and at the centre of the body most of a pixel is covered even
  // at the merge's 0.98 m per pixel (a car is 1.8 m wide at its base, 0.9 m at mid length).
  int max_c = 0;
  for (int rr = 41; rr <= 42; ++rr) {
    for (int cc = 41; cc <= 42; ++cc) max_c = std::max<int>(max_c, img[rr * 84 + cc]);
  }
  EXPECT_LE(max_c, render::kRv) << env;
  EXPECT_GE(max_c, render::kRv * 6 / 10) << env;
}

TEST_P(RenderEnv, MaskRoadAndBackground) {
  const std::string env = GetParam();
  const Scene sn = make_scene(env, 300);
  const render::Camera cam = camera_for(env);
  render::BevRenderer r(sn.sc.network, cam);
  const auto img = frame(r, sn, view_center(env, sn));
  int white = 0, black_inside = 0, outside_nonzero = 0;
  for (int rr = 0; rr < 84; ++rr) {
    for (int cc = 0; cc < 84; ++cc) {
      const uint8_t v = img[rr * 84 + cc];
      if (cam.circle_mask && outside_circle(rr, cc, 84)) {
        outside_nonzero += v != 0;
      } else {
        white += v == render::kBackground;
        black_inside += v == render::kRoad;
      }
    }
  }
  EXPECT_EQ(outside_nonzero, 0) << env;
  EXPECT_GT(white, 200) << env;
  EXPECT_GT(black_inside, 100) << env;
}

// The road as geometry, independent of the rasterizer, in two bounds:
// - a subset of the painted road: each centreline segment's rectangle, a disc at every
//   interior vertex of a lane (covered by the miter quads), a smaller disc where a lane
//   continues into the next (radius h cos(turn/2), inside the bevel), junction polygons;
// - a superset: capsules (all points within half a width of a segment) and junctions.
struct RoadModel {
  struct Seg {
    sim::Vec2 a;
    double ux, uy, len, half;
  };
  struct Disc {
    sim::Vec2 c;
    double r;
  };
  std::vector<Seg> segs;
  std::vector<Disc> discs;
  std::vector<std::vector<sim::Vec2>> junctions;

  explicit RoadModel(const sim::Network& net) {
    std::vector<std::vector<Seg>> lane_segs(net.lanes.size());
    for (size_t l = 0; l < net.lanes.size(); ++l) {
      const sim::Lane& lane = net.lanes[l];
      for (int32_t k = lane.shape.begin; k + 1 < lane.shape.end(); ++k) {
        const sim::Vec2 a = net.shape_points[k], b = net.shape_points[k + 1];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        if (len > 1e-9) {
          lane_segs[l].push_back(
              {a, (b.x - a.x) / len, (b.y - a.y) / len, len, 0.5 * lane.width_m});
        }
      }
      for (size_t k = 1; k < lane_segs[l].size(); ++k)
        discs.push_back({lane_segs[l][k].a, 0.5 * lane.width_m});
      segs.insert(segs.end(), lane_segs[l].begin(), lane_segs[l].end());
    }
    for (const sim::Link& link : net.links) {
      const auto &from = lane_segs[link.from_lane], &to = lane_segs[link.to_lane];
      if (from.empty() || to.empty()) continue;
      const Seg& f = from.back();
      const sim::Vec2 end{f.a.x + f.ux * f.len, f.a.y + f.uy * f.len};
      if (std::hypot(end.x - to.front().a.x, end.y - to.front().a.y) > 1e-6) continue;
      const double cos_turn = std::clamp(f.ux * to.front().ux + f.uy * to.front().uy, -1.0, 1.0);
      const double cos_half = std::sqrt(0.5 * (1.0 + cos_turn));
      discs.push_back({end, std::min(f.half, to.front().half) * cos_half});
    }
    for (const sim::Range& r : net.junction_shapes) {
      junctions.emplace_back(net.junction_points.begin() + r.begin,
                             net.junction_points.begin() + r.end());
    }
  }
  static bool in_polygon(const std::vector<sim::Vec2>& poly, sim::Vec2 q) {
    bool in = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      const sim::Vec2 a = poly[i], b = poly[j];
      if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y))
        in = !in;
    }
    return in;
  }
  static double dist_to_edges(const std::vector<sim::Vec2>& poly, sim::Vec2 q) {
    double d = 1e300;
    for (size_t i = 0, k = poly.size() - 1; i < poly.size(); k = i++) {
      const double ex = poly[i].x - poly[k].x, ey = poly[i].y - poly[k].y, el = std::hypot(ex, ey);
      const double t = std::clamp(((q.x - poly[k].x) * ex + (q.y - poly[k].y) * ey) / el, 0.0, el);
      d = std::min(d, std::hypot(q.x - poly[k].x - t * ex / el, q.y - poly[k].y - t * ey / el));
    }
    return d;
  }
  // How deep q lies inside the subset (m): a lower bound of its distance to the background.
  double depth(sim::Vec2 q) const {
    double best = -1e300;
    for (const Seg& g : segs) {
      const double dx = q.x - g.a.x, dy = q.y - g.a.y, t = dx * g.ux + dy * g.uy;
      best = std::max(best, std::min({t, g.len - t, g.half - std::fabs(dx * g.uy - dy * g.ux)}));
    }
    for (const Disc& c : discs) best = std::max(best, c.r - std::hypot(q.x - c.c.x, q.y - c.c.y));
    for (const auto& j : junctions) {
      if (in_polygon(j, q)) best = std::max(best, dist_to_edges(j, q));
    }
    return best;
  }
  // Distance from q to the superset (m); <= 0 on it.
  double clearance(sim::Vec2 q) const {
    double d = 1e300;
    for (const Seg& g : segs) {
      const double dx = q.x - g.a.x, dy = q.y - g.a.y;
      const double t = std::clamp(dx * g.ux + dy * g.uy, 0.0, g.len);
      d = std::min(d, std::hypot(dx - t * g.ux, dy - t * g.uy) - g.half);
    }
    for (const auto& j : junctions) d = std::min(d, in_polygon(j, q) ? -1.0 : dist_to_edges(j, q));
    return d;
  }
};

// World coordinates of the view's top-left corner: the renderer snaps it to the road
// layer's pixel grid (nearest pixel), which this recomputes from the layer.
sim::Vec2 view_origin(const render::BevRenderer& r, sim::Vec2 c) {
  const render::RoadLayer& l = r.road_layer();
  const double mpp = l.metres_per_pixel, half = 0.5 * r.camera().size;
  return {l.origin_x + std::floor((c.x - l.origin_x) / mpp - half + 0.5) * mpp,
          l.origin_y - std::floor((l.origin_y - c.y) / mpp - half + 0.5) * mpp};
}

TEST_P(RenderEnv, RoadLayerIsPureBlackAndWhiteAwayFromEdges) {
  const std::string env = GetParam();
  Scene sn = make_scene(env, 0);
  std::fill(sn.s.active.begin(), sn.s.active.end(), 0);  // no vehicles at all
  const render::Camera cam = camera_for(env);
  render::BevRenderer r(sn.sc.network, cam);
  const RoadModel road(sn.sc.network);
  const double mpp = cam.metres_per_pixel();
  // Views on every lane's start: where strips meet (lane joints, lane drops, ramps, the
  // junction areas), which is where seams or double darkening would show.
  int inside = 0, outside = 0, uncertain = 0;
  for (const sim::Lane& lane : sn.sc.network.lanes) {
    const sim::Vec2 c = sn.sc.network.shape_points[lane.shape.begin];
    std::vector<uint8_t> img(84 * 84);
    r.render(sn.sc.params, sn.s, nullptr, c, img.data());
    const sim::Vec2 o = view_origin(r, c);
    for (int rr = 0; rr < 84; ++rr) {
      for (int cc = 0; cc < 84; ++cc) {
        if (cam.circle_mask && outside_circle(rr, cc, 84)) continue;
        const uint8_t v = img[rr * 84 + cc];
        const sim::Vec2 q{o.x + (cc + 0.5) * mpp, o.y - (rr + 0.5) * mpp};
        // Well clear of the superset (half a pixel diagonal, plus 0.1 m for miter tips
        // reaching past the capsules): background.
        if (road.clearance(q) > 0.75 * mpp + 0.1) {
          ++outside;
          ASSERT_EQ(v, render::kBackground) << env << " at " << cc << "," << rr;
          continue;
        }
        // 5 x 5 samples 0.25 px apart, each deeper than the 0.177 px half diagonal of its
        // cell in the subset: the whole pixel is road (also where it straddles several
        // strips, i.e. at every seam) and must be fully black.
        bool all_in = true;
        for (int i = 0; i < 5 && all_in; ++i) {
          for (int j = 0; j < 5 && all_in; ++j) {
            all_in = road.depth({o.x + (cc + 0.125 + 0.25 * i) * mpp,
                                 o.y - (rr + 0.125 + 0.25 * j) * mpp}) >= 0.18 * mpp;
          }
        }
        if (all_in) {
          ++inside;
          ASSERT_EQ(v, render::kRoad)
              << env << " at " << cc << "," << rr << " view on lane " << lane.edge_id;
        } else {
          ++uncertain;
        }
      }
    }
  }
  // The classes are not vacuous: most pixels are decided, both colours occur.
  EXPECT_GT(inside, 1000) << env;
  EXPECT_GT(outside, 1000) << env;
  EXPECT_LT(uncertain, (inside + outside) / 4) << env;
}

TEST_P(RenderEnv, HvGrayAppearsWhenAnHvIsInView) {
  const std::string env = GetParam();
  const Scene sn = make_scene(env, 300);
  render::BevRenderer r(sn.sc.network, camera_for(env));
  const auto img = frame(r, sn, view_center(env, sn));
  // Some pixel is (nearly) fully covered by an HV: 179 over black road.
  int near_hv = 0;
  for (uint8_t v : img) near_hv += v >= render::kHv - 8 && v <= render::kHv;
  EXPECT_GT(near_hv, 0) << env;
}

TEST_P(RenderEnv, SameStateSameBytesAndNoDependenceOnPreviousFrames) {
  const std::string env = GetParam();
  const Scene sn = make_scene(env, 200);
  const Scene later = make_scene(env, 260);
  render::BevRenderer r(sn.sc.network, camera_for(env));
  const sim::Vec2 c = view_center(env, sn);
  const auto a = frame(r, sn, c);
  const auto other = frame(r, later, view_center(env, later));  // dirties the scratch
  const auto b = frame(r, sn, c);
  render::BevRenderer fresh(sn.sc.network, camera_for(env));
  EXPECT_EQ(a, b) << env;
  EXPECT_EQ(a, frame(fresh, sn, c)) << env;
  EXPECT_NE(a, other) << env;
}

TEST_P(RenderEnv, MatchesGoldenImage) {
  const std::string env = GetParam();
  const Scene sn = make_scene(env, 300, 7);
  render::BevRenderer r(sn.sc.network, camera_for(env));
  const auto img = frame(r, sn, view_center(env, sn));
  const std::string path = std::string(MTC_TEST_DATA_DIR) + "/" + env + ".pgm";
  const char* update = std::getenv("MTC_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    io::write_pgm(path, img.data(), 84, 84);
    std::cout << "wrote " << path << "\n";
    return;
  }
  int w = 0, h = 0;
  const std::vector<uint8_t> golden = io::read_pgm(path, &w, &h);
  ASSERT_EQ(w, 84);
  ASSERT_EQ(h, 84);
  if (golden != img) {
    const std::string actual =
        (std::filesystem::temp_directory_path() / ("mtc_render_" + env + ".pgm")).string();
    io::write_pgm(actual, img.data(), 84, 84);
    int differ = 0;
    for (size_t k = 0; k < img.size(); ++k) differ += img[k] != golden[k];
    FAIL() << env << ": " << differ << " pixels differ from " << path << " (frame written to "
           << actual << "; MTC_UPDATE_GOLDEN=1 regenerates the goldens after an intended change)";
  }
}

INSTANTIATE_TEST_SUITE_P(RenderEnvs, RenderEnv,
                         ::testing::Values("ring", "figure_eight", "intersection", "merge",
                                           "bottleneck"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           return std::string(i.param);
                         });

TEST(RenderView, OffTheNetworkIsBackgroundThenMask) {
  const Scene sn = make_scene("ring", 0);
  render::BevRenderer r(sn.sc.network, camera_for("ring"));
  for (sim::Vec2 c : {sim::Vec2{5000.0, 0.0}, sim::Vec2{0.0, -1e12}, sim::Vec2{NAN, 0.0}}) {
    const auto img = frame(r, sn, c);
    for (int rr = 0; rr < 84; ++rr) {
      for (int cc = 0; cc < 84; ++cc) {
        ASSERT_EQ(img[rr * 84 + cc], outside_circle(rr, cc, 84) ? 0 : render::kBackground);
      }
    }
  }
}

TEST(RenderImageIo, PgmRoundTripAndErrorsNameThePath) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "mtc_image_io_test.pgm").string();
  std::vector<uint8_t> img(7 * 3);
  for (size_t k = 0; k < img.size(); ++k) img[k] = static_cast<uint8_t>(k * 37);
  io::write_pgm(path, img.data(), 7, 3);
  int w = 0, h = 0;
  EXPECT_EQ(io::read_pgm(path, &w, &h), img);
  EXPECT_EQ(w, 7);
  EXPECT_EQ(h, 3);
  const std::string missing = (dir / "mtc_no_such_image.pgm").string();
  try {
    io::read_pgm(missing, &w, &h);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string png = (dir / "mtc_image_io_test.png").string();
  io::write_png_gray(png, img.data(), 7, 3);
  EXPECT_GT(std::filesystem::file_size(png), 8u);
  std::filesystem::remove(path);
  std::filesystem::remove(png);
}

}  // namespace
}  // namespace mtc

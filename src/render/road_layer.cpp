#include "render/road_layer.h"

#include <algorithm>
#include <cmath>

#include "render/raster.h"

namespace mtc::render {
namespace {

// World -> layer pixels, north up.
struct LayerFrame {
  double origin_x, origin_y, mpp;
  PixelPoint operator()(sim::Vec2 p) const {
    return {static_cast<float>((p.x - origin_x) / mpp), static_cast<float>((origin_y - p.y) / mpp)};
  }
};

// All shapes are accumulated into ONE buffer and resolved once, so the road is the
// (winding-weighted) union of its pieces: consecutive quads of a strip share their joint
// edge exactly and those contributions cancel (no seam, as a max() of per-quad coverage
// would leave), while overlaps (a lane and its junction area, lanes converging at a merge)
// just clamp at full coverage (no double darkening of the interior). Every piece is given
// the same orientation first, otherwise opposite windings would cancel into holes. The
// one approximation: a pixel crossed by the edges of two overlapping pieces may count
// their shared part twice and come out a little darker than its true coverage.
void add_oriented(PixelPoint* pts, int n, const PixelBox& window, float* acc) {
  double area2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const PixelPoint a = pts[k], b = pts[(k + 1) % n];
    area2 += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
  }
  if (area2 < 0.0) std::reverse(pts, pts + n);
  accumulate_polygon(pts, n, window, acc);
}

// A lane strip as one quad per centreline segment. Interior vertices are offset along the
// miter (the bisector of the two segment normals, lengthened by 1/cos of half the turn)
// so the strip keeps its full width through bends and neighbouring quads meet edge to
// edge (quads built from each segment's own normal would gap on the outside of a bend
// and overlap on the inside).
void add_lane_strip(const sim::Network& net, const sim::Lane& lane, const LayerFrame& frame,
                    const PixelBox& window, float* acc) {
  // Centreline without repeated points (zero-length segments have no normal).
  std::vector<sim::Vec2> c;
  const sim::Vec2* p = net.shape_points.data() + lane.shape.begin;
  for (int32_t k = 0; k < lane.shape.count; ++k) {
    if (c.empty() || std::hypot(p[k].x - c.back().x, p[k].y - c.back().y) > 1e-9) c.push_back(p[k]);
  }
  const size_t n = c.size();
  if (n < 2) return;
  std::vector<sim::Vec2> normal(n - 1);  // left normal of each segment
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dx = c[k + 1].x - c[k].x, dy = c[k + 1].y - c[k].y, len = std::hypot(dx, dy);
    normal[k] = {-dy / len, dx / len};
  }
  const double half = 0.5 * lane.width_m;
  std::vector<sim::Vec2> left(n), right(n);
  for (size_t k = 0; k < n; ++k) {
    const sim::Vec2 na = normal[k == 0 ? 0 : k - 1], nb = normal[k + 1 == n ? n - 2 : k];
    // The miter direction; a near reversal has none: fall back to the incoming normal.
    double mx = na.x, my = na.y;
    const double mlen = std::hypot(na.x + nb.x, na.y + nb.y);
    if (mlen >= 1e-6) {
      mx = (na.x + nb.x) / mlen;
      my = (na.y + nb.y) / mlen;
    }
    // Limit the miter (at most 4 half widths) for sharp turns, as stroking libraries do.
    const double cos_half = std::max(0.25, mx * nb.x + my * nb.y);
    const double off = half / cos_half;
    left[k] = {c[k].x + mx * off, c[k].y + my * off};
    right[k] = {c[k].x - mx * off, c[k].y - my * off};
  }
  for (size_t k = 0; k + 1 < n; ++k) {
    PixelPoint quad[4] = {frame(left[k]), frame(left[k + 1]), frame(right[k + 1]), frame(right[k])};
    add_oriented(quad, 4, window, acc);
  }
}

// Unit direction of a lane's shape leaving its first point (at_end false) or arriving at
// its last point (at_end true), skipping repeated points; {0, 0} if the shape is a point.
sim::Vec2 end_direction(const sim::Network& net, const sim::Lane& lane, bool at_end) {
  const sim::Vec2* p = net.shape_points.data() + lane.shape.begin;
  const int32_t n = lane.shape.count;
  const sim::Vec2 anchor = at_end ? p[n - 1] : p[0];
  for (int32_t k = 1; k < n; ++k) {
    const sim::Vec2 q = at_end ? p[n - 1 - k] : p[k];
    const double dx = q.x - anchor.x, dy = q.y - anchor.y, len = std::hypot(dx, dy);
    if (len > 1e-9) return at_end ? sim::Vec2{-dx / len, -dy / len} : sim::Vec2{dx / len, dy / len};
  }
  return {0.0, 0.0};
}

// Where lane `from` continues into lane `to` at a different heading, the end edge of the
// first strip and the start edge of the second open a wedge on the outside of the turn
// (an arc's first chord after a straight, the bottleneck's lane drops): fill it with the
// bevel triangle between the two edges. The inside of the turn, where the strips overlap,
// needs nothing.
void add_bevel(const sim::Network& net, const sim::Lane& from, const sim::Lane& to,
               const LayerFrame& frame, const PixelBox& window, float* acc) {
  const sim::Vec2 joint = net.shape_points[from.shape.end() - 1];
  const sim::Vec2 start = net.shape_points[to.shape.begin];
  if (std::hypot(joint.x - start.x, joint.y - start.y) > 1e-6) return;  // not end to start
  const sim::Vec2 u1 = end_direction(net, from, true), u2 = end_direction(net, to, false);
  const double turn = u1.x * u2.y - u1.y * u2.x;  // > 0: left turn, the outside is right
  if (std::fabs(turn) < 1e-9) return;
  const double side = turn > 0.0 ? -1.0 : 1.0;
  const double h1 = 0.5 * from.width_m * side, h2 = 0.5 * to.width_m * side;
  PixelPoint tri[3] = {frame(joint), frame({joint.x - u1.y * h1, joint.y + u1.x * h1}),
                       frame({joint.x - u2.y * h2, joint.y + u2.x * h2})};
  add_oriented(tri, 3, window, acc);
}

// Joins every link's lanes. netconvert-style connector stubs (0.1 m junction lanes, often
// drawn off the driving direction and not ending where the next lane starts, e.g. the
// figure eight's four joints) break the chain, so a lane shorter than its half width is
// looked through: its predecessor is also joined to its successors directly.
void add_link_bevels(const sim::Network& net, const LayerFrame& frame, const PixelBox& window,
                     float* acc) {
  for (const sim::Link& link : net.links) {
    const sim::Lane& from = net.lanes[link.from_lane];
    const sim::Lane& to = net.lanes[link.to_lane];
    add_bevel(net, from, to, frame, window, acc);
    if (to.shape_length_m >= 0.5 * to.width_m) continue;
    for (int32_t k = to.links.begin; k < to.links.end(); ++k) {
      add_bevel(net, from, net.lanes[net.links[k].to_lane], frame, window, acc);
    }
  }
}

}  // namespace

RoadLayer build_road_layer(const sim::Network& net, double metres_per_pixel, double margin_m,
                           uint8_t road, uint8_t background) {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0, max_half = 0.0;
  bool any = false;
  auto grow = [&](sim::Vec2 q) {
    if (!any) x0 = x1 = q.x, y0 = y1 = q.y, any = true;
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  };
  for (const sim::Vec2& q : net.shape_points) grow(q);
  for (const sim::Vec2& q : net.junction_points) grow(q);
  for (const sim::Lane& l : net.lanes) max_half = std::max(max_half, 0.5 * l.width_m);
  const double pad = margin_m + max_half;
  RoadLayer layer;
  layer.metres_per_pixel = metres_per_pixel;
  layer.origin_x = x0 - pad;
  layer.origin_y = y1 + pad;
  layer.width = static_cast<int>(std::ceil((x1 - x0 + 2.0 * pad) / metres_per_pixel));
  layer.height = static_cast<int>(std::ceil((y1 - y0 + 2.0 * pad) / metres_per_pixel));
  const PixelBox window{0, 0, layer.width, layer.height};
  std::vector<float> acc(static_cast<size_t>(window.stride()) * window.height(), 0.0f);
  const LayerFrame frame{layer.origin_x, layer.origin_y, metres_per_pixel};

  for (const sim::Lane& l : net.lanes) add_lane_strip(net, l, frame, window, acc.data());
  add_link_bevels(net, frame, window, acc.data());
  std::vector<PixelPoint> poly;
  for (const sim::Range& r : net.junction_shapes) {
    poly.clear();
    for (int32_t k = r.begin; k < r.end(); ++k) poly.push_back(frame(net.junction_points[k]));
    add_oriented(poly.data(), static_cast<int>(poly.size()), window, acc.data());
  }
  resolve_coverage(window, acc.data());

  layer.pixels.resize(static_cast<size_t>(layer.width) * layer.height);
  const float bg = background, rd = road;
  for (int r = 0; r < layer.height; ++r) {
    const float* row = acc.data() + static_cast<size_t>(r) * window.stride();
    uint8_t* out = layer.pixels.data() + static_cast<size_t>(r) * layer.width;
    for (int c = 0; c < layer.width; ++c) {
      out[c] = static_cast<uint8_t>(bg + (rd - bg) * row[c] + 0.5f);
    }
  }
  return layer;
}

}  // namespace mtc::render

#include "render/bev.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "render/raster.h"

namespace mtc::render {
namespace {

// sumo-gui's vehicleQuality 0 shapes (reference notes Sec. 2.1): SUMO switches from the
// triangle to the pointed box at 8 m; the nose is the front 15 % of the length.
inline constexpr double kBoxMinLengthM = 8.0;
inline constexpr double kNoseFraction = 0.15;

bool overlaps(const WorldBox& a, const WorldBox& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

}  // namespace

BevRenderer::BevRenderer(const sim::Network& net, const Camera& cam)
    : cam_(cam),
      mpp_(cam.metres_per_pixel()),
      layer_(build_road_layer(net, mpp_, cam.radius_m, kRoad, kBackground)),
      lanes_(net),
      mask_(static_cast<size_t>(cam.size) * cam.size),
      scratch_(static_cast<size_t>(cam.size + 1) * cam.size, 0.0f),
      lane_visible_(net.lanes.size(), 0) {
  // The inscribed circle as OpenCV's filled circle of radius size/2 about the centre
  // (reference notes 2.2 step 6), tested at pixel centres; all 0xFF without a mask, so
  // the crop applies it unconditionally.
  const double half = 0.5 * cam.size;
  for (int r = 0; r < cam.size; ++r) {
    for (int c = 0; c < cam.size; ++c) {
      const double dx = c + 0.5 - half, dy = r + 0.5 - half;
      mask_[static_cast<size_t>(r) * cam.size + c] =
          !cam.circle_mask || dx * dx + dy * dy <= half * half ? 0xFF : 0;
    }
  }
  // A circle meets each row in one run of columns: the crop copies only that run.
  row_lo_.assign(static_cast<size_t>(cam.size), 0);
  row_hi_.assign(static_cast<size_t>(cam.size), 0);
  for (int r = 0; r < cam.size; ++r) {
    const uint8_t* m = mask_.data() + static_cast<size_t>(r) * cam.size;
    int lo = 0, hi = cam.size;
    while (lo < cam.size && m[lo] == 0) ++lo;
    while (hi > lo && m[hi - 1] == 0) --hi;
    row_lo_[r] = lo;
    row_hi_[r] = hi;
  }
  blank_.resize(mask_.size());
  for (size_t k = 0; k < mask_.size(); ++k) blank_[k] = kBackground & mask_[k];
}

namespace {

// Image pixels of the view: x_px = (x - ox) * inv, y_px = (oy - y) * inv, n x n.
struct ViewFrame {
  double ox, oy, inv;
  int n;
};

// One vehicle, its front bumper at pose ps, as a filled polygon (a box, or a box with a nose
// for vehicles long enough to show one), then re-masked where it touched (mask: null for no
// circle mask; the crop masked everything else already).
void draw_vehicle(const sim::VehicleType& t, const Pose& ps, const ViewFrame& v, bool rv,
                  const uint8_t* mask, float* scratch, uint8_t* out) {
  const int n = v.n;
  const double fx = (ps.p.x - v.ox) * v.inv, fy = (v.oy - ps.p.y) * v.inv;
  // Backwards along the vehicle and to its left, in image pixels (the y axis flips).
  const double bx = -ps.ux, by = ps.uy, lx = -ps.uy, ly = -ps.ux;
  const double len = t.length_m * v.inv, hw = 0.5 * t.width_m * v.inv;
  // The whole shape lies within len + hw of its front bumper: skip it when that disc
  // misses the view (most vehicles of a lane that reaches into the view).
  const double reach_px = len + hw + 1.0;
  if (fx < -reach_px || fy < -reach_px || fx > n + reach_px || fy > n + reach_px) return;
  auto at = [&](double back, double left) {
    return PixelPoint{static_cast<float>(fx + bx * back + lx * left),
                      static_cast<float>(fy + by * back + ly * left)};
  };
  PixelPoint pts[5];
  int np = 0;
  pts[np++] = at(0.0, 0.0);
  if (t.length_m < kBoxMinLengthM) {
    pts[np++] = at(len, hw);
    pts[np++] = at(len, -hw);
  } else {
    pts[np++] = at(kNoseFraction * len, hw);
    pts[np++] = at(len, hw);
    pts[np++] = at(len, -hw);
    pts[np++] = at(kNoseFraction * len, -hw);
  }
  const PixelBox box = fill_polygon(pts, np, rv ? kRv : kHv, out, n, n, scratch);
  if (mask == nullptr) return;
  for (int r = box.y0; r < box.y1; ++r) {
    uint8_t* __restrict row = out + static_cast<std::ptrdiff_t>(r) * n;
    const uint8_t* __restrict m = mask + static_cast<std::ptrdiff_t>(r) * n;
    for (int c = box.x0; c < box.x1; ++c) row[c] &= m[c];
  }
}

}  // namespace

void BevRenderer::render(const sim::Params& params, const sim::State& s, const uint8_t* draw_as_rv,
                         sim::Vec2 center, uint8_t* out) {
  const int n = cam_.size;
  // The static layer is reused every frame. To crop it exactly (a copy, no resampling
  // blur) the view's top-left corner snaps to the layer's pixel grid (nearest pixel);
  // vehicles are then drawn at their exact sub-pixel positions relative to that snapped
  // origin, so `center` lies within half a pixel of the image centre.
  double uf = std::floor((center.x - layer_.origin_x) / mpp_ - 0.5 * n + 0.5);
  double vf = std::floor((layer_.origin_y - center.y) / mpp_ - 0.5 * n + 0.5);
  // A centre far off the network (or NaN) shows background only; keep the integers sane.
  if (!(std::fabs(uf) < 1e8)) uf = -1e8;
  if (!(std::fabs(vf) < 1e8)) vf = -1e8;
  const int64_t u0 = static_cast<int64_t>(uf), v0 = static_cast<int64_t>(vf);
  const int64_t lw = layer_.width, lh = layer_.height;
  const int64_t c_lo = std::clamp<int64_t>(-u0, 0, n), c_hi = std::clamp<int64_t>(lw - u0, 0, n);
  const uint8_t* mask = mask_.data();
  // Start from the blank frame (background inside the circle, 0 outside: one copy), then
  // copy, row by row, the part of the layer that lies inside the circle.
  std::memcpy(out, blank_.data(), blank_.size());
  for (int r = 0; r < n; ++r) {
    const int64_t lr = v0 + r;
    if (lr < 0 || lr >= lh) continue;
    const int64_t a = std::max<int64_t>(row_lo_[r], c_lo), b = std::min<int64_t>(row_hi_[r], c_hi);
    if (a >= b) continue;
    std::memcpy(out + static_cast<std::ptrdiff_t>(r) * n + a,
                layer_.pixels.data() + lr * lw + u0 + a, static_cast<size_t>(b - a));
  }

  // World -> image pixels: x_px = (x - ox) / mpp, y_px = (oy - y) / mpp (north up).
  const double ox = layer_.origin_x + uf * mpp_, oy = layer_.origin_y - vf * mpp_;
  const double inv = 1.0 / mpp_;
  // Lanes whose centreline box, grown by the longest vehicle, misses the view cannot hold
  // a visible vehicle: skip their vehicles before locating them on the lane.
  double reach = 0.0;
  for (const sim::VehicleType& t : params.types) reach = std::max(reach, t.length_m + t.width_m);
  const WorldBox view{ox - reach, oy - n * mpp_ - reach, ox + n * mpp_ + reach, oy + reach};
  for (int32_t l = 0; l < lanes_.num_lanes(); ++l) {
    lane_visible_[l] = overlaps(lanes_.bounds(l), view);
  }

  // Visit only the vehicles of visible lanes through the state's lane index (kept current
  // by sim::step and sim::refresh), lane by lane, rear to front: a 1 km bottleneck holds
  // hundreds of vehicles but a view sees a dozen.
  // (A state whose index is stale — vehicles added by hand without sim::refresh — is
  // drawn by scanning every slot instead.)
  const bool indexed = static_cast<int32_t>(s.lane_start.size()) == lanes_.num_lanes() + 1 &&
                       s.num_pending == 0 && !s.index_dirty;
  int32_t lane_cursor = 0, k = indexed ? 0 : -1, k_end = 0;
  for (;;) {
    int32_t id = -1;
    if (indexed) {
      while (k >= k_end && lane_cursor < lanes_.num_lanes()) {
        const int32_t l = lane_cursor++;
        if (!lane_visible_[l]) continue;
        k = s.lane_start[l];
        k_end = s.lane_start[l + 1];
      }
      if (k >= k_end) break;
      id = s.lane_order[k++];
    } else {
      if (++k >= s.capacity()) break;
      id = k;
    }
    const int32_t lane = s.lane[id];
    if (!s.active[id] || lane < 0 || !lane_visible_[lane]) continue;
    const bool rv = draw_as_rv != nullptr && draw_as_rv[id] != 0;
    draw_vehicle(params.types[s.type[id]], lanes_.pose(lane, s.pos_m[id]), {ox, oy, inv, n}, rv,
                 cam_.circle_mask ? mask : nullptr, scratch_.data(), out);
  }
}

sim::Vec2 vehicle_center(const sim::Network& net, const sim::Params& params, const sim::State& s,
                         int32_t id) {
  if (id < 0 || id >= s.capacity() || !s.active[id] || s.lane[id] < 0) return {};
  const sim::Route& route = net.routes[s.route[id]];
  int32_t lane = s.lane[id], rp = s.route_pos[id];
  double pos = s.pos_m[id];
  // The body is drawn L world metres long behind the bumper, so walk back L/2 drawn
  // metres. Positions scale onto lane shapes (Network::position): the bottleneck's edges
  // drive 280 m over 240 drawn, the ring's 0.1 m junction lanes are drawn as points.
  double back_m = 0.5 * params.types[s.type[id]].length_m;
  // The rear half may reach back over several short lanes, so walk as far as needed. A
  // looping route's first lane is entered from its last one (every looping route in mtc
  // loops to lane 0); an open route's first lane has nothing behind it: clamp there.
  for (int32_t guard = 0; guard <= route.lanes.count; ++guard) {
    const sim::Lane& l = net.lanes[lane];
    const double scale = l.length_m > 0.0 ? l.shape_length_m / l.length_m : 0.0;
    const double drawn = std::clamp(pos, 0.0, l.length_m) * scale;
    if (scale > 0.0 && drawn >= back_m) return net.position(lane, pos - back_m / scale);
    back_m -= drawn;
    int32_t prev = rp - 1;
    if (rp == 0) {
      if (route.loop_to < 0) break;
      prev = route.lanes.count - 1;
    }
    rp = prev;
    lane = net.route_lane(s.route[id], rp);
    pos = net.lanes[lane].length_m;
  }
  return net.position(lane, 0.0);
}

}  // namespace mtc::render

#pragma once
// Lane geometry prepared for per-frame lookups by the renderer.
//
// pose() is the polyline interpolation of sim::Network::position/heading (same clamping,
// same segment choice, positions scaled onto the drawn shape), but with each segment's
// cumulative start distance and unit direction precomputed: a binary search instead of a
// walk with one hypot per segment (the ring's quarter lanes have 40 segments), and no
// atan2/cos/sin per vehicle. Results agree with Network to rounding (~1e-12 m).
#include <cstdint>
#include <vector>

#include "sim/network.h"

namespace mtc::render {

struct Pose {
  sim::Vec2 p;                // world position (m)
  double ux = 1.0, uy = 0.0;  // unit heading, (cos, sin) of Network::heading
};

// Axis-aligned world rectangle (m).
struct WorldBox {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

class LaneTable {
 public:
  explicit LaneTable(const sim::Network& net);
  Pose pose(int32_t lane, double s_m) const;
  // Bounding box of the lane's centreline points.
  const WorldBox& bounds(int32_t lane) const { return bounds_[lane]; }
  int32_t num_lanes() const { return static_cast<int32_t>(lanes_.size()); }

 private:
  struct LaneInfo {
    int32_t seg_begin = 0, seg_count = 0;  // into segs_
    double length_m = 0.0;                 // driving length
    double scale = 0.0;                    // shape length / driving length
  };
  struct Segment {
    double start_m = 0.0, end_m = 0.0;  // cumulative geometric distance along the shape
    sim::Vec2 a, b;
    double ux = 1.0, uy = 0.0;
  };
  std::vector<LaneInfo> lanes_;
  std::vector<Segment> segs_;  // zero-length segments dropped (their heading is undefined)
  std::vector<WorldBox> bounds_;
};

}  // namespace mtc::render

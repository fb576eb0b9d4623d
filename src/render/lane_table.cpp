#include "render/lane_table.h"

#include <algorithm>
#include <cmath>

namespace mtc::render {

LaneTable::LaneTable(const sim::Network& net) {
  lanes_.reserve(net.lanes.size());
  bounds_.reserve(net.lanes.size());
  for (const sim::Lane& l : net.lanes) {
    LaneInfo info;
    info.seg_begin = static_cast<int32_t>(segs_.size());
    info.length_m = l.length_m;
    info.scale = l.length_m > 0.0 ? l.shape_length_m / l.length_m : 0.0;
    const sim::Vec2* p = net.shape_points.data() + l.shape.begin;
    WorldBox box{p[0].x, p[0].y, p[0].x, p[0].y};
    double cum = 0.0;
    for (int32_t k = 0; k + 1 < l.shape.count; ++k) {
      box.x0 = std::min(box.x0, p[k + 1].x), box.x1 = std::max(box.x1, p[k + 1].x);
      box.y0 = std::min(box.y0, p[k + 1].y), box.y1 = std::max(box.y1, p[k + 1].y);
      const double len = std::hypot(p[k + 1].x - p[k].x, p[k + 1].y - p[k].y);
      if (!(len > 0.0)) continue;
      segs_.push_back({cum, cum + len, p[k], p[k + 1], (p[k + 1].x - p[k].x) / len,
                       (p[k + 1].y - p[k].y) / len});
      cum += len;
    }
    if (segs_.size() == static_cast<size_t>(info.seg_begin)) {
      segs_.push_back({0.0, 0.0, p[0], p[0], 1.0, 0.0});  // a lane drawn as a single point
    }
    info.seg_count = static_cast<int32_t>(segs_.size()) - info.seg_begin;
    lanes_.push_back(info);
    bounds_.push_back(box);
  }
}

Pose LaneTable::pose(int32_t lane, double s_m) const {
  const LaneInfo& info = lanes_[lane];
  const double d = std::clamp(s_m, 0.0, info.length_m) * info.scale;
  // First segment whose end reaches d (the last one if rounding leaves d beyond it), as
  // Network's walk picks it.
  const Segment* first = segs_.data() + info.seg_begin;
  const Segment* last = first + info.seg_count - 1;
  const Segment* seg = std::lower_bound(
      first, last, d, [](const Segment& sg, double dist) { return sg.end_m < dist; });
  const double len = seg->end_m - seg->start_m;
  const double t = len > 0.0 ? std::clamp((d - seg->start_m) / len, 0.0, 1.0) : 0.0;
  return {{seg->a.x + t * (seg->b.x - seg->a.x), seg->a.y + t * (seg->b.y - seg->a.y)},
          seg->ux,
          seg->uy};
}

}  // namespace mtc::render

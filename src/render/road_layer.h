#pragma once
// The static part of every bird's-eye view: lanes and junction areas, rasterised once at
// the camera's scale and cropped (memcpy of rows) for every frame.
#include <cstdint>
#include <vector>

#include "sim/network.h"

namespace mtc::render {

struct RoadLayer {
  int width = 0, height = 0;  // pixels
  // World coordinates of the north-west corner of pixel (0, 0); pixel (c, r) covers
  // x in [origin_x + c mpp, origin_x + (c+1) mpp], y in [origin_y - (r+1) mpp, origin_y - r mpp].
  double origin_x = 0.0, origin_y = 0.0;
  double metres_per_pixel = 1.0;
  std::vector<uint8_t> pixels;  // (height, width) row-major
};

// Every lane as a strip of its width_m around its centreline, plus the junction polygons,
// in `road` gray on `background`, anti-aliased by exact area coverage, over the network's
// bounding box grown by margin_m on every side.
RoadLayer build_road_layer(const sim::Network& net, double metres_per_pixel, double margin_m,
                           uint8_t road, uint8_t background);

}  // namespace mtc::render

#pragma once
// Bird's-eye-view images of the simulation, as the paper's policies see them (spec
// ENVIRONMENTS.md "Pixels"; the authors' sumo-gui screenshots, reference notes Sec. 2):
// white background, black lanes and junction areas, HVs as cyan-gray and RVs as red-gray
// triangles (pointed boxes when 8 m or longer), north up, black outside the circle mask.
//
// The renderer reads `const State&` and writes bytes; it owns its buffers, so render()
// neither allocates nor touches the simulation.
#include <cstdint>
#include <vector>

#include "render/camera.h"
#include "render/lane_table.h"
#include "render/road_layer.h"
#include "sim/network.h"
#include "sim/state.h"
#include "sim/step.h"

namespace mtc::render {

// Grays of sumo-gui's colours after PIL's ITU-R 601 "L" conversion: white, black,
// cyan (0, 255, 255) -> 179, red (255, 0, 0) -> 76.
inline constexpr uint8_t kBackground = 255, kRoad = 0, kHv = 179, kRv = 76;

class BevRenderer {
 public:
  // Rasterises the static road layer (every lane as a strip of its width_m around its
  // centreline polyline, plus net.junction_shapes polygons, kRoad on kBackground) ONCE at
  // the camera's scale, covering the network's bounding box plus radius_m margin on every
  // side. The renderer keeps its own copy of the lane geometry: `net` may go away.
  BevRenderer(const sim::Network& net, const Camera& cam);

  // Writes cam.size * cam.size bytes to out: the view centred on world point `center`
  // (north up, world frame, not rotated), every active vehicle drawn on top with
  // area-coverage anti-aliasing, gray kRv if draw_as_rv[id] != 0 else kHv (draw_as_rv may
  // be null: all HVs; else it holds s.capacity() bytes). Shape: front bumper at the lane
  // position, heading along the lane there; length L and width from its type; L < 8 m an
  // isosceles triangle (apex at the front bumper, full-width base at the rear), else a
  // pentagon (full-width rectangle over the rear 85 %, pointed nose over the front 15 %).
  // Then the circle mask if enabled. No heap allocation.
  void render(const sim::Params& params, const sim::State& s, const uint8_t* draw_as_rv,
              sim::Vec2 center, uint8_t* out);

  const Camera& camera() const { return cam_; }
  const RoadLayer& road_layer() const { return layer_; }
  // (size, size): 0xFF where render() keeps the pixel, 0 where the circle mask blackens it.
  const std::vector<uint8_t>& mask() const { return mask_; }

 private:
  Camera cam_;
  double mpp_;
  RoadLayer layer_;
  LaneTable lanes_;
  std::vector<uint8_t> mask_;  // (size, size): 0xFF inside the circle (or no mask), else 0
  std::vector<int32_t> row_lo_, row_hi_;  // (size) the circle's columns [lo, hi) in each row
  std::vector<uint8_t> blank_;            // (size, size): background inside the circle, 0 outside
  std::vector<float> scratch_;            // (size, size + 1) accumulation rows, kept zeroed
  std::vector<uint8_t> lane_visible_;     // (num_lanes) per-frame culling flags
};

// Centre point of vehicle id: the midpoint of its body, half its length behind the front
// bumper along its route (in drawn metres, as render() draws the body; if the rear half
// reaches back onto earlier route lanes, walk back along the route; a route with nothing
// behind its first lane clamps at that lane's start). {0, 0} for an inactive id.
sim::Vec2 vehicle_center(const sim::Network& net, const sim::Params& params, const sim::State& s,
                         int32_t id);

}  // namespace mtc::render

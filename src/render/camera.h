#pragma once
// What one bird's-eye-view image shows: its size in pixels and the world radius it spans.
namespace mtc::render {

// The paper's views are fixed metric radii (ring 28.75 m, figure eight 21.25 m, merge
// 41.25 m, bottleneck 25 m; the intersection a 50 m square, radius 25 m, no mask), always
// drawn into 84 x 84 pixels.
struct Camera {
  int size = 84;            // output is size x size gray bytes, row-major, row 0 = north (top)
  double radius_m = 28.75;  // metres per pixel = 2 * radius_m / size
  bool circle_mask = true;  // pixels whose centre lies outside the inscribed circle are 0

  double metres_per_pixel() const { return 2.0 * radius_m / size; }
};

}  // namespace mtc::render

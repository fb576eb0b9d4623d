// The coverage rasterizer: exact pixel areas, exact clipping, clamped overlaps, blending.
#include "render/raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mtc {
namespace {

using render::PixelBox;
using render::PixelPoint;

// Coverage of a polygon over a window (window coordinates = image coordinates).
std::vector<float> coverage(const std::vector<PixelPoint>& poly, const PixelBox& win) {
  std::vector<float> acc(static_cast<size_t>(win.stride()) * win.height(), 0.0f);
  render::accumulate_polygon(poly.data(), static_cast<int>(poly.size()), win, acc.data());
  render::resolve_coverage(win, acc.data());
  return acc;
}

float at(const std::vector<float>& cov, const PixelBox& win, int x, int y) {
  return cov[static_cast<size_t>(y - win.y0) * win.stride() + (x - win.x0)];
}

double total(const std::vector<float>& cov, const PixelBox& win) {
  double sum = 0.0;
  for (int y = win.y0; y < win.y1; ++y) {
    for (int x = win.x0; x < win.x1; ++x) sum += at(cov, win, x, y);
  }
  return sum;
}

double area(const std::vector<PixelPoint>& poly) {
  double a2 = 0.0;
  for (size_t k = 0; k < poly.size(); ++k) {
    const PixelPoint a = poly[k], b = poly[(k + 1) % poly.size()];
    a2 += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
  }
  return std::fabs(a2) / 2.0;
}

TEST(RasterCoverage, FullyCoveredPixelIsOneAndCornersAreQuarters) {
  const PixelBox win{0, 0, 5, 5};
  const auto cov = coverage({{0.5f, 0.5f}, {3.5f, 0.5f}, {3.5f, 3.5f}, {0.5f, 3.5f}}, win);
  EXPECT_NEAR(at(cov, win, 1, 1), 1.0f, 1e-6);
  EXPECT_NEAR(at(cov, win, 2, 2), 1.0f, 1e-6);
  EXPECT_NEAR(at(cov, win, 0, 0), 0.25f, 1e-6);
  EXPECT_NEAR(at(cov, win, 3, 1), 0.5f, 1e-6);
  EXPECT_NEAR(at(cov, win, 4, 4), 0.0f, 1e-6);
}

TEST(RasterCoverage, AxisAlignedEdgeThroughPixelMiddleIsHalf) {
  const PixelBox win{0, 0, 6, 4};
  // Both orientations: the sign of the accumulated area must not matter.
  for (bool reversed : {false, true}) {
    std::vector<PixelPoint> poly = {{2.5f, -1.0f}, {10.0f, -1.0f}, {10.0f, 1.5f}, {2.5f, 1.5f}};
    if (reversed) std::reverse(poly.begin(), poly.end());
    const auto cov = coverage(poly, win);
    EXPECT_NEAR(at(cov, win, 2, 0), 0.5f, 1e-6);  // vertical edge x = 2.5
    EXPECT_NEAR(at(cov, win, 3, 1), 0.5f, 1e-6);  // horizontal edge y = 1.5
    EXPECT_NEAR(at(cov, win, 2, 1), 0.25f, 1e-6);
    EXPECT_NEAR(at(cov, win, 4, 0), 1.0f, 1e-6);
    EXPECT_NEAR(at(cov, win, 1, 0), 0.0f, 1e-6);
    EXPECT_NEAR(at(cov, win, 4, 2), 0.0f, 1e-6);
  }
}

TEST(RasterCoverage, TriangleTotalCoverageIsItsArea) {
  const PixelBox win{0, 0, 12, 12};
  const std::vector<std::vector<PixelPoint>> tris = {
      {{0.3f, 0.7f}, {7.9f, 2.2f}, {3.1f, 6.6f}},
      {{5.5f, 0.2f}, {5.9f, 11.3f}, {5.2f, 11.0f}},     // thin, steep
      {{0.1f, 5.05f}, {11.8f, 5.6f}, {11.9f, 5.3f}},    // thin, flat
      {{1.0f, 1.0f}, {2.0f, 1.0f}, {1.5f, 1.3f}},       // inside one row
      {{2.25f, 3.75f}, {2.75f, 3.25f}, {2.5f, 3.9f}}};  // inside one pixel
  for (const auto& t : tris) {
    const auto cov = coverage(t, win);
    EXPECT_NEAR(total(cov, win), area(t), 1e-3 * area(t));
  }
}

TEST(RasterCoverage, ClippedPolygonMatchesTheSameCutFromALargerWindow) {
  // A triangle crossing all four sides of the 10 x 10 image: each pixel's coverage must
  // equal the one computed in a window that holds the whole triangle.
  const std::vector<PixelPoint> tri = {{-6.3f, 2.1f}, {15.7f, -4.4f}, {7.2f, 17.9f}};
  const PixelBox small{0, 0, 10, 10}, big{-8, -6, 18, 20};
  const auto a = coverage(tri, small), b = coverage(tri, big);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) EXPECT_NEAR(at(a, small, x, y), at(b, big, x, y), 1e-5);
  }
  EXPECT_NEAR(total(b, big), area(tri), 1e-3 * area(tri));
}

TEST(RasterCoverage, NeverExceedsOneAndOverlapsClamp) {
  const PixelBox win{0, 0, 16, 16};
  std::vector<float> acc(static_cast<size_t>(win.stride()) * win.height(), 0.0f);
  const std::vector<PixelPoint> a = {{1.2f, 1.7f}, {14.1f, 3.3f}, {6.6f, 13.9f}};
  const std::vector<PixelPoint> b = {{3.3f, 0.4f}, {15.5f, 12.2f}, {0.6f, 9.9f}, {2.0f, 4.0f}};
  for (int k = 0; k < 3; ++k) render::accumulate_polygon(a.data(), 3, win, acc.data());
  render::accumulate_polygon(b.data(), 4, win, acc.data());
  render::resolve_coverage(win, acc.data());
  float max_c = 0.0f;
  int full = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float c = at(acc, win, x, y);
      EXPECT_GE(c, 0.0f);
      EXPECT_LE(c, 1.0f);
      max_c = std::max(max_c, c);
      full += c == 1.0f;
    }
  }
  EXPECT_EQ(max_c, 1.0f);
  EXPECT_GT(full, 20);
}

TEST(RasterFill, BlendsByCoverageTouchesOnlyItsBoxAndLeavesScratchZeroed) {
  const int w = 8, h = 6;
  std::vector<uint8_t> img(w * h, 200);
  std::vector<float> scratch((w + 1) * h, 0.0f);
  // Square [2, 4.5] x [1, 3]: columns 2, 3 full, column 4 half.
  const PixelPoint sq[4] = {{2.0f, 1.0f}, {4.5f, 1.0f}, {4.5f, 3.0f}, {2.0f, 3.0f}};
  render::fill_polygon(sq, 4, 100, img.data(), w, h, scratch.data());
  EXPECT_EQ(img[1 * w + 2], 100);
  EXPECT_EQ(img[2 * w + 3], 100);
  EXPECT_EQ(img[1 * w + 4], 150);
  EXPECT_EQ(img[1 * w + 1], 200);
  EXPECT_EQ(img[0 * w + 3], 200);
  EXPECT_EQ(img[3 * w + 3], 200);
  for (float v : scratch) ASSERT_EQ(v, 0.0f);
  // Entirely outside, or degenerate: nothing changes.
  const PixelPoint off[3] = {{-9.0f, 1.0f}, {-1.0f, 1.0f}, {-4.0f, 5.0f}};
  const PixelPoint nan[3] = {{NAN, 1.0f}, {3.0f, 1.0f}, {4.0f, 5.0f}};
  const std::vector<uint8_t> before = img;
  render::fill_polygon(off, 3, 0, img.data(), w, h, scratch.data());
  render::fill_polygon(nan, 3, 0, img.data(), w, h, scratch.data());
  EXPECT_EQ(img, before);
}

}  // namespace
}  // namespace mtc

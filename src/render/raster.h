#pragma once
// Exact area-coverage polygon rasterizer (signed-area accumulation, as in font-rs by Raph
// Levien and stb_truetype v2): every edge adds, per pixel row it crosses, the signed area
// it leaves to its right into an accumulation buffer; a prefix sum along each row then
// yields the winding-weighted covered area of every pixel. Exact for any simple polygon,
// no supersampling, and a car 2.6 px wide keeps its true (fractional) ink.
//
// Pixel frame: x to the right, y down, pixel (c, r) is the unit square [c, c+1) x [r, r+1).
// An accumulation window holds `height` rows of `width + 1` floats: edges may deposit into
// the cell just right of the last column, which is never read.
#include <cstdint>

namespace mtc::render {

struct PixelPoint {
  float x = 0.0f, y = 0.0f;
};

// A rectangle of pixels [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int stride() const { return width() + 1; }  // floats per accumulation row
};

// The pixels the polygon's bounding box touches, clipped to [0, w) x [0, h); may be empty.
PixelBox polygon_box(const PixelPoint* pts, int n, int w, int h);

// Adds the closed polygon pts[0..n) (either orientation) to `acc`, the accumulation rows of
// `window` (window.height() rows of window.stride() floats, image coordinates). Parts of
// the polygon outside the window are clipped exactly: what lies left of it still covers
// the pixels to its right, what lies above, below or right of it contributes nothing.
// Several polygons may be accumulated into one window; their signed areas add up.
// Coordinates must be finite (fill_polygon checks; the static layer's are by construction).
void accumulate_polygon(const PixelPoint* pts, int n, const PixelBox& window, float* acc);

// Turns accumulated rows into coverage in place: cell x of each row becomes
// min(1, |prefix sum up to x|), the covered fraction of that pixel.
void resolve_coverage(const PixelBox& window, float* acc);

// Fills the polygon with `gray` over an image of w x h bytes (row-major, stride w) with
// area-coverage anti-aliasing, pix = pix (1 - c) + gray c rounded; touches only the rows
// and columns of its clipped bounding box. `scratch` must hold (w + 1) * h zeroed floats
// and is left zeroed again, so one buffer serves every polygon of a frame without clears.
// Returns the box it touched (empty if the polygon misses the image).
PixelBox fill_polygon(const PixelPoint* pts, int n, uint8_t gray, uint8_t* img, int w, int h,
                      float* scratch);

}  // namespace mtc::render

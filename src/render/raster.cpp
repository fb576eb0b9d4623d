#include "render/raster.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace mtc::render {
namespace {

// Deposits one edge whose x lies in [0, w] into the rows [0, h) it crosses. Per row the
// edge covers a height dy (signed by direction: downward +, upward -) and spans the
// columns [xa, xb]; the area it leaves to its right within each cell goes into that cell
// and the remainder of dy into the next, so the row's prefix sum is the signed cover.
// (The per-row formulas are font-rs's `draw_line`; x is recomputed from the edge's start
// every row rather than stepped, so long edges of the static layer do not drift.)
void deposit_edge(float* acc, int stride, int w, int h, float x0, float y0, float x1, float y1) {
  if (y0 == y1) return;
  float dir = 1.0f;
  if (y0 > y1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
    dir = -1.0f;
  }
  if (y1 <= 0.0f || y0 >= static_cast<float>(h)) return;
  const float dxdy = (x1 - x0) / (y1 - y0);
  // 1 / (x span of a full row), so only partial rows pay for a division.
  const float inv_span = 1.0f / std::fabs(dxdy);
  const float fw = static_cast<float>(w);
  const int row_begin = static_cast<int>(std::max(0.0f, y0));           // floor: non-negative
  int row_end = static_cast<int>(std::min(y1, static_cast<float>(h)));  // ceil: y1 > 0
  row_end = std::min(h, row_end + (static_cast<float>(row_end) < y1));
  float x = std::clamp(x0 + (std::max(0.0f, y0) - y0) * dxdy, 0.0f, fw);
  for (int y = row_begin; y < row_end; ++y) {
    float* row = acc + static_cast<std::ptrdiff_t>(y) * stride;
    const float ybot = std::min(static_cast<float>(y + 1), y1);
    const float dy = ybot - std::max(static_cast<float>(y), y0);
    const float xnext = ybot == y1 ? x1 : std::clamp(x0 + (ybot - y0) * dxdy, 0.0f, fw);
    const float d = dy * dir;
    const float xa = std::min(x, xnext), xb = std::max(x, xnext);
    // x >= 0 here, so truncation is floor (std::floor/ceil cost a dozen instructions
    // each without SSE4.1). An edge exactly on x = w belongs to cell w - 1's right border:
    // clamping the floor keeps every write inside the row's w + 1 cells (the weight then
    // lands in cell w).
    const int xai = std::min(static_cast<int>(xa), w - 1);
    const float xa_floor = static_cast<float>(xai);
    int xbi = static_cast<int>(xb);
    xbi += static_cast<float>(xbi) < xb;
    const float xb_ceil = static_cast<float>(xbi);
    if (xbi <= xai + 1) {
      // Within one cell: the area right of the edge's mean x stays in it.
      const float xmf = 0.5f * (x + xnext) - xa_floor;
      row[xai] += d - d * xmf;
      row[xai + 1] += d * xmf;
    } else {
      // Across several cells: the covered area grows quadratically in the first and last
      // cell and linearly (s per cell) in between.
      const float s = dy == 1.0f ? inv_span : 1.0f / (xb - xa);
      const float xaf = xa - xa_floor;
      const float a0 = 0.5f * s * (1.0f - xaf) * (1.0f - xaf);
      const float xbf = xb - xb_ceil + 1.0f;
      const float am = 0.5f * s * xbf * xbf;
      row[xai] += d * a0;
      if (xbi == xai + 2) {
        row[xai + 1] += d * (1.0f - a0 - am);
      } else {
        const float a1 = s * (1.5f - xaf);
        row[xai + 1] += d * (a1 - a0);
        for (int xi = xai + 2; xi < xbi - 1; ++xi) row[xi] += d * s;
        const float a2 = a1 + static_cast<float>(xbi - xai - 3) * s;
        row[xbi - 1] += d * (1.0f - a2 - am);
      }
      row[xbi] += d * am;
    }
    x = xnext;
  }
}

// Clips an edge (window coordinates) to the columns [0, w]: split where it crosses x = 0
// or x = w; a piece left of the window becomes a vertical edge on x = 0 (it still covers
// everything to its right), a piece right of it is dropped (it only covers cells >= w).
void add_edge(float* acc, int stride, int w, int h, PixelPoint a, PixelPoint b) {
  const float fw = static_cast<float>(w);
  // The common case (a polygon inside its own box): nothing to split.
  if (a.x >= 0.0f && b.x >= 0.0f && a.x <= fw && b.x <= fw) {
    deposit_edge(acc, stride, w, h, a.x, a.y, b.x, b.y);
    return;
  }
  float ts[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  int nt = 1;
  if ((a.x < 0.0f) != (b.x < 0.0f)) ts[nt++] = (0.0f - a.x) / (b.x - a.x);
  if ((a.x > fw) != (b.x > fw)) ts[nt++] = (fw - a.x) / (b.x - a.x);
  if (nt == 3 && ts[2] < ts[1]) std::swap(ts[1], ts[2]);
  ts[nt++] = 1.0f;
  PixelPoint p = a;
  for (int k = 1; k < nt; ++k) {
    const float t = ts[k];
    const PixelPoint q = k + 1 == nt ? b : PixelPoint{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const float mid = 0.5f * (p.x + q.x);
    if (mid < fw) {
      const float px = mid <= 0.0f ? 0.0f : std::clamp(p.x, 0.0f, fw);
      const float qx = mid <= 0.0f ? 0.0f : std::clamp(q.x, 0.0f, fw);
      deposit_edge(acc, stride, w, h, px, p.y, qx, q.y);
    }
    p = q;
  }
}

}  // namespace

PixelBox polygon_box(const PixelPoint* pts, int n, int w, int h) {
  if (n < 3) return {};
  float x0 = pts[0].x, x1 = pts[0].x, y0 = pts[0].y, y1 = pts[0].y;
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(pts[k].x) || !std::isfinite(pts[k].y)) return {};
    x0 = std::min(x0, pts[k].x), x1 = std::max(x1, pts[k].x);
    y0 = std::min(y0, pts[k].y), y1 = std::max(y1, pts[k].y);
  }
  // Clamp in float before converting, so far-away polygons cannot overflow an int.
  const float fw = static_cast<float>(w), fh = static_cast<float>(h);
  PixelBox box;
  box.x0 = static_cast<int>(std::clamp(std::floor(x0), 0.0f, fw));
  box.x1 = static_cast<int>(std::clamp(std::ceil(x1), 0.0f, fw));
  box.y0 = static_cast<int>(std::clamp(std::floor(y0), 0.0f, fh));
  box.y1 = static_cast<int>(std::clamp(std::ceil(y1), 0.0f, fh));
  if (box.empty()) return {};
  return box;
}

void accumulate_polygon(const PixelPoint* pts, int n, const PixelBox& window, float* acc) {
  if (n < 3 || window.empty()) return;
  const float ox = static_cast<float>(window.x0), oy = static_cast<float>(window.y0);
  for (int k = 0; k < n; ++k) {
    const PixelPoint a = pts[k], b = pts[k + 1 == n ? 0 : k + 1];
    add_edge(acc, window.stride(), window.width(), window.height(), {a.x - ox, a.y - oy},
             {b.x - ox, b.y - oy});
  }
}

void resolve_coverage(const PixelBox& window, float* acc) {
  const int w = window.width();
  for (int r = 0; r < window.height(); ++r) {
    float* row = acc + static_cast<std::ptrdiff_t>(r) * window.stride();
    float sum = 0.0f;
    for (int x = 0; x < w; ++x) {
      sum += row[x];
      row[x] = std::min(1.0f, std::fabs(sum));
    }
  }
}

PixelBox fill_polygon(const PixelPoint* pts, int n, uint8_t gray, uint8_t* img, int w, int h,
                      float* scratch) {
  const PixelBox box = polygon_box(pts, n, w, h);
  if (box.empty()) return box;
  // The window is the polygon's own box, packed at its own stride in the scratch buffer.
  accumulate_polygon(pts, n, box, scratch);
  const int bw = box.width();
  const float g = static_cast<float>(gray);
  for (int r = 0; r < box.height(); ++r) {
    float* row = scratch + static_cast<std::ptrdiff_t>(r) * box.stride();
    uint8_t* pix = img + static_cast<std::ptrdiff_t>(box.y0 + r) * w + box.x0;
    float sum = 0.0f;
    for (int x = 0; x < bw; ++x) {
      sum += row[x];
      row[x] = 0.0f;
      const float c = std::min(1.0f, std::fabs(sum));
      const float p = static_cast<float>(pix[x]);
      // c = 1 gives exactly `gray`, c = 0 leaves the pixel as it was.
      pix[x] = static_cast<uint8_t>(p + (g - p) * c + 0.5f);
    }
    row[bw] = 0.0f;
  }
  return box;
}

}  // namespace mtc::render

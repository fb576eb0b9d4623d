#include "env/episode_view.h"

#include <algorithm>
#include <cmath>

namespace mtc::env {
namespace {

constexpr uint8_t kOutline = 128;  // observation windows drawn in mid gray
constexpr int32_t kGap = 8;

void put(uint8_t* canvas, int32_t w, int32_t h, int32_t x, int32_t y, uint8_t v) {
  if (x >= 0 && y >= 0 && x < w && y < h) canvas[static_cast<size_t>(y) * w + x] = v;
}

}  // namespace

EpisodeView::EpisodeView(const Env& e, int32_t overview_px) : overview_px_(overview_px) {
  const int32_t channels = e.image_channels();
  cols_ = std::min<int32_t>(channels, 3);
  const int32_t rows = (channels + cols_ - 1) / cols_;
  const int32_t tile = kImageSize * scale_;
  width_ = overview_px_ + kGap + cols_ * (tile + kGap);
  height_ = std::max(overview_px_, rows * (tile + kGap));
  rebuild(e);
}

void EpisodeView::rebuild(const Env& e) {
  const sim::Network& net = e.scenario().network;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const sim::Vec2& p : net.shape_points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  center_ = {(x0 + x1) / 2, (y0 + y1) / 2};
  render::Camera cam;
  cam.size = overview_px_;
  cam.radius_m = 0.5 * std::max(x1 - x0, y1 - y0) + 8.0;
  cam.circle_mask = false;
  overview_ = std::make_unique<render::BevRenderer>(net, cam);
  network_key_ = net.total_length_m();
}

void EpisodeView::compose(const Env& e, const uint8_t* obs, uint8_t* canvas) {
  if (e.scenario().network.total_length_m() != network_key_) rebuild(e);
  std::fill(canvas, canvas + static_cast<size_t>(width_) * height_, uint8_t{255});
  std::vector<uint8_t> frame(static_cast<size_t>(overview_px_) * overview_px_);
  const sim::State& s = e.state();
  overview_->render(e.scenario().params, s, e.slots().controlled(), center_, frame.data());
  for (int32_t y = 0; y < overview_px_; ++y) {
    std::copy_n(frame.data() + static_cast<size_t>(y) * overview_px_, overview_px_,
                canvas + static_cast<size_t>(y) * width_);
  }
  // Outline each RV's observation window (or the fixed junction square).
  const double mpp = 2.0 * overview_->camera().radius_m / overview_px_;
  const double r_px = e.config().camera_radius_m / mpp;
  auto to_px = [&](sim::Vec2 p) {
    return std::pair<double, double>{(p.x - center_.x) / mpp + overview_px_ / 2.0,
                                     (center_.y - p.y) / mpp + overview_px_ / 2.0};
  };
  auto outline = [&](sim::Vec2 c, bool square) {
    const auto [cx, cy] = to_px(c);
    const int n = std::max(32, static_cast<int>(8 * r_px));
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      double dx = std::cos(a), dy = std::sin(a);
      if (square) {
        const double m = std::max(std::abs(dx), std::abs(dy));
        dx /= m, dy /= m;
      }
      put(canvas, width_, height_, static_cast<int32_t>(cx + r_px * dx),
          static_cast<int32_t>(cy + r_px * dy), kOutline);
    }
  };
  if (e.config().camera_fixed) {
    outline({0.0, 0.0}, true);
  } else {
    for (int32_t k = 0; k < e.num_slots(); ++k) {
      const int32_t id = e.slots().vehicle(k);
      if (id >= 0)
        outline(render::vehicle_center(e.scenario().network, e.scenario().params, s, id), false);
    }
  }
  // The views, scaled up by nearest neighbour.
  const int32_t tile = kImageSize * scale_;
  for (int32_t ch = 0; ch < e.image_channels(); ++ch) {
    const int32_t ox = overview_px_ + kGap + (ch % cols_) * (tile + kGap);
    const int32_t oy = (ch / cols_) * (tile + kGap);
    const uint8_t* src = obs + static_cast<size_t>(ch) * kImageSize * kImageSize;
    for (int32_t y = 0; y < tile; ++y) {
      for (int32_t x = 0; x < tile; ++x) {
        put(canvas, width_, height_, ox + x, oy + y, src[(y / scale_) * kImageSize + x / scale_]);
      }
    }
  }
}

}  // namespace mtc::env

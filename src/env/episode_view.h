#pragma once
// Pictures of an environment for people: the whole network with each RV's observation
// window outlined, next to the RVs' 84x84 views (what `mtc render --frames` writes as a GIF).
#include <cstdint>
#include <memory>
#include <vector>

#include "env/environment.h"
#include "render/bev.h"

namespace mtc::env {

class EpisodeView {
 public:
  // overview_px: side of the square whole-network picture.
  EpisodeView(const Env& e, int32_t overview_px = 336);
  int32_t width() const { return width_; }
  int32_t height() const { return height_; }
  // Composes the current state of e (whose last observation is `obs`, image_bytes() bytes)
  // into a width() x height() gray canvas.
  void compose(const Env& e, const uint8_t* obs, uint8_t* canvas);

 private:
  int32_t overview_px_, width_, height_, cols_, scale_ = 2;
  double network_key_ = -1.0;
  sim::Vec2 center_{};
  std::unique_ptr<render::BevRenderer> overview_;
  void rebuild(const Env& e);
};

}  // namespace mtc::env

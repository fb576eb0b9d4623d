#include "io/gif.h"

#include <cgif.h>

#include <stdexcept>
#include <vector>

namespace mtc::io {

GifWriter::GifWriter(const std::string& path, int width, int height, int delay_centiseconds)
    : width_(width), height_(height), delay_(delay_centiseconds), path_(path) {
  for (int k = 0; k < 256; ++k)
    palette_[3 * k] = palette_[3 * k + 1] = palette_[3 * k + 2] = static_cast<uint8_t>(k);
  CGIF_Config cfg{};
  cfg.pGlobalPalette = palette_;
  cfg.path = path_.c_str();
  cfg.attrFlags = CGIF_ATTR_IS_ANIMATED;
  cfg.width = static_cast<uint16_t>(width);
  cfg.height = static_cast<uint16_t>(height);
  cfg.numGlobalPaletteEntries = 256;
  cfg.numLoops = 0;  // loop forever
  gif_ = cgif_newgif(&cfg);
  if (!gif_) throw std::runtime_error("cannot create GIF '" + path + "'");
}

GifWriter::~GifWriter() {
  if (gif_) cgif_close(gif_);
}

void GifWriter::add_frame(const uint8_t* gray) {
  CGIF_FrameConfig f{};
  std::vector<uint8_t> indices(gray, gray + static_cast<size_t>(width_) * height_);
  f.pImageData = indices.data();
  f.delay = static_cast<uint16_t>(delay_);
  if (cgif_addframe(gif_, &f) != 0)
    throw std::runtime_error("cannot write a frame to '" + path_ + "'");
}

void GifWriter::close() {
  if (gif_ && cgif_close(gif_) != 0) {
    gif_ = nullptr;
    throw std::runtime_error("cannot finish GIF '" + path_ + "'");
  }
  gif_ = nullptr;
}

}  // namespace mtc::io

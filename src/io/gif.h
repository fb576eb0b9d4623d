#pragma once
// Animated grayscale GIFs (libcgif): the renderer's few gray levels fit a palette exactly.
#include <cstdint>
#include <string>

struct st_gif;

namespace mtc::io {

class GifWriter {
 public:
  // Throws std::runtime_error naming the path if the file cannot be created.
  GifWriter(const std::string& path, int width, int height, int delay_centiseconds);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  // One width x height frame of gray bytes.
  void add_frame(const uint8_t* gray);
  void close();

 private:
  st_gif* gif_ = nullptr;
  int width_, height_, delay_;
  uint8_t palette_[256 * 3];
  std::string path_;
};

}  // namespace mtc::io

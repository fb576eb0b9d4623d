#include "io/image.h"

#include <stb_image_write.h>

#include <cctype>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/output_dir.h"

namespace mtc::io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("'" + path + "': " + why);
}

void check_size(const std::string& path, int w, int h) {
  if (w <= 0 || h <= 0) fail(path, "image size must be positive");
}

// Next header token of a PGM: skips whitespace and '#' comments to the end of the line.
std::string header_token(const std::string& data, size_t& at) {
  while (at < data.size()) {
    if (data[at] == '#') {
      while (at < data.size() && data[at] != '\n') ++at;
    } else if (std::isspace(static_cast<unsigned char>(data[at]))) {
      ++at;
    } else {
      break;
    }
  }
  const size_t begin = at;
  while (at < data.size() && !std::isspace(static_cast<unsigned char>(data[at])) &&
         data[at] != '#') {
    ++at;
  }
  return data.substr(begin, at - begin);
}

int header_int(const std::string& path, const std::string& data, size_t& at, const char* what) {
  const std::string tok = header_token(data, at);
  if (tok.empty() || tok.size() > 9 || tok.find_first_not_of("0123456789") != std::string::npos) {
    fail(path, std::string("not a binary PGM (bad ") + what + ")");
  }
  return std::stoi(tok);
}

}  // namespace

void write_pgm(const std::string& path, const uint8_t* gray, int w, int h) {
  check_size(path, w, h);
  std::string text = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  text.append(reinterpret_cast<const char*>(gray), static_cast<size_t>(w) * h);
  write_file_atomic(path, text);
}

std::vector<uint8_t> read_pgm(const std::string& path, int* w, int* h) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open for reading");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at = 0;
  if (header_token(data, at) != "P5") fail(path, "not a binary PGM (no P5 magic)");
  const int width = header_int(path, data, at, "width");
  const int height = header_int(path, data, at, "height");
  const int maxval = header_int(path, data, at, "maxval");
  if (width <= 0 || height <= 0) fail(path, "not a binary PGM (empty image)");
  if (maxval != 255) fail(path, "PGM maxval " + std::to_string(maxval) + " (only 255 is read)");
  // Exactly one whitespace byte separates the header from the pixels.
  if (at >= data.size() || !std::isspace(static_cast<unsigned char>(data[at]))) {
    fail(path, "truncated PGM header");
  }
  ++at;
  const size_t n = static_cast<size_t>(width) * height;
  if (data.size() - at < n) fail(path, "truncated PGM pixel data");
  *w = width;
  *h = height;
  return std::vector<uint8_t>(data.begin() + static_cast<std::ptrdiff_t>(at),
                              data.begin() + static_cast<std::ptrdiff_t>(at + n));
}

void write_png_gray(const std::string& path, const uint8_t* gray, int w, int h) {
  check_size(path, w, h);
  std::string png;
  auto append = [](void* ctx, void* bytes, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(bytes), size);
  };
  if (!stbi_write_png_to_func(append, &png, w, h, 1, gray, w)) fail(path, "PNG encoding failed");
  write_file_atomic(path, png);
}

}  // namespace mtc::io

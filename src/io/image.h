#pragma once
// 8-bit gray images on disk: binary PGM (P5) for test goldens (exact bytes, readable
// back without a library) and PNG for looking at frames.
#include <cstdint>
#include <string>
#include <vector>

namespace mtc::io {

// Writes w x h bytes (row-major) as binary PGM, maxval 255, atomically.
void write_pgm(const std::string& path, const uint8_t* gray, int w, int h);

// Reads a binary PGM with maxval 255 (comments allowed in the header); sets *w and *h.
// Throws std::runtime_error naming the path if the file is missing or not such a PGM.
std::vector<uint8_t> read_pgm(const std::string& path, int* w, int* h);

// Writes w x h bytes (row-major) as an 8-bit grayscale PNG (stb_image_write), atomically.
void write_png_gray(const std::string& path, const uint8_t* gray, int w, int h);

}  // namespace mtc::io

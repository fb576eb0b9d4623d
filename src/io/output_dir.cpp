#include "io/output_dir.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace mtc::io {

void ensure_writable_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot write to output folder '" + dir + "': " + ec.message());
  if (!fs::is_directory(dir, ec)) {
    throw std::runtime_error("cannot write to output folder '" + dir + "': not a directory");
  }
  const fs::path probe = fs::path(dir) / ".mtc-write-test";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) {
    throw std::runtime_error("cannot write to output folder '" + dir + "': permission denied");
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

}  // namespace mtc::io

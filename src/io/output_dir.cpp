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

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + tmp + "' for writing");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("write error on '" + tmp + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

}  // namespace mtc::io

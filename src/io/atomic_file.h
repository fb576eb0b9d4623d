#pragma once
// Files that are either wholly the old version or wholly the new one, whatever kills the
// process: written to "<path>.tmp", flushed to disk, renamed over `path`, the folder synced.
// Every failure (disk full, permissions, a missing folder) is one line naming the file, the
// action and the system's reason, and leaves no .tmp behind.
#include <string>

namespace mtc::io {

// Replaces `path` with `bytes` atomically. `what` names the file for errors ("checkpoint").
// Throws std::runtime_error("cannot write <what> '<path>': <reason>").
void write_file_atomic(const std::string& path, const std::string& bytes,
                       const std::string& what = "file");

// The whole file. Throws std::runtime_error("cannot read <what> '<path>': <reason>").
std::string read_file(const std::string& path, const std::string& what = "file");

// Appends whole lines to a log (progress.csv); each append is flushed before it returns.
class AppendFile {
 public:
  AppendFile(const std::string& path, const std::string& what);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  void append(const std::string& text);

 private:
  int fd_ = -1;
  std::string path_, what_;
};

}  // namespace mtc::io

#include "io/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.h"

namespace mtc::io {

RunLock::RunLock(const std::string& dir) : pid_path_(dir + "/train.pid") {
  // O_CLOEXEC: a child (gnuplot) must not inherit, and so outlive us holding, the lock.
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::runtime_error("cannot lock run folder '" + dir + "': " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK) {
      throw std::runtime_error("cannot lock run folder '" + dir + "': " + std::strerror(err));
    }
    std::string pid;
    std::ifstream(pid_path_) >> pid;
    throw std::runtime_error("run folder '" + dir + "' is in use by another mtc process (pid " +
                             (pid.empty() ? "unknown" : pid) + "); wait for it or stop it");
  }
  write_file_atomic(pid_path_, std::to_string(::getpid()) + "\n", "lock file");
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  ::unlink(pid_path_.c_str());  // while still holding the lock: no one else reads it now
  ::close(fd_);                 // releases the flock
}

}  // namespace mtc::io

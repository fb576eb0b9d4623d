#pragma once
// One writer per run folder. The lock is flock(2) on the folder itself, so taking it writes
// nothing, a refused writer changes nothing on disk, and the kernel drops it when the holder
// dies (SIGKILL included): no stale lock to clear by hand. The holder's pid goes into
// <dir>/train.pid so that the refused writer can say who holds it.
#include <string>

namespace mtc::io {

class RunLock {
 public:
  // Takes the lock on the existing folder `dir` or throws std::runtime_error
  // ("run folder 'DIR' is in use by another mtc process (pid N)").
  explicit RunLock(const std::string& dir);
  ~RunLock();  // removes train.pid, then releases the lock
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
  std::string pid_path_;
};

}  // namespace mtc::io

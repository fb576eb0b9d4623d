#pragma once
// Independent jobs (training runs, evaluations, sweep settings) spread over the ranks of a
// job (rl/process_group.h): each rank claims the next unclaimed index from a counter in the
// rendezvous store, so a long job does not hold up the short ones queued behind it. Which
// rank runs a job does not change its result (each is a pure function of its config and
// seed), so the results equal one process's.
//
// Waiting for the others uses the store, not a collective: a rank may legitimately run a
// job for hours. Every rank beats a heartbeat into the store once a second from a thread of
// its own; a rank whose heartbeat stops for the job's timeout (--dist-timeout) is named as
// dead or hung. (mtc's own --nproc launcher notices a dead rank at once and ends the job.)
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "rl/process_group.h"

namespace mtc::rl {

class WorkQueue {
 public:
  // group null: one process, claim() hands out 0, 1, ... in order. `name` keeps the keys of
  // two queues of one job apart (every rank must use the same names in the same order).
  WorkQueue(ProcessGroup* group, std::string name);
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  int rank() const { return group_ ? group_->rank() : 0; }
  int world() const { return group_ ? group_->world() : 1; }
  bool lead() const { return rank() == 0; }

  // The next job index below n that this rank runs, or -1 when all are claimed. Rank r's
  // first is job r; later ones come from the shared counter.
  int64_t claim(int64_t n);
  // Leaves job k's result for rank 0 (finish returns it there).
  void put(int64_t k, const std::string& result);
  // Waits until every rank has finished its jobs. Rank 0 gets the n results put (empty
  // strings for jobs without one), in job order; other ranks an empty vector. Throws one
  // line naming a rank whose heartbeat stopped.
  std::vector<std::string> finish(int64_t n);
  // Polls ready() until it holds (e.g. a file that another rank's job writes), throwing one
  // line naming a rank whose heartbeat stopped meanwhile: it may be the one that would have
  // made it hold. `what` names the wait in that line. One process: ready() must hold.
  void wait_until(const std::function<bool()>& ready, const std::string& what);

 private:
  std::string key(const std::string& what, int64_t i) const;
  void wait_for(const std::string& what);  // every rank's key(what, r)

  ProcessGroup* group_;
  std::string name_;
  int64_t next_ = 0;  // claims so far (one process: the next job)
  std::vector<std::string> local_;
  std::atomic<bool> stop_{false};
  std::thread heartbeat_;
};

}  // namespace mtc::rl

#include "rl/work_queue.h"

#include <fmt/format.h>

#include <chrono>
#include <functional>
#include <stdexcept>

namespace mtc::rl {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

WorkQueue::WorkQueue(ProcessGroup* group, std::string name)
    : group_(group), name_(std::move(name)) {
  if (!group_) return;
  heartbeat_ = std::thread([this] {
    // A failing store is reported by the main thread's next call; the beat just stops.
    try {
      for (int64_t beat = 1; !stop_; ++beat) {
        group_->store_set(key("alive", group_->rank()), std::to_string(beat));
        for (int i = 0; i < 10 && !stop_; ++i) {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
      }
    } catch (const std::exception&) {
    }
  });
}

WorkQueue::~WorkQueue() {
  stop_ = true;
  if (heartbeat_.joinable()) heartbeat_.join();
}

std::string WorkQueue::key(const std::string& what, int64_t i) const {
  return fmt::format("mtc-queue/{}/{}/{}", name_, what, i);
}

int64_t WorkQueue::claim(int64_t n) {
  int64_t k = next_++;
  if (group_) {
    // Each rank's first job is its own rank's (every rank gets one when there are enough),
    // the rest first come, first served: store_add returns the counter after the add, so
    // the first shared claim gets job `world`.
    k = k == 0 ? group_->rank() : group_->world() - 1 + group_->store_add(key("next", 0), 1);
  }
  return k < n ? k : -1;
}

void WorkQueue::put(int64_t k, const std::string& result) {
  if (!group_) {
    if (static_cast<int64_t>(local_.size()) <= k) local_.resize(static_cast<size_t>(k) + 1);
    local_[static_cast<size_t>(k)] = result;
    return;
  }
  group_->store_set(key("result", k), result);
}

namespace {

// Each rank's heartbeat as last seen while waiting: a rank whose beat has not changed for
// the job's timeout is dead or hung.
class BeatWatch {
 public:
  // `during`: what the wait is, for the message ("while this rank waited for X").
  BeatWatch(ProcessGroup& g, std::function<std::string(int)> alive_key, std::string during)
      : g_(g),
        key_(std::move(alive_key)),
        during_(std::move(during)),
        beat_(static_cast<size_t>(g.world())),
        seen_(static_cast<size_t>(g.world()), Clock::now()) {}
  // Throws one line once rank r's heartbeat has been still for the timeout.
  void check(int r) {
    const std::string b = g_.store_get(key_(r)).value_or("");
    if (b != beat_[static_cast<size_t>(r)]) {
      beat_[static_cast<size_t>(r)] = b;
      seen_[static_cast<size_t>(r)] = Clock::now();
    } else if (seconds_since(seen_[static_cast<size_t>(r)]) > g_.timeout_s()) {
      throw std::runtime_error(
          fmt::format("rank {} of {}: rank {} stopped its heartbeat for {:.0f} s {}: died or hung",
                      g_.rank(), g_.world(), r, g_.timeout_s(), during_));
    }
  }

 private:
  ProcessGroup& g_;
  std::function<std::string(int)> key_;
  std::string during_;
  std::vector<std::string> beat_;
  std::vector<Clock::time_point> seen_;
};

}  // namespace

void WorkQueue::wait_for(const std::string& what) {
  BeatWatch watch(
      *group_, [this](int r) { return key("alive", r); }, "before finishing its share of " + name_);
  for (;;) {
    bool all = true;
    for (int r = 0; r < group_->world(); ++r) {
      if (group_->store_get(key(what, r))) continue;
      all = false;
      watch.check(r);
    }
    if (all) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

void WorkQueue::wait_until(const std::function<bool()>& ready, const std::string& what) {
  if (!group_) {
    if (!ready()) throw std::logic_error("wait_until in one process: " + what + " never comes");
    return;
  }
  BeatWatch watch(
      *group_, [this](int r) { return key("alive", r); }, "while this rank waited for " + what);
  while (!ready()) {
    for (int r = 0; r < group_->world(); ++r) {
      if (r != group_->rank()) watch.check(r);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

std::vector<std::string> WorkQueue::finish(int64_t n) {
  std::vector<std::string> out;
  if (!group_) {
    out = local_;
    out.resize(static_cast<size_t>(n));
    return out;
  }
  group_->store_set(key("done", group_->rank()), "1");
  wait_for("done");
  if (!lead()) {
    // Rank 0 may end (and, serving the TCPStore, take it along) only once every rank has
    // seen that all are done.
    group_->store_set(key("left", group_->rank()), "1");
    return out;
  }
  for (int64_t k = 0; k < n; ++k) out.push_back(group_->store_get(key("result", k)).value_or(""));
  // Rank 0's own "left" key, then everyone's.
  group_->store_set(key("left", 0), "1");
  wait_for("left");
  return out;
}

}  // namespace mtc::rl

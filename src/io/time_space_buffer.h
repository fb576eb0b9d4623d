#pragma once
// Time-space samples of an episode of any length in bounded memory: every `stride`-th
// sampling step is kept, and when the buffer is full the stride doubles and every other
// kept step is dropped. A diagram of a billion steps then shows the whole episode, thinner,
// instead of the process growing until it runs out of memory.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/time_space.h"

namespace mtc::io {

class TimeSpaceBuffer {
 public:
  explicit TimeSpaceBuffer(size_t max_samples = size_t{1} << 21) : max_(max_samples) {}
  // Whether sampling step k (0, 1, 2, ...) is kept; ask before collecting its samples.
  bool wants(int64_t k) const { return k % stride_ == 0; }
  // Adds one vehicle's sample of sampling step k (wants(k) must hold).
  void add(int64_t k, const TimeSpaceSample& s);
  const std::vector<TimeSpaceSample>& samples() const { return samples_; }
  int64_t stride() const { return stride_; }

 private:
  void thin();
  size_t max_;
  int64_t stride_ = 1;
  std::vector<TimeSpaceSample> samples_;
  std::vector<int64_t> steps_;  // sampling step of each sample
};

}  // namespace mtc::io

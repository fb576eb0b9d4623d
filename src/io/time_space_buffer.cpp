#include "io/time_space_buffer.h"

namespace mtc::io {

void TimeSpaceBuffer::add(int64_t k, const TimeSpaceSample& s) {
  if (k % stride_ != 0) return;  // the rest of a step that a thinning just dropped
  samples_.push_back(s);
  steps_.push_back(k);
  if (samples_.size() >= max_) thin();
}

void TimeSpaceBuffer::thin() {
  stride_ *= 2;
  size_t out = 0;
  for (size_t i = 0; i < samples_.size(); ++i) {
    if (steps_[i] % stride_ != 0) continue;
    samples_[out] = samples_[i];
    steps_[out] = steps_[i];
    ++out;
  }
  samples_.resize(out);
  steps_.resize(out);
}

}  // namespace mtc::io

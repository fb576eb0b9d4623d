#include "env/speed_stats.h"

#include <algorithm>
#include <cmath>

namespace mtc::env {

void SpeedAccumulator::add(const sim::State& s) {
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    const double v = s.speed_mps[id];
    sum_ += v;
    sum_sq_ += v * v;
    min_ = std::min(min_, v);
    max_ = std::max(max_, v);
    ++n_;
  }
}

SpeedStats SpeedAccumulator::result() const {
  SpeedStats r;
  r.samples = n_;
  if (n_ == 0) return r;
  r.mean_mps = sum_ / static_cast<double>(n_);
  const double var = std::max(0.0, sum_sq_ / static_cast<double>(n_) - r.mean_mps * r.mean_mps);
  r.std_mps = std::sqrt(var);
  r.min_mps = min_;
  r.max_mps = max_;
  return r;
}

void WaveOnset::add(const sim::State& s, double time_s) {
  if (onset_s_ >= 0.0) return;
  if (!all_moving_) {
    bool all = true;
    for (int32_t id = 0; id < s.capacity() && id < 256; ++id) {
      if (!s.active[id]) continue;
      uint64_t& word = moved_mask_words_[id / 64];
      if (s.speed_mps[id] > moving_) word |= uint64_t{1} << (id % 64);
      if (!(word & (uint64_t{1} << (id % 64)))) all = false;
    }
    all_moving_ = all;
    return;
  }
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (s.active[id] && s.speed_mps[id] < stopped_) {
      onset_s_ = time_s;
      return;
    }
  }
}

}  // namespace mtc::env

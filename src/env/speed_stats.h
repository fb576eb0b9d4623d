#pragma once
// Speed statistics over a window of steps: the paper's ring metric is the mean speed of
// all vehicles over the last 100 s, and waves show as a large spread and a minimum near 0.
#include <cstdint>
#include <limits>

#include "sim/state.h"

namespace mtc::env {

struct SpeedStats {
  double mean_mps = 0.0;
  double std_mps = 0.0;  // over every (vehicle, step) sample in the window
  double min_mps = 0.0;
  double max_mps = 0.0;
  int64_t samples = 0;
};

class SpeedAccumulator {
 public:
  void add(const sim::State& s);
  SpeedStats result() const;

 private:
  double sum_ = 0.0, sum_sq_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
  int64_t n_ = 0;
};

// The time stop-and-go waves first appear: the first step, after every vehicle has once
// exceeded `moving_mps` (the start from rest is not a wave), at which some vehicle's speed
// drops below `stopped_mps`. -1 until then.
class WaveOnset {
 public:
  WaveOnset(double moving_mps = 1.0, double stopped_mps = 0.5)
      : moving_(moving_mps), stopped_(stopped_mps) {}
  void add(const sim::State& s, double time_s);
  double onset_s() const { return onset_s_; }

 private:
  double moving_, stopped_;
  bool all_moving_ = false;
  double onset_s_ = -1.0;
  uint64_t moved_mask_words_[4] = {0, 0, 0, 0};  // up to 256 vehicles tracked
};

}  // namespace mtc::env

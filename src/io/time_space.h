#pragma once
// Time-space diagrams like the paper's Fig. 3 (middle/right): each vehicle's position
// along the road against time, coloured by speed. Data goes to CSV with a gnuplot script
// beside it, so users can restyle the figure; gnuplot renders the PNG.
#include <string>
#include <vector>

namespace mtc::io {

struct TimeSpaceSample {
  float time_s;
  float position_m;  // along the route, wrapped to one lap on looping roads
  float speed_mps;
  int vehicle;
  bool is_rv;
};

struct TimeSpaceSpec {
  std::string title;
  double road_length_m = 0.0;  // y-axis range
  double warmup_end_s = -1.0;  // marked with a vertical line when >= 0
  double max_speed_mps = 0.0;  // colour scale top; 0 = from the data
  double point_size = 0.0;     // 0: gnuplot dots; > 0: filled circles of this size
};

// Writes <stem>.csv and <stem>.gp into dir and runs gnuplot to make <stem>.png.
// Returns the PNG path, or "" (with `warning` set) when gnuplot is missing or failed:
// the CSV and script are still there to render later.
std::string write_time_space(const std::string& dir, const std::string& stem,
                             const std::vector<TimeSpaceSample>& samples, const TimeSpaceSpec& spec,
                             std::string* warning);

}  // namespace mtc::io

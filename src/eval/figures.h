#pragma once
// The paper's figures as gnuplot scripts + CSV data, rendered to PNG (like io/time_space):
// line charts with error bars (mean speed vs density) and clustered bar charts (merge,
// bottleneck). Each returns the PNG path, or "" with *warning set when gnuplot failed (the
// CSV and script stay, to render later).
#include <string>
#include <vector>

#include "env/baseline.h"

namespace mtc::eval {

struct Series {
  std::string name;
  std::vector<double> mean, std;  // one per x (NaN: no value)
  std::string style;              // gnuplot line style, e.g. "lc rgb '#d62728' pt 7"
};

// <stem>.csv: x,<series>_mean,<series>_std,...; <stem>.gp; <stem>.png.
std::string write_line_figure(const std::string& dir, const std::string& stem,
                              const std::string& title, const std::string& xlabel,
                              const std::string& ylabel, const std::vector<double>& x,
                              const std::vector<Series>& series, std::string* warning);

// Clustered bars, one cluster per category, one bar per series, error bars = std.
// <stem>.csv: category,<series>_mean,<series>_std,...
std::string write_bar_figure(const std::string& dir, const std::string& stem,
                             const std::string& title, const std::string& ylabel,
                             const std::vector<std::string>& categories,
                             const std::vector<Series>& series, std::string* warning,
                             double ymin = 0.0);

// A line with a shaded band (e.g. the mean over training seeds and their min..max), each
// with its own x values.
struct BandSeries {
  std::string name;
  std::vector<double> x, mean, lo, hi;
  std::string colour;  // e.g. "#d62728"
};
// A horizontal reference line (e.g. the all-HV metric).
struct HLine {
  std::string name;
  double y = 0.0;
  std::string colour;
};
// <stem>.csv in long form: series,x,mean,lo,hi (one row per point; an HLine is a series with
// lo = hi = mean at the figure's smallest and largest x); <stem>.gp; <stem>.png.
std::string write_band_figure(const std::string& dir, const std::string& stem,
                              const std::string& title, const std::string& xlabel,
                              const std::string& ylabel, const std::vector<BandSeries>& bands,
                              const std::vector<HLine>& lines, std::string* warning);

// Runs `gnuplot <stem>.gp` in dir; true when <stem>.png exists afterwards.
bool render_gnuplot(const std::string& dir, const std::string& stem);

}  // namespace mtc::eval

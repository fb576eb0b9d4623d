#pragma once
// Several training seeds per (environment, observation): run folder names, the mean over
// seeds with a Student-t 95 % confidence interval, and the learning curves of progress.csv
// (torch-free; used by `mtc reproduce` and its REPORT.md).
#include <cstdint>
#include <string>
#include <vector>

namespace mtc::eval {

// "<env>-<obs>-s<seed>": the run folder of one training seed under reproduce's runs/.
std::string seed_run_name(const std::string& env, const std::string& obs, int seed);

// Two-sided 95 % quantile of Student's t with df degrees of freedom (df >= 1).
double student_t95(int df);

// Per-seed values, their mean and the 95 % confidence interval of the mean (Student t over
// the seeds, sample std with ddof 1). With fewer than two values lo and hi are NaN.
struct SeedStats {
  std::vector<double> values;
  double mean = 0.0, lo = 0.0, hi = 0.0;
  int n() const { return static_cast<int>(values.size()); }
  bool has_ci() const { return values.size() >= 2; }
};
SeedStats seed_stats(const std::vector<double>& values);

// One run's deterministic in-training evaluation: progress.csv's env_steps and
// eval_metric_mean columns (found by header name; rows with an empty metric are skipped).
struct ProgressCurve {
  std::vector<double> env_steps, metric;
};
// Throws std::runtime_error naming the file when it cannot be read or lacks a column.
ProgressCurve read_eval_curve(const std::string& progress_csv);

// The mean over seeds with the seeds' min and max at every env-step count that all the
// seeds evaluated at.
struct BandCurve {
  std::string name;
  std::vector<double> x, mean, lo, hi;
  int seeds = 0;
};
BandCurve band_over_seeds(const std::string& name, const std::vector<ProgressCurve>& runs);

}  // namespace mtc::eval

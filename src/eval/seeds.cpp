#include "eval/seeds.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mtc::eval {

std::string seed_run_name(const std::string& env, const std::string& obs, int seed) {
  return fmt::format("{}-{}-s{}", env, obs, seed);
}

double student_t95(int df) {
  // t_{0.975, df}; beyond 30 degrees of freedom the normal quantile is within 2 %.
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) throw std::invalid_argument("student_t95 needs df >= 1");
  return df <= 30 ? t[df - 1] : 1.960;
}

SeedStats seed_stats(const std::vector<double>& values) {
  SeedStats s;
  s.values = values;
  if (values.empty()) {
    s.mean = s.lo = s.hi = NAN;
    return s;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.lo = s.hi = NAN;
  if (values.size() >= 2) {
    double ss = 0.0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    const int n = static_cast<int>(values.size());
    const double half = student_t95(n - 1) * std::sqrt(ss / (n - 1)) / std::sqrt(n);
    s.lo = s.mean - half, s.hi = s.mean + half;
  }
  return s;
}

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

ProgressCurve read_eval_curve(const std::string& progress_csv) {
  std::ifstream in(progress_csv);
  std::string line;
  if (!in || !std::getline(in, line)) {
    throw std::runtime_error("cannot read " + progress_csv);
  }
  const std::vector<std::string> head = split_csv(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end()) throw std::runtime_error(progress_csv + " has no column " + name);
    return static_cast<size_t>(it - head.begin());
  };
  const size_t xs = column("env_steps"), ms = column("eval_metric_mean");
  ProgressCurve c;
  while (std::getline(in, line)) {
    const std::vector<std::string> row = split_csv(line);
    if (row.size() <= std::max(xs, ms) || row[ms].empty() || row[xs].empty()) continue;
    c.env_steps.push_back(std::stod(row[xs]));
    c.metric.push_back(std::stod(row[ms]));
  }
  return c;
}

BandCurve band_over_seeds(const std::string& name, const std::vector<ProgressCurve>& runs) {
  BandCurve b;
  b.name = name;
  b.seeds = static_cast<int>(runs.size());
  std::map<double, std::vector<double>> at;
  for (const ProgressCurve& r : runs) {
    for (size_t i = 0; i < r.env_steps.size(); ++i) at[r.env_steps[i]].push_back(r.metric[i]);
  }
  for (const auto& [x, v] : at) {
    if (static_cast<int>(v.size()) != b.seeds) continue;  // not every seed evaluated there
    double sum = 0.0;
    for (double m : v) sum += m;
    b.x.push_back(x);
    b.mean.push_back(sum / static_cast<double>(v.size()));
    b.lo.push_back(*std::min_element(v.begin(), v.end()));
    b.hi.push_back(*std::max_element(v.begin(), v.end()));
  }
  return b;
}

}  // namespace mtc::eval

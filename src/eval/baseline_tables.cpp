#include "eval/baseline_tables.h"

#include <fmt/format.h>

namespace mtc::eval {
namespace {

constexpr const char* kInflowCurveGrid = "inflow_curve";  // the bottleneck's (env/env_spec.cpp)

nlohmann::json row_json(const env::BaselineRow& r) {
  nlohmann::json jr = row_moments_json(r);
  jr["env"] = r.env, jr["grid"] = r.grid, jr["setting"] = r.label, jr["x"] = r.x;
  jr["seeds"] = r.seeds, jr["paper_metric"] = r.paper_metric;
  jr["collisions"] = r.collisions, jr["max_backlog"] = r.max_backlog;
  for (const auto& [g, m] : r.stopped) {
    jr["stopped_" + g + "_mean"] = m.mean;
    jr["stopped_" + g + "_std"] = m.std;
  }
  return jr;
}

}  // namespace

std::string moments_text(const env::Moments& m, int digits) {
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.std, digits);
}

nlohmann::json row_moments_json(const env::BaselineRow& r) {
  nlohmann::json j = nlohmann::json::object();
  const std::pair<const char*, const env::Moments*> moments[] = {{"metric", &r.metric},
                                                                 {"mean_speed", &r.mean_speed},
                                                                 {"outflow", &r.outflow},
                                                                 {"wave_onset_s", &r.wave_onset_s}};
  for (const auto& [name, m] : moments) {
    j[std::string(name) + "_mean"] = m->mean;
    j[std::string(name) + "_std"] = m->std;
  }
  return j;
}

nlohmann::json baseline_json(const std::vector<env::BaselineRow>& rows,
                             const BaselineRunInfo& run) {
  nlohmann::json j = {{"seeds", run.seeds},     {"seed_base", run.seed_base},
                      {"engine", run.engine},   {"hv_noise", run.hv_noise},
                      {"git_rev", run.git_rev}, {"rows", nlohmann::json::array()}};
  for (const auto& r : rows) j["rows"].push_back(row_json(r));
  return j;
}

std::string baseline_csv(const std::vector<env::BaselineRow>& rows) {
  std::string csv =
      "env,grid,setting,x,seeds,paper_metric,metric_mean,metric_std,mean_speed_mean,"
      "mean_speed_std,outflow_mean,outflow_std,wave_onset_s_mean,wave_onset_s_std,collisions\n";
  for (const auto& r : rows) {
    csv += fmt::format(
        "{},{},{},{:.3f},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.2f},{:.2f},{:.1f},{:.1f},{}\n", r.env,
        r.grid, r.label, r.x, r.seeds, r.paper_metric, r.metric.mean, r.metric.std,
        r.mean_speed.mean, r.mean_speed.std, r.outflow.mean, r.outflow.std, r.wave_onset_s.mean,
        r.wave_onset_s.std, r.collisions);
  }
  return csv;
}

std::string baseline_md(const std::vector<env::BaselineRow>& rows) {
  std::string md =
      "| env | grid | setting | paper metric | mean speed (m/s) | outflow (veh/h) | stopped at end "
      "|\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    std::string stopped;
    for (const auto& [g, m] : r.stopped) {
      stopped += fmt::format("{}{} {}", stopped.empty() ? "" : "; ", g, moments_text(m, 1));
    }
    md += fmt::format("| {} | {} | {} | {} {} | {} | {} | {} |\n", r.env, r.grid, r.label,
                      r.paper_metric, moments_text(r.metric, r.paper_metric == "outflow" ? 1 : 3),
                      moments_text(r.mean_speed, 3), moments_text(r.outflow, 1),
                      stopped.empty() ? "-" : stopped);
  }
  return md;
}

bool has_inflow_curve(const std::vector<env::BaselineRow>& rows) {
  for (const auto& r : rows) {
    if (r.grid == kInflowCurveGrid) return true;
  }
  return false;
}

std::string inflow_curve_csv(const std::vector<env::BaselineRow>& rows) {
  std::string csv = "inflow_vph,outflow_mean_vph,outflow_std_vph\n";
  for (const auto& r : rows) {
    if (r.grid == kInflowCurveGrid) {
      csv += fmt::format("{:.0f},{:.2f},{:.2f}\n", r.x, r.outflow.mean, r.outflow.std);
    }
  }
  return csv;
}

std::string inflow_curve_gnuplot() {
  return "# Outflow vs inflow of the all-HV bottleneck; re-render: gnuplot "
         "bottleneck_inflow_curve.gp\n"
         "set terminal pngcairo size 800,500 font 'Sans,11'\n"
         "set output 'bottleneck_inflow_curve.png'\n"
         "set datafile separator ','\n"
         "set title 'Bottleneck, all HVs: outflow over the last 500 s' noenhanced\n"
         "set xlabel 'inflow (veh/h)'\nset ylabel 'outflow (veh/h)'\nset key top left\n"
         "set grid\n"
         "plot 'bottleneck_inflow_curve.csv' every ::1 using 1:2:3 with yerrorlines "
         "lw 2 pt 7 title 'mtc (mean ± std over seeds)', x with lines dt 2 lc "
         "'gray' title 'outflow = inflow'\n";
}

}  // namespace mtc::eval

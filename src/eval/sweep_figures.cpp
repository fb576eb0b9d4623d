#include "eval/sweep_figures.h"

#include <fmt/format.h>

#include <cmath>

#include "env/env_spec.h"
#include "eval/figures.h"
#include "eval/report.h"

namespace mtc::eval {
namespace {

// Line charts get points and dashes; bars only a colour.
std::string style_for(const std::string& name, bool bars = false) {
  const bool paper = name.rfind("paper", 0) == 0;
  std::string colour = "#2ca02c", marks = " pt 11";
  if (name.find("all-HV") != std::string::npos) {
    colour = paper ? "#bbbbbb" : "#555555", marks = " pt 5 dt 2";
  } else if (name.find("image") != std::string::npos) {
    colour = paper ? "#f4a6a6" : "#d62728", marks = " pt 7";
  } else if (name.find("precise") != std::string::npos) {
    colour = paper ? "#a6c8e8" : "#1f77b4", marks = " pt 9";
  }
  return fmt::format("lc rgb '{}'{}", colour, bars ? "" : marks);
}

// The paper's all-HV, image and precise bars per category (NaN where it reports none).
void add_paper_series(const std::string& env, const std::vector<std::string>& cats,
                      std::vector<Series>& series) {
  Series ph{"paper all-HV", {}, {}, style_for("paper all-HV", true)};
  Series pi{"paper image", {}, {}, style_for("paper image", true)};
  Series pp{"paper precise", {}, {}, style_for("paper precise", true)};
  for (const std::string& l : cats) {
    const auto p = paper_numbers(env, l);
    ph.mean.push_back(p ? p->hv.mean : NAN), ph.std.push_back(p ? p->hv.std : NAN);
    pi.mean.push_back(p ? p->image.mean : NAN), pi.std.push_back(p ? p->image.std : NAN);
    pp.mean.push_back(p ? p->precise.mean : NAN), pp.std.push_back(p ? p->precise.std : NAN);
  }
  series.push_back(ph), series.push_back(pi), series.push_back(pp);
}

}  // namespace

std::pair<GridCurve, GridCurve> curves_from_rows(const std::string& name,
                                                 const std::vector<SweepRow>& rows) {
  GridCurve p{name, {}, {}, {}}, h{"all-HV", {}, {}, {}};
  for (const SweepRow& r : rows) {
    const double density = r.policy.density_veh_per_km;
    const double x = density > 0 ? density : r.setting.x;
    for (auto* c : {&p, &h}) {
      c->labels.push_back(r.setting.label);
      c->x.push_back(x);
      c->values.push_back((c == &p ? r.policy : r.hv).metric);
    }
  }
  return {p, h};
}

std::string write_grid_figure(const std::string& dir, const std::string& stem,
                              const std::string& env, const std::vector<GridCurve>& curves,
                              std::string* warning) {
  if (curves.empty()) return "";
  const env::EnvironmentSpec& spec = env::environment_spec(env);
  const bool bars = spec.figure == env::FigureLayout::kBarsPerSetting;
  std::vector<Series> series;
  for (const GridCurve& c : curves) {
    Series s{c.name, {}, {}, style_for(c.name, bars)};
    for (const env::Moments& m : c.values) s.mean.push_back(m.mean), s.std.push_back(m.std);
    series.push_back(std::move(s));
  }
  if (!bars) {
    return write_line_figure(dir, stem, std::string(spec.figure_title), "density (veh/km)",
                             "mean speed (m/s)", curves[0].x, series, warning);
  }
  const std::vector<std::string>& cats = curves[0].labels;
  if (!spec.paper.empty()) add_paper_series(env, cats, series);
  // From the spec's floor unless a bar (minus its error bar) would fall below it: then from
  // 0, so that no bar is hidden.
  double floor = spec.figure_floor;
  for (const Series& s : series) {
    for (size_t i = 0; i < s.mean.size(); ++i) {
      const double low = s.mean[i] - (std::isnan(s.std[i]) ? 0.0 : s.std[i]);
      if (!std::isnan(s.mean[i]) && low < floor) floor = 0.0;
    }
  }
  std::string title(spec.figure_title);
  if (floor > 0.0) title += fmt::format(" (y axis from {:.0f})", floor);
  const bool outflow = spec.metric == env::PaperMetric::kOutflow;
  return write_bar_figure(dir, stem, title, outflow ? "outflow (veh/h)" : "mean speed (m/s)", cats,
                          series, warning, floor);
}

std::string write_grid_figure(
    const std::string& dir, const std::string& stem, const std::string& env,
    const std::vector<std::pair<std::string, std::vector<SweepRow>>>& runs, std::string* warning) {
  std::vector<GridCurve> curves;
  for (const auto& [name, rows] : runs) {
    auto [p, h] = curves_from_rows(name, rows);
    if (curves.empty()) curves.push_back(h);
    curves.push_back(p);
  }
  return write_grid_figure(dir, stem, env, curves, warning);
}

std::string sweep_table(const std::vector<SweepRow>& rows) {
  std::string md =
      "| setting | density (veh/km) | policy | all-HV | policy vs all-HV |\n"
      "|---|---|---|---|---|\n";
  for (const SweepRow& r : rows) {
    const bool outflow = r.policy.paper_metric == "outflow";
    md += fmt::format(
        "| {} | {} | {} | {} | {} |\n", r.setting.label,
        r.policy.density_veh_per_km > 0 ? fmt::format("{:.1f}", r.policy.density_veh_per_km) : "—",
        fmt_moments(r.policy.metric, outflow), fmt_moments(r.hv.metric, outflow),
        pct_change(r.policy.metric.mean, r.hv.metric.mean));
  }
  return md;
}

}  // namespace mtc::eval

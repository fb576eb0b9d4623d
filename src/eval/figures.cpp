#include "eval/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/gnuplot.h"
#include "io/output_dir.h"

namespace mtc::eval {
namespace fs = std::filesystem;
namespace {

// The gnuplot script's common head (terminal, output, CSV, title, axes, grid), then `extra`
// and the start of the plot command.
std::string plot_header(const std::string& stem, const std::string& title,
                        const std::string& xlabel, const std::string& ylabel,
                        const std::string& extra) {
  return fmt::format(
      "# Written by mtc; re-render with: gnuplot {stem}.gp (data: {stem}.csv)\n"
      "set terminal pngcairo size 900,600 font 'Sans,12'\n"
      "set output '{stem}.png'\n"
      "set datafile separator ','\n"
      "set title '{title}' noenhanced\n"
      "set xlabel '{xl}' noenhanced\nset ylabel '{yl}' noenhanced\n"
      "set grid\n{extra}plot ",
      fmt::arg("stem", stem), fmt::arg("title", io::gnuplot_escape(title)),
      fmt::arg("xl", io::gnuplot_escape(xlabel)), fmt::arg("yl", io::gnuplot_escape(ylabel)),
      fmt::arg("extra", extra));
}

std::string column_name(const std::string& s) {
  std::string out;
  for (char c : s) out.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return out;
}

// A name as one CSV cell (no separators or quotes).
std::string csv_text(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '"' || c == '\n') c = ';';
  }
  return s;
}

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : ""; }

std::string header(const std::string& first, const std::vector<Series>& series) {
  std::string h = first;
  for (const Series& s : series) {
    h += fmt::format(",{0}_mean,{0}_std", column_name(s.name));
  }
  h += '\n';
  return h;
}

std::string finish(const std::string& dir, const std::string& stem, std::string* warning) {
  if (render_gnuplot(dir, stem)) return (fs::path(dir) / (stem + ".png")).string();
  if (warning) {
    *warning = fmt::format("gnuplot could not render {}/{}.png (is gnuplot installed?)", dir, stem);
  }
  return "";
}

// <stem>.csv: one row per key, each series' mean and std beside it.
void write_series_csv(const std::string& dir, const std::string& stem, const std::string& key,
                      const std::vector<std::string>& rows, const std::vector<Series>& series) {
  std::string csv = header(key, series);
  for (size_t i = 0; i < rows.size(); ++i) {
    csv += rows[i];
    for (const Series& s : series) {
      csv += fmt::format(",{},{}", cell(i < s.mean.size() ? s.mean[i] : NAN),
                         cell(i < s.std.size() ? s.std[i] : NAN));
    }
    csv += "\n";
  }
  io::write_file_atomic((fs::path(dir) / (stem + ".csv")).string(), csv);
}

}  // namespace

bool render_gnuplot(const std::string& dir, const std::string& stem) {
  const std::string cmd = fmt::format("cd '{}' && gnuplot '{}.gp' 2>&1", dir, stem);
  return std::system(cmd.c_str()) == 0 && fs::exists(fs::path(dir) / (stem + ".png"));
}

std::string write_line_figure(const std::string& dir, const std::string& stem,
                              const std::string& title, const std::string& xlabel,
                              const std::string& ylabel, const std::vector<double>& x,
                              const std::vector<Series>& series, std::string* warning) {
  std::vector<std::string> rows;
  for (double v : x) rows.push_back(fmt::format("{:.4f}", v));
  write_series_csv(dir, stem, "x", rows, series);
  std::string script = plot_header(
      stem, title, xlabel, ylabel,
      "set key top right\nset offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n");
  for (size_t k = 0; k < series.size(); ++k) {
    script += fmt::format(
        "{}'{}.csv' every ::1 using 1:{}:{} with yerrorlines lw 2 {} title '{}' noenhanced",
        k ? ", \\\n     " : "", stem, 2 + 2 * k, 3 + 2 * k, series[k].style,
        io::gnuplot_escape(series[k].name));
  }
  script += "\n";
  io::write_file_atomic((fs::path(dir) / (stem + ".gp")).string(), script);
  return finish(dir, stem, warning);
}

std::string write_bar_figure(const std::string& dir, const std::string& stem,
                             const std::string& title, const std::string& ylabel,
                             const std::vector<std::string>& categories,
                             const std::vector<Series>& series, std::string* warning, double ymin) {
  write_series_csv(dir, stem, "category", categories, series);
  // The key goes beside the plot (inside it covered a bar of the bottleneck's figure), and
  // the figure is wider so that the merge's category labels still fit.
  std::string script = fmt::format(
      "# Written by mtc; re-render with: gnuplot {stem}.gp (data: {stem}.csv)\n"
      "set terminal pngcairo size 1150,600 font 'Sans,12'\n"
      "set output '{stem}.png'\n"
      "set datafile separator ','\n"
      "set title '{title}' noenhanced\n"
      "set ylabel '{yl}' noenhanced\n"
      "set style data histogram\nset style histogram errorbars gap 2 lw 1\n"
      "set style fill solid 0.85 border -1\nset boxwidth 0.9\n"
      "set grid ytics\nset key outside right top\nset yrange [{ymin}:*]\nset xtics noenhanced\n"
      "plot ",
      fmt::arg("stem", stem), fmt::arg("title", io::gnuplot_escape(title)),
      fmt::arg("yl", io::gnuplot_escape(ylabel)), fmt::arg("ymin", ymin));
  for (size_t k = 0; k < series.size(); ++k) {
    script += fmt::format("{}'{}.csv' every ::1 using {}:{}{} {} title '{}' noenhanced",
                          k ? ", \\\n     " : "", stem, 2 + 2 * k, 3 + 2 * k, k ? "" : ":xtic(1)",
                          series[k].style, io::gnuplot_escape(series[k].name));
  }
  script += "\n";
  io::write_file_atomic((fs::path(dir) / (stem + ".gp")).string(), script);
  return finish(dir, stem, warning);
}

std::string write_band_figure(const std::string& dir, const std::string& stem,
                              const std::string& title, const std::string& xlabel,
                              const std::string& ylabel, const std::vector<BandSeries>& bands,
                              const std::vector<HLine>& lines, std::string* warning) {
  double x0 = INFINITY, x1 = -INFINITY;
  for (const BandSeries& b : bands) {
    for (double x : b.x) x0 = std::min(x0, x), x1 = std::max(x1, x);
  }
  if (!(x0 <= x1)) x0 = 0.0, x1 = 1.0;
  // Long form: column 1 numbers the series, so that gnuplot picks one series per plot
  // clause (rows of the others are undefined there and drawn as nothing).
  std::string csv = "series_index,series,x,mean,lo,hi\n";
  size_t index = 0;
  for (const BandSeries& b : bands) {
    for (size_t i = 0; i < b.x.size(); ++i) {
      csv += fmt::format("{},{},{:.1f},{},{},{}\n", index, csv_text(b.name), b.x[i],
                         cell(b.mean[i]), cell(b.lo[i]), cell(b.hi[i]));
    }
    ++index;
  }
  for (const HLine& l : lines) {
    for (double x : {x0, x1}) {
      csv += fmt::format("{},{},{:.1f},{},{},{}\n", index, csv_text(l.name), x, cell(l.y),
                         cell(l.y), cell(l.y));
    }
    ++index;
  }
  io::write_file_atomic((fs::path(dir) / (stem + ".csv")).string(), csv);
  std::string script =
      plot_header(stem, title, xlabel, ylabel,
                  "set key below\nset style fill transparent solid 0.2 noborder\n");
  std::vector<std::string> clauses;
  index = 0;
  for (const BandSeries& b : bands) {
    clauses.push_back(fmt::format(
        "'{0}.csv' every ::1 using 3:($1=={1} ? $5 : 1/0):6 with filledcurves lc rgb '{2}' "
        "notitle",
        stem, index, b.colour));
    clauses.push_back(fmt::format(
        "'{0}.csv' every ::1 using 3:($1=={1} ? $4 : 1/0) with linespoints lw 2 pt 7 lc rgb "
        "'{2}' title '{3}' noenhanced",
        stem, index, b.colour, io::gnuplot_escape(b.name)));
    ++index;
  }
  for (const HLine& l : lines) {
    clauses.push_back(fmt::format(
        "'{0}.csv' every ::1 using 3:($1=={1} ? $4 : 1/0) with lines lw 2 dt 2 lc rgb '{2}' "
        "title '{3}' noenhanced",
        stem, index, l.colour, io::gnuplot_escape(l.name)));
    ++index;
  }
  for (size_t k = 0; k < clauses.size(); ++k) script += (k ? ", \\\n     " : "") + clauses[k];
  script += "\n";
  io::write_file_atomic((fs::path(dir) / (stem + ".gp")).string(), script);
  return finish(dir, stem, warning);
}

}  // namespace mtc::eval

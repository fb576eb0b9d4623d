#include "io/network_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/gnuplot.h"
#include "io/output_dir.h"

namespace mtc::io {
namespace {

// The outline of a lane: its centreline offset by +-width/2, as one closed polygon.
void lane_polygon(const sim::Network& net, int32_t lane, std::string& out) {
  const sim::Lane& l = net.lanes[lane];
  const sim::Vec2* p = net.shape_points.data() + l.shape.begin;
  const int32_t n = l.shape.count;
  std::vector<sim::Vec2> left, right;
  for (int32_t k = 0; k < n; ++k) {
    const sim::Vec2 a = p[std::max(0, k - 1)], b = p[std::min(n - 1, k + 1)];
    double dx = b.x - a.x, dy = b.y - a.y;
    const double len = std::hypot(dx, dy);
    if (len <= 0) continue;
    dx /= len;
    dy /= len;
    const double h = l.width_m / 2.0;
    left.push_back({p[k].x - dy * h, p[k].y + dx * h});
    right.push_back({p[k].x + dy * h, p[k].y - dx * h});
  }
  if (left.empty()) return;
  for (const auto& q : left) out += fmt::format("{:.3f} {:.3f}\n", q.x, q.y);
  for (auto it = right.rbegin(); it != right.rend(); ++it)
    out += fmt::format("{:.3f} {:.3f}\n", it->x, it->y);
  out += fmt::format("{:.3f} {:.3f}\n\n", left.front().x, left.front().y);
}

// SUMO's simple vehicle shapes: a triangle under 8 m, else a box with a pointed front.
void vehicle_polygon(const sim::Network& net, const sim::VehicleType& t, int32_t lane, double pos,
                     std::string& out) {
  const sim::Vec2 f = net.position(lane, pos);
  const double h = net.heading(lane, pos);
  const double dx = std::cos(h), dy = std::sin(h);
  const double w = t.width_m / 2.0, len = t.length_m;
  auto pt = [&](double along, double side) {
    out +=
        fmt::format("{:.3f} {:.3f}\n", f.x - dx * along - dy * side, f.y - dy * along + dx * side);
  };
  if (len < 8.0) {
    pt(0, 0), pt(len, w), pt(len, -w), pt(0, 0);
  } else {
    const double nose = 0.15 * len;
    pt(0, 0), pt(nose, w), pt(len, w), pt(len, -w), pt(nose, -w), pt(0, 0);
  }
  out += "\n";
}

}  // namespace

std::string write_network_plot(const std::string& dir, const std::string& stem,
                               const std::string& title, const sim::Network& net,
                               const sim::Params& params, const sim::State& s,
                               std::string* warning) {
  namespace fs = std::filesystem;
  std::string lanes, hvs, rvs;
  for (int32_t l = 0; l < net.num_lanes(); ++l) lane_polygon(net, l, lanes);
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    vehicle_polygon(net, params.types[s.type[id]], s.lane[id], s.pos_m[id],
                    s.is_rv[id] ? rvs : hvs);
  }
  // gnuplot indexes data blocks separated by two blank lines.
  write_file_atomic((fs::path(dir) / (stem + ".dat")).string(),
                    "# lanes\n" + lanes + "\n\n# hv\n" + (hvs.empty() ? "nan nan\n" : hvs) +
                        "\n\n# rv\n" + (rvs.empty() ? "nan nan\n" : rvs));
  // Very elongated networks (the 1 km x 13 m bottleneck) would be a hairline at equal
  // scales: stretch y and say so in the title.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const sim::Vec2& p : net.shape_points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double aspect = (x1 - x0) / std::max(1.0, y1 - y0 + 3.2);
  const bool stretch = aspect > 8.0;
  const std::string full_title = stretch ? title + " (y axis stretched)" : title;
  const std::string script = fmt::format(
      "# Network picture written by mtc; re-render with: gnuplot {stem}.gp\n"
      "set terminal pngcairo size 1400,1000 font 'Sans,11'\n"
      "set output '{stem}.png'\n"
      "set title '{title}' noenhanced\n"
      "{ratio}\nset key off\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
      "set style fill solid 1.0 noborder\n"
      "plot '{stem}.dat' index 0 with filledcurves closed fc rgb 'black', \\\n"
      "     '' index 1 with filledcurves closed fc rgb '#00ffff', \\\n"
      "     '' index 2 with filledcurves closed fc rgb '#ff0000'\n",
      fmt::arg("stem", stem), fmt::arg("title", gnuplot_escape(full_title)),
      fmt::arg("ratio", stretch ? "set size ratio 0.2\nset terminal pngcairo size 2000,700 font "
                                  "'Sans,11'\nset output '" +
                                      stem + ".png'"
                                : "set size ratio -1"));
  write_file_atomic((fs::path(dir) / (stem + ".gp")).string(), script);
  const std::string cmd = fmt::format("cd '{}' && gnuplot '{}.gp' 2>&1", dir, stem);
  const fs::path png = fs::path(dir) / (stem + ".png");
  if (std::system(cmd.c_str()) != 0 || !fs::exists(png)) {
    if (warning) *warning = "gnuplot could not render " + png.string();
    return "";
  }
  return png.string();
}

}  // namespace mtc::io

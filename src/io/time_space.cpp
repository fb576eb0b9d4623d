#include "io/time_space.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "io/gnuplot.h"
#include "io/output_dir.h"

namespace mtc::io {

std::string write_time_space(const std::string& dir, const std::string& stem,
                             const std::vector<TimeSpaceSample>& samples, const TimeSpaceSpec& spec,
                             std::string* warning) {
  namespace fs = std::filesystem;
  const fs::path csv = fs::path(dir) / (stem + ".csv");
  const fs::path gp = fs::path(dir) / (stem + ".gp");
  const fs::path png = fs::path(dir) / (stem + ".png");

  std::string data = "time_s,position_m,speed_mps,vehicle,is_rv\n";
  data.reserve(samples.size() * 32);
  float vmax = 0.0f;
  for (const TimeSpaceSample& s : samples) {
    data += fmt::format("{:.1f},{:.2f},{:.3f},{},{}\n", s.time_s, s.position_m, s.speed_mps,
                        s.vehicle, s.is_rv ? 1 : 0);
    vmax = std::max(vmax, s.speed_mps);
  }
  write_file_atomic(csv.string(), data);

  const std::string title = gnuplot_escape(spec.title);
  const double cb_max = spec.max_speed_mps > 0.0 ? spec.max_speed_mps : std::max(1.0f, vmax);
  std::string script = fmt::format(
      "# Time-space diagram written by mtc; re-render with: gnuplot {gp}\n"
      "set terminal pngcairo size 1000,500 font 'Sans,11'\n"
      "set output '{png}'\n"
      "set datafile separator ','\n"
      "set title '{title}' noenhanced\n"
      "set xlabel 'time (s)'\n"
      "set ylabel 'position (m)'\n"
      "set cblabel 'speed (m/s)'\n"
      "set yrange [0:{len:.1f}]\n"
      "set cbrange [0:{cbmax:.1f}]\n"
      "set palette defined (0 '#b2182b', 0.35 '#ef8a62', 0.6 '#fddb6d', 1 '#1a9850')\n"
      "set key off\n",
      fmt::arg("gp", gp.filename().string()), fmt::arg("png", png.filename().string()),
      fmt::arg("title", title), fmt::arg("len", spec.road_length_m), fmt::arg("cbmax", cb_max));
  if (spec.warmup_end_s >= 0.0) {
    script += fmt::format(
        "set arrow from {0:.1f}, graph 0 to {0:.1f}, graph 1 nohead dt 2 lw 2 lc rgb 'black'\n"
        "set label 'end of warm-up' at {0:.1f}, graph 0.96 left offset 0.5,0 front "
        "tc rgb 'black' boxed\n"
        "set style textbox opaque noborder\n",
        spec.warmup_end_s);
  }
  script +=
      spec.point_size > 0.0
          ? fmt::format("plot '{}' every ::1 using 1:2:3 with points pt 7 ps {:.2f} lc palette\n",
                        csv.filename().string(), spec.point_size)
          : fmt::format("plot '{}' every ::1 using 1:2:3 with dots lc palette\n",
                        csv.filename().string());
  // RVs drawn on top in black would hide the waves; the colour already tells the story.
  write_file_atomic(gp.string(), script);

  // Run gnuplot in the folder so the script's relative paths resolve.
  const std::string cmd = fmt::format("cd '{}' && gnuplot '{}' 2>&1", dir, gp.filename().string());
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !fs::exists(png)) {
    if (warning) {
      *warning = fmt::format(
          "gnuplot could not render {} (is gnuplot-nox installed?); data and script are in {}",
          png.string(), dir);
    }
    return "";
  }
  return png.string();
}

}  // namespace mtc::io

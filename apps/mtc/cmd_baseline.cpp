// `mtc baseline <env|all>`: all-HV episodes on the paper's evaluation grids, mean and std
// of the paper's metric across seeds, as a table, JSON, CSV and (bottleneck) a figure.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "engine_flag.h"
#include "env/baseline.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "scenarios/registry.h"
#include "seed_flag.h"

namespace mtc::app {
namespace {

struct BaselineOptions {
  std::string env;
  int32_t seeds = 10;
  uint64_t seed_base = 0;
  double hv_noise = 0.2;
  CLI::Option* noise = nullptr;
  int32_t threads = 1;
  std::string out = "out/baseline";
  bool json = false;
  std::string engine = "native";
};

struct Job {
  std::string env, grid;
  env::BaselineSetting setting;
};

std::string fmt_moments(const env::Moments& m, int digits) {
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.std, digits);
}

void write_curve(const std::string& dir, const std::vector<env::BaselineRow>& rows) {
  std::string csv = "inflow_vph,outflow_mean_vph,outflow_std_vph\n";
  for (const auto& r : rows) {
    if (r.grid == "inflow_curve") {  // the bottleneck's grid (env/env_spec.cpp)
      csv += fmt::format("{:.0f},{:.2f},{:.2f}\n", r.x, r.outflow.mean, r.outflow.std);
    }
  }
  io::write_file_atomic(dir + "/bottleneck_inflow_curve.csv", csv);
  io::write_file_atomic(
      dir + "/bottleneck_inflow_curve.gp",
      "# Outflow vs inflow of the all-HV bottleneck; re-render: gnuplot "
      "bottleneck_inflow_curve.gp\n"
      "set terminal pngcairo size 800,500 font 'Sans,11'\n"
      "set output 'bottleneck_inflow_curve.png'\n"
      "set datafile separator ','\n"
      "set title 'Bottleneck, all HVs: outflow over the last 500 s' noenhanced\n"
      "set xlabel 'inflow (veh/h)'\nset ylabel 'outflow (veh/h)'\nset key top left\n"
      "set grid\n"
      "plot 'bottleneck_inflow_curve.csv' every ::1 using 1:2:3 with yerrorlines "
      "lw 2 pt 7 title 'mtc (mean ± std over seeds)', x with lines dt 2 lc "
      "'gray' title 'outflow = inflow'\n");
  const std::string cmd = fmt::format("cd '{}' && gnuplot bottleneck_inflow_curve.gp 2>&1", dir);
  if (std::system(cmd.c_str()) != 0) {
    fmt::print(stderr, "mtc: warning: gnuplot could not render the inflow curve\n");
  }
}

void run_baseline_cmd(const BaselineOptions& o) {
  std::vector<std::string> envs;
  if (o.env == "all") {
    for (const auto& e : scenarios::environments()) envs.emplace_back(e.name);
  } else {
    scenarios::require_environment(o.env);
    envs.push_back(o.env);
  }
  io::ensure_writable_dir(o.out);
  scenarios::Overrides common;
  if (o.noise->count()) common.hv_noise = o.hv_noise;
  std::vector<Job> jobs;
  for (const std::string& e : envs) {
    for (auto& [grid, settings] : env::paper_grids(e, common)) {
      for (auto& s : settings) jobs.push_back({e, grid, s});
    }
  }
  std::vector<env::BaselineRow> rows(jobs.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex print_mutex;
  const bool tty = isatty(fileno(stderr));
  // libsumo runs one simulation per process: the SUMO engine runs the settings one by one.
  const std::unique_ptr<env::Engine> engine = make_engine(o.engine);
  const int32_t threads = o.engine == "sumo" ? 1 : std::max(1, o.threads);
  auto worker = [&] {
    for (size_t k; (k = next++) < jobs.size();) {
      rows[k] = env::run_baseline(jobs[k].env, jobs[k].grid, jobs[k].setting, o.seeds, o.seed_base,
                                  o.engine == "sumo" ? engine.get() : nullptr);
      const size_t n = ++done;
      std::lock_guard<std::mutex> lock(print_mutex);
      fmt::print(stderr, "{}baseline {}/{}: {} {} {}{}", tty ? "\r\033[K" : "", n, jobs.size(),
                 jobs[k].env, jobs[k].grid, jobs[k].setting.label, tty ? "" : "\n");
    }
  };
  std::vector<std::thread> pool;
  for (int32_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (tty) fmt::print(stderr, "\r\033[K");

  nlohmann::json j = {
      {"seeds", o.seeds},
      {"seed_base", o.seed_base},
      {"engine", o.engine},
      {"hv_noise", o.noise->count() ? nlohmann::json(o.hv_noise) : nlohmann::json("default")},
      {"git_rev", io::git_revision()},
      {"rows", nlohmann::json::array()}};
  std::string csv =
      "env,grid,setting,x,seeds,paper_metric,metric_mean,metric_std,mean_speed_mean,"
      "mean_speed_std,outflow_mean,outflow_std,wave_onset_s_mean,wave_onset_s_std,collisions\n";
  std::string md = fmt::format(
      "| env | grid | setting | paper metric | mean speed (m/s) | outflow (veh/h) | stopped at end "
      "|\n"
      "|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows) {
    nlohmann::json jr = {{"env", r.env},
                         {"grid", r.grid},
                         {"setting", r.label},
                         {"x", r.x},
                         {"seeds", r.seeds},
                         {"paper_metric", r.paper_metric},
                         {"metric_mean", r.metric.mean},
                         {"metric_std", r.metric.std},
                         {"mean_speed_mean", r.mean_speed.mean},
                         {"mean_speed_std", r.mean_speed.std},
                         {"outflow_mean", r.outflow.mean},
                         {"outflow_std", r.outflow.std},
                         {"wave_onset_s_mean", r.wave_onset_s.mean},
                         {"wave_onset_s_std", r.wave_onset_s.std},
                         {"collisions", r.collisions},
                         {"max_backlog", r.max_backlog}};
    std::string stopped;
    for (const auto& [g, m] : r.stopped) {
      jr["stopped_" + g + "_mean"] = m.mean;
      jr["stopped_" + g + "_std"] = m.std;
      stopped += fmt::format("{}{} {}", stopped.empty() ? "" : "; ", g, fmt_moments(m, 1));
    }
    j["rows"].push_back(jr);
    csv += fmt::format(
        "{},{},{},{:.3f},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.2f},{:.2f},{:.1f},{:.1f},{}\n", r.env,
        r.grid, r.label, r.x, r.seeds, r.paper_metric, r.metric.mean, r.metric.std,
        r.mean_speed.mean, r.mean_speed.std, r.outflow.mean, r.outflow.std, r.wave_onset_s.mean,
        r.wave_onset_s.std, r.collisions);
    md += fmt::format("| {} | {} | {} | {} {} | {} | {} | {} |\n", r.env, r.grid, r.label,
                      r.paper_metric, fmt_moments(r.metric, r.paper_metric == "outflow" ? 1 : 3),
                      fmt_moments(r.mean_speed, 3), fmt_moments(r.outflow, 1),
                      stopped.empty() ? "-" : stopped);
  }
  io::write_file_atomic(o.out + "/baseline.json", j.dump(2) + "\n");
  io::write_file_atomic(o.out + "/baseline.csv", csv);
  io::write_file_atomic(o.out + "/baseline.md", md);
  bool has_curve = false;
  for (const auto& r : rows) has_curve |= r.grid == "inflow_curve";
  if (has_curve) write_curve(o.out, rows);
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}", md);
    fmt::print("wrote {}/baseline.json, baseline.csv, baseline.md{}\n", o.out,
               has_curve ? ", bottleneck_inflow_curve.png" : "");
  }
}

}  // namespace

void add_baseline_command(CLI::App& app) {
  auto o = std::make_shared<BaselineOptions>();
  CLI::App* cmd =
      app.add_subcommand("baseline", "All-HV baselines on the paper's evaluation grids");
  cmd->add_option("env", o->env, "Environment name or 'all'")->required();
  cmd->add_option("--seeds", o->seeds, "Episodes per setting")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed-base", o->seed_base, "First seed")->check(seed_range());
  o->noise =
      cmd->add_option("--hv-noise", o->hv_noise, "Std of the HV acceleration noise (0 = reference)")
          ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--threads", o->threads, "Settings run in parallel (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", o->out, "Output folder (default out/baseline)");
  cmd->add_flag("--json", o->json, "Print the results as JSON");
  add_engine_flag(cmd, o->engine);
  cmd->callback([o] { run_baseline_cmd(*o); });
}

}  // namespace mtc::app

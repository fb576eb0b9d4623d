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
#include <vector>

#include "commands.h"
#include "engine_flag.h"
#include "env/baseline.h"
#include "eval/baseline_tables.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "scenarios/registry.h"
#include "seed_flag.h"
#include "sim/fan_out.h"

namespace mtc::app {
namespace {

struct BaselineOptions {
  std::string env;
  std::string config;
  std::vector<std::string> set;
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
  const env::EnvConfig* base;  // the environment's config (configs/<env>.yaml, --set)
  std::string grid;
  env::BaselineSetting setting;
};

// Renders the inflow curve's PNG with gnuplot (its CSV and script are already written).
void render_curve(const std::string& dir) {
  const std::string cmd = fmt::format("cd '{}' && gnuplot bottleneck_inflow_curve.gp 2>&1", dir);
  if (std::system(cmd.c_str()) != 0) {
    fmt::print(stderr, "mtc: warning: gnuplot could not render the inflow curve\n");
  }
}

std::vector<std::string> baseline_envs(const BaselineOptions& o) {
  std::vector<std::string> envs;
  if (o.env == "all") {
    for (const auto& e : scenarios::environments()) envs.emplace_back(e.name);
  } else {
    scenarios::require_environment(o.env);
    envs.push_back(o.env);
  }
  if (!o.config.empty() && envs.size() > 1) {
    throw std::invalid_argument("baseline: --config is for one environment, not 'all'");
  }
  return envs;
}

// Every job's row, in job order whatever the thread count, with a progress line.
std::vector<env::BaselineRow> run_jobs(const std::vector<Job>& jobs, const BaselineOptions& o) {
  std::vector<env::BaselineRow> rows(jobs.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex print_mutex;
  const bool tty = isatty(fileno(stderr));
  // libsumo runs one simulation per process: the SUMO engine runs the settings one by one.
  const std::unique_ptr<env::Engine> engine = make_engine(o.engine);
  const int32_t threads = o.engine == "sumo" ? 1 : std::max(1, o.threads);
  auto worker = [&] {
    for (size_t k; (k = next++) < jobs.size();) {
      rows[k] = env::run_baseline(*jobs[k].base, jobs[k].grid, jobs[k].setting, o.seeds,
                                  o.seed_base, o.engine == "sumo" ? engine.get() : nullptr);
      const size_t n = ++done;
      std::lock_guard<std::mutex> lock(print_mutex);
      fmt::print(stderr, "{}baseline {}/{}: {} {} {}{}", tty ? "\r\033[K" : "", n, jobs.size(),
                 jobs[k].base->env, jobs[k].grid, jobs[k].setting.label, tty ? "" : "\n");
    }
  };
  sim::fan_out(threads, [&worker](int) { worker(); });
  if (tty) fmt::print(stderr, "\r\033[K");
  return rows;
}

void run_baseline_cmd(const BaselineOptions& o) {
  const std::vector<std::string> envs = baseline_envs(o);
  io::ensure_writable_dir(o.out);
  scenarios::Overrides common;
  if (o.noise->count()) common.hv_noise = o.hv_noise;
  std::vector<env::EnvConfig> bases;
  bases.reserve(envs.size());  // the jobs point into it
  std::vector<Job> jobs;
  for (const std::string& e : envs) {
    bases.push_back(env::resolve_config(e, o.config, o.set));
    for (auto& [grid, settings] : env::paper_grids(e, common)) {
      for (auto& s : settings) jobs.push_back({&bases.back(), grid, s});
    }
  }
  const std::vector<env::BaselineRow> rows = run_jobs(jobs, o);

  const eval::BaselineRunInfo info{
      o.seeds, o.seed_base, o.engine,
      o.noise->count() ? nlohmann::json(o.hv_noise) : nlohmann::json("default"),
      io::git_revision()};
  const nlohmann::json j = eval::baseline_json(rows, info);
  const std::string md = eval::baseline_md(rows);
  io::write_file_atomic(o.out + "/baseline.json", j.dump(2) + "\n");
  io::write_file_atomic(o.out + "/baseline.csv", eval::baseline_csv(rows));
  io::write_file_atomic(o.out + "/baseline.md", md);
  const bool has_curve = eval::has_inflow_curve(rows);
  if (has_curve) {
    io::write_file_atomic(o.out + "/bottleneck_inflow_curve.csv", eval::inflow_curve_csv(rows));
    io::write_file_atomic(o.out + "/bottleneck_inflow_curve.gp", eval::inflow_curve_gnuplot());
    render_curve(o.out);
  }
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
  cmd->add_option("--config", o->config,
                  "Environment config (default configs/<env>.yaml): demand, noise and timing of "
                  "every setting; one environment only")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", o->set, "Config overrides key=value (repeatable; each environment's)");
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

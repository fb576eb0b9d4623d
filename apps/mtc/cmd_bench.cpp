// `mtc bench`: runs the registered google-benchmark cases in this process and writes
// bench/results/<machine>/ring.csv (one row per case) so regressions can be diffed.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "engine_flag.h"
#include "env/config.h"
#include "env/episode_scenario.h"
#include "env_cases.h"
#include "io/csv_merge.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "render_cases.h"
#include "scenarios/build.h"
#include "scenarios/registry.h"
#include "sim_cases.h"
#include "train_cases.h"

namespace mtc::app {
namespace {

constexpr const char* kAllCases = ".*";

struct BenchOptions {
  bool json = false;
  std::string results_dir = "bench/results";
  std::string filter = kAllCases;
  double min_time_s = 1.0;
  int repetitions = 3;
  bool train = false;  // the trainer's cases (train.csv) instead of the simulator's
  std::string engine = "native";
};

// Steps per second of `engine` over whole all-HV episodes of `sc` (warm-up + horizon),
// repeated until min_time_s has passed; resets are not timed. Best of `repetitions`.
double engine_steps_per_s(env::Engine& engine, const scenarios::Scenario& sc, double min_time_s,
                          int repetitions) {
  double best = 0.0;
  const int64_t steps = sc.warmup_steps + sc.horizon_steps;
  for (int rep = 0; rep < repetitions; ++rep) {
    double timed = 0.0;
    int64_t done = 0;
    while (timed < min_time_s) {
      sim::State s = sc.initial;
      engine.reset(sc, s);
      const auto t0 = std::chrono::steady_clock::now();
      for (int64_t k = 0; k < steps; ++k) engine.step(sc, s);
      timed += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      done += steps;
    }
    best = std::max(best, static_cast<double>(done) / timed);
  }
  return best;
}

// `mtc bench --engine both`: native vs SUMO on every environment, in this process.
void run_engine_bench(const BenchOptions& o) {
  const std::string machine = io::machine_name();
  const std::string dir = (std::filesystem::path(o.results_dir) / machine).string();
  io::ensure_writable_dir(dir);
  const std::unique_ptr<env::Engine> native = make_engine("native");
  const std::unique_ptr<env::Engine> sumo = make_engine("sumo");
  const std::string rev = io::git_revision();
  const std::string when = io::utc_timestamp();
  std::string csv =
      "env,steps_per_episode,native_steps_per_s,sumo_steps_per_s,ratio,repetitions_best_of,"
      "machine,git_rev,date\n";
  nlohmann::json j = {{"machine", machine}, {"git_rev", rev}, {"date", when}, {"envs", {}}};
  for (const auto& e : scenarios::environments()) {
    if (!e.implemented) continue;
    env::EnvConfig c = env::resolve_config(std::string(e.name), "", {});  // configs/<env>.yaml
    c.all_hv = true;
    const scenarios::Scenario sc = env::episode_scenario(c, 1);
    const double n = engine_steps_per_s(*native, sc, o.min_time_s, o.repetitions);
    const double s = engine_steps_per_s(*sumo, sc, o.min_time_s, o.repetitions);
    const int64_t steps = sc.warmup_steps + sc.horizon_steps;
    csv += fmt::format("{},{},{:.0f},{:.0f},{:.1f},{},{},{},{}\n", e.name, steps, n, s, n / s,
                       o.repetitions, machine, rev, when);
    j["envs"].push_back(
        {{"env", e.name}, {"native_steps_per_s", n}, {"sumo_steps_per_s", s}, {"ratio", n / s}});
    if (!o.json) {
      fmt::print("{:<13} native {:>10.0f} steps/s   SUMO {:>8.0f} steps/s   ratio {:>6.1f}\n",
                 e.name, n, s, n / s);
    }
  }
  const std::string path = (std::filesystem::path(dir) / "engines.csv").string();
  io::write_file_atomic(path, csv);
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("wrote {}\n", path);
  }
}

// A filtered run updates only the rows it measured (io/csv_merge.h); a run that measured
// nothing writes nothing: a typo in --filter must not replace a results table by an empty one.
void write_results(const std::string& path, const std::string& csv, const BenchOptions& o) {
  std::string text = csv;
  if (o.filter != kAllCases && std::filesystem::exists(path)) {
    text = io::merge_csv_rows(io::read_file(path, "results table"), csv);
  }
  io::write_file_atomic(path, text, "results table");
}

void require_rows(size_t rows, const BenchOptions& o) {
  if (rows == 0) {
    throw std::invalid_argument("bench: --filter '" + o.filter +
                                "' matched no case (nothing written)");
  }
}

struct Row {
  std::string name;
  int64_t iterations;
  double ns_per_iter;
  double steps_per_s;
  double vehicle_steps_per_s;
  double samples_per_s = 0.0;
};

// Collects google-benchmark's runs instead of printing its console table.
class Collector : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred || r.run_type == Run::RT_Aggregate) continue;
      // With repetitions keep each case's fastest run: on a shared 2-core VM the noise is
      // one-sided (other work only ever slows a run down).
      // GetAdjustedRealTime is in the case's unit (ms for the PPO updates): back to ns.
      const double ns =
          r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit) * 1e9;
      Row row{r.run_name.function_name, r.iterations, ns, 0.0, 0.0};
      if (auto it = r.counters.find("steps_per_s"); it != r.counters.end()) {
        row.steps_per_s = it->second.value;
      }
      if (auto it = r.counters.find("vehicle_steps_per_s"); it != r.counters.end()) {
        row.vehicle_steps_per_s = it->second.value;
      }
      if (auto it = r.counters.find("samples_per_s"); it != r.counters.end()) {
        row.samples_per_s = it->second.value;
      }
      auto same =
          std::find_if(rows.begin(), rows.end(), [&](const Row& x) { return x.name == row.name; });
      if (same == rows.end()) {
        rows.push_back(row);
      } else if (row.ns_per_iter < same->ns_per_iter) {
        *same = row;
      }
    }
  }
  std::vector<Row> rows;
};

// train.csv: samples/s of each update variant and its speed-up over the libtorch baseline
// with the same channels, measured in this process.
void write_train_results(const std::vector<Row>& rows, const std::string& dir,
                         const BenchOptions& o, const std::string& machine, const std::string& rev,
                         const std::string& when) {
  std::string csv =
      "case,iterations,ms_per_iteration,samples_per_s,speedup_vs_libtorch_fp32,"
      "repetitions_best_of,machine,git_rev,date\n";
  for (const Row& r : rows) {
    const std::string channels = r.name.substr(r.name.rfind('/'));
    double base = 0.0;
    for (const Row& b : rows) {
      if (b.name == "ppo_update/libtorch_fp32" + channels) base = b.samples_per_s;
    }
    const double speedup = base > 0 ? r.samples_per_s / base : 0.0;
    csv += fmt::format("{},{},{:.2f},{:.0f},{:.2f},{},{},{},{}\n", r.name, r.iterations,
                       r.ns_per_iter / 1e6, r.samples_per_s, speedup, o.repetitions, machine, rev,
                       when);
    fmt::print("{:<32} {:>10.0f} samples/s  x{:.2f}\n", r.name, r.samples_per_s, speedup);
  }
  const std::string path = (std::filesystem::path(dir) / "train.csv").string();
  write_results(path, csv, o);
  fmt::print("wrote {}\n", path);
}

// The registered cases run through google-benchmark, collected as rows.
std::vector<Row> run_cases(const BenchOptions& o) {
  if (o.train) {
    bench::register_train_cases();
  } else {
    bench::register_sim_cases();
    bench::register_render_cases();
    bench::register_env_cases();
  }
  std::vector<std::string> args_store = {
      "mtc-bench", fmt::format("--benchmark_min_time={}", o.min_time_s),
      "--benchmark_filter=" + o.filter, fmt::format("--benchmark_repetitions={}", o.repetitions)};
  std::vector<char*> argv;
  for (auto& a : args_store) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  Collector collector;
  // google-benchmark's own complaints (no case matched) would be a second line: the
  // empty result is reported by require_rows instead.
  std::ostringstream quiet;
  collector.SetErrorStream(&quiet);
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::ClearRegisteredBenchmarks();
  require_rows(collector.rows.size(), o);
  return collector.rows;
}

// vs_sumo.csv: the cases that have a SUMO 1.15 time on this machine type, with the ratio.
// Not in this process yet (the SUMO backend will time it in-process): ring from
// ../shared/spec/DEPENDENCIES.md, bottleneck from tools/sumo_reference/time_bottleneck.sh
// (libsumo, simulationStep only).
std::string vs_sumo_csv(const std::vector<Row>& rows, const std::string& machine,
                        const std::string& rev, const std::string& when, nlohmann::json& j) {
  const std::vector<std::pair<std::string, double>> sumo = {{"ring_step", 27000.0},
                                                            {"episode/bottleneck_2300", 2900.0},
                                                            {"episode/bottleneck_2500", 2330.0}};
  std::string csv =
      "case,mtc_steps_per_s,sumo_1_15_steps_per_s,ratio,sumo_source,machine,git_rev,date\n";
  for (const auto& [name, sumo_sps] : sumo) {
    for (const Row& r : rows) {
      if (r.name != name) continue;
      const char* source = name == "ring_step"
                               ? "DEPENDENCIES.md (libsumo)"
                               : "tools/sumo_reference/time_bottleneck.sh (libsumo)";
      csv += fmt::format("{},{:.0f},{:.0f},{:.1f},{},{},{},{}\n", name, r.steps_per_s, sumo_sps,
                         r.steps_per_s / sumo_sps, source, machine, rev, when);
      j["vs_sumo"].push_back({{"case", name},
                              {"mtc_steps_per_s", r.steps_per_s},
                              {"sumo_steps_per_s", sumo_sps},
                              {"ratio", r.steps_per_s / sumo_sps}});
    }
  }
  return csv;
}

// ring.csv and vs_sumo.csv (the simulator's cases), then the table or --json.
void write_sim_results(const std::vector<Row>& rows, const std::string& dir, const BenchOptions& o,
                       const std::string& machine, const std::string& rev,
                       const std::string& when) {
  std::string csv =
      "case,iterations,ns_per_iteration,steps_per_s,vehicle_steps_per_s,repetitions_best_of,"
      "machine,git_rev,date\n";
  nlohmann::json j = {{"machine", machine}, {"git_rev", rev}, {"date", when}, {"cases", {}}};
  for (const Row& r : rows) {
    csv +=
        fmt::format("{},{},{:.2f},{:.0f},{:.0f},{},{},{},{}\n", r.name, r.iterations, r.ns_per_iter,
                    r.steps_per_s, r.vehicle_steps_per_s, o.repetitions, machine, rev, when);
    j["cases"].push_back({{"case", r.name},
                          {"iterations", r.iterations},
                          {"ns_per_iteration", r.ns_per_iter},
                          {"steps_per_s", r.steps_per_s},
                          {"vehicle_steps_per_s", r.vehicle_steps_per_s}});
  }
  const std::string ratio_csv = vs_sumo_csv(rows, machine, rev, when, j);
  const std::string path = (std::filesystem::path(dir) / "ring.csv").string();
  write_results(path, csv, o);
  write_results((std::filesystem::path(dir) / "vs_sumo.csv").string(), ratio_csv, o);
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    for (const Row& r : rows) {
      fmt::print("{:<22} {:>12.1f} ns/iter  {:>14.0f} steps/s  {:>14.0f} vehicle-steps/s\n", r.name,
                 r.ns_per_iter, r.steps_per_s, r.vehicle_steps_per_s);
    }
    fmt::print("wrote {} and vs_sumo.csv\n", path);
  }
}

void run_bench(const BenchOptions& o) {
  if (o.engine == "both") {
    run_engine_bench(o);
    return;
  }
  const std::string machine = io::machine_name();
  const std::string dir = (std::filesystem::path(o.results_dir) / machine).string();
  io::ensure_writable_dir(dir);
  const std::vector<Row> rows = run_cases(o);
  const std::string rev = io::git_revision();
  const std::string when = io::utc_timestamp();
  if (o.train) return write_train_results(rows, dir, o, machine, rev, when);
  write_sim_results(rows, dir, o, machine, rev, when);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Benchmark the simulator (single env, one core)");
  cmd->add_flag("--json", o->json, "Print results as JSON");
  cmd->add_option("--results-dir", o->results_dir, "Where <machine>/ring.csv goes");
  cmd->add_option("--filter", o->filter, "Regex of cases to run");
  cmd->add_option("--min-time", o->min_time_s, "Minimum seconds per case")
      ->check(CLI::Range(0.01, 600.0));
  cmd->add_option("--repetitions", o->repetitions, "Runs per case; the fastest is kept")
      ->check(CLI::Range(1, 100));
  cmd->add_flag("--train", o->train,
                "PPO update throughput (samples/s, minibatch 128, 2 threads) into train.csv");
  cmd->add_option("--engine", o->engine,
                  "native: the google-benchmark cases; both: native vs SUMO steps/s per "
                  "environment (whole all-HV episodes) into <machine>/engines.csv")
      ->check(CLI::IsMember({"native", "both"}));
  cmd->callback([o] { run_bench(*o); });
}

}  // namespace mtc::app

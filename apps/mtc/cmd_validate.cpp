// `mtc validate`: every environment's all-HV baseline on the native engine and on SUMO,
// side by side, written to docs/validation.md (and as JSON). Intersection, merge and
// bottleneck are compared with hv_noise 0 (the reference's HVs are SUMO's noise-free IDM),
// with the native default-noise numbers beside; ring and figure eight use the default
// noise in both engines (mtc's IDM + noise drives their HVs in SUMO too, as FLOW's did).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "engine_flag.h"
#include "env/baseline.h"
#include "env/env_spec.h"
#include "eval/validation_tables.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "scenarios/registry.h"
#include "seed_flag.h"

namespace mtc::app {
namespace {

struct ValidateOptions {
  int32_t seeds = 10;
  uint64_t seed_base = 0;
  std::vector<std::string> envs;
  std::string md = "docs/validation.md";
  bool json = false;
};

void run_validate(const ValidateOptions& o) {
  std::vector<std::string> envs = o.envs;
  if (envs.empty()) {
    for (const auto& e : scenarios::environments()) {
      if (e.implemented) envs.emplace_back(e.name);
    }
  }
  for (const std::string& e : envs) scenarios::require_environment(e);
  const std::unique_ptr<env::Engine> sumo = make_engine("sumo");
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<eval::EnginePair> pairs;
  for (const std::string& e : envs) {
    const bool noise0 = env::environment_spec(e).sumo.validate_without_noise;
    scenarios::Overrides common;
    if (noise0) common.hv_noise = 0.0;
    const env::EnvConfig base = env::resolve_config(e, "", {});  // configs/<env>.yaml
    const auto grids = env::paper_grids(e, common);
    const auto default_grids = env::paper_grids(e, {});
    for (size_t k = 0; k < grids[0].second.size(); ++k) {
      const env::BaselineSetting& s = grids[0].second[k];
      eval::EnginePair p;
      p.env = e;
      p.noise0 = noise0;
      auto t0 = std::chrono::steady_clock::now();
      p.native = env::run_baseline(base, grids[0].first, s, o.seeds, o.seed_base);
      auto t1 = std::chrono::steady_clock::now();
      p.sumo = env::run_baseline(base, grids[0].first, s, o.seeds, o.seed_base, sumo.get());
      auto t2 = std::chrono::steady_clock::now();
      p.native_s = std::chrono::duration<double>(t1 - t0).count();
      p.sumo_s = std::chrono::duration<double>(t2 - t1).count();
      if (noise0) {
        p.native_default = env::run_baseline(base, grids[0].first, default_grids[0].second[k],
                                             o.seeds, o.seed_base);
      }
      fmt::print(stderr, "validate {} {}: native {:.3f}, SUMO {:.3f} ({:+.1f} %)\n", e, s.label,
                 p.native.metric.mean, p.sumo.metric.mean,
                 100.0 * eval::rel_diff(p.native.metric.mean, p.sumo.metric.mean));
      pairs.push_back(std::move(p));
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const eval::ValidationRunInfo info{
      o.seeds, o.seed_base, o.envs, io::git_revision(), io::utc_timestamp(), io::machine_name(),
      wall};
  if (!o.md.empty()) {
    io::write_file_atomic(o.md, eval::validation_markdown(pairs, info));
    fmt::print(stderr, "wrote {}\n", o.md);
  }
  if (o.json) {
    fmt::print("{}\n", eval::validation_json(pairs, info).dump(2));
  } else {
    for (const eval::EnginePair& p : pairs) {
      fmt::print("{:<13} {:<13} {:<10} native {:>9.3f}  SUMO {:>9.3f}  {:+6.1f} %\n", p.env,
                 p.native.label, p.native.paper_metric, p.native.metric.mean, p.sumo.metric.mean,
                 100.0 * eval::rel_diff(p.native.metric.mean, p.sumo.metric.mean));
    }
  }
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "All-HV baselines on the native engine and on SUMO, side by side");
  cmd->add_option("--seeds", o->seeds, "Episodes per setting and engine")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed-base", o->seed_base, "First seed")->check(seed_range());
  cmd->add_option("--env", o->envs, "Environments (default: all)")->delimiter(',');
  cmd->add_option("--md", o->md, "Markdown report (default docs/validation.md; '' for none)");
  cmd->add_flag("--json", o->json, "Print the results as JSON");
  cmd->callback([o] { run_validate(*o); });
}

}  // namespace mtc::app

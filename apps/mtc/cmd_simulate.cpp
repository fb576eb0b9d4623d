// `mtc simulate <env>`: an all-HV episode, written as an emission CSV, a time-space
// diagram and (with --json) the paper's ring statistics.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "env/speed_stats.h"
#include "io/emission.h"
#include "io/output_dir.h"
#include "io/time_space.h"
#include "scenarios/registry.h"
#include "scenarios/ring.h"
#include "sim/step.h"

namespace mtc::app {
namespace {

struct SimulateOptions {
  std::string env;
  double length_m = 260.0;
  int64_t steps = -1;  // -1: warm-up + horizon
  uint64_t seed = 0;
  double hv_noise = 0.2;
  std::string out;
  bool json = false;
  bool no_emission = false;
  std::string rv_warmup = "paper";
};

void run_simulate(const SimulateOptions& o) {
  scenarios::require_environment(o.env);
  scenarios::RingDef def;
  def.length_m = o.length_m;
  def.hv_noise = o.hv_noise;
  def.rv_warmup = o.rv_warmup == "reference" ? scenarios::RvWarmup::kReferenceSumoIdm
                                             : scenarios::RvWarmup::kHuman;
  scenarios::Scenario sc = scenarios::build_ring(def, o.seed);
  const int64_t steps = o.steps > 0 ? o.steps : sc.warmup_steps + sc.horizon_steps;
  const std::string out = o.out.empty() ? "out/simulate-" + o.env : o.out;
  io::ensure_writable_dir(out);

  std::unique_ptr<io::EmissionWriter> emission;
  const std::string emission_path = (std::filesystem::path(out) / "emission.csv").string();
  if (!o.no_emission) emission = std::make_unique<io::EmissionWriter>(emission_path);

  const double dt = sc.params.dt_s;
  const int64_t window = std::llround(100.0 / dt);  // the paper's "last 100 s"
  const int64_t sample_every = std::max<int64_t>(1, std::llround(0.2 / dt));
  sim::State s = sc.initial;
  env::SpeedAccumulator last_window;
  env::WaveOnset waves;
  std::vector<io::TimeSpaceSample> ts;
  ts.reserve(static_cast<size_t>(steps / sample_every + 1) * s.capacity());
  const sim::Route& loop = sc.network.routes[0];
  const bool is_tty = isatty(fileno(stderr));

  double sim_seconds = 0.0;
  if (emission) emission->write(sc.network, sc.params, s, 0.0);
  for (int64_t k = 1; k <= steps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    sim::step(sc.network, sc.params, s);
    sim_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double t = static_cast<double>(k) * dt;
    if (emission) emission->write(sc.network, sc.params, s, t);
    if (k > steps - window) last_window.add(s);
    waves.add(s, t);
    if (k % sample_every == 0) {
      for (int32_t id = 0; id < s.capacity(); ++id) {
        if (!s.active[id]) continue;
        double x = sc.network.route_offset(s.route[id], s.route_pos[id]) + s.pos_m[id];
        if (loop.loop_to >= 0) x = std::fmod(x, loop.loop_length_m);
        ts.push_back({static_cast<float>(t), static_cast<float>(x),
                      static_cast<float>(s.speed_mps[id]), id, s.is_rv[id] != 0});
      }
    }
    if (is_tty && !o.json && k % 500 == 0) {
      fmt::print(stderr, "\rsimulate {}: step {}/{} ({:.0f}%)", o.env, k, steps, 100.0 * k / steps);
    }
  }
  if (is_tty && !o.json) fmt::print(stderr, "\r\033[K");

  io::TimeSpaceSpec spec;
  spec.title = fmt::format("ring L = {:.0f} m, {} vehicles, HV noise {:.2f}, seed {}", o.length_m,
                           s.num_active, o.hv_noise, o.seed);
  spec.road_length_m = loop.loop_length_m;
  spec.warmup_end_s = steps > sc.warmup_steps ? sc.warmup_steps * dt : -1.0;
  std::string warning;
  const std::string png = io::write_time_space(out, "time_space", ts, spec, &warning);
  if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);

  const env::SpeedStats st = last_window.result();
  const double steps_per_second = sim_seconds > 0.0 ? static_cast<double>(steps) / sim_seconds : 0.0;
  nlohmann::json j = {
      {"env", o.env},
      {"length_m", o.length_m},
      {"vehicles", s.num_active},
      {"density_veh_per_km", 1000.0 * s.num_active / o.length_m},
      {"steps", steps},
      {"dt_s", dt},
      {"seed", o.seed},
      {"hv_noise", o.hv_noise},
      {"rv_warmup", o.rv_warmup},
      {"mean_speed_last_100s", st.mean_mps},
      {"speed_std_last_100s", st.std_mps},
      {"min_speed_last_100s", st.min_mps},
      {"max_speed_last_100s", st.max_mps},
      {"wave_onset_s", waves.onset_s()},
      {"collisions", s.collisions},
      {"steps_per_second", steps_per_second},
      {"state_hash", fmt::format("{:016x}", sim::hash(s))},
      {"outputs",
       {{"dir", out}, {"emission", emission ? emission_path : ""}, {"time_space_png", png}}},
  };
  io::write_file_atomic((std::filesystem::path(out) / "summary.json").string(), j.dump(2) + "\n");
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("ring L={:.0f} m, {} steps: mean speed (last 100 s) {:.3f} m/s, std {:.3f}, min {:.3f}; "
               "collisions {}; {:.0f} steps/s\n",
               o.length_m, steps, st.mean_mps, st.std_mps, st.min_mps, s.collisions,
               steps_per_second);
    fmt::print("wrote {}/ (summary.json{}{})\n", out, emission ? ", emission.csv" : "",
               png.empty() ? ", time_space.csv/.gp" : ", time_space.png");
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate an environment with human drivers only");
  cmd->add_option("env", o->env, "Environment name (see 'mtc envs')")->required();
  cmd->add_option("--length", o->length_m, "Ring circumference (m)")
      ->check(CLI::Range(20.0, 100000.0));
  cmd->add_option("--steps", o->steps, "Steps to simulate (default: warm-up + horizon)")
      ->check(CLI::Range(int64_t{1}, int64_t{1} << 40));
  cmd->add_option("--seed", o->seed, "Seed of every random stream");
  cmd->add_option("--hv-noise", o->hv_noise, "Std of the HV acceleration noise")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--out", o->out, "Output folder (default out/simulate-<env>)");
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->add_flag("--no-emission", o->no_emission, "Skip the emission CSV");
  cmd->add_option("--rv-warmup", o->rv_warmup,
                  "How the RV drives before a policy does: paper (as an HV) or reference "
                  "(SUMO's IDM, as the authors' code)")
      ->check(CLI::IsMember({"paper", "reference"}));
  cmd->callback([o] { run_simulate(*o); });
}

}  // namespace mtc::app

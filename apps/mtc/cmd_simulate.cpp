// `mtc simulate <env>`: an episode with every vehicle driven by its driver model, written
// as an emission CSV, a time-space diagram and a summary with the paper's metric.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "engine_flag.h"
#include "env/config.h"
#include "env/env_spec.h"
#include "env/episode_metrics.h"
#include "env/episode_scenario.h"
#include "io/emission.h"
#include "io/output_dir.h"
#include "io/time_space.h"
#include "io/time_space_buffer.h"
#include "scenario_flags.h"
#include "seed_flag.h"
#include "sim/step.h"

namespace mtc::app {
namespace {

struct SimulateOptions {
  std::string env;
  ScenarioFlags flags;
  std::string config;
  std::vector<std::string> set;
  int64_t steps = -1;  // -1: warm-up + horizon
  uint64_t seed = 0;
  std::string out;
  bool json = false;
  bool no_emission = false;
  std::string engine = "native";
  std::string sumo_dir;
};

// Distance along route 0 of every lane on it (-1 elsewhere): the time-space axis.
std::vector<double> route0_offsets(const sim::Network& net) {
  std::vector<double> off(net.lanes.size(), -1.0);
  const sim::Route& r = net.routes[0];
  for (int32_t k = 0; k < r.lanes.count; ++k) off[net.route_lane(0, k)] = net.route_offset(0, k);
  return off;
}

// One episode's end state, metrics, timing and time-space samples.
struct Episode {
  sim::State s;
  env::EpisodeMetrics metrics;
  double sim_seconds = 0.0;  // inside engine->step only
  int64_t vehicle_steps = 0;
  io::TimeSpaceBuffer ts;  // bounded: --steps 1e9 must not grow until bad_alloc
};

// Steps the scenario, writing the emission CSV when one is given and sampling the time-space
// diagram along route 0 every 0.2 s.
Episode run_episode(const SimulateOptions& o, const scenarios::Scenario& sc, int64_t steps,
                    io::EmissionWriter* emission) {
  const double dt = sc.params.dt_s;
  const int64_t sample_every = std::max<int64_t>(1, std::llround(0.2 / dt));
  Episode ep;
  sim::State& s = ep.s;
  s = sc.initial;
  const std::unique_ptr<env::Engine> engine = make_engine(o.engine, o.sumo_dir);
  engine->reset(sc, s);
  env::EpisodeRecorder recorder(sc, steps);
  const std::vector<double> offsets = route0_offsets(sc.network);
  const bool is_tty = isatty(fileno(stderr));
  if (emission) emission->write(sc.network, sc.params, s, 0.0);
  for (int64_t k = 1; k <= steps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    engine->step(sc, s);
    ep.sim_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ep.vehicle_steps += s.num_active;
    const double t = static_cast<double>(k) * dt;
    if (emission) emission->write(sc.network, sc.params, s, t);
    recorder.add(s, k);
    if (k % sample_every == 0 && ep.ts.wants(k / sample_every)) {
      for (int32_t id = 0; id < s.capacity(); ++id) {
        if (!s.active[id] || offsets[s.lane[id]] < 0) continue;
        double x = offsets[s.lane[id]] + s.pos_m[id];
        if (sc.loop_length_m > 0) x = std::fmod(x, sc.loop_length_m);
        ep.ts.add(k / sample_every, {static_cast<float>(t), static_cast<float>(x),
                                     static_cast<float>(s.speed_mps[id]), id, s.is_rv[id] != 0});
      }
    }
    if (is_tty && !o.json && k % 500 == 0) {
      fmt::print(stderr, "\rsimulate {}: step {}/{} ({:.0f}%)", o.env, k, steps, 100.0 * k / steps);
    }
  }
  if (is_tty && !o.json) fmt::print(stderr, "\r\033[K");
  ep.metrics = recorder.result(s);
  return ep;
}

// time_space.png (or its CSV + gnuplot script); returns the PNG's path ("" if not drawn).
std::string write_time_space(const SimulateOptions& o, const scenarios::Scenario& sc, int64_t steps,
                             const Episode& ep, const std::string& out) {
  io::TimeSpaceSpec spec;
  const double noise = sc.params.types.empty() ? 0.0 : sc.params.types[0].noise_sigma;
  spec.title = sc.loop_length_m > 0
                   ? fmt::format("{}, {:.1f} m loop, {} vehicles, HV noise {:.2f}, seed {}", o.env,
                                 sc.loop_length_m, sc.initial.num_active, noise, o.seed)
                   : fmt::format("{} (route '{}'), HV noise {:.2f}, seed {}", o.env,
                                 sc.network.routes[0].name, noise, o.seed);
  spec.road_length_m = sc.loop_length_m > 0 ? sc.loop_length_m : sc.network.route_length_m(0);
  const double dt = sc.params.dt_s;
  spec.warmup_end_s = sc.warmup_steps > 0 && steps > sc.warmup_steps ? sc.warmup_steps * dt : -1.0;
  std::string warning;
  const std::string png = io::write_time_space(out, "time_space", ep.ts.samples(), spec, &warning);
  if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);
  return png;
}

nlohmann::json summary_json(const SimulateOptions& o, const scenarios::Scenario& sc, int64_t steps,
                            const Episode& ep) {
  const env::EpisodeMetrics& m = ep.metrics;
  const double steps_per_second =
      ep.sim_seconds > 0.0 ? static_cast<double>(steps) / ep.sim_seconds : 0.0;
  const auto w = static_cast<int>(std::lround(m.speed_window_s));
  nlohmann::json j = {
      {"env", o.env},
      {"engine", o.engine},
      {"steps", steps},
      {"dt_s", sc.params.dt_s},
      {"seed", o.seed},
      {"paper_metric", sc.paper_metric},
      {"paper_metric_value", m.paper_value(sc.paper_metric)},
      {"mean_speed_mps", m.mean_speed_mps},
      {"speed_window_s", m.speed_window_s},
      {fmt::format("mean_speed_last_{}s", w), m.mean_speed_mps},
      {fmt::format("speed_std_last_{}s", w), m.speed_std_mps},
      {fmt::format("min_speed_last_{}s", w), m.min_speed_mps},
      {fmt::format("max_speed_last_{}s", w), m.max_speed_mps},
      {"outflow_vph", m.outflow_vph},
      {"outflow_window_s", m.outflow_window_s},
      {"wave_onset_s", m.wave_onset_s},
      {"collisions", m.collisions},
      {"inserted", m.inserted},
      {"arrivals", m.arrivals},
      {"backlog", m.backlog},
      {"vehicles_in_network", m.in_network},
      {"steps_per_second", steps_per_second},
      {"vehicle_steps_per_second",
       ep.sim_seconds > 0.0 ? static_cast<double>(ep.vehicle_steps) / ep.sim_seconds : 0.0},
      {"state_hash", fmt::format("{:016x}", sim::hash(ep.s))},
  };
  for (const auto& [group, n] : m.stopped) j["stopped_" + group] = n;
  if (env::environment_spec(sc.name).density_of_nominal_length) {
    j["length_m"] = sc.network.total_length_m();
    j["density_veh_per_km"] = 1000.0 * ep.s.num_active / sc.network.total_length_m();
  }
  return j;
}

void run_simulate(const SimulateOptions& o) {
  env::EnvConfig c = env::resolve_config(o.env, o.config, o.set);
  o.flags.apply_to(c);
  const scenarios::Scenario sc = env::episode_scenario(c, o.seed);
  const int64_t steps = o.steps > 0 ? o.steps : sc.warmup_steps + sc.horizon_steps;
  const std::string out = o.out.empty() ? "out/simulate-" + o.env : o.out;
  io::ensure_writable_dir(out);

  std::unique_ptr<io::EmissionWriter> emission;
  const std::string emission_path = (std::filesystem::path(out) / "emission.csv").string();
  if (!o.no_emission) emission = std::make_unique<io::EmissionWriter>(emission_path);
  const Episode ep = run_episode(o, sc, steps, emission.get());
  const std::string png = write_time_space(o, sc, steps, ep, out);

  nlohmann::json j = summary_json(o, sc, steps, ep);
  j["outputs"] = {
      {"dir", out}, {"emission", emission ? emission_path : ""}, {"time_space_png", png}};
  io::write_file_atomic((std::filesystem::path(out) / "summary.json").string(), j.dump(2) + "\n");
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    const env::EpisodeMetrics& m = ep.metrics;
    fmt::print(
        "{}{} {} steps: mean speed {:.3f} m/s over the last {:.0f} s, outflow {:.0f} veh/h; "
        "collisions {}; {:.0f} steps/s\n",
        o.env, o.engine == "native" ? "" : " (" + o.engine + ")", steps, m.mean_speed_mps,
        m.speed_window_s, m.outflow_vph, m.collisions, j["steps_per_second"].get<double>());
    fmt::print("wrote {}/ (summary.json{}{})\n", out, emission ? ", emission.csv" : "",
               png.empty() ? ", time_space.csv/.gp" : ", time_space.png");
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate an environment with human drivers only");
  cmd->add_option("env", o->env, "Environment name (see 'mtc envs')")->required();
  o->flags.add_to(cmd);
  cmd->add_option("--config", o->config,
                  "Environment config (default configs/<env>.yaml): its network at the evaluation "
                  "size, demand, noise and timing")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", o->set, "Config overrides key=value (repeatable)");
  cmd->add_option("--steps", o->steps, "Steps to simulate (default: warm-up + horizon)")
      ->check(CLI::Range(int64_t{1}, int64_t{1} << 40));
  cmd->add_option("--seed", o->seed, "Seed of every random stream")->check(seed_range());
  cmd->add_option("--out", o->out, "Output folder (default out/simulate-<env>)");
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->add_flag("--no-emission", o->no_emission, "Skip the emission CSV");
  add_engine_flag(cmd, o->engine);
  cmd->add_option("--sumo-dir", o->sumo_dir,
                  "Keep the SUMO inputs (plain XML, .net.xml, routes) in this folder");
  cmd->callback([o] { run_simulate(*o); });
}

}  // namespace mtc::app

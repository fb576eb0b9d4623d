#include "eval/reproduce.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

#include "env/config.h"
#include "env/env_spec.h"
#include "eval/figures.h"
#include "eval/protocol.h"
#include "eval/recipes.h"
#include "eval/report.h"
#include "eval/seeds.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "rl/trainer.h"
#include "rl/work_queue.h"
#include "scenarios/registry.h"

namespace mtc::eval {
namespace fs = std::filesystem;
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

std::string colour_for(const std::string& obs) {
  if (obs == "image") return "#d62728";
  if (obs == "precise") return "#1f77b4";
  return "#2ca02c";
}

// True when `product` exists and is at least as new as every input.
bool up_to_date(const fs::path& product, const std::vector<fs::path>& inputs) {
  if (!fs::exists(product)) return false;
  for (const fs::path& in : inputs) {
    if (!fs::exists(in) || fs::last_write_time(in) > fs::last_write_time(product)) return false;
  }
  return true;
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

int quick_iterations(const std::string& env, const std::string& obs) {
  // Sized with the fast profile's measured iteration times on two cores (docs/evaluation.md)
  // so the whole grid (11 trainings) finishes in a few hours (env/env_spec.cpp).
  const env::EnvironmentSpec* spec = env::find_environment_spec(env);
  if (!spec) return 20;
  if (obs == "image" && spec->quick_iterations_image > 0) return spec->quick_iterations_image;
  return spec->quick_iterations;
}

int standard_iterations(const std::string& env, const std::string& obs) {
  // Twice quick's for now; the training experiments of issue 13 tune them.
  return 2 * quick_iterations(env, obs);
}

int budget_iterations(const std::string& budget, const std::string& env, const std::string& obs) {
  if (budget == "paper") return 200;
  if (budget == "standard") return standard_iterations(env, obs);
  return quick_iterations(env, obs);
}

std::string budget_profile(const std::string& budget) {
  return budget == "paper" ? "paper" : "fast";
}

int budget_seeds(const std::string& budget) { return budget == "quick" ? 1 : 3; }

bool budget_transfer(const std::string& budget) { return budget == "standard"; }

std::vector<std::string> observations_for(const std::string& env) {
  const env::EnvironmentSpec* spec = env::find_environment_spec(env);
  if (spec && spec->position_observation) return {"image", "precise", "position"};
  return {"image", "precise"};
}

rl::RunConfig reproduce_run_config(const ReproduceOptions& o, const std::string& env,
                                   const std::string& obs, int seed) {
  rl::RunConfig cfg = rl::load_run_config(env::default_config_path(env), env);
  rl::apply_profile(cfg.train, budget_profile(o.budget));
  cfg.env.observation = obs;
  apply_recipe(cfg, recipe_path(env, obs, o.recipes));
  cfg.train.iterations = o.iterations > 0 ? o.iterations : budget_iterations(o.budget, env, obs);
  cfg.train.seed = seed;
  rl::apply_run_overrides(cfg, o.set);
  return cfg;
}

std::string policy_checkpoint(const fs::path& run_dir) {
  // best.pt (best deterministic evaluation during training, written when eval_every > 0) is
  // the run's selected policy; checkpoint.pt (the last iteration) otherwise.
  return fs::exists(run_dir / "best.pt") ? "best.pt" : "checkpoint.pt";
}

std::pair<GridCurve, GridCurve> curves_from_sweep(const std::string& name,
                                                  const nlohmann::json& rows) {
  GridCurve p{name, {}, {}, {}}, h{"all-HV", {}, {}, {}};
  for (const auto& r : rows) {
    const std::string label = r.at("setting").get<std::string>();
    const double density = r.at("policy").value("density_veh_per_km", 0.0);
    const double x = density > 0 ? density : r.at("x").get<double>();
    for (auto* c : {&p, &h}) {
      const auto& e = r.at(c == &p ? "policy" : "all_hv");
      c->labels.push_back(label);
      c->x.push_back(x);
      c->values.push_back({e.at("metric_mean").get<double>(), e.at("metric_std").get<double>()});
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
    auto [p, h] = curves_from_sweep(name, sweep_json(rows));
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

namespace {

struct Stage {
  int k = 0, n = 0;
  std::string who;  // "rank r: " in a job of several ranks
  void say(const std::string& what) {
    ++k;
    fmt::print(stderr, "reproduce {}[{}/{}] {}\n", who, k, n, what);
  }
};

// What every stage needs: the options resolved (seeds, transfer) and the folders.
struct Pipeline {
  const ReproduceOptions& o;
  fs::path out, figs, runs;
  int seeds = 1;
  bool transfer = false;
  Stage st;
};

EvalOptions eval_options(const ReproduceOptions& o) {
  EvalOptions e;
  e.rollouts = o.rollouts;
  e.threads = o.threads;
  e.stochastic = o.stochastic;
  e.seed = kReproduceEvalSeed;  // disjoint from every training seed (protocol.h)
  return e;
}

nlohmann::json protocol_json(const ReproduceOptions& o, const std::string& engine, int rollouts) {
  return {{"rollouts", rollouts},
          {"stochastic", o.stochastic},
          {"engine", engine},
          {"seed", kReproduceEvalSeed},
          {"randomize_network", false}};
}

// An evaluation file made with this protocol (older files lack keys and are redone).
bool same_protocol(const fs::path& file, const ReproduceOptions& o,
                   const std::string& engine = "native", int rollouts = -1) {
  const auto j = read_json_file(file);
  if (!j || !j->contains("protocol")) return false;
  const nlohmann::json& p = j->at("protocol");
  return p.value("stochastic", false) == o.stochastic &&
         p.value("rollouts", 0) == (rollouts > 0 ? rollouts : o.rollouts) &&
         p.value("seed", uint64_t{0}) == kReproduceEvalSeed &&
         p.value("engine", std::string("native")) == engine;
}

std::string ew_queue_note(const EvalResult& r) {
  for (const auto& [g, n] : r.rollouts[0].stopped) {
    if (g == "east_west_approaches") return fmt::format(" (E/W vehicles stopped: {})", n);
  }
  return "";
}

void warn(const std::string& warning) {
  if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);
}

// runs/<env>-<obs>-s<seed>; seed 0 takes over a legacy runs/<env>-<obs> trained with seed 0.
fs::path run_dir(const fs::path& runs, const std::string& e, const std::string& obs, int seed) {
  const fs::path dir = runs / seed_run_name(e, obs, seed), legacy = runs / (e + "-" + obs);
  if (seed != 0 || fs::exists(dir) || !fs::exists(legacy / "config.yaml")) return dir;
  try {
    if (load_run(legacy.string()).train.seed != 0) return dir;
  } catch (const std::exception&) {
    return dir;  // an unreadable legacy config: train anew
  }
  fs::rename(legacy, dir);
  fmt::print(stderr, "reproduce: renamed the seed-0 run {} to {}\n", legacy.string(), dir.string());
  return dir;
}

// Trains (or continues, or skips) one training seed of (env, obs).
void train_run(Pipeline& p, const std::string& e, const std::string& obs, int seed,
               const fs::path& dir) {
  const rl::RunConfig cfg = reproduce_run_config(p.o, e, obs, seed);
  const auto summary = read_json_file(dir / "summary.json");
  const bool trained = summary && summary->value("iterations", 0) >= cfg.train.iterations;
  p.st.say(fmt::format("train {} {} seed {} ({} iterations, {} profile){}", e, obs, seed,
                       cfg.train.iterations, cfg.train.profile, trained ? ": done, skipped" : ""));
  if (trained) return;
  rl::TrainOptions t;
  t.out = dir.string();
  t.resume = fs::exists(dir / "config.yaml");
  t.threads = p.o.threads;
  t.after_rollout = p.o.after_rollout;
  rl::train(cfg, t);
}

// The figures drawn from one run's evaluation at the config's setting (seed 0 only).
struct RunFigures {
  bool time_space = false, final_frame = false;
  fs::path ts_png, frame_png;
};
RunFigures run_figures(const Pipeline& p, const std::string& e, const std::string& obs, int seed) {
  RunFigures f;
  const env::EnvironmentSpec& spec = env::environment_spec(e);
  f.time_space = seed == 0 && spec.records_time_space && obs != "precise";
  f.final_frame = seed == 0 && spec.records_final_frame && obs == "image";
  f.ts_png = p.figs / fmt::format("ring_time_space_{}.png", obs);
  f.frame_png = p.figs / "intersection_final_image.png";
  return f;
}

// The run's policy at its config's own setting (network randomisation off).
EvalResult evaluate_at_setting(const rl::RunConfig& run, const Policy& policy,
                               const EvalOptions& eo) {
  env::EnvConfig at = run.env;
  at.randomize_network = false;
  return evaluate(run, at, &policy, eo);
}

// eval.json / eval_sumo.json: the result with where it came from.
void write_eval_json(const fs::path& file, const EvalResult& r, const fs::path& dir,
                     const std::string& ckpt_name, const nlohmann::json& protocol) {
  nlohmann::json j = to_json(r);
  j["run"] = dir.string();
  j["checkpoint"] = ckpt_name;
  j["protocol"] = protocol;
  j["git_rev"] = io::git_revision();
  io::write_file_atomic(file.string(), j.dump(2) + "\n");
}

void draw_run_figures(const Pipeline& p, const std::string& obs, const RunFigures& f,
                      const rl::RunConfig& run, const EvalResult& r) {
  std::string warning;
  if (f.time_space) {
    write_time_space_figure(
        p.figs.string(), f.ts_png.stem().string(),
        fmt::format("Ring, {} policy (rollout 0, {:.0f} m)", obs, r.time_space_road_m), r,
        run.env.warmup_steps * run.env.dt_s, &warning);
  }
  if (f.final_frame) {
    write_final_frame_figure(p.figs.string(), f.frame_png.stem().string(),
                             "Intersection, image policy, end of the episode" + ew_queue_note(r), r,
                             &warning);
  }
  warn(warning);
}

// eval.json (the config's setting) and sweep.json/.csv (the paper's grid) of one run.
void evaluate_run(Pipeline& p, const std::string& e, const std::string& obs, int seed,
                  const fs::path& dir) {
  const std::string ckpt_name = policy_checkpoint(dir);
  const fs::path ckpt = dir / ckpt_name;
  const RunFigures f = run_figures(p, e, obs, seed);
  const bool done =
      up_to_date(dir / "sweep.json", {ckpt}) && up_to_date(dir / "eval.json", {ckpt}) &&
      same_protocol(dir / "sweep.json", p.o) && same_protocol(dir / "eval.json", p.o) &&
      (!f.time_space || fs::exists(f.ts_png)) && (!f.final_frame || fs::exists(f.frame_png));
  p.st.say(fmt::format("evaluate and sweep {} {} seed {}{}", e, obs, seed,
                       done ? ": done, skipped" : ""));
  if (done) return;
  const rl::RunConfig run = load_run(dir.string());
  const auto policy = load_policy(dir.string(), run, ckpt_name);
  EvalOptions eo = eval_options(p.o);
  eo.record_time_space = f.time_space;
  eo.record_final_frame = f.final_frame;
  const EvalResult r = evaluate_at_setting(run, *policy, eo);
  write_eval_json(dir / "eval.json", r, dir, ckpt_name, protocol_json(p.o, "native", p.o.rollouts));
  fmt::print(stderr, "  {}\n", summary_line(r));
  draw_run_figures(p, obs, f, run, r);
  const auto rows =
      run_sweep(run, *policy, eval_options(p.o), [&](size_t k, size_t n, const std::string& l) {
        fmt::print(stderr, "  sweep {}/{}: {}\n", k + 1, n, l);
      });
  const nlohmann::json sj = {{"run", dir.string()},
                             {"env", e},
                             {"observation", obs},
                             {"training_seed", seed},
                             {"checkpoint", ckpt_name},
                             {"protocol", protocol_json(p.o, "native", p.o.rollouts)},
                             {"git_rev", io::git_revision()},
                             {"rows", sweep_json(rows)}};
  io::write_file_atomic((dir / "sweep.json").string(), sj.dump(2) + "\n");
  io::write_file_atomic((dir / "sweep.csv").string(), sweep_csv(rows));
}

// eval_sumo.json: the run's selected policy on SUMO at the config's setting.
void transfer_run(Pipeline& p, const std::string& e, const std::string& obs, int seed,
                  const fs::path& dir) {
  const std::string ckpt_name = policy_checkpoint(dir);
  const fs::path file = dir / "eval_sumo.json";
  const bool done = up_to_date(file, {dir / ckpt_name}) &&
                    same_protocol(file, p.o, "sumo", p.o.transfer_rollouts);
  p.st.say(
      fmt::format("evaluate {} {} seed {} on SUMO{}", e, obs, seed, done ? ": done, skipped" : ""));
  if (done) return;
  const rl::RunConfig run = load_run(dir.string());
  const auto policy = load_policy(dir.string(), run, ckpt_name);
  EvalOptions eo = eval_options(p.o);
  eo.rollouts = p.o.transfer_rollouts;
  eo.threads = 1;
  eo.engine_factory = p.o.sumo_engine;
  eo.one_per_process = true;  // libsumo: one simulation at a time
  const EvalResult r = evaluate_at_setting(run, *policy, eo);
  write_eval_json(file, r, dir, ckpt_name, protocol_json(p.o, "sumo", p.o.transfer_rollouts));
  fmt::print(stderr, "  sumo: {}\n", summary_line(r));
}

// figures/<env>_eval_all_hv.json: all-HV at the config's setting, same protocol and seeds
// (the learning curve's line; ring and intersection: the all-HV figures too).
void all_hv_at_setting(Pipeline& p, const std::string& e) {
  const fs::path file = p.figs / (e + "_eval_all_hv.json");
  const env::EnvironmentSpec& spec = env::environment_spec(e);
  const bool ts = spec.records_time_space, frame = spec.records_final_frame;
  if (same_protocol(file, p.o) && (!ts || fs::exists(p.figs / "ring_time_space_all_hv.png")) &&
      (!frame || fs::exists(p.figs / "intersection_final_all_hv.png"))) {
    return;
  }
  if (p.o.report_only) {
    warn(file.string() + " is missing or from another protocol, and --report-only evaluates "
                         "nothing: the figures lack the all-HV evaluation");
    return;
  }
  const rl::RunConfig run = load_run((p.runs / seed_run_name(e, "image", 0)).string());
  EvalOptions eo = eval_options(p.o);
  eo.record_time_space = ts;
  eo.record_final_frame = frame;
  env::EnvConfig at = run.env;
  at.randomize_network = false;
  const EvalResult r = evaluate(run, at, nullptr, eo);
  nlohmann::json j = to_json(r);
  j["protocol"] = protocol_json(p.o, "native", p.o.rollouts);
  io::write_file_atomic(file.string(), j.dump(2) + "\n");
  std::string warning;
  if (ts) {
    write_time_space_figure(p.figs.string(), "ring_time_space_all_hv",
                            fmt::format("Ring, all HVs (rollout 0, {:.0f} m)", r.time_space_road_m),
                            r, run.env.warmup_steps * run.env.dt_s, &warning);
  }
  if (frame) {
    write_final_frame_figure(p.figs.string(), "intersection_final_all_hv",
                             "Intersection, all HVs, end of the episode" + ew_queue_note(r), r,
                             &warning);
  }
  warn(warning);
}

// One grid curve per observation: the seeds' mean per setting. Error bars: the std across
// rollouts with one seed, the std across the seeds' means (ddof 1) with several.
std::vector<GridCurve> seed_curves(const Pipeline& p, const std::string& e) {
  std::vector<GridCurve> curves;
  for (const std::string& obs : observations_for(e)) {
    std::vector<GridCurve> per_seed;
    for (int s = 0; s < p.seeds; ++s) {
      if (const auto sj = read_json_file(p.runs / seed_run_name(e, obs, s) / "sweep.json")) {
        auto [c, h] = curves_from_sweep(obs, sj->at("rows"));
        if (curves.empty()) curves.push_back(h);
        per_seed.push_back(c);
      }
    }
    if (per_seed.empty()) continue;
    GridCurve c = per_seed[0];
    if (per_seed.size() > 1) {
      for (size_t k = 0; k < c.values.size(); ++k) {
        std::vector<double> v;
        for (const GridCurve& g : per_seed) {
          if (k < g.values.size()) v.push_back(g.values[k].mean);
        }
        const SeedStats st = seed_stats(v);
        double ss = 0.0;
        for (double x : v) ss += (x - st.mean) * (x - st.mean);
        c.values[k] = {st.mean, v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0};
      }
      c.name = fmt::format("{} ({} seeds)", obs, per_seed.size());
    }
    curves.push_back(c);
  }
  return curves;
}

// figures/<env>_learning.png: progress.csv's eval_metric_mean vs env steps, the seeds' mean
// with their min..max band per observation, all-HV at the same setting as a line.
void learning_figure(const Pipeline& p, const std::string& e) {
  std::vector<BandSeries> bands;
  for (const std::string& obs : observations_for(e)) {
    std::vector<ProgressCurve> runs;
    for (int s = 0; s < p.seeds; ++s) {
      const fs::path csv = p.runs / seed_run_name(e, obs, s) / "progress.csv";
      if (!fs::exists(csv)) continue;
      try {
        runs.push_back(read_eval_curve(csv.string()));
      } catch (const std::exception& ex) {
        warn(ex.what());
      }
    }
    if (runs.empty()) continue;
    const BandCurve b = band_over_seeds(obs, runs);
    const std::string name =
        runs.size() > 1 ? fmt::format("{} (mean of {} seeds, band min..max)", obs, runs.size())
                        : obs;
    bands.push_back({name, b.x, b.mean, b.lo, b.hi, colour_for(obs)});
  }
  if (bands.empty()) return;
  std::vector<HLine> lines;
  std::string ylabel = "mean speed (m/s)";
  if (const auto hv = read_json_file(p.figs / (e + "_eval_all_hv.json"))) {
    lines.push_back(
        {"all-HV (evaluation setting)", hv->at("metric_mean").get<double>(), "#555555"});
    if (hv->value("paper_metric", std::string()) == "outflow") ylabel = "outflow (veh/h)";
  }
  std::string warning;
  write_band_figure(p.figs.string(), e + "_learning",
                    fmt::format("{}: deterministic evaluation during training", e), "env steps",
                    ylabel, bands, lines, &warning);
  warn(warning);
}

void figures_for(Pipeline& p, const std::string& e) {
  p.st.say(fmt::format("baselines and figures for {}", e));
  all_hv_at_setting(p, e);
  std::string warning;
  write_grid_figure(p.figs.string(), e + "_grid", e, seed_curves(p, e), &warning);
  warn(warning);
  learning_figure(p, e);
}

std::vector<std::string> chosen_envs(const ReproduceOptions& o) {
  std::vector<std::string> envs = o.envs;
  if (envs.empty()) {
    for (const auto& e : scenarios::environments()) envs.emplace_back(e.name);
  }
  for (const std::string& e : envs) scenarios::require_environment(e);
  return envs;
}

}  // namespace

void reproduce(const ReproduceOptions& o) {
  if (o.budget != "quick" && o.budget != "standard" && o.budget != "paper") {
    throw std::invalid_argument("unknown budget '" + o.budget + "' (quick, standard or paper)");
  }
  const std::vector<std::string> envs = chosen_envs(o);
  Pipeline p{o,
             fs::path(o.out),
             fs::path(o.out) / "figures",
             fs::path(o.out) / "runs",
             o.seeds > 0 ? o.seeds : budget_seeds(o.budget),
             o.transfer < 0 ? budget_transfer(o.budget) : o.transfer > 0,
             Stage{}};
  const bool sumo = p.transfer && o.sumo_engine;
  if (p.transfer && !sumo) {
    fmt::print(stderr,
               "reproduce: SUMO transfer skipped: this mtc was built without the SUMO backend "
               "(install the Debian package 'sumo' and re-run cmake)\n");
  }
  io::ensure_writable_dir(p.figs.string());
  io::ensure_writable_dir(p.runs.string());
  // Every (env, obs, seed) run is one job: train, evaluate and sweep, transfer.
  struct Job {
    std::string env, obs;
    int seed;
  };
  std::vector<Job> jobs;
  for (const std::string& e : envs) {
    for (const std::string& obs : observations_for(e)) {
      for (int s = 0; s < p.seeds; ++s) jobs.push_back({e, obs, s});
    }
  }
  const int per_job = sumo ? 3 : 2;
  rl::WorkQueue queue(o.group, "reproduce-runs");
  if (queue.world() > 1) p.st.who = fmt::format("rank {}: ", queue.rank());
  p.st.n = static_cast<int>(jobs.size()) * per_job + static_cast<int>(envs.size());
  for (int64_t k; !o.report_only && (k = queue.claim(static_cast<int64_t>(jobs.size()))) >= 0;) {
    const Job& j = jobs[static_cast<size_t>(k)];
    p.st.k = static_cast<int>(k) * per_job;  // the job's own stage numbers, whoever runs it
    const fs::path dir = run_dir(p.runs, j.env, j.obs, j.seed);
    train_run(p, j.env, j.obs, j.seed, dir);
    evaluate_run(p, j.env, j.obs, j.seed, dir);
    if (sumo) transfer_run(p, j.env, j.obs, j.seed, dir);
  }
  queue.finish(0);
  if (!queue.lead()) return;  // rank 0 draws and writes for the job
  p.st.k = static_cast<int>(jobs.size()) * per_job;
  for (const std::string& e : envs) figures_for(p, e);
  write_report({&o, envs, p.seeds, p.transfer, sumo, p.out});
}

}  // namespace mtc::eval

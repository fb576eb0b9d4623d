#include "eval/reproduce.h"

#include <fmt/format.h>

#include <algorithm>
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
#include "io/config.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "rl/train_config.h"
#include "rl/trainer.h"
#include "rl/work_queue.h"
#include "scenarios/registry.h"
#include "scenarios/scenario.h"

namespace mtc::eval {
namespace fs = std::filesystem;
namespace {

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
  // Quick's: every recipe was measured at quick's length, and no environment has been shown
  // to gain from twice as many (the ring's students were not tried at 24). Three seeds of
  // them fit the 2.5 hours (results/README.md); a longer environment must show its gain.
  return quick_iterations(env, obs);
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
  if (cfg.train.teacher_obs != "none" && cfg.train.teacher_run.empty()) {
    cfg.train.teacher_run = teacher_dir(o, env, seed).string();
  }
  return cfg;
}

fs::path teacher_dir(const ReproduceOptions& o, const std::string& env, int seed) {
  return fs::path(o.out) / "runs" / seed_run_name(env, "precise", seed);
}

std::string policy_checkpoint(const fs::path& run_dir) {
  // best.pt (best deterministic evaluation during training, written when eval_every > 0) is
  // the run's selected policy; checkpoint.pt (the last iteration) otherwise.
  return fs::exists(run_dir / "best.pt") ? "best.pt" : "checkpoint.pt";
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
  rl::WorkQueue* queue = nullptr;  // the ranks sharing the runs (--nproc / --group)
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
    if (g == scenarios::kEastWestApproaches) return fmt::format(" (E/W vehicles stopped: {})", n);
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

// One (env, obs, training seed) run and its folder.
struct Job {
  std::string env, obs;
  int seed = 0;
  fs::path dir;
};

// A run folder begun under another config (an older recipe or budget) is not this run:
// skipping or resuming it would report the old config's policy under the new one's name.
void refuse_other_config(const Job& j, const rl::RunConfig& cfg) {
  const fs::path file = j.dir / "config.yaml";
  if (!fs::exists(file)) return;
  const io::YamlDifference d = io::first_yaml_difference(
      rl::to_yaml(rl::load_run_config(file.string())), rl::to_yaml(rl::saved_config(cfg)),
      {"train.iterations", "train.teacher_run"});
  if (d.key.empty()) return;
  throw std::invalid_argument(fmt::format(
      "reproduce: {} was trained with {} = {}, but the budget and recipe now give {}; move the "
      "run folder away to train it again",
      j.dir.string(), d.key, d.a, d.b));
}

// A distilled run's teacher is the precise job of its seed, which comes before it in the job
// list (all_jobs): done by now in one process; with several ranks another rank may still be
// training it, so this one waits (the teacher's job never waits on anything), and fails
// naming a rank that dies meanwhile.
void await_teacher(Pipeline& p, const Job& j, const std::string& teacher) {
  const int need = reproduce_run_config(p.o, j.env, "precise", j.seed).train.iterations;
  const auto ready = [&] {
    const auto s = read_train_summary(teacher);
    return s && s->iterations >= need;
  };
  if (ready()) return;
  if (p.queue->world() <= 1) {
    throw std::runtime_error(
        fmt::format("reproduce: {} distils from {}, which has not finished its {} iterations",
                    j.dir.string(), teacher, need));
  }
  fmt::print(stderr, "reproduce {}waiting for the teacher {} (another rank trains it)\n", p.st.who,
             teacher);
  p.queue->wait_until(ready, "the teacher " + teacher);
}

// Trains (or continues, or skips) one training seed of (env, obs): its summary.
std::optional<TrainSummary> train_run(Pipeline& p, const Job& j) {
  const rl::RunConfig cfg = reproduce_run_config(p.o, j.env, j.obs, j.seed);
  refuse_other_config(j, cfg);
  const auto before = read_train_summary(j.dir);
  const bool trained = before && before->iterations >= cfg.train.iterations;
  p.st.say(fmt::format("train {} {} seed {} ({} iterations, {} profile){}", j.env, j.obs, j.seed,
                       cfg.train.iterations, cfg.train.profile, trained ? ": done, skipped" : ""));
  if (trained) return before;
  if (cfg.train.teacher_obs != "none") await_teacher(p, j, cfg.train.teacher_run);
  rl::TrainOptions t;
  t.out = j.dir.string();
  t.resume = fs::exists(j.dir / "config.yaml");
  t.threads = p.o.threads;
  t.after_rollout = p.o.after_rollout;
  rl::train(cfg, t);
  return read_train_summary(j.dir);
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

// What evaluate_run gives: eval.json's result and sweep.json's rows.
struct Evaluated {
  std::optional<EvalResult> at_setting;
  std::vector<SweepRow> sweep;
};

void write_sweep_files(const Pipeline& p, const Job& j, const std::string& ckpt_name,
                       const std::vector<SweepRow>& rows) {
  const nlohmann::json sj = {
      {"run", j.dir.string()},         {"env", j.env},
      {"observation", j.obs},          {"training_seed", j.seed},
      {"checkpoint", ckpt_name},       {"protocol", protocol_json(p.o, "native", p.o.rollouts)},
      {"git_rev", io::git_revision()}, {"rows", sweep_json(rows)}};
  io::write_file_atomic((j.dir / "sweep.json").string(), sj.dump(2) + "\n");
  io::write_file_atomic((j.dir / "sweep.csv").string(), sweep_csv(rows));
}

// eval.json (the config's setting) and sweep.json/.csv (the paper's grid) of one run; read
// back when they are up to date.
Evaluated evaluate_run(Pipeline& p, const Job& j) {
  const std::string ckpt_name = policy_checkpoint(j.dir);
  const fs::path ckpt = j.dir / ckpt_name;
  const RunFigures f = run_figures(p, j.env, j.obs, j.seed);
  const bool done =
      up_to_date(j.dir / "sweep.json", {ckpt}) && up_to_date(j.dir / "eval.json", {ckpt}) &&
      same_protocol(j.dir / "sweep.json", p.o) && same_protocol(j.dir / "eval.json", p.o) &&
      (!f.time_space || fs::exists(f.ts_png)) && (!f.final_frame || fs::exists(f.frame_png));
  p.st.say(fmt::format("evaluate and sweep {} {} seed {}{}", j.env, j.obs, j.seed,
                       done ? ": done, skipped" : ""));
  if (done) return {read_eval_file(j.dir / "eval.json"), read_sweep_file(j.dir / "sweep.json")};
  const rl::RunConfig run = load_run(j.dir.string());
  const auto policy = load_policy(j.dir.string(), run, ckpt_name);
  EvalOptions eo = eval_options(p.o);
  eo.record_time_space = f.time_space;
  eo.record_final_frame = f.final_frame;
  Evaluated out;
  out.at_setting = evaluate_at_setting(run, *policy, eo);
  write_eval_json(j.dir / "eval.json", *out.at_setting, j.dir, ckpt_name,
                  protocol_json(p.o, "native", p.o.rollouts));
  fmt::print(stderr, "  {}\n", summary_line(*out.at_setting));
  draw_run_figures(p, j.obs, f, run, *out.at_setting);
  out.sweep =
      run_sweep(run, *policy, eval_options(p.o), [&](size_t k, size_t n, const std::string& l) {
        fmt::print(stderr, "  sweep {}/{}: {}\n", k + 1, n, l);
      });
  write_sweep_files(p, j, ckpt_name, out.sweep);
  return out;
}

// eval_sumo.json: the run's selected policy on SUMO at the config's setting; read back when
// it is up to date.
std::optional<EvalResult> transfer_run(Pipeline& p, const Job& j) {
  const std::string ckpt_name = policy_checkpoint(j.dir);
  const fs::path file = j.dir / "eval_sumo.json";
  const bool done = up_to_date(file, {j.dir / ckpt_name}) &&
                    same_protocol(file, p.o, "sumo", p.o.transfer_rollouts);
  p.st.say(fmt::format("evaluate {} {} seed {} on SUMO{}", j.env, j.obs, j.seed,
                       done ? ": done, skipped" : ""));
  if (done) return read_eval_file(file);
  const rl::RunConfig run = load_run(j.dir.string());
  const auto policy = load_policy(j.dir.string(), run, ckpt_name);
  EvalOptions eo = eval_options(p.o);
  eo.rollouts = p.o.transfer_rollouts;
  eo.threads = 1;
  eo.engine_factory = p.o.sumo_engine;
  eo.one_per_process = true;  // libsumo: one simulation at a time
  const EvalResult r = evaluate_at_setting(run, *policy, eo);
  write_eval_json(file, r, j.dir, ckpt_name, protocol_json(p.o, "sumo", p.o.transfer_rollouts));
  fmt::print(stderr, "  sumo: {}\n", summary_line(r));
  return r;
}

// One job's stages: train, evaluate and sweep, transfer (without --transfer: an earlier
// eval_sumo.json made with the same action choice, if any).
RunOutcome run_job(Pipeline& p, const Job& j, bool sumo) {
  RunOutcome r{j.env, j.obs, j.seed, train_run(p, j), {}, {}, {}};
  Evaluated e = evaluate_run(p, j);
  r.at_setting = std::move(e.at_setting);
  r.sweep = std::move(e.sweep);
  r.sumo = sumo ? transfer_run(p, j) : read_transfer_file(j.dir, p.o.stochastic);
  return r;
}

void draw_all_hv_figures(const Pipeline& p, const EvalResult& r, const rl::RunConfig& run, bool ts,
                         bool frame) {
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

// figures/<env>_eval_all_hv.json: all-HV at the config's setting, same protocol and seeds
// (the learning curve's line; ring and intersection: the all-HV figures too); read back
// when it is up to date (and with --report-only, which evaluates nothing).
std::optional<EvalResult> all_hv_at_setting(Pipeline& p, const std::string& e) {
  const fs::path file = p.figs / (e + "_eval_all_hv.json");
  const env::EnvironmentSpec& spec = env::environment_spec(e);
  const bool ts = spec.records_time_space, frame = spec.records_final_frame;
  if (same_protocol(file, p.o) && (!ts || fs::exists(p.figs / "ring_time_space_all_hv.png")) &&
      (!frame || fs::exists(p.figs / "intersection_final_all_hv.png"))) {
    return read_eval_file(file);
  }
  if (p.o.report_only) {
    std::optional<EvalResult> r = read_eval_file(file);
    warn(file.string() + (r ? " is from another protocol (or lacks its figures); --report-only "
                              "evaluates nothing, so the figures use it as it is"
                            : " is missing, and --report-only evaluates nothing: the figures "
                              "lack the all-HV evaluation"));
    return r;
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
  draw_all_hv_figures(p, r, run, ts, frame);
  return r;
}

// One grid curve per observation: the seeds' mean per setting. Error bars: the std across
// rollouts with one seed, the std across the seeds' means (ddof 1) with several.
std::vector<GridCurve> seed_curves(const EnvOutcomes& e) {
  std::vector<GridCurve> curves;
  for (const std::string& obs : e.obs) {
    std::vector<GridCurve> per_seed;
    for (const RunOutcome& r : e.runs.at(obs)) {
      if (r.sweep.empty()) continue;
      auto [c, h] = curves_from_rows(obs, r.sweep);
      if (curves.empty()) curves.push_back(h);
      per_seed.push_back(c);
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
void learning_figure(const Pipeline& p, const std::string& e, const std::optional<EvalResult>& hv) {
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
  if (rl::selects_over_grid(reproduce_run_config(p.o, e, observations_for(e).front(), 0).train)) {
    // train.select_by grid_min_gain: the evaluation is the worst setting's ratio to all-HV.
    ylabel = "worst setting's metric / all-HV's";
    lines.push_back({"all-HV", 1.0, "#555555"});
  } else if (hv) {
    lines.push_back({"all-HV (evaluation setting)", hv->metric.mean, "#555555"});
    if (hv->paper_metric == "outflow") ylabel = "outflow (veh/h)";
  }
  std::string warning;
  write_band_figure(p.figs.string(), e + "_learning",
                    fmt::format("{}: deterministic evaluation during training", e), "env steps",
                    ylabel, bands, lines, &warning);
  warn(warning);
}

void figures_for(Pipeline& p, const EnvOutcomes& e) {
  p.st.say(fmt::format("baselines and figures for {}", e.env));
  const std::optional<EvalResult> hv = all_hv_at_setting(p, e.env);
  std::string warning;
  write_grid_figure(p.figs.string(), e.env + "_grid", e.env, seed_curves(e), &warning);
  warn(warning);
  learning_figure(p, e.env, hv);
}

std::vector<std::string> chosen_envs(const ReproduceOptions& o) {
  std::vector<std::string> envs = o.envs;
  if (envs.empty()) {
    for (const auto& e : scenarios::environments()) envs.emplace_back(e.name);
  }
  for (const std::string& e : envs) scenarios::require_environment(e);
  return envs;
}

// Every (env, obs, seed) run of the chosen environments, in report order, except that an
// environment whose image runs distil from its precise runs (train.teacher_obs) has those
// first: the teachers.
std::vector<Job> all_jobs(const Pipeline& p, const std::vector<std::string>& envs) {
  std::vector<Job> jobs;
  for (const std::string& e : envs) {
    std::vector<std::string> order = observations_for(e);
    if (reproduce_run_config(p.o, e, "image", 0).train.teacher_obs == "precise") {
      std::stable_partition(order.begin(), order.end(),
                            [](const std::string& obs) { return obs == "precise"; });
    }
    for (const std::string& obs : order) {
      for (int s = 0; s < p.seeds; ++s)
        jobs.push_back({e, obs, s, p.runs / seed_run_name(e, obs, s)});
    }
  }
  return jobs;
}

// The outcomes grouped per environment; the runs this process did not do itself (another
// rank's, or every run with --report-only) read back from their folders.
std::vector<EnvOutcomes> outcomes_by_env(const Pipeline& p, const std::vector<std::string>& envs,
                                         const std::vector<Job>& jobs,
                                         std::vector<std::optional<RunOutcome>>& done) {
  std::vector<EnvOutcomes> out;
  for (const std::string& e : envs) out.push_back({e, observations_for(e), {}});
  for (size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    if (!done[k]) done[k] = read_run_outcome(j.dir, j.env, j.obs, j.seed, p.o.stochastic);
    for (EnvOutcomes& e : out) {
      if (e.env == j.env) e.runs[j.obs].push_back(std::move(*done[k]));
    }
  }
  return out;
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
  std::vector<Job> jobs = all_jobs(p, envs);
  // Every folder checked before any run starts, on every rank: a stale folder found after
  // hours of the other runs' training, or by one rank while the others wait for it, would
  // waste them. (train_run checks again, for a legacy seed-0 folder run_dir renames.)
  for (const Job& j : jobs) {
    if (!o.report_only) refuse_other_config(j, reproduce_run_config(o, j.env, j.obs, j.seed));
  }
  std::vector<std::optional<RunOutcome>> done(jobs.size());
  const int per_job = sumo ? 3 : 2;
  rl::WorkQueue queue(o.group, "reproduce-runs");
  p.queue = &queue;
  if (queue.world() > 1) p.st.who = fmt::format("rank {}: ", queue.rank());
  p.st.n = static_cast<int>(jobs.size()) * per_job + static_cast<int>(envs.size());
  for (int64_t k; !o.report_only && (k = queue.claim(static_cast<int64_t>(jobs.size()))) >= 0;) {
    Job& j = jobs[static_cast<size_t>(k)];
    p.st.k = static_cast<int>(k) * per_job;  // the job's own stage numbers, whoever runs it
    j.dir = run_dir(p.runs, j.env, j.obs, j.seed);
    done[static_cast<size_t>(k)] = run_job(p, j, sumo);
  }
  queue.finish(0);
  if (!queue.lead()) return;  // rank 0 draws and writes for the job
  p.st.k = static_cast<int>(jobs.size()) * per_job;
  const std::vector<EnvOutcomes> outcomes = outcomes_by_env(p, envs, jobs, done);
  for (const EnvOutcomes& e : outcomes) figures_for(p, e);
  write_report({&o, envs, p.seeds, p.transfer, sumo, p.out}, outcomes);
}

}  // namespace mtc::eval

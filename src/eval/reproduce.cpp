#include "eval/reproduce.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "env/config.h"
#include "eval/figures.h"
#include "eval/protocol.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "rl/trainer.h"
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

// The paper's numbers (Table I / II, ENVIRONMENTS.md): {all-HV, image, precise} per setting.
struct PaperRow {
  env::Moments hv, image, precise;
};
std::optional<PaperRow> paper_numbers(const std::string& env, const std::string& label) {
  if (env == "intersection") return PaperRow{{3.50, 0.00}, {4.75, 0.02}, {5.90, 0.23}};
  if (env == "bottleneck" && label == "F=2300") {
    return PaperRow{{1448.64, 23.40}, {1497.60, 26.94}, {1528.56, 49.26}};
  }
  if (env == "bottleneck" && label == "F=2500") {
    return PaperRow{{1447.20, 14.04}, {1506.96, 29.17}, {1513.44, 24.90}};
  }
  return std::nullopt;
}
// Merge: the paper's image-vs-precise comparison per inflow pair.
std::string paper_merge_gap(const std::string& label) {
  if (label == "F=1100/M=200") return "+7 %";
  if (label == "F=1300/M=100") return "worse";
  if (label == "F=1300/M=200") return "+8 % (+1.29 m/s)";
  if (label == "F=1500/M=200") return "+3 %";
  if (label == "F=1500/M=300") return "similar";
  return "";
}

std::optional<nlohmann::json> read_json(const fs::path& p) {
  if (!fs::exists(p)) return std::nullopt;
  std::ifstream in(p);
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// True when `product` exists and is at least as new as every input.
bool up_to_date(const fs::path& product, const std::vector<fs::path>& inputs) {
  if (!fs::exists(product)) return false;
  for (const fs::path& in : inputs) {
    if (!fs::exists(in) || fs::last_write_time(in) > fs::last_write_time(product)) return false;
  }
  return true;
}

std::string fmt_m(const env::Moments& m, bool outflow) {
  return outflow ? fmt::format("{:.1f} ± {:.1f}", m.mean, m.std)
                 : fmt::format("{:.2f} ± {:.2f}", m.mean, m.std);
}

std::string pct(double a, double b) {
  if (!(std::abs(b) > 0)) return "—";
  return fmt::format("{:+.1f} %", 100.0 * (a / b - 1.0));
}

}  // namespace

int quick_iterations(const std::string& env) {
  // Sized with the fast profile's measured iteration times on two cores (docs/evaluation.md)
  // so the whole grid (11 trainings) finishes in a few hours.
  if (env == "ring") return 25;
  if (env == "figure_eight") return 40;
  if (env == "intersection") return 60;
  if (env == "merge") return 30;
  if (env == "bottleneck") return 20;
  return 20;
}

std::vector<std::string> recipe_overrides(const std::string& env, const std::string& obs,
                                          const std::string& budget) {
  std::vector<std::string> set;
  // The ring's reward with the reference's speed scale (0.2): with the paper's printed 1 the
  // precise policy settles near all-HV (docs/paper-vs-reference.md row 10, measured in
  // results/training/README.md). --set on the command line comes after and wins.
  if (env == "ring") set.emplace_back("reward.speed_weight=0.2");
  // The quick budget's CNN updates in bfloat16 (about 3x the fp32 samples/s here; the ring
  // pixel policy learned as in fp32, docs/training.md).
  if (budget == "quick" && obs == "image") set.emplace_back("train.precision=bf16");
  return set;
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
  std::vector<Series> series;
  for (const GridCurve& c : curves) {
    const bool bars = env != "ring" && env != "figure_eight";
    Series s{c.name, {}, {}, style_for(c.name, bars)};
    for (const env::Moments& m : c.values) s.mean.push_back(m.mean), s.std.push_back(m.std);
    series.push_back(std::move(s));
  }
  if (env == "ring" || env == "figure_eight") {
    const std::string title =
        env == "ring" ? "Ring: mean speed over the last 100 s vs density (Fig. 3 left)"
                      : "Figure eight: mean speed over the RL period vs density (Fig. 4 left)";
    return write_line_figure(dir, stem, title, "density (veh/km)", "mean speed (m/s)", curves[0].x,
                             series, warning);
  }
  const std::vector<std::string>& cats = curves[0].labels;
  if (env == "bottleneck" || env == "intersection") {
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
  if (env == "bottleneck") {
    // From 1000 veh/h, so that the differences between outflows of 1400-1700 show, unless a
    // bar (minus its error bar) would fall below it: then from 0, so that no bar is hidden.
    double floor_vph = 1000.0;
    for (const Series& s : series) {
      for (size_t i = 0; i < s.mean.size(); ++i) {
        const double low = s.mean[i] - (std::isnan(s.std[i]) ? 0.0 : s.std[i]);
        if (!std::isnan(s.mean[i]) && low < floor_vph) floor_vph = 0.0;
      }
    }
    const std::string title = floor_vph > 0.0
                                  ? "Bottleneck: outflow over the last 500 s (y axis from 1000)"
                                  : "Bottleneck: outflow over the last 500 s";
    return write_bar_figure(dir, stem, title, "outflow (veh/h)", cats, series, warning, floor_vph);
  }
  if (env == "merge") {
    return write_bar_figure(dir, stem,
                            "Merge: mean speed over the rollout per inflow pair (Fig. 4 right)",
                            "mean speed (m/s)", cats, series, warning);
  }
  return write_bar_figure(dir, stem, "Intersection: mean speed over the episode",
                          "mean speed (m/s)", cats, series, warning);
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
        fmt_m(r.policy.metric, outflow), fmt_m(r.hv.metric, outflow),
        pct(r.policy.metric.mean, r.hv.metric.mean));
  }
  return md;
}

namespace {

std::vector<std::string> observations_for(const std::string& env) {
  if (env == "ring") return {"image", "precise", "position"};
  return {"image", "precise"};
}

struct Stage {
  int k = 0, n = 0;
  void say(const std::string& what) {
    ++k;
    fmt::print(stderr, "reproduce [{}/{}] {}\n", k, n, what);
  }
};

EvalOptions eval_options(const ReproduceOptions& o) {
  EvalOptions e;
  e.rollouts = o.rollouts;
  e.threads = o.threads;
  e.stochastic = o.stochastic;
  return e;
}

// An evaluation file made with this protocol (files without the key: mean actions).
bool same_protocol(const fs::path& file, const ReproduceOptions& o) {
  const auto j = read_json(file);
  if (!j || !j->contains("protocol")) return false;
  return j->at("protocol").value("stochastic", false) == o.stochastic &&
         j->at("protocol").value("rollouts", 0) == o.rollouts;
}

}  // namespace

void reproduce(const ReproduceOptions& o) {
  if (o.budget != "quick" && o.budget != "paper") {
    throw std::invalid_argument("unknown budget '" + o.budget + "' (quick or paper)");
  }
  std::vector<std::string> envs = o.envs;
  if (envs.empty()) {
    for (const auto& e : scenarios::environments()) envs.emplace_back(e.name);
  }
  for (const std::string& e : envs) scenarios::require_environment(e);
  const fs::path out(o.out), figs = out / "figures", runs = out / "runs";
  io::ensure_writable_dir(figs.string());
  io::ensure_writable_dir(runs.string());
  Stage st;
  for (const std::string& e : envs) st.n += 2 * static_cast<int>(observations_for(e).size()) + 1;

  for (const std::string& e : envs) {
    std::vector<GridCurve> curves;
    for (const std::string& obs : observations_for(e)) {
      const fs::path dir = runs / (e + "-" + obs);
      rl::RunConfig cfg = rl::load_run_config(env::default_config_path(e), e);
      rl::apply_profile(cfg.train, o.budget == "paper" ? "paper" : "fast");
      cfg.env.observation = obs;
      rl::apply_run_overrides(cfg, recipe_overrides(e, obs, o.budget));
      cfg.train.iterations = o.iterations > 0      ? o.iterations
                             : o.budget == "paper" ? 200
                                                   : quick_iterations(e);
      rl::apply_run_overrides(cfg, o.set);
      const auto summary = read_json(dir / "summary.json");
      const bool trained = summary && summary->value("iterations", 0) >= cfg.train.iterations;
      st.say(fmt::format("train {} {} ({} iterations, {} profile){}", e, obs, cfg.train.iterations,
                         cfg.train.profile, trained ? ": done, skipped" : ""));
      if (!trained) {
        rl::TrainOptions t;
        t.out = dir.string();
        t.resume = fs::exists(dir / "config.yaml");
        t.threads = o.threads;
        rl::train(cfg, t);
      }
      const std::string ckpt_name = policy_checkpoint(dir);
      const fs::path ckpt = dir / ckpt_name;
      const bool ts = e == "ring" && obs != "precise";
      const bool frame = e == "intersection" && obs == "image";
      const fs::path ts_png = figs / fmt::format("ring_time_space_{}.png", obs);
      const fs::path frame_png = figs / "intersection_final_image.png";
      const bool swept =
          up_to_date(dir / "sweep.json", {ckpt}) && up_to_date(dir / "eval.json", {ckpt}) &&
          same_protocol(dir / "sweep.json", o) && same_protocol(dir / "eval.json", o) &&
          (!ts || fs::exists(ts_png)) && (!frame || fs::exists(frame_png));
      st.say(fmt::format("evaluate and sweep {} {}{}", e, obs, swept ? ": done, skipped" : ""));
      if (!swept) {
        const rl::RunConfig run = load_run(dir.string());
        const auto policy = load_policy(dir.string(), run, ckpt_name);
        EvalOptions eo = eval_options(o);
        eo.record_time_space = ts;
        eo.record_final_frame = frame;
        env::EnvConfig at = run.env;
        at.randomize_network = false;
        const EvalResult r = evaluate(run, at, policy.get(), eo);
        nlohmann::json j = to_json(r);
        j["run"] = dir.string();
        j["checkpoint"] = ckpt_name;
        j["protocol"] = {{"rollouts", o.rollouts},
                         {"stochastic", o.stochastic},
                         {"engine", "native"},
                         {"seed", 0},
                         {"randomize_network", false}};
        j["git_rev"] = io::git_revision();
        io::write_file_atomic((dir / "eval.json").string(), j.dump(2) + "\n");
        fmt::print(stderr, "  {}\n", summary_line(r));
        std::string warning;
        if (ts) {
          write_time_space_figure(
              figs.string(), ts_png.stem().string(),
              fmt::format("Ring, {} policy (rollout 0, {:.0f} m)", obs, r.time_space_road_m), r,
              run.env.warmup_steps * run.env.dt_s, &warning);
        }
        if (frame) {
          std::string q;
          for (const auto& [g, n] : r.rollouts[0].stopped) {
            if (g == "east_west_approaches") q = fmt::format(" (E/W vehicles stopped: {})", n);
          }
          write_final_frame_figure(figs.string(), frame_png.stem().string(),
                                   "Intersection, image policy, end of the episode" + q, r,
                                   &warning);
        }
        const auto rows =
            run_sweep(run, *policy, eval_options(o), [&](size_t k, size_t n, const std::string& l) {
              fmt::print(stderr, "  sweep {}/{}: {}\n", k + 1, n, l);
            });
        nlohmann::json sj = {
            {"run", dir.string()},
            {"env", e},
            {"observation", obs},
            {"checkpoint", ckpt_name},
            {"protocol", {{"rollouts", o.rollouts}, {"seed", 0}, {"stochastic", o.stochastic}}},
            {"git_rev", io::git_revision()},
            {"rows", sweep_json(rows)}};
        io::write_file_atomic((dir / "sweep.json").string(), sj.dump(2) + "\n");
        io::write_file_atomic((dir / "sweep.csv").string(), sweep_csv(rows));
        if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);
      }
      if (const auto sj = read_json(dir / "sweep.json")) {
        auto [p, h] = curves_from_sweep(obs, sj->at("rows"));
        if (curves.empty()) curves.push_back(h);
        curves.push_back(p);
      }
    }
    st.say(fmt::format("baselines and figures for {}", e));
    // The all-HV side of the time-space / end-of-episode figures, same protocol and seeds.
    const fs::path image_dir = runs / (e + "-image");
    if ((e == "ring" && !fs::exists(figs / "ring_time_space_all_hv.png")) ||
        (e == "intersection" && !fs::exists(figs / "intersection_final_all_hv.png"))) {
      const rl::RunConfig run = load_run(image_dir.string());
      EvalOptions eo = eval_options(o);
      eo.record_time_space = e == "ring";
      eo.record_final_frame = e == "intersection";
      env::EnvConfig at = run.env;
      at.randomize_network = false;
      const EvalResult r = evaluate(run, at, nullptr, eo);
      io::write_file_atomic((figs / (e + "_eval_all_hv.json")).string(), to_json(r).dump(2) + "\n");
      std::string warning;
      if (e == "ring") {
        write_time_space_figure(
            figs.string(), "ring_time_space_all_hv",
            fmt::format("Ring, all HVs (rollout 0, {:.0f} m)", r.time_space_road_m), r,
            run.env.warmup_steps * run.env.dt_s, &warning);
      } else {
        std::string q;
        for (const auto& [g, n] : r.rollouts[0].stopped) {
          if (g == "east_west_approaches") q = fmt::format(" (E/W vehicles stopped: {})", n);
        }
        write_final_frame_figure(figs.string(), "intersection_final_all_hv",
                                 "Intersection, all HVs, end of the episode" + q, r, &warning);
      }
      if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);
    }
    std::string warning;
    write_grid_figure(figs.string(), e + "_grid", e, curves, &warning);
    if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);
  }

  // REPORT.md from the files on disk (so a resumed run reports everything).
  std::string md = fmt::format(
      "# mtc reproduce: results\n\n"
      "- command: `{}`\n- git revision: `{}`\n- date (UTC): {}\n- machine: {}\n"
      "- budget: {} ({} training profile{})\n"
      "- protocol: {} rollouts per setting, {}, network randomisation off, mean "
      "± population std across rollouts (docs/evaluation.md)\n\n",
      o.command, io::git_revision(), io::utc_timestamp(), io::machine_name(), o.budget,
      o.budget == "paper" ? "paper" : "fast",
      o.iterations > 0 ? fmt::format(", {} iterations per run", o.iterations) : "", o.rollouts,
      o.stochastic ? "sampled policy actions (--stochastic, as the reference evaluated)"
                   : "policy mean actions");
  md +=
      "## Results beside the paper\n\n"
      "Metric: ring mean speed over the last 100 s; figure eight, intersection and merge mean "
      "speed over the RL period (m/s); bottleneck outflow over the last 500 s (veh/h). "
      "All-HV rows use the same seeds and protocol as the policies.\n\n"
      "| env | setting | all-HV | image | precise | position | image vs precise | image vs "
      "all-HV | paper all-HV | paper image | paper precise | paper image vs precise |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string runs_md =
      "| run | iterations | env steps | train time (s) | weights |\n|---|---|---|---|---|\n";
  std::vector<std::string> goal_notes;
  for (const std::string& e : envs) {
    std::map<std::string, nlohmann::json> sweeps;
    for (const std::string& obs : observations_for(e)) {
      const fs::path dir = runs / (e + "-" + obs);
      if (auto sj = read_json(dir / "sweep.json")) sweeps[obs] = sj->at("rows");
      if (auto s = read_json(dir / "summary.json")) {
        runs_md +=
            fmt::format("| {}-{} | {} | {} | {:.0f} | `{}` |\n", e, obs, s->value("iterations", 0),
                        s->value("env_steps", 0), s->value("train_seconds", 0.0),
                        s->value("weights_digest", std::string()));
      }
    }
    if (!sweeps.count("image")) continue;
    const nlohmann::json& img = sweeps["image"];
    const bool outflow = e == "bottleneck";
    int within2 = 0, beats_hv = 0, n = 0;
    for (size_t k = 0; k < img.size(); ++k) {
      const std::string label = img[k].at("setting");
      auto get = [&](const std::string& obs, const char* side) -> std::optional<env::Moments> {
        if (!sweeps.count(obs) || k >= sweeps[obs].size()) return std::nullopt;
        const auto& r = sweeps[obs][k].at(side);
        return env::Moments{r.at("metric_mean").get<double>(), r.at("metric_std").get<double>()};
      };
      const auto hv = get("image", "all_hv"), im = get("image", "policy"),
                 pr = get("precise", "policy"), po = get("position", "policy");
      const auto paper = paper_numbers(e, label);
      const double density = img[k].at("policy").value("density_veh_per_km", 0.0);
      const std::string setting =
          density > 0 ? fmt::format("{} ({:.1f} veh/km)", label, density) : label;
      auto cellm = [&](const std::optional<env::Moments>& m) {
        return m ? fmt_m(*m, outflow) : std::string("—");
      };
      std::string paper_gap = e == "merge" ? paper_merge_gap(label) : "";
      if (paper) paper_gap = pct(paper->image.mean, paper->precise.mean);
      if (e == "ring" || e == "figure_eight") paper_gap = "same level (figure only)";
      md += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", e, setting, cellm(hv),
          cellm(im), cellm(pr), cellm(po), im && pr ? pct(im->mean, pr->mean) : "—",
          im && hv ? pct(im->mean, hv->mean) : "—", paper ? fmt_m(paper->hv, outflow) : "—",
          paper ? fmt_m(paper->image, outflow) : "—", paper ? fmt_m(paper->precise, outflow) : "—",
          paper_gap.empty() ? "—" : paper_gap);
      if (im && pr && hv) {
        ++n;
        within2 += im->mean >= pr->mean * 0.98;
        beats_hv += im->mean > hv->mean;
      }
      if (e == "intersection") {
        auto queue = [&](const std::string& obs, const char* side) -> std::string {
          if (!sweeps.count(obs)) return "—";
          const auto& s = sweeps[obs][k].at(side).at("stopped_at_end");
          if (!s.contains("east_west_approaches")) return "—";
          return fmt::format("{:.1f} ± {:.1f}", s["east_west_approaches"]["mean"].get<double>(),
                             s["east_west_approaches"]["std"].get<double>());
        };
        md += fmt::format(
            "| intersection | E/W vehicles stopped at the end | {} | {} | {} | — | — "
            "| — | 5 | 3 | 3 | — |\n",
            queue("image", "all_hv"), queue("image", "policy"), queue("precise", "policy"));
      }
    }
    if (n > 0) {
      goal_notes.push_back(fmt::format(
          "- {}: image at least 98 % of precise at {}/{} settings; image above all-HV at {}/{}.", e,
          within2, n, beats_hv, n));
    }
  }
  md +=
      "\n## Goals (reported, not tuned for)\n\n"
      "The issue's goals: the pixel policy matches the precise one within 2 % in ring and "
      "figure eight at every density and beats all-HV everywhere; intersection, merge and "
      "bottleneck image policies beat all-HV and come within the paper's gaps of precise.\n\n";
  for (const std::string& g : goal_notes) md += g + "\n";
  md += "\n## Figures\n\n";
  const std::pair<const char*, const char*> figures[] = {
      {"ring_grid.png",
       "Ring: mean speed vs density, image / precise / position / all-HV (Fig. 3 left)"},
      {"ring_time_space_all_hv.png", "Ring time-space diagram, all HVs (Fig. 3 middle)"},
      {"ring_time_space_image.png", "Ring time-space diagram, image policy (Fig. 3 right)"},
      {"ring_time_space_position.png",
       "Ring time-space diagram, position-only policy (Fig. 3 right)"},
      {"figure_eight_grid.png", "Figure eight: mean speed vs density (Fig. 4 left)"},
      {"merge_grid.png", "Merge: mean speed per inflow pair (Fig. 4 right)"},
      {"intersection_final_all_hv.png", "Intersection at the end of an episode, all HVs (Fig. 5)"},
      {"intersection_final_image.png",
       "Intersection at the end of an episode, image policy (Fig. 5)"},
      {"intersection_grid.png", "Intersection mean speed beside the paper's"},
      {"bottleneck_grid.png", "Bottleneck outflow per inflow beside the paper's"}};
  for (const auto& [file, caption] : figures) {
    if (fs::exists(figs / file))
      md += fmt::format("### {}\n\n![{}](figures/{})\n\n", caption, caption, file);
  }
  md += "## Runs\n\n" + runs_md +
        "\nEach run folder (`runs/<env>-<obs>/`) holds config.yaml, progress.csv, checkpoint.pt, "
        "summary.json, eval.json (the config's own setting) and sweep.csv/.json (the paper's "
        "grid).\n";
  io::write_file_atomic((out / "REPORT.md").string(), md);
  fmt::print("wrote {}\n", (out / "REPORT.md").string());
}

}  // namespace mtc::eval

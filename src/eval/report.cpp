#include "eval/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "env/env_spec.h"
#include "eval/protocol.h"
#include "eval/reproduce.h"
#include "eval/results.h"
#include "io/machine.h"
#include "io/output_dir.h"

namespace mtc::eval {
namespace fs = std::filesystem;
using nlohmann::json;

std::optional<PaperRow> paper_numbers(const std::string& env, const std::string& label) {
  const env::EnvironmentSpec* spec = env::find_environment_spec(env);
  if (!spec) return std::nullopt;
  for (const env::PaperNumbers& p : spec->paper) {
    if (p.label.empty() || p.label == label) {  // "": the same numbers at every setting
      return PaperRow{{p.hv[0], p.hv[1]}, {p.image[0], p.image[1]}, {p.precise[0], p.precise[1]}};
    }
  }
  return std::nullopt;
}

std::string fmt_moments(const env::Moments& m, bool outflow) {
  return outflow ? fmt::format("{:.1f} ± {:.1f}", m.mean, m.std)
                 : fmt::format("{:.2f} ± {:.2f}", m.mean, m.std);
}

std::string pct_change(double a, double b) {
  if (!(std::abs(b) > 0) || !std::isfinite(a)) return "—";
  return fmt::format("{:+.1f} %", 100.0 * (a / b - 1.0));
}

bool goal_holds(const SeedStats& s, double target, bool strict, double hv) {
  if (s.values.empty() || !std::isfinite(target) || !std::isfinite(hv)) return false;
  const bool mean_ok = strict ? s.mean > target : s.mean >= target;
  return mean_ok && *std::min_element(s.values.begin(), s.values.end()) >= hv;
}

namespace {

// The paper's own image-vs-precise comparison at a setting (merge: per inflow pair).
std::string paper_gap(const env::EnvironmentSpec& spec, const std::string& label) {
  for (const env::PaperGap& g : spec.paper_gaps) {
    if (g.label == label) return std::string(g.text);
  }
  return "";
}

// An evaluation's metric: mean and std across its rollouts.
env::Moments moments(const json& e) {
  return {e.at("metric_mean").get<double>(), e.at("metric_std").get<double>()};
}

std::string num(double v, bool outflow) {
  if (!std::isfinite(v)) return "—";
  return outflow ? fmt::format("{:.1f}", v) : fmt::format("{:.2f}", v);
}

// "4.84 [4.63, 5.05]": the mean over seeds and its 95 % CI; one seed: the value alone.
std::string mean_ci(const SeedStats& s, bool outflow) {
  if (s.values.empty()) return "—";
  if (!s.has_ci()) return num(s.mean, outflow);
  return fmt::format("{} [{}, {}]", num(s.mean, outflow), num(s.lo, outflow), num(s.hi, outflow));
}
std::string ci_only(const SeedStats& s, bool outflow) {
  if (!s.has_ci()) return "—";
  return fmt::format("[{}, {}]", num(s.lo, outflow), num(s.hi, outflow));
}

// Every file reproduce wrote for one environment, per observation and training seed.
struct EnvFiles {
  std::string env;
  const env::EnvironmentSpec* spec = nullptr;
  bool outflow = false;
  std::vector<std::string> obs;
  std::map<std::string, std::vector<std::optional<json>>> sweep, eval, sumo, summary;

  // The per-seed values of obs at sweep row k (seeds without the row are left out).
  SeedStats at(const std::string& o, size_t k) const {
    std::vector<double> v;
    if (!sweep.count(o)) return seed_stats(v);
    for (const auto& j : sweep.at(o)) {
      if (j && k < j->at("rows").size()) {
        v.push_back(moments(j->at("rows")[k].at("policy")).mean);
      }
    }
    return seed_stats(v);
  }
  // The first sweep (image seed 0 if present): its rows give the settings and all-HV.
  const json* rows() const {
    for (const std::string& o : obs) {
      for (const auto& j : sweep.at(o)) {
        if (j) return &j->at("rows");
      }
    }
    return nullptr;
  }
  // Stalled rollouts of obs at row k summed over seeds, "s/n".
  std::string stalled(const std::string& o, size_t k) const {
    int s = 0, n = 0;
    for (const auto& j : sweep.at(o)) {
      if (!j || k >= j->at("rows").size()) continue;
      const json& e = j->at("rows")[k].at("policy");
      s += e.value("stalled", 0);
      n += static_cast<int>(e.at("rollouts").size());
    }
    return n ? fmt::format("{}/{}", s, n) : "—";
  }
};

EnvFiles read_env_files(const ReportInputs& in, const std::string& e) {
  EnvFiles f;
  f.env = e;
  f.spec = &env::environment_spec(e);
  f.outflow = f.spec->metric == env::PaperMetric::kOutflow;
  f.obs = observations_for(e);
  for (const std::string& o : f.obs) {
    for (int s = 0; s < in.seeds; ++s) {
      const fs::path dir = in.out / "runs" / seed_run_name(e, o, s);
      f.sweep[o].push_back(read_json_file(dir / "sweep.json"));
      f.eval[o].push_back(read_json_file(dir / "eval.json"));
      auto sumo = read_json_file(dir / "eval_sumo.json");
      if (sumo && (!sumo->contains("protocol") ||
                   sumo->at("protocol").value("stochastic", false) != in.options->stochastic)) {
        sumo.reset();  // made with the other action choice: not comparable
      }
      f.sumo[o].push_back(std::move(sumo));
      f.summary[o].push_back(read_json_file(dir / "summary.json"));
    }
  }
  return f;
}

std::string header_md(const ReportInputs& in) {
  const ReproduceOptions& o = *in.options;
  std::string iters = fmt::format("{} iterations per run", o.iterations);
  if (o.iterations <= 0) {
    iters = "iterations";
    for (const std::string& e : in.envs) {
      const int image = budget_iterations(o.budget, e, "image");
      const int other = budget_iterations(o.budget, e);
      iters += fmt::format(" {} {}{}{}", e, other,
                           image == other ? "" : fmt::format(" (image {})", image),
                           e == in.envs.back() ? "" : ",");
    }
  }
  return fmt::format(
      "# mtc reproduce: results\n\n"
      "- command: `{}`\n- git revision: `{}`\n- date (UTC): {}\n- machine: {}\n"
      "- budget: {} ({} training profile, {}; recipes from configs/recipes)\n"
      "- training seeds: {} (train.seed 0..{}); evaluation seed base {} for every evaluation, "
      "disjoint from the training seeds (docs/evaluation.md)\n"
      "- protocol: {} rollouts per setting, {}, network randomisation off; per seed: mean "
      "± population std across rollouts; across seeds: the mean of the per-seed means with "
      "a 95 % Student-t confidence interval [low, high] (docs/evaluation.md)\n\n",
      o.command, io::git_revision(), io::utc_timestamp(), io::machine_name(), o.budget,
      budget_profile(o.budget), iters, in.seeds, in.seeds - 1, kReproduceEvalSeed, o.rollouts,
      o.stochastic ? "sampled policy actions (--stochastic, as the reference evaluated)"
                   : "policy mean actions");
}

// The paper's columns of setting `label` (all-HV, image, precise, image vs precise).
std::string paper_cells(const EnvFiles& f, const std::string& label) {
  const bool outflow = f.outflow;
  const auto paper = paper_numbers(f.env, label);
  std::string gap = paper_gap(*f.spec, label);
  if (paper) gap = pct_change(paper->image.mean, paper->precise.mean);
  if (!f.spec->paper_gap_note.empty()) gap = f.spec->paper_gap_note;
  return fmt::format("{} | {} | {} | {}", paper ? fmt_moments(paper->hv, outflow) : "—",
                     paper ? fmt_moments(paper->image, outflow) : "—",
                     paper ? fmt_moments(paper->precise, outflow) : "—", gap.empty() ? "—" : gap);
}

std::string queue_cell(const EnvFiles& f, const std::string& o, size_t k, const char* side) {
  if (!f.sweep.count(o) || f.sweep.at(o).empty() || !f.sweep.at(o)[0]) return "—";
  const json& s = f.sweep.at(o)[0]->at("rows")[k].at(side).at("stopped_at_end");
  if (!s.contains("east_west_approaches")) return "—";
  return fmt::format("{:.1f} ± {:.1f}", s["east_west_approaches"]["mean"].get<double>(),
                     s["east_west_approaches"]["std"].get<double>());
}

// The mean over the seeds' sweeps of one moments field of a setting's side (e.g. the
// vehicles still waiting to enter at the end, "backlog_at_end"): holding traffic out of the
// network raises its mean speed, so the merge's speed needs these beside it. "—" for sweeps
// written before the field existed.
std::string seeds_mean_cell(const EnvFiles& f, const std::string& o, size_t k, const char* side,
                            const char* field, int decimals) {
  if (!f.sweep.count(o)) return "—";
  double sum = 0.0;
  int n = 0;
  for (const auto& sw : f.sweep.at(o)) {
    if (!sw) continue;
    const json& row = sw->at("rows")[k].at(side);
    if (!row.contains(field)) continue;
    sum += row[field]["mean"].get<double>(), ++n;
  }
  return n ? fmt::format("{:.{}f}", sum / n, decimals) : "—";
}

// The main table's rows of one environment and its goal lines.
struct EnvRows {
  std::string md;
  std::vector<std::string> goals;
};
EnvRows beside_paper(const EnvFiles& f) {
  EnvRows out;
  const json* rows = f.rows();
  if (!rows) return out;
  int img_hv = 0, pr_hv = 0, close = 0, n = 0;
  const double share = f.spec->goal_share_of_precise;
  for (size_t k = 0; k < rows->size(); ++k) {
    const json& row = (*rows)[k];
    const std::string label = row.at("setting");
    const double hv = row.at("all_hv").at("metric_mean").get<double>();
    const double density = row.at("policy").value("density_veh_per_km", 0.0);
    const SeedStats im = f.at("image", k), pr = f.at("precise", k),
                    po = f.sweep.count("position") ? f.at("position", k) : seed_stats({});
    out.md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", f.env,
                          density > 0 ? fmt::format("{} ({:.1f} veh/km)", label, density) : label,
                          num(hv, f.outflow), mean_ci(im, f.outflow), mean_ci(pr, f.outflow),
                          mean_ci(po, f.outflow), pct_change(im.mean, pr.mean),
                          pct_change(im.mean, hv), paper_cells(f, label));
    if (f.spec->report_queues) {
      out.md += fmt::format(
          "| intersection | E/W vehicles stopped at the end | {} | {} | {} | — | — | — | 5 | 3 "
          "| 3 | — |\n",
          queue_cell(f, "image", k, "all_hv"), queue_cell(f, "image", k, "policy"),
          queue_cell(f, "precise", k, "policy"));
    }
    if (f.spec->report_backlog) {
      for (const auto& [what, field, decimals] :
           {std::tuple{"vehicles waiting to enter at the end", "backlog_at_end", 1},
            std::tuple{"mean speed with the waiting vehicles at 0 (m/s)", "mean_speed_with_backlog",
                       2}}) {
        out.md +=
            fmt::format("| merge | {}: {} | {} | {} | {} | — | — | — | — | — | — | — |\n", label,
                        what, seeds_mean_cell(f, "image", k, "all_hv", field, decimals),
                        seeds_mean_cell(f, "image", k, "policy", field, decimals),
                        seeds_mean_cell(f, "precise", k, "policy", field, decimals));
      }
    }
    if (im.values.empty() || pr.values.empty()) continue;
    ++n;
    img_hv += goal_holds(im, hv, true, hv);
    pr_hv += goal_holds(pr, hv, true, hv);
    close += goal_holds(im, share * pr.mean, false, hv);
  }
  if (n > 0) {
    out.goals.push_back(fmt::format(
        "- {}: image above all-HV at {}/{} settings; precise above all-HV at {}/{}; image at "
        "least {:.0f} % of precise at {}/{}.",
        f.env, img_hv, n, pr_hv, n, 100 * share, close, n));
  }
  return out;
}

// Per setting and observation: every seed's mean ± std across rollouts, the mean over seeds,
// its CI and the stalled rollouts.
std::string per_seed_table(const EnvFiles& f, int seeds) {
  const json* rows = f.rows();
  if (!rows) return "";
  std::string md = fmt::format("### {}\n\n| setting | observation | all-HV |", f.env);
  for (int s = 0; s < seeds; ++s) md += fmt::format(" seed {} |", s);
  md += " mean | 95 % CI | vs all-HV | stalled (policy) | stalled (all-HV) |\n|---|---|---|";
  for (int s = 0; s < seeds; ++s) md += "---|";
  md += "---|---|---|---|---|\n";
  for (size_t k = 0; k < rows->size(); ++k) {
    const json& hv = (*rows)[k].at("all_hv");
    for (const std::string& o : f.obs) {
      const SeedStats st = f.at(o, k);
      if (st.values.empty()) continue;
      md += fmt::format("| {} | {} | {} |", (*rows)[k].at("setting").get<std::string>(), o,
                        fmt_moments(moments(hv), f.outflow));
      for (const auto& j : f.sweep.at(o)) {
        if (!j || k >= j->at("rows").size()) {
          md += " — |";
          continue;
        }
        const json& p = j->at("rows")[k].at("policy");
        md += " " + fmt_moments(moments(p), f.outflow) + " |";
      }
      md += fmt::format(" {} | {} | {} | {} | {}/{} |\n", num(st.mean, f.outflow),
                        ci_only(st, f.outflow), pct_change(st.mean, moments(hv).mean),
                        f.stalled(o, k), hv.value("stalled", 0), hv.at("rollouts").size());
    }
  }
  return md + "\n";
}

// The evaluation setting on the native engine and on SUMO, per observation.
std::string transfer_rows(const EnvFiles& f) {
  std::string md;
  for (const std::string& o : f.obs) {
    std::vector<double> native, sumo;
    std::string per_native, per_sumo;
    int stalled_native = 0, stalled_sumo = 0, n_native = 0, n_sumo = 0;
    for (size_t s = 0; s < f.eval.at(o).size(); ++s) {
      const auto& ev = f.eval.at(o)[s];
      const auto& su = f.sumo.at(o)[s];
      per_native += (s ? ", " : "") + (ev ? num(moments(*ev).mean, f.outflow) : "—");
      per_sumo += (s ? ", " : "") + (su ? num(moments(*su).mean, f.outflow) : "—");
      if (ev) {
        native.push_back(moments(*ev).mean);
        stalled_native += ev->value("stalled", 0);
        n_native += static_cast<int>(ev->at("rollouts").size());
      }
      if (su) {
        sumo.push_back(moments(*su).mean);
        stalled_sumo += su->value("stalled", 0);
        n_sumo += static_cast<int>(su->at("rollouts").size());
      }
    }
    if (native.empty()) continue;
    const SeedStats a = seed_stats(native), b = seed_stats(sumo);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {}/{} | {} |\n", f.env, o, per_native,
                      mean_ci(a, f.outflow), per_sumo, mean_ci(b, f.outflow),
                      sumo.empty() ? "—" : pct_change(b.mean, a.mean), stalled_native, n_native,
                      n_sumo ? fmt::format("{}/{}", stalled_sumo, n_sumo) : "—");
  }
  return md;
}

std::string transfer_md(const ReportInputs& in, const std::vector<EnvFiles>& files) {
  std::string md =
      "\n## Evaluation setting: native engine and SUMO (transfer)\n\n"
      "Each run's selected policy at its config's setting (eval.json, native) and the same "
      "policy on SUMO 1.15 (eval_sumo.json, `--transfer`, " +
      fmt::format("{} rollouts", in.options->transfer_rollouts) +
      "). Per-seed values, then the "
      "mean over seeds [95 % CI].\n\n";
  if (in.transfer && !in.sumo_built) {
    md += "SUMO transfer skipped: this mtc was built without the SUMO backend.\n\n";
  } else if (!in.transfer) {
    md +=
        "SUMO transfer not run (`--transfer`, on by default for `--budget standard`); SUMO "
        "cells show earlier eval_sumo.json files if any.\n\n";
  }
  md +=
      "| env | observation | native per seed | native mean | SUMO per seed | SUMO mean | SUMO "
      "vs native | stalled (native) | stalled (SUMO) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const EnvFiles& f : files) md += transfer_rows(f);
  return md;
}

std::string figures_md(const fs::path& figs, const std::vector<std::string>& envs) {
  std::vector<std::pair<std::string, std::string>> figures = {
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
  for (const std::string& e : envs) {
    figures.emplace_back(e + "_learning.png",
                         e + ": learning curves (deterministic in-training evaluation vs env "
                             "steps; mean over seeds, band = min..max; all-HV dashed)");
  }
  std::string md = "\n## Figures\n\n";
  for (const auto& [file, caption] : figures) {
    if (fs::exists(figs / file)) {
      md += fmt::format("### {}\n\n![{}](figures/{})\n\n", caption, caption, file);
    }
  }
  return md;
}

std::string runs_md(const std::vector<EnvFiles>& files) {
  std::string md =
      "## Runs\n\n| run | seed | iterations | env steps | train time (s) | weights |\n"
      "|---|---|---|---|---|---|\n";
  for (const EnvFiles& f : files) {
    for (const std::string& o : f.obs) {
      for (size_t s = 0; s < f.summary.at(o).size(); ++s) {
        const auto& j = f.summary.at(o)[s];
        if (!j) continue;
        md += fmt::format(
            "| {} | {} | {} | {} | {:.0f} | `{}` |\n", seed_run_name(f.env, o, static_cast<int>(s)),
            s, j->value("iterations", 0), j->value("env_steps", 0), j->value("train_seconds", 0.0),
            j->value("weights_digest", std::string()));
      }
    }
  }
  return md +
         "\nEach run folder (`runs/<env>-<obs>-s<seed>/`) holds config.yaml, progress.csv, "
         "checkpoint.pt, summary.json, eval.json (the config's own setting), eval_sumo.json "
         "(with --transfer) and sweep.csv/.json (the paper's grid).\n";
}

}  // namespace

void write_report(const ReportInputs& in) {
  std::vector<EnvFiles> files;
  for (const std::string& e : in.envs) files.push_back(read_env_files(in, e));
  std::string md = header_md(in);
  md +=
      "## Results beside the paper\n\n"
      "Metric: ring mean speed over the last 100 s; figure eight, intersection and merge mean "
      "speed over the RL period (m/s); bottleneck outflow over the last 500 s (veh/h). "
      "All-HV rows use the same seeds and protocol as the policies. Policy cells: the mean over "
      "the training seeds [95 % CI] (one seed: its value).\n\n"
      "| env | setting | all-HV | image | precise | position | image vs precise | image vs "
      "all-HV | paper all-HV | paper image | paper precise | paper image vs precise |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> goals;
  for (const EnvFiles& f : files) {
    EnvRows r = beside_paper(f);
    md += r.md;
    goals.insert(goals.end(), r.goals.begin(), r.goals.end());
  }
  md +=
      "\n## Goals (reported, not tuned for)\n\n"
      "The issue's rule: a goal holds at a setting when the mean over the training seeds meets "
      "it and no seed is below all-HV. Targets: above all-HV everywhere; image at least 98 % "
      "of precise on the ring and figure eight, at least precise elsewhere.\n\n";
  for (const std::string& g : goals) md += g + "\n";
  md +=
      "\n## Per seed\n\nEach seed: mean ± std across its rollouts. Stalled: rollouts whose "
      "mean speed stayed below 0.5 m/s, summed over the seeds.\n\n";
  for (const EnvFiles& f : files) md += per_seed_table(f, in.seeds);
  md += transfer_md(in, files);
  md += figures_md(in.out / "figures", in.envs);
  md += runs_md(files);
  io::write_file_atomic((in.out / "REPORT.md").string(), md);
  fmt::print("wrote {}\n", (in.out / "REPORT.md").string());
}

}  // namespace mtc::eval

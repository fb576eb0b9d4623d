#include "eval/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "env/env_spec.h"
#include "eval/protocol.h"
#include "eval/reproduce.h"
#include "eval/results.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "scenarios/scenario.h"

namespace mtc::eval {
namespace fs = std::filesystem;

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

// a as a share of the bound b ("—" without a value).
std::string share_of(double a, double b) {
  return std::isfinite(a) && a > 0.0 ? fmt::format("{:.1f} %", 100.0 * a / b) : "—";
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

// One environment's runs with what the tables ask of them.
struct EnvFiles {
  std::string env;
  const env::EnvironmentSpec* spec = nullptr;
  bool outflow = false;
  std::vector<std::string> obs;
  const std::map<std::string, std::vector<RunOutcome>>* runs = nullptr;

  const std::vector<RunOutcome>& of(const std::string& o) const {
    static const std::vector<RunOutcome> none;
    return runs->count(o) ? runs->at(o) : none;
  }
  // The per-seed values of obs at sweep row k (seeds without the row are left out).
  SeedStats at(const std::string& o, size_t k) const {
    std::vector<double> v;
    for (const RunOutcome& r : of(o)) {
      if (k < r.sweep.size()) v.push_back(r.sweep[k].policy.metric.mean);
    }
    return seed_stats(v);
  }
  // The first sweep (image seed 0 if present): its rows give the settings and all-HV.
  const std::vector<SweepRow>* rows() const {
    for (const std::string& o : obs) {
      for (const RunOutcome& r : of(o)) {
        if (!r.sweep.empty()) return &r.sweep;
      }
    }
    return nullptr;
  }
  // Stalled rollouts of obs at row k summed over seeds, "s/n".
  std::string stalled(const std::string& o, size_t k) const {
    int s = 0, n = 0;
    for (const RunOutcome& r : of(o)) {
      if (k >= r.sweep.size()) continue;
      s += r.sweep[k].policy.stalled;
      n += static_cast<int>(r.sweep[k].policy.rollouts.size());
    }
    return n ? fmt::format("{}/{}", s, n) : "—";
  }
};

EnvFiles env_files(const EnvOutcomes& e) {
  EnvFiles f;
  f.env = e.env;
  f.spec = &env::environment_spec(e.env);
  f.outflow = f.spec->metric == env::PaperMetric::kOutflow;
  f.obs = e.obs;
  f.runs = &e.runs;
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

// A sweep row's policy side, or its all-HV side.
enum class Side { kPolicy, kAllHv };
const EvalResult& side_of(const SweepRow& r, Side side) {
  return side == Side::kPolicy ? r.policy : r.hv;
}

// The E/W vehicles stopped at the end in training seed 0's sweep.
std::string queue_cell(const EnvFiles& f, const std::string& o, size_t k, Side side) {
  const auto& runs = f.of(o);
  if (runs.empty() || k >= runs[0].sweep.size()) return "—";
  for (const auto& [group, m] : side_of(runs[0].sweep[k], side).stopped) {
    if (group == scenarios::kEastWestApproaches)
      return fmt::format("{:.1f} ± {:.1f}", m.mean, m.std);
  }
  return "—";
}

// The mean over the seeds' sweeps of one moments field of a setting's side (e.g. the
// vehicles still waiting to enter at the end, EvalResult::backlog): holding traffic out of
// the network raises its mean speed, so the merge's speed needs these beside it.
std::string seeds_mean_cell(const EnvFiles& f, const std::string& o, size_t k, Side side,
                            env::Moments EvalResult::*field, int decimals) {
  double sum = 0.0;
  int n = 0;
  for (const RunOutcome& r : f.of(o)) {
    if (k >= r.sweep.size()) continue;
    sum += (side_of(r.sweep[k], side).*field).mean, ++n;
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
  const std::vector<SweepRow>* rows = f.rows();
  if (!rows) return out;
  int img_hv = 0, pr_hv = 0, close = 0, n = 0;
  const double share = f.spec->goal_share_of_precise;
  for (size_t k = 0; k < rows->size(); ++k) {
    const SweepRow& row = (*rows)[k];
    const std::string& label = row.setting.label;
    const double hv = row.hv.metric.mean;
    const double density = row.policy.density_veh_per_km;
    const SeedStats im = f.at("image", k), pr = f.at("precise", k),
                    po = f.runs->count("position") ? f.at("position", k) : seed_stats({});
    out.md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", f.env,
                          density > 0 ? fmt::format("{} ({:.1f} veh/km)", label, density) : label,
                          num(hv, f.outflow), mean_ci(im, f.outflow), mean_ci(pr, f.outflow),
                          mean_ci(po, f.outflow), pct_change(im.mean, pr.mean),
                          pct_change(im.mean, hv), paper_cells(f, label));
    if (f.spec->report_queues) {
      out.md += fmt::format(
          "| intersection | E/W vehicles stopped at the end | {} | {} | {} | — | — | — | 5 | 3 "
          "| 3 | — |\n",
          queue_cell(f, "image", k, Side::kAllHv), queue_cell(f, "image", k, Side::kPolicy),
          queue_cell(f, "precise", k, Side::kPolicy));
    }
    if (f.spec->report_backlog) {
      for (const auto& [what, field, decimals] :
           {std::tuple{"vehicles waiting to enter at the end", &EvalResult::backlog, 1},
            std::tuple{"mean speed with the waiting vehicles at 0 (m/s)",
                       &EvalResult::mean_speed_with_backlog, 2}}) {
        out.md +=
            fmt::format("| merge | {}: {} | {} | {} | {} | — | — | — | — | — | — | — |\n", label,
                        what, seeds_mean_cell(f, "image", k, Side::kAllHv, field, decimals),
                        seeds_mean_cell(f, "image", k, Side::kPolicy, field, decimals),
                        seeds_mean_cell(f, "precise", k, Side::kPolicy, field, decimals));
      }
    }
    if (f.spec->bound_metric > 0.0) {
      out.md += fmt::format(
          "| {} | {}: share of the bound, {} {} at {:.1f} m/s in ideally spaced platoons | {} | {} "
          "| {} | — | — | — | — | — | — | — |\n",
          f.env, label, num(f.spec->bound_metric, f.outflow), f.outflow ? "veh/h" : "m/s",
          f.spec->bound_speed_mps, share_of(hv, f.spec->bound_metric),
          share_of(im.mean, f.spec->bound_metric), share_of(pr.mean, f.spec->bound_metric));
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
  const std::vector<SweepRow>* rows = f.rows();
  if (!rows) return "";
  std::string md = fmt::format("### {}\n\n| setting | observation | all-HV |", f.env);
  for (int s = 0; s < seeds; ++s) md += fmt::format(" seed {} |", s);
  md += " mean | 95 % CI | vs all-HV | stalled (policy) | stalled (all-HV) |\n|---|---|---|";
  for (int s = 0; s < seeds; ++s) md += "---|";
  md += "---|---|---|---|---|\n";
  for (size_t k = 0; k < rows->size(); ++k) {
    const EvalResult& hv = (*rows)[k].hv;
    for (const std::string& o : f.obs) {
      const SeedStats st = f.at(o, k);
      if (st.values.empty()) continue;
      md += fmt::format("| {} | {} | {} |", (*rows)[k].setting.label, o,
                        fmt_moments(hv.metric, f.outflow));
      for (const RunOutcome& r : f.of(o)) {
        md += fmt::format(
            " {} |", k < r.sweep.size() ? fmt_moments(r.sweep[k].policy.metric, f.outflow) : "—");
      }
      md += fmt::format(" {} | {} | {} | {} | {}/{} |\n", num(st.mean, f.outflow),
                        ci_only(st, f.outflow), pct_change(st.mean, hv.metric.mean),
                        f.stalled(o, k), hv.stalled, hv.rollouts.size());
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
    const std::vector<RunOutcome>& runs = f.of(o);
    for (size_t s = 0; s < runs.size(); ++s) {
      const auto& ev = runs[s].at_setting;
      const auto& su = runs[s].sumo;
      const char* sep = s ? ", " : "";
      per_native += fmt::format("{}{}", sep, ev ? num(ev->metric.mean, f.outflow) : "—");
      per_sumo += fmt::format("{}{}", sep, su ? num(su->metric.mean, f.outflow) : "—");
      if (ev) {
        native.push_back(ev->metric.mean);
        stalled_native += ev->stalled;
        n_native += static_cast<int>(ev->rollouts.size());
      }
      if (su) {
        sumo.push_back(su->metric.mean);
        stalled_sumo += su->stalled;
        n_sumo += static_cast<int>(su->rollouts.size());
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
      for (const RunOutcome& r : f.of(o)) {
        if (!r.trained) continue;
        const TrainSummary& t = *r.trained;
        md +=
            fmt::format("| {} | {} | {} | {} | {:.0f} | `{}` |\n", seed_run_name(f.env, o, r.seed),
                        r.seed, t.iterations, t.env_steps, t.train_seconds, t.weights_digest);
      }
    }
  }
  return md +
         "\nEach run folder (`runs/<env>-<obs>-s<seed>/`) holds config.yaml, progress.csv, "
         "checkpoint.pt, summary.json, eval.json (the config's own setting), eval_sumo.json "
         "(with --transfer) and sweep.csv/.json (the paper's grid).\n";
}

}  // namespace

void write_report(const ReportInputs& in, const std::vector<EnvOutcomes>& outcomes) {
  std::vector<EnvFiles> files;
  for (const EnvOutcomes& e : outcomes) files.push_back(env_files(e));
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

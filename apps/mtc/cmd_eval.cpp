// `mtc eval RUN`: a trained run's checkpoint evaluated with the paper's protocol (10
// rollouts, network randomisation off, mean and std across rollouts of the paper's
// metric, policy mean actions unless --stochastic), written to RUN/eval.json (or --out DIR).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "checkpoint_flag.h"
#include "commands.h"
#include "engine_flag.h"
#include "eval/evaluator.h"
#include "eval/protocol.h"
#include "eval/results.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "seed_flag.h"

namespace mtc::app {
namespace {

struct EvalFlags {
  std::string run, engine = "native", checkpoint = "checkpoint.pt";
  std::string out;  // folder of eval.json and the figures ("": the run folder)
  std::vector<std::string> set;
  int32_t rollouts = 10, threads = 1;
  uint64_t seed = 0;
  double standstill_share = 0.0;
  bool stochastic = false, json = false, all_hv = false, time_space = false, final_frame = false;
};

// eval.json's protocol, setting and checkpoint: what was evaluated, and how.
void describe_protocol(nlohmann::json& j, const EvalFlags& f, const rl::RunConfig& cfg,
                       const eval::Policy* policy) {
  j["protocol"] = {{"rollouts", f.rollouts},
                   {"stochastic", f.stochastic},
                   {"engine", f.engine},
                   {"seed", f.seed},
                   {"randomize_network", false},
                   {"set", f.set},
                   {"standstill_starts", f.standstill_share}};
  j["setting"] = {
      {"ring_length_m", cfg.env.ring_length_m}, {"radius_m", cfg.env.radius_m},
      {"inflow_vph", cfg.env.inflow_vph},       {"ramp_inflow_vph", cfg.env.ramp_inflow_vph},
      {"warmup_steps", cfg.env.warmup_steps},   {"horizon_steps", cfg.env.horizon_steps}};
  if (policy) {
    const eval::PolicyInfo info = eval::policy_info(*policy);
    j["checkpoint"] = {{"file", f.checkpoint},
                       {"iteration", info.iteration},
                       {"env_steps", info.env_steps},
                       {"model", info.model},
                       {"weights_digest", info.weights_digest}};
  }
}

void run_eval(const EvalFlags& f) {
  const rl::RunConfig run = eval::load_run(f.run);
  rl::RunConfig cfg = run;
  rl::apply_run_overrides(cfg, f.set);
  cfg.env.randomize_network = false;  // the paper evaluates at fixed network sizes
  rl::check(cfg);
  std::shared_ptr<const eval::Policy> policy;
  // The policy is the run's (checked against its config.yaml); the episodes are cfg's.
  if (!f.all_hv) policy = eval::load_policy(f.run, run, f.checkpoint);
  eval::EvalOptions o;
  o.rollouts = f.rollouts;
  o.stochastic = f.stochastic;
  o.seed = f.seed;
  o.standstill_start_share = f.standstill_share;
  o.threads = f.engine == "sumo" ? 1 : f.threads;
  if (f.engine == "sumo") {
    make_engine("sumo").reset();  // fails here, clearly, when SUMO is not built in
    o.engine_factory = [] { return make_engine("sumo"); };
    o.one_per_process = true;
  }
  o.record_time_space = f.time_space;
  o.record_final_frame = f.final_frame;
  // Elsewhere than the run folder, an evaluation at another setting (--set) leaves the
  // run's own eval.json, which reproduce's REPORT.md reads, as it was.
  const std::string out = f.out.empty() ? f.run : f.out;
  io::ensure_writable_dir(out);
  const auto t0 = std::chrono::steady_clock::now();
  const eval::EvalResult r = eval::evaluate(cfg, cfg.env, policy.get(), o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j = eval::to_json(r);
  j["run"] = f.run;
  describe_protocol(j, f, cfg, policy.get());
  j["git_rev"] = io::git_revision();
  const std::string suffix = f.all_hv ? "_all_hv" : "";
  const std::string json_path = (std::filesystem::path(out) / ("eval" + suffix + ".json")).string();
  io::write_file_atomic(json_path, j.dump(2) + "\n");

  std::vector<std::string> written = {json_path};
  std::string warning;
  if (f.time_space) {
    const std::string title =
        fmt::format("{} {}: time-space diagram of rollout 0 ({:.0f} m loop)", r.env,
                    f.all_hv ? "all-HV" : r.observation + " policy", r.time_space_road_m);
    const std::string png = eval::write_time_space_figure(
        out, "time_space" + suffix, title, r, cfg.env.warmup_steps * cfg.env.dt_s, &warning);
    written.push_back(png.empty() ? out + "/time_space" + suffix + ".csv" : png);
  }
  if (f.final_frame) {
    std::string queue;
    if (!r.rollouts.empty()) {
      for (const auto& [g, n] : r.rollouts[0].stopped) {
        if (g == "east_west_approaches") queue = fmt::format(" (E/W vehicles stopped: {})", n);
      }
    }
    const std::string title = fmt::format("{} {}: rollout 0 at the end of the episode{}", r.env,
                                          f.all_hv ? "all-HV" : r.observation + " policy", queue);
    const std::string png =
        eval::write_final_frame_figure(out, "final_frame" + suffix, title, r, &warning);
    if (!png.empty()) written.push_back(png);
  }
  if (!warning.empty()) fmt::print(stderr, "mtc: warning: {}\n", warning);
  if (f.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}\n", eval::summary_line(r));
    for (const std::string& w : written) fmt::print("wrote {}\n", w);
  }
  fmt::print(stderr, "eval took {:.1f} s\n", wall);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto f = std::make_shared<EvalFlags>();
  auto* cmd = app.add_subcommand(
      "eval", "evaluate a run's checkpoint with the paper's protocol (writes RUN/eval.json)");
  cmd->add_option("run", f->run, "run folder (from mtc train)")->required();
  cmd->add_option("--rollouts", f->rollouts, "rollouts (the paper: 10)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--stochastic", f->stochastic, "sample actions instead of the policy mean");
  add_checkpoint_flag(cmd, f->checkpoint);
  add_engine_flag(cmd, f->engine);
  cmd->add_option("--set", f->set,
                  "override a config key, e.g. --set network.length_m=230 (repeatable)");
  cmd->add_option("--seed", f->seed, "evaluation seed (rollout seeds derive from it)")
      ->check(seed_range());
  cmd->add_option("--threads", f->threads, "env threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--standstill-starts", f->standstill_share,
                  "share of rollouts whose RV is held still at the warm-up's end (the run's "
                  "train.standstill_start_s), as training's standstill starts (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--all-hv", f->all_hv,
                "evaluate the all-HV baseline with the same protocol and seeds (eval_all_hv.json)");
  cmd->add_flag("--time-space", f->time_space,
                "also write rollout 0's time-space diagram (time_space.png/.csv)");
  cmd->add_flag("--final-frame", f->final_frame,
                "also draw rollout 0's network at the episode's end (final_frame.png)");
  cmd->add_flag("--json", f->json, "print eval.json");
  cmd->add_option("--out", f->out,
                  "folder for eval.json and the figures (default: the run folder, whose eval.json "
                  "mtc reproduce reports)");
  cmd->callback([f] { run_eval(*f); });
}

}  // namespace mtc::app

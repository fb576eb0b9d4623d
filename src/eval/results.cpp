#include "eval/results.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "eval/protocol.h"
#include "scenarios/scenario.h"

namespace mtc::eval {

std::optional<nlohmann::json> read_json_file(const std::filesystem::path& p) {
  if (!std::filesystem::exists(p)) return std::nullopt;
  std::ifstream in(p);
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

namespace {

nlohmann::json moments_json(const env::Moments& m) { return {{"mean", m.mean}, {"std", m.std}}; }

// JSON writes NaN as null.
double number(const nlohmann::json& v) { return v.is_null() ? NAN : v.get<double>(); }
env::Moments moments_from(const nlohmann::json& j) {
  return {number(j.at("mean")), number(j.at("std"))};
}

}  // namespace

env::Moments east_west_queue(const EvalResult& r, bool* present) {
  for (const auto& [g, m] : r.stopped) {
    if (g == scenarios::kEastWestApproaches) {
      if (present) *present = true;
      return m;
    }
  }
  if (present) *present = false;
  return {-1.0, 0.0};
}

nlohmann::json to_json(const EvalResult& r) {
  nlohmann::json j = {{"env", r.env},
                      {"observation", r.observation},
                      {"controller", r.all_hv ? "all_hv" : "policy"},
                      {"stochastic", r.stochastic},
                      {"paper_metric", r.paper_metric},
                      {"metric_mean", r.metric.mean},
                      {"metric_std", r.metric.std},
                      {"mean_speed", moments_json(r.mean_speed)},
                      {"outflow_vph", moments_json(r.outflow)},
                      {"episode_return", moments_json(r.episode_return)},
                      {"backlog_at_end", moments_json(r.backlog)},
                      {"mean_speed_with_backlog", moments_json(r.mean_speed_with_backlog)},
                      {"speed_window_s", r.speed_window_s},
                      {"outflow_window_s", r.outflow_window_s},
                      {"vehicles", r.vehicles},
                      {"network_length_m", r.network_length_m},
                      {"density_veh_per_km", r.density_veh_per_km},
                      {"terminated", r.terminated},
                      {"stalled", r.stalled},
                      {"stalled_below_mps", kStalledMps},
                      {"collisions", r.collisions}};
  nlohmann::json stopped = nlohmann::json::object();
  for (const auto& [g, m] : r.stopped) stopped[g] = moments_json(m);
  j["stopped_at_end"] = stopped;
  nlohmann::json rolls = nlohmann::json::array();
  for (const RolloutResult& rr : r.rollouts) {
    nlohmann::json jr = {{"seed", rr.seed},
                         {"metric", rr.metric},
                         {"mean_speed_mps", rr.mean_speed_mps},
                         {"outflow_vph", rr.outflow_vph},
                         {"episode_return", rr.episode_return},
                         {"length", rr.length},
                         {"terminated", rr.terminated},
                         {"collisions", rr.collisions},
                         {"inserted", rr.inserted},
                         {"backlog_at_end", rr.backlog},
                         {"mean_speed_with_backlog_mps", rr.mean_speed_with_backlog_mps}};
    for (const auto& [g, n] : rr.stopped) jr["stopped_" + g] = n;
    rolls.push_back(jr);
  }
  j["rollouts"] = rolls;
  return j;
}

EvalResult eval_result_from_json(const nlohmann::json& j) {
  EvalResult r;
  r.env = j.at("env").get<std::string>();
  r.observation = j.at("observation").get<std::string>();
  r.all_hv = j.at("controller").get<std::string>() == "all_hv";
  r.stochastic = j.at("stochastic").get<bool>();
  r.paper_metric = j.at("paper_metric").get<std::string>();
  r.metric = {number(j.at("metric_mean")), number(j.at("metric_std"))};
  r.mean_speed = moments_from(j.at("mean_speed"));
  r.outflow = moments_from(j.at("outflow_vph"));
  r.episode_return = moments_from(j.at("episode_return"));
  r.backlog = moments_from(j.at("backlog_at_end"));
  r.mean_speed_with_backlog = moments_from(j.at("mean_speed_with_backlog"));
  r.speed_window_s = number(j.at("speed_window_s"));
  r.outflow_window_s = number(j.at("outflow_window_s"));
  r.vehicles = j.at("vehicles").get<int32_t>();
  r.network_length_m = number(j.at("network_length_m"));
  r.density_veh_per_km = number(j.at("density_veh_per_km"));
  r.terminated = j.at("terminated").get<int32_t>();
  r.stalled = j.at("stalled").get<int32_t>();
  r.collisions = j.at("collisions").get<int64_t>();
  for (const auto& [g, m] : j.at("stopped_at_end").items())
    r.stopped.emplace_back(g, moments_from(m));
  for (const auto& jr : j.at("rollouts")) {
    RolloutResult rr;
    rr.seed = jr.at("seed").get<uint64_t>();
    rr.metric = number(jr.at("metric"));
    rr.mean_speed_mps = number(jr.at("mean_speed_mps"));
    rr.outflow_vph = number(jr.at("outflow_vph"));
    rr.episode_return = number(jr.at("episode_return"));
    rr.length = jr.at("length").get<int32_t>();
    rr.terminated = jr.at("terminated").get<bool>();
    rr.collisions = jr.at("collisions").get<int64_t>();
    rr.inserted = jr.at("inserted").get<int64_t>();
    rr.backlog = jr.at("backlog_at_end").get<int64_t>();
    rr.mean_speed_with_backlog_mps = number(jr.at("mean_speed_with_backlog_mps"));
    const std::string prefix = "stopped_";
    for (const auto& [k, v] : jr.items()) {
      if (k.rfind(prefix, 0) == 0)
        rr.stopped.emplace_back(k.substr(prefix.size()), v.get<int32_t>());
    }
    r.rollouts.push_back(std::move(rr));
  }
  return r;
}

std::string summary_line(const EvalResult& r) {
  const bool outflow = r.paper_metric == "outflow";
  std::string s = fmt::format(
      "{} {}: {} {:.{}f} ± {:.{}f} {} ({} rollouts, {} over the last {:.0f} s)", r.env,
      r.all_hv ? "all-HV" : r.observation, r.paper_metric, r.metric.mean, outflow ? 1 : 3,
      r.metric.std, outflow ? 1 : 3, outflow ? "veh/h" : "m/s", r.rollouts.size(),
      outflow ? "outflow" : "mean speed", outflow ? r.outflow_window_s : r.speed_window_s);
  if (r.density_veh_per_km > 0) s += fmt::format(", density {:.1f} veh/km", r.density_veh_per_km);
  bool q = false;
  const env::Moments ew = east_west_queue(r, &q);
  if (q) s += fmt::format(", E/W stopped at the end {:.1f} ± {:.1f}", ew.mean, ew.std);
  if (r.terminated > 0) s += fmt::format(", {} rollouts ended early (crash)", r.terminated);
  if (r.stalled > 0) {
    s += fmt::format(", {} of {} rollouts stalled (mean speed below {} m/s)", r.stalled,
                     r.rollouts.size(), kStalledMps);
  }
  return s;
}

std::vector<SweepRow> run_sweep(
    const rl::RunConfig& run, const Policy& policy, const EvalOptions& o,
    const std::function<void(size_t, size_t, const std::string&)>& progress, rl::WorkQueue* queue) {
  const std::vector<env::BaselineSetting> settings = sweep_settings(run.env.env);
  EvalOptions plain = o;
  plain.record_time_space = plain.record_final_frame = false;
  auto evaluate_setting = [&](size_t k) {
    if (progress) progress(k, settings.size(), settings[k].label);
    const env::EnvConfig c = at_setting(run.env, settings[k]);
    return SweepRow{settings[k], evaluate(run, c, &policy, plain),
                    evaluate(run, c, nullptr, plain)};
  };
  std::vector<SweepRow> rows;
  if (!queue) {
    for (size_t k = 0; k < settings.size(); ++k) rows.push_back(evaluate_setting(k));
    return rows;
  }
  const auto n = static_cast<int64_t>(settings.size());
  for (int64_t k; (k = queue->claim(n)) >= 0;) {
    const SweepRow row = evaluate_setting(static_cast<size_t>(k));
    queue->put(k,
               nlohmann::json{{"policy", to_json(row.policy)}, {"all_hv", to_json(row.hv)}}.dump());
  }
  const std::vector<std::string> results = queue->finish(n);
  if (!queue->lead()) return rows;
  for (int64_t k = 0; k < n; ++k) {
    const auto j = nlohmann::json::parse(results[static_cast<size_t>(k)]);
    rows.push_back({settings[static_cast<size_t>(k)], eval_result_from_json(j.at("policy")),
                    eval_result_from_json(j.at("all_hv"))});
  }
  return rows;
}

std::string sweep_csv(const std::vector<SweepRow>& rows) {
  std::string csv =
      "env,observation,setting,x,density_veh_per_km,paper_metric,policy_mean,policy_std,hv_mean,"
      "hv_std,gain_pct,policy_terminated,policy_ew_queue,hv_ew_queue,policy_stalled,hv_stalled,"
      "rollouts\n";
  for (const SweepRow& r : rows) {
    bool q = false;
    const env::Moments pq = east_west_queue(r.policy, &q), hq = east_west_queue(r.hv, nullptr);
    const double gain =
        r.hv.metric.mean != 0 ? 100.0 * (r.policy.metric.mean / r.hv.metric.mean - 1.0) : 0.0;
    csv += fmt::format(
        "{},{},{},{:.4f},{:.3f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.2f},{},{},{},{},{},{}\n",
        r.policy.env, r.policy.observation, r.setting.label, r.setting.x,
        r.policy.density_veh_per_km, r.policy.paper_metric, r.policy.metric.mean,
        r.policy.metric.std, r.hv.metric.mean, r.hv.metric.std, gain, r.policy.terminated,
        q ? fmt::format("{:.2f}", pq.mean) : "", q ? fmt::format("{:.2f}", hq.mean) : "",
        r.policy.stalled, r.hv.stalled, r.policy.rollouts.size());
  }
  return csv;
}

nlohmann::json sweep_json(const std::vector<SweepRow>& rows) {
  nlohmann::json a = nlohmann::json::array();
  for (const SweepRow& r : rows) {
    a.push_back({{"setting", r.setting.label},
                 {"x", r.setting.x},
                 {"policy", to_json(r.policy)},
                 {"all_hv", to_json(r.hv)}});
  }
  return a;
}

}  // namespace mtc::eval

#include "io/network_plot.h"

namespace mtc::eval {

std::string write_time_space_figure(const std::string& dir, const std::string& stem,
                                    const std::string& title, const EvalResult& r,
                                    double warmup_end_s, std::string* warning) {
  io::TimeSpaceSpec spec;
  spec.title = title;
  spec.road_length_m = r.time_space_road_m;
  spec.warmup_end_s = warmup_end_s;
  spec.max_speed_mps = 8.0;
  spec.point_size = 0.35;  // samples every 0.5 s: dots alone would be too faint
  return io::write_time_space(dir, stem, r.time_space, spec, warning);
}

std::string write_final_frame_figure(const std::string& dir, const std::string& stem,
                                     const std::string& title, const EvalResult& r,
                                     std::string* warning) {
  if (!r.final_frame) {
    if (warning) *warning = "no final frame was recorded (the rollout ended early)";
    return "";
  }
  const FinalFrame& f = *r.final_frame;
  return io::write_network_plot(dir, stem, title, f.network, f.params, f.state, warning);
}

}  // namespace mtc::eval

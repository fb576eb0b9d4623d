#include "eval/run_outcome.h"

#include <exception>

namespace mtc::eval {
namespace fs = std::filesystem;

std::vector<SweepRow> sweep_rows_from_json(const nlohmann::json& rows) {
  std::vector<SweepRow> out;
  for (const auto& r : rows) {
    SweepRow row;
    row.setting.label = r.at("setting").get<std::string>();
    row.setting.x = r.at("x").get<double>();
    row.policy = eval_result_from_json(r.at("policy"));
    row.hv = eval_result_from_json(r.at("all_hv"));
    out.push_back(std::move(row));
  }
  return out;
}

std::optional<TrainSummary> read_train_summary(const fs::path& dir) {
  const auto j = read_json_file(dir / "summary.json");
  if (!j) return std::nullopt;
  return TrainSummary{j->value("iterations", int64_t{0}), j->value("env_steps", int64_t{0}),
                      j->value("train_seconds", 0.0), j->value("weights_digest", std::string())};
}

std::optional<EvalResult> read_eval_file(const fs::path& file) {
  const auto j = read_json_file(file);
  if (!j) return std::nullopt;
  try {
    return eval_result_from_json(*j);
  } catch (const std::exception&) {
    return std::nullopt;  // written by an older mtc (a key missing): as if not evaluated
  }
}

std::vector<SweepRow> read_sweep_file(const fs::path& file) {
  const auto j = read_json_file(file);
  if (!j) return {};
  try {
    return sweep_rows_from_json(j->at("rows"));
  } catch (const std::exception&) {
    return {};
  }
}

std::optional<EvalResult> read_transfer_file(const fs::path& dir, bool stochastic) {
  std::optional<EvalResult> r = read_eval_file(dir / "eval_sumo.json");
  if (r && r->stochastic != stochastic) r.reset();
  return r;
}

RunOutcome read_run_outcome(const fs::path& dir, const std::string& env, const std::string& obs,
                            int seed, bool stochastic) {
  RunOutcome r{env,
               obs,
               seed,
               read_train_summary(dir),
               read_eval_file(dir / "eval.json"),
               read_transfer_file(dir, stochastic),
               read_sweep_file(dir / "sweep.json")};
  return r;
}

}  // namespace mtc::eval

#include "rl/run_folder.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/config.h"
#include "io/output_dir.h"
#include "rl/checkpoint_file.h"
#include "rl/ppo.h"

namespace mtc::rl {

namespace fs = std::filesystem;

namespace {

void warn(const std::string& text) { fmt::print(stderr, "mtc: warning: {}\n", text); }

// selected_by: the metric the evaluations rank by (train.select_by resolved).
std::string best_json_text(int64_t iteration, double eval, const std::string& selected_by) {
  return nlohmann::json{
             {"iteration", iteration}, {"eval_metric_mean", eval}, {"selected_by", selected_by}}
             .dump(2) +
         "\n";
}

// A checkpoint from before format 2 keeps its best evaluation in best.json only.
void read_legacy_best(const RunFiles& f, CheckpointMeta& m) {
  if (!fs::exists(f.best_json)) return;
  try {
    const auto j = nlohmann::json::parse(io::read_file(f.best_json, "best.json"));
    m.best_eval = j.at("eval_metric_mean").get<double>();
    m.best_iteration = j.at("iteration").get<int64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("cannot read '" + f.best_json + "' (" + e.what() +
                             "): restore it, or delete best.json and best.pt to select anew");
  }
}

// best.pt must hold the checkpoint's best iteration: a kill after checkpoint.pt and before
// best.pt (or best.json) landed is repaired here, as that iteration is checkpoint.pt itself.
void reconcile_best(const RunFiles& f, const CheckpointMeta& m, const std::string& selected_by) {
  if (m.legacy || m.best_iteration == 0) return;
  int64_t have = -1;  // best.pt's iteration; -1 missing or damaged, -2 from before format 2
  try {
    if (fs::exists(f.best)) {
      const CheckpointFile b = read_checkpoint_file(f.best);
      have = b.legacy ? -2 : b.header.iteration;
    }
  } catch (const std::exception&) {
  }
  if (have != m.best_iteration && m.best_iteration == m.iteration) {
    io::write_file_atomic(f.best, io::read_file(f.ckpt, "checkpoint"), "best checkpoint");
    have = m.best_iteration;
  }
  if (have != m.best_iteration) {
    if (have != -2)
      warn(fmt::format("'{}' is not iteration {}, the run's best (left as it is)", f.best,
                       m.best_iteration));
    return;
  }
  const std::string text = best_json_text(m.best_iteration, m.best_eval, selected_by);
  std::string old;
  try {
    old = io::read_file(f.best_json, "best.json");
  } catch (const std::exception&) {
  }
  if (old != text) io::write_file_atomic(f.best_json, text, "best.json");
}

}  // namespace

// The folder exists and is locked before anything in it is read.
std::unique_ptr<io::RunLock> lock_folder(const TrainOptions& opt, const RunFiles& f) {
  if (opt.resume) {
    if (!fs::is_directory(f.dir) || !fs::exists(f.config)) {
      throw std::runtime_error("cannot resume: '" + f.dir +
                               "' has no config.yaml (not a run folder)");
    }
  } else {
    io::ensure_writable_dir(f.dir);
  }
  return std::make_unique<io::RunLock>(f.dir);
}

// The config this run uses. A new run must not land on another run's checkpoint; a resume
// runs with the folder's config, only train.iterations may differ.
RunConfig resolve_config(const RunConfig& cfg, const TrainOptions& opt, const RunFiles& f) {
  if (!opt.resume) {
    if (fs::exists(f.ckpt)) {
      throw std::runtime_error(
          "'" + f.dir +
          "' already holds a run: pass --resume to continue it, or choose another --out");
    }
    return cfg;
  }
  const RunConfig stored = load_run_config(f.config);
  RunConfig asked = stored;
  if (opt.resume_config) {
    asked = opt.resume_config(stored);
  } else {
    asked.train.iterations = std::max(stored.train.iterations, cfg.train.iterations);
  }
  const io::YamlDifference d =
      io::first_yaml_difference(to_yaml(stored), to_yaml(asked), {"train.iterations"});
  if (!d.key.empty()) {
    throw std::invalid_argument("a resumed run keeps its config: " + d.key + " is " + d.a + " in " +
                                f.config + ", not " + d.b);
  }
  return asked;
}

StartState read_start_state(const RunFiles& f, const RunConfig& cfg, const TrainOptions& opt,
                            Ppo& ppo, const CheckpointHeader& identity) {
  StartState st;
  if (!opt.resume || !fs::exists(f.ckpt)) return st;
  st.meta = load_checkpoint(f.ckpt, ppo, &identity);
  if (st.meta.legacy) read_legacy_best(f, st.meta);
  if (cfg.train.iterations < st.meta.iteration) {
    throw std::invalid_argument(
        fmt::format("'{}' has done {} iterations, more than the {} asked (--iterations)", f.dir,
                    st.meta.iteration, cfg.train.iterations));
  }
  if (fs::exists(f.progress)) {
    st.progress = keep_progress_rows(io::read_file(f.progress, "progress log"), st.meta.iteration);
  }
  return st;
}

// The first writes of a session, once every check has passed.
void commit_start(const RunFiles& f, const RunConfig& cfg, const StartState& st,
                  const std::string& selected_by) {
  io::write_file_atomic(f.config, to_yaml(cfg), "run config");
  if (st.progress.dropped > 0) {
    warn(fmt::format("{}: dropped {} line(s) that are not rows of iterations 1..{}", f.progress,
                     st.progress.dropped, st.meta.iteration));
  }
  std::string old;
  if (fs::exists(f.progress)) old = io::read_file(f.progress, "progress log");
  if (old != st.progress.text) io::write_file_atomic(f.progress, st.progress.text, "progress log");
  reconcile_best(f, st.meta, selected_by);
}

void save_best(const RunFiles& f, const std::string& checkpoint_bytes, int64_t iteration,
               double eval, const std::string& selected_by) {
  io::write_file_atomic(f.best, checkpoint_bytes, "best checkpoint");
  io::write_file_atomic(f.best_json, best_json_text(iteration, eval, selected_by), "best.json");
}

std::string kept_checkpoint_name(int64_t iteration) {
  return fmt::format("checkpoints/it{:04d}.pt", iteration);
}

void save_kept_checkpoint(const RunFiles& f, const std::string& checkpoint_bytes,
                          int64_t iteration) {
  fs::create_directories(fs::path(f.dir) / "checkpoints");
  io::write_file_atomic((fs::path(f.dir) / kept_checkpoint_name(iteration)).string(),
                        checkpoint_bytes, "kept checkpoint");
}

}  // namespace mtc::rl

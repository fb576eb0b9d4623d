#pragma once
// A run folder (docs/reliability.md): its files, and the rules that keep them consistent
// whatever kills the trainer when: every check (lock, config, checkpoint header and
// checksum, best.json) comes before the first write; checkpoint.pt is the last complete
// iteration; best.pt and best.json follow it and are repaired on resume.
#include <cstdint>
#include <memory>
#include <string>

#include "io/run_lock.h"
#include "rl/checkpoint.h"
#include "rl/progress_log.h"
#include "rl/trainer.h"

namespace mtc::rl {

class Ppo;

struct RunFiles {
  explicit RunFiles(const std::string& d)
      : dir(d),
        config(d + "/config.yaml"),
        ckpt(d + "/checkpoint.pt"),
        progress(d + "/progress.csv"),
        best(d + "/best.pt"),
        best_json(d + "/best.json") {}
  std::string dir, config, ckpt, progress, best, best_json;
};

// The folder exists and is locked before anything in it is read.
std::unique_ptr<io::RunLock> lock_folder(const TrainOptions& opt, const RunFiles& f);

// The config this run uses. A new run must not land on another run's checkpoint; a resume
// runs with the folder's config, only train.iterations may differ.
RunConfig resolve_config(const RunConfig& cfg, const TrainOptions& opt, const RunFiles& f);

// What a resume finds, read and checked before anything is written.
struct StartState {
  CheckpointMeta meta;
  KeptProgress progress{progress_csv_header(), 0};
};
StartState read_start_state(const RunFiles& f, const RunConfig& cfg, const TrainOptions& opt,
                            Ppo& ppo, const CheckpointHeader& identity);

// The first writes of a session, once every check has passed: config.yaml, progress.csv
// without rows past the checkpoint, best.pt / best.json repaired. selected_by: the metric
// the evaluations rank by (train.select_by resolved).
void commit_start(const RunFiles& f, const RunConfig& cfg, const StartState& st,
                  const std::string& selected_by);

// best.pt (the checkpoint's bytes) and best.json of a new best iteration.
void save_best(const RunFiles& f, const std::string& checkpoint_bytes, int64_t iteration,
               double eval, const std::string& selected_by);
// train.keep_eval_checkpoints: an evaluated iteration's checkpoint, kept under its number
// ("checkpoints/it0004.pt", relative to the run folder).
std::string kept_checkpoint_name(int64_t iteration);
void save_kept_checkpoint(const RunFiles& f, const std::string& checkpoint_bytes,
                          int64_t iteration);

}  // namespace mtc::rl

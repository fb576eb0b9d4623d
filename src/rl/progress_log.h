#pragma once
// progress.csv: one row per iteration. A kill between a row and its checkpoint leaves a row
// that the resumed run redoes, and a hand-edited or half-written file may hold anything; on
// resume only the rows of iterations 1..last, in order and complete, are kept.
#include <cmath>
#include <cstdint>
#include <string>

namespace mtc::rl {

struct IterationLog {
  int64_t iteration = 0, env_steps = 0, episodes = 0;
  double reward_mean = 0.0, metric_mean = 0.0;  // over episodes finished this iteration
  double kl = 0.0, kl_coeff = 0.0, entropy = 0.0;
  double policy_loss = 0.0, vf_loss = 0.0, total_loss = 0.0;
  double eval_metric = NAN;  // deterministic evaluation (iterations divisible by eval_every)
  double rollout_s = 0.0, update_s = 0.0, samples_per_s = 0.0, wall_s = 0.0;
  int64_t sgd_steps = 0;   // optimizer steps this iteration (fewer when train.kl_stop ended it)
  double lr = 0.0;         // Adam's learning rate this iteration (train.lr_schedule)
  double grad_norm = 0.0;  // largest minibatch gradient norm (measured with train.grad_clip)
};

// The CSV header of progress.csv.
const char* progress_csv_header();
// One row, newline-terminated.
std::string progress_csv_row(const IterationLog& l);

struct KeptProgress {
  std::string text;     // the header and the rows of iterations 1..last that are intact
  int64_t dropped = 0;  // lines that were not (garbage, a row beyond `last`, a half row)
};
// What progress.csv `text` keeps for a run resumed after iteration `last`.
KeptProgress keep_progress_rows(const std::string& text, int64_t last);

}  // namespace mtc::rl

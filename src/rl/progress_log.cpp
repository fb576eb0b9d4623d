#include "rl/progress_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace mtc::rl {

const char* progress_csv_header() {
  return "iteration,env_steps,episodes,episode_reward_mean,paper_metric_mean,kl,kl_coeff,entropy,"
         "policy_loss,vf_loss,total_loss,eval_metric_mean,rollout_s,update_s,samples_per_s,wall_"
         "s,sgd_steps,lr,grad_norm_max\n";
}

std::string progress_csv_row(const IterationLog& l) {
  const std::string eval = std::isnan(l.eval_metric) ? "" : fmt::format("{:.6g}", l.eval_metric);
  return fmt::format(
      "{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.3f},{:.3f},"
      "{:.1f},{:.1f},{},{:.6g},{:.6g}\n",
      l.iteration, l.env_steps, l.episodes, l.reward_mean, l.metric_mean, l.kl, l.kl_coeff,
      l.entropy, l.policy_loss, l.vf_loss, l.total_loss, eval, l.rollout_s, l.update_s,
      l.samples_per_s, l.wall_s, l.sgd_steps, l.lr, l.grad_norm);
}

namespace {

// The iteration number a row starts with, or -1 when the line is not a whole row.
int64_t row_iteration(const std::string& line, size_t columns) {
  if (static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1 != columns) return -1;
  const size_t comma = line.find(',');
  if (comma == 0 || line.find_first_not_of("0123456789") != comma) return -1;
  return std::atoll(line.c_str());
}

}  // namespace

KeptProgress keep_progress_rows(const std::string& text, int64_t last) {
  const std::string header = progress_csv_header();
  const size_t columns = static_cast<size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  KeptProgress k{header, 0};
  std::istringstream in(text);
  std::string line;
  int64_t next = 1;
  bool first = true;
  while (std::getline(in, line)) {
    if (first && line + "\n" == header) {
      first = false;
      continue;
    }
    first = false;
    // A row counts only in sequence: a duplicate or a gap means the lines are not this run's.
    if (in.eof() || row_iteration(line, columns) != next || next > last) {
      ++k.dropped;  // (in.eof(): the last line had no newline: a write cut short)
      continue;
    }
    k.text += line + "\n";
    ++next;
  }
  return k;
}

}  // namespace mtc::rl

#include "rl/train_log.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace mtc::rl {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const auto t = static_cast<int64_t>(s);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, t / 60 % 60);
  return fmt::format("{}m{:02}s", t / 60, t % 60);
}

}  // namespace

TrainLog::TrainLog(const std::string& dir, const std::string& progress_csv, bool write_files,
                   bool show)
    : show_(show), tty_(isatty(fileno(stderr))) {
  if (!write_files) return;
  events_ = std::make_unique<io::EventWriter>(dir, now_s());
  progress_ = std::make_unique<io::AppendFile>(progress_csv, "progress log");
}

void TrainLog::record(const IterationLog& l) {
  if (!progress_) return;
  progress_->append(progress_csv_row(l));
  events_->add_scalars(l.iteration, now_s(),
                       {{"episode_reward_mean", static_cast<float>(l.reward_mean)},
                        {"paper_metric_mean", static_cast<float>(l.metric_mean)},
                        {"kl", static_cast<float>(l.kl)},
                        {"kl_coeff", static_cast<float>(l.kl_coeff)},
                        {"entropy", static_cast<float>(l.entropy)},
                        {"policy_loss", static_cast<float>(l.policy_loss)},
                        {"vf_loss", static_cast<float>(l.vf_loss)},
                        {"total_loss", static_cast<float>(l.total_loss)},
                        {"samples_per_s", static_cast<float>(l.samples_per_s)}});
  if (!std::isnan(l.eval_metric)) {
    events_->add_scalars(l.iteration, now_s(),
                         {{"eval_metric_mean", static_cast<float>(l.eval_metric)}});
  }
  events_->flush();
}

void TrainLog::show(const IterationLog& l, int64_t total, double eta_s) {
  if (!show_) return;
  const int width = 24;
  const int filled = static_cast<int>(width * l.iteration / std::max<int64_t>(total, 1));
  const std::string bar = std::string(filled, '=') + std::string(width - filled, ' ');
  const std::string eval =
      std::isnan(l.eval_metric) ? "" : fmt::format(" eval {:.4g}", l.eval_metric);
  const std::string text = fmt::format(
      "it {}/{} {:.0f} samples/s reward {:.4g} metric {:.4g}{} kl {:.3g} ETA {}", l.iteration,
      total, l.samples_per_s, l.reward_mean, l.metric_mean, eval, l.kl, duration(eta_s));
  if (tty_) {
    fmt::print(stderr, "\r\033[K[{}] {}", bar, text);
  } else {
    fmt::print(stderr, "train: {}\n", text);
  }
  shown_ = true;
}

void TrainLog::end() {
  if (show_ && tty_ && shown_) fmt::print(stderr, "\n");
}

}  // namespace mtc::rl

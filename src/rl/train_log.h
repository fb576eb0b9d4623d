#pragma once
// What a training run reports after each iteration, in one place: a progress.csv row
// (rl/progress_log.h), TensorBoard scalars (events.out.tfevents.*, io/tfrecord.h), and the
// progress bar on a terminal or one "train: ..." line per iteration otherwise (stderr).
#include <cstdint>
#include <memory>
#include <string>

#include "io/atomic_file.h"
#include "io/tfrecord.h"
#include "rl/progress_log.h"

namespace mtc::rl {

class TrainLog {
 public:
  // write_files: the run's writer (rank 0) appends to progress_csv and writes events into
  // dir; show: the progress display on stderr.
  TrainLog(const std::string& dir, const std::string& progress_csv, bool write_files, bool show);
  // The iteration's CSV row and scalars, flushed (before its checkpoint: see the trainer).
  void record(const IterationLog& l);
  // The display after iteration l of total, eta_s seconds left.
  void show(const IterationLog& l, int64_t total, double eta_s);
  // Ends the bar's line on a terminal.
  void end();

 private:
  std::unique_ptr<io::EventWriter> events_;
  std::unique_ptr<io::AppendFile> progress_;
  bool show_ = false, tty_ = false, shown_ = false;
};

}  // namespace mtc::rl

#include "rl/teacher.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "rl/checkpoint.h"
#include "rl/rule_teacher.h"

namespace mtc::rl {
namespace fs = std::filesystem;

namespace {

// The teacher's config, checked against what distillation needs of it.
RunConfig teacher_config(const std::string& dir, const RunConfig& student) {
  const std::string path = dir + "/config.yaml";
  if (!fs::is_regular_file(path)) {
    throw std::invalid_argument(fmt::format(
        "train.teacher_run '{}' is not a run folder (no config.yaml): train a precise run "
        "first, e.g. mtc train {} --obs precise --out DIR",
        dir, student.env.env));
  }
  RunConfig t = load_run_config(path, student.env.env);
  if (t.env.observation != "precise") {
    throw std::invalid_argument(
        fmt::format("train.teacher_run '{}' observes '{}': the teacher must be a precise run", dir,
                    t.env.observation));
  }
  // The teacher's normalised actions mean the student's only under the same action.
  if (t.env.action_kind != student.env.action_kind ||
      t.env.action_range[0] != student.env.action_range[0] ||
      t.env.action_range[1] != student.env.action_range[1]) {
    throw std::invalid_argument(fmt::format(
        "train.teacher_run '{}' acts with {} in [{}, {}], this run with {} in [{}, {}]", dir,
        t.env.action_kind, t.env.action_range[0], t.env.action_range[1], student.env.action_kind,
        student.env.action_range[0], student.env.action_range[1]));
  }
  return t;
}

}  // namespace

Teacher::Teacher(const std::string& run_dir, const RunConfig& student, int64_t vector_dim,
                 int64_t action_dim) {
  const RunConfig t = teacher_config(run_dir, student);
  checkpoint_ = run_dir + "/best.pt";
  if (!fs::is_regular_file(checkpoint_)) checkpoint_ = run_dir + "/checkpoint.pt";
  if (!fs::is_regular_file(checkpoint_)) {
    throw std::invalid_argument(
        fmt::format("train.teacher_run '{}' has no best.pt or checkpoint.pt", run_dir));
  }
  model_ = make_actor_critic(net_spec(t, 0, vector_dim), action_dim, 0);
  load_weights(checkpoint_, model_);  // throws where the network does not fit these envs
  model_->eval();
  clip_means_ = student.train.teacher_clip_means;
}

void Teacher::label(SampleBatch& b) {
  torch::InferenceMode guard;
  const int64_t n = b.size(), a = b.action_dim;
  if (b.vector_dim == 0) throw std::logic_error("Teacher::label: the batch holds no precise state");
  b.teacher_dist.resize(static_cast<size_t>(n * 2 * a));
  constexpr int64_t kChunk = 4096;  // rows per forward pass: bounded memory for any batch
  for (int64_t at = 0; at < n; at += kChunk) {
    const int64_t m = std::min(kChunk, n - at);
    auto x =
        torch::from_blob(b.vectors.data() + at * b.vector_dim, {m, b.vector_dim}, torch::kFloat32);
    auto [mean, log_std] = model_->policy(x);
    if (clip_means_) mean = torch::clamp(mean, -1.0, 1.0);
    auto both = torch::cat({mean.to(torch::kFloat32), log_std.to(torch::kFloat32)}, 1).contiguous();
    std::copy_n(both.data_ptr<float>(), m * 2 * a, b.teacher_dist.data() + at * 2 * a);
  }
}

std::unique_ptr<DistillationTeacher> make_teacher(const RunConfig& cfg, int64_t vector_dim,
                                                  int64_t action_dim) {
  if (cfg.train.teacher_rule == "crossing_yield") {
    return std::make_unique<CrossingYieldTeacher>(cfg, vector_dim, action_dim);
  }
  if (!cfg.train.teacher_run.empty()) {
    return std::make_unique<Teacher>(cfg.train.teacher_run, cfg, vector_dim, action_dim);
  }
  return nullptr;
}

}  // namespace mtc::rl

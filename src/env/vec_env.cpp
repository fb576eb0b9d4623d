#include "env/vec_env.h"

#include <algorithm>

#include "sim/splitmix.h"

namespace mtc::env {
namespace {

uint64_t env_seed(uint64_t seed, int32_t i) {
  return sim::splitmix64_finalize(seed * sim::kGoldenGamma + static_cast<uint64_t>(i) + 1);
}

}  // namespace

VecEnv::VecEnv(const EnvConfig& config, int32_t num_envs, uint64_t seed, int32_t threads,
               int32_t first_index)
    : first_index_(first_index) {
  if (num_envs < 1) throw std::invalid_argument("VecEnv needs at least one environment");
  envs_.reserve(num_envs);
  for (int32_t i = 0; i < num_envs; ++i)
    envs_.emplace_back(config, env_seed(seed, first_index + i));
  start_threads(threads);
}

VecEnv::VecEnv(const EnvConfig& config, const std::vector<uint64_t>& env_seeds, int32_t threads) {
  if (env_seeds.empty()) throw std::invalid_argument("VecEnv needs at least one environment");
  envs_.reserve(env_seeds.size());
  for (uint64_t s : env_seeds) envs_.emplace_back(config, s);
  start_threads(threads);
}

void VecEnv::start_threads(int32_t threads) {
  const int32_t num_envs = size();
  returns_.assign(num_envs, 0.0);
  reset_pending_.assign(num_envs, 0);
  finished_.resize(num_envs);
  const int32_t n_threads = std::clamp(threads, 1, num_envs);
  // The calling thread does the work itself when there is one thread.
  // n_threads is passed in: a worker may start before threads_ holds all of its siblings.
  for (int32_t t = 1; t < n_threads; ++t)
    threads_.emplace_back(&VecEnv::worker, this, t, n_threads);
}

VecEnv::~VecEnv() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    ++generation_;
  }
  start_cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void VecEnv::do_env(int32_t i, int job) {
  Env& e = envs_[i];
  uint8_t* image =
      batch_.images ? batch_.images + static_cast<size_t>(i) * e.image_bytes() : nullptr;
  float* vec = batch_.vectors ? batch_.vectors + static_cast<size_t>(i) * e.vector_dim() : nullptr;
  if (job == 0 || reset_pending_[i]) {
    // A reset, or the step after a next-step auto-reset's end of episode: the actions are
    // ignored and the step reports the new episode's first observation with reward 0.
    e.reset(image, vec);
    returns_[i] = 0.0;
    reset_pending_[i] = 0;
    if (job == 1) {
      if (batch_.rewards) batch_.rewards[i] = 0.0f;
      if (batch_.terminated) batch_.terminated[i] = 0;
      if (batch_.truncated) batch_.truncated[i] = 0;
    }
    return;
  }
  const StepResult r = e.step(actions_ + static_cast<size_t>(i) * e.num_slots(), image, vec);
  returns_[i] += r.reward;
  if (batch_.rewards) batch_.rewards[i] = r.reward;
  if (batch_.terminated) batch_.terminated[i] = r.terminated;
  if (batch_.truncated) batch_.truncated[i] = r.truncated;
  if (r.terminated || r.truncated) {
    FinishedEpisode f;
    f.env = first_index_ + i;
    f.episode = e.episodes_started() - 1;
    f.episode_return = returns_[i];
    f.length = e.rl_step();
    f.terminated = r.terminated;
    f.nonfinite_actions = r.nonfinite_actions;
    f.metrics = e.metrics();
    finished_[i].push_back(std::move(f));
    if (autoreset_ == Autoreset::kNextStep) {
      reset_pending_[i] = 1;  // the slot keeps the final observation
      return;
    }
    e.reset(image, vec);  // auto-reset: the slot now holds the next episode's first observation
    returns_[i] = 0.0;
  }
}

void VecEnv::set_next_episode(int64_t episode) {
  for (Env& e : envs_) e.set_next_episode(episode);
  for (auto& f : finished_) f.clear();
}

void VecEnv::worker(int32_t index, int32_t n_threads) {
  uint64_t seen = 0;
  for (;;) {
    int job = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return generation_ != seen; });
      seen = generation_;
      if (stop_) return;
      job = job_;
    }
    // Static partition: env i belongs to thread i % n_threads (results do not depend on it).
    for (int32_t i = index; i < size(); i += n_threads) do_env(i, job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }
}

void VecEnv::run_parallel(int job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    pending_ = static_cast<int32_t>(threads_.size());
    ++generation_;
  }
  start_cv_.notify_all();
  const int32_t n_threads = static_cast<int32_t>(threads_.size()) + 1;
  for (int32_t i = 0; i < size(); i += n_threads) do_env(i, job);
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return pending_ == 0; });
}

void VecEnv::reset(const Batch& out) {
  batch_ = out;
  run_parallel(0);
}

void VecEnv::step(const float* actions, const Batch& out) {
  batch_ = out;
  actions_ = actions;
  run_parallel(1);
}

std::vector<FinishedEpisode> VecEnv::take_finished() {
  std::vector<FinishedEpisode> all;
  for (auto& f : finished_) {
    for (auto& e : f) all.push_back(std::move(e));
    f.clear();
  }
  return all;
}

}  // namespace mtc::env

#pragma once
// N environments stepped on a thread pool, EnvPool style: the caller owns preallocated
// batch buffers and the environments write straight into their slots. Each environment has
// its own seed stream (derived from the VecEnv seed and its index), so results are
// bit-identical whatever the thread count. Auto-reset: when an episode ends, its finished
// episode's metrics are queued for take_finished() and the env starts its next episode,
// either within the same step (the trainer's mode: the observation slot already holds the
// next episode's first observation) or at the next step (Gymnasium 1.x's default: the slot
// keeps the final observation, and the next step() resets that env instead of stepping it).
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "env/environment.h"

namespace mtc::env {

struct Batch {
  uint8_t* images = nullptr;      // [N, C, 84, 84] for image observations
  float* vectors = nullptr;       // [N, D] for precise / position observations
  float* rewards = nullptr;       // [N]
  uint8_t* terminated = nullptr;  // [N]
  uint8_t* truncated = nullptr;   // [N]
};

enum class Autoreset {
  kSameStep,  // done at step t: the step's observation is the next episode's first
  kNextStep,  // done at step t: the final observation; step t + 1 resets (reward 0, no flags)
};

struct FinishedEpisode {
  int32_t env = 0;
  int64_t episode = 0;  // that env's episode counter
  double episode_return = 0.0;
  int32_t length = 0;  // RL steps
  bool terminated = false;
  int32_t nonfinite_actions = 0;
  EpisodeMetrics metrics;
};

class VecEnv {
 public:
  // first_index: the index of this VecEnv's first env in a larger set split across
  // processes (its seed stream and FinishedEpisode::env are those of that index).
  VecEnv(const EnvConfig& config, int32_t num_envs, uint64_t seed, int32_t threads,
         int32_t first_index = 0);
  // One env per seed, env i seeded with env_seeds[i] exactly (evaluation picks its seeds).
  VecEnv(const EnvConfig& config, const std::vector<uint64_t>& env_seeds, int32_t threads);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int32_t size() const { return static_cast<int32_t>(envs_.size()); }
  const Env& env(int32_t i) const { return envs_[i]; }
  // Replaces env i's engine (takes effect at its next reset; see Env::set_engine).
  void set_engine(int32_t i, std::unique_ptr<Engine> engine) {
    envs_[i].set_engine(std::move(engine));
  }
  int32_t num_slots() const { return envs_[0].num_slots(); }
  bool image_observation() const { return envs_[0].image_observation(); }
  int32_t image_bytes() const { return envs_[0].image_bytes(); }
  int32_t vector_dim() const { return envs_[0].vector_dim(); }

  // Takes effect from the next step; reset() clears pending next-step resets.
  void set_autoreset(Autoreset mode) { autoreset_ = mode; }
  Autoreset autoreset() const { return autoreset_; }

  void reset(const Batch& out);
  // The episode every env's next reset() starts; finished-episode queues are cleared.
  void set_next_episode(int64_t episode);
  // actions: [N, num_slots]
  void step(const float* actions, const Batch& out);
  // Episodes finished since the last call, in env order (deterministic).
  std::vector<FinishedEpisode> take_finished();

 private:
  void start_threads(int32_t threads);
  void run_parallel(int job);  // job 0: reset, 1: step
  void worker(int32_t index, int32_t n_threads);
  void do_env(int32_t i, int job);

  std::vector<Env> envs_;
  int32_t first_index_ = 0;
  std::vector<double> returns_;
  Autoreset autoreset_ = Autoreset::kSameStep;
  std::vector<uint8_t> reset_pending_;  // (N) kNextStep: the env's episode ended last step
  std::vector<std::vector<FinishedEpisode>> finished_;  // per env
  const float* actions_ = nullptr;
  Batch batch_;
  int job_ = 0;

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  uint64_t generation_ = 0;
  int32_t pending_ = 0;
  bool stop_ = false;
};

}  // namespace mtc::env

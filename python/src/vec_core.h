#pragma once
// The C++ side of the Python API: a VecEnv with its caller-owned batch buffers, allocated
// once, so the Python package can hand out NumPy views of them (no copy, no allocation per
// step). Plain C++ (no pybind11 here): module.cpp binds it.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "env/config.h"
#include "env/episode_view.h"
#include "env/precise_obs.h"
#include "env/vec_env.h"

namespace mtc::python {

// The environment's config: the file (configs/<env>.yaml when `path` is empty), then the
// observation kind (when not empty), then the overrides ("key=value", labelled "overrides"
// in errors). Throws io::ConfigError / std::invalid_argument as the CLI's loader does.
env::EnvConfig make_config(const std::string& env_name, const std::string& observation,
                           const std::string& path, const std::vector<std::string>& overrides);

class VecCore {
 public:
  VecCore(env::EnvConfig config, int32_t num_envs, int32_t threads, uint64_t seed,
          env::Autoreset mode);
  VecCore(const VecCore&) = delete;
  VecCore& operator=(const VecCore&) = delete;

  // A new seed: the environments start over from episode 0 of their new seed streams.
  void reseed(uint64_t seed);
  void reset();
  void set_next_episode(int64_t episode);
  // actions: [num_envs, num_slots]. Throws std::runtime_error when another thread is
  // inside reset or step of the same core (the buffers would be written twice at once).
  void step(const float* actions);
  // `steps` steps with the same actions, holding the core for all of them (the benchmark's
  // C++ loop).
  void step_repeated(const float* actions, int64_t steps);
  std::vector<env::FinishedEpisode> take_finished();

  const env::EnvConfig& config() const { return cfg_; }
  int32_t num_envs() const { return num_envs_; }
  int32_t threads() const { return threads_; }
  int32_t num_slots() const { return vec_->num_slots(); }
  bool image() const { return vec_->image_observation(); }
  int32_t image_channels() const { return vec_->env(0).image_channels(); }
  int32_t vector_dim() const { return vec_->vector_dim(); }
  const env::Env& env(int32_t i) const { return vec_->env(i); }
  const std::string& paper_metric() const { return vec_->env(0).scenario().paper_metric; }

  uint8_t* images() { return images_.data(); }  // [N, C, 84, 84]
  float* vectors() { return vectors_.data(); }  // [N, D]
  float* rewards() { return rewards_.data(); }  // [N]
  uint8_t* terminated() { return terminated_.data(); }
  uint8_t* truncated() { return truncated_.data(); }

  // Floats of the precise observation that belong to each slot (the merge's per-RV
  // neighbours: slot k owns [k d, (k + 1) d)), or 0 when the vector describes the network.
  int32_t slot_vector_dim() const;
  // Bounds of one env's precise observation (vector_dim floats each).
  void precise_bounds(float* lo, float* hi) const;
  // Per slot of env i, the name of the RV it holds ("<type>_<serial>", as FLOW and SUMO
  // name vehicles; unique within an episode), or "" for an empty slot.
  std::vector<std::string> slot_agents(int32_t i) const;
  // Every name slot_agents can return in one episode: per RV type, serials below the
  // initial vehicles of that type plus every vehicle its flows are due to insert by the
  // end of the episode.
  std::vector<std::string> possible_agents() const;
  // Env i's picture (the network with the observation windows, its views beside when the
  // observation is an image), gray, height x width.
  std::vector<uint8_t> render(int32_t i, int32_t& height, int32_t& width);

 private:
  env::Batch batch();
  env::EnvConfig cfg_;
  int32_t num_envs_, threads_;
  env::Autoreset mode_;
  std::unique_ptr<env::VecEnv> vec_;
  std::vector<uint8_t> images_;
  std::vector<float> vectors_, rewards_;
  std::vector<uint8_t> terminated_, truncated_;
  std::vector<std::unique_ptr<env::EpisodeView>> views_;  // per env, made on first render
  std::mutex busy_;
};

}  // namespace mtc::python

#include "python/src/vec_core.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "sim/demand.h"

namespace mtc::python {
namespace {

constexpr int32_t kOverviewPx = 336;  // side of the whole-network picture

}  // namespace

env::EnvConfig make_config(const std::string& env_name, const std::string& observation,
                           const std::string& path, const std::vector<std::string>& overrides) {
  const std::string file = path.empty() ? env::default_config_path(env_name) : path;
  env::EnvConfig c;
  if (path.empty() && !std::filesystem::exists(file)) {
    c = env::default_config(env_name);  // no configs/ folder: the same defaults
  } else {
    c = env::load_config(file, env_name);
  }
  if (!observation.empty()) env::apply_overrides(c, {"observation.kind=" + observation}, "obs");
  env::apply_overrides(c, overrides, "overrides");
  return c;
}

VecCore::VecCore(env::EnvConfig config, int32_t num_envs, int32_t threads, uint64_t seed,
                 env::Autoreset mode)
    : cfg_(std::move(config)), num_envs_(num_envs), threads_(threads), mode_(mode) {
  if (num_envs < 1) throw std::invalid_argument("num_envs must be at least 1");
  if (threads < 1) throw std::invalid_argument("threads must be at least 1");
  reseed(seed);
  const size_t n = static_cast<size_t>(num_envs);
  // Sized once: the Python views point into these for the core's whole life.
  images_.assign(image() ? n * vec_->image_bytes() : 0, 0);
  vectors_.assign(image() ? 0 : n * vector_dim(), 0.0f);
  rewards_.assign(n, 0.0f);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  views_.resize(n);
}

void VecCore::reseed(uint64_t seed) {
  std::lock_guard<std::mutex> lock(busy_);
  vec_ = std::make_unique<env::VecEnv>(cfg_, num_envs_, seed, threads_);
  vec_->set_autoreset(mode_);
}

env::Batch VecCore::batch() {
  return {images_.empty() ? nullptr : images_.data(), vectors_.empty() ? nullptr : vectors_.data(),
          rewards_.data(), terminated_.data(), truncated_.data()};
}

void VecCore::reset() {
  std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
  if (!lock) throw std::runtime_error("reset() while another thread steps this environment");
  vec_->reset(batch());
  std::fill(rewards_.begin(), rewards_.end(), 0.0f);
  std::fill(terminated_.begin(), terminated_.end(), uint8_t{0});
  std::fill(truncated_.begin(), truncated_.end(), uint8_t{0});
}

void VecCore::set_next_episode(int64_t episode) {
  if (episode < 0) throw std::invalid_argument("the episode number must be non-negative");
  vec_->set_next_episode(episode);
}

void VecCore::step(const float* actions) {
  std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
  if (!lock) throw std::runtime_error("step() while another thread steps this environment");
  vec_->step(actions, batch());
}

void VecCore::step_repeated(const float* actions, int64_t steps) {
  std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
  if (!lock) throw std::runtime_error("step() while another thread steps this environment");
  const env::Batch b = batch();
  for (int64_t t = 0; t < steps; ++t) vec_->step(actions, b);
}

std::vector<env::FinishedEpisode> VecCore::take_finished() { return vec_->take_finished(); }

int32_t VecCore::slot_vector_dim() const {
  const env::PreciseKind kind = env::precise_kind(cfg_);
  if (image() || (kind != env::PreciseKind::kSlotNeighbours && kind != env::PreciseKind::kMergeEgo))
    return 0;
  return vector_dim() / num_slots();
}

void VecCore::precise_bounds(float* lo, float* hi) const {
  const env::Env& e = vec_->env(0);
  env::precise_bounds(env::precise_kind(cfg_), cfg_, e.scenario(), lo, hi);
}

std::vector<std::string> VecCore::slot_agents(int32_t i) const {
  const env::Env& e = vec_->env(i);
  const sim::State& s = e.state();
  const auto& types = e.scenario().params.types;
  std::vector<std::string> names(static_cast<size_t>(e.num_slots()));
  for (int32_t k = 0; k < e.num_slots(); ++k) {
    const int32_t id = e.slots().vehicle(k);
    if (id >= 0) names[k] = types[s.type[id]].name + "_" + std::to_string(s.serial[id]);
  }
  return names;
}

std::vector<std::string> VecCore::possible_agents() const {
  const scenarios::Scenario& sc = vec_->env(0).scenario();
  const sim::State& s0 = sc.initial;
  const auto& types = sc.params.types;
  std::vector<uint8_t> has_rv(types.size(), 0);
  std::vector<int64_t> count(types.size(), 0);
  for (int32_t id = 0; id < s0.capacity(); ++id) {
    if (!s0.active[id]) continue;
    ++count[s0.type[id]];
    has_rv[s0.type[id]] |= s0.is_rv[id];
  }
  // One step past the episode's end, in case of rounding in due_count.
  const double end_s = (cfg_.warmup_steps + cfg_.horizon_steps + 1) * cfg_.dt_s;
  for (const sim::Flow& f : sc.params.demand.flows) {
    count[f.type] += sim::due_count(f, end_s);
    has_rv[f.type] |= f.is_rv;
  }
  std::vector<std::string> names;
  if (cfg_.all_hv) return names;
  for (size_t t = 0; t < types.size(); ++t) {
    if (!has_rv[t]) continue;
    for (int64_t k = 0; k < count[t]; ++k) names.push_back(types[t].name + "_" + std::to_string(k));
  }
  return names;
}

std::vector<uint8_t> VecCore::render(int32_t i, int32_t& height, int32_t& width) {
  std::lock_guard<std::mutex> lock(busy_);
  const env::Env& e = vec_->env(i);
  if (!views_[i]) views_[i] = std::make_unique<env::EpisodeView>(e, kOverviewPx);
  env::EpisodeView& v = *views_[i];
  std::vector<uint8_t> canvas(static_cast<size_t>(v.width()) * v.height());
  if (image()) {
    v.compose(e, images_.data() + static_cast<size_t>(i) * vec_->image_bytes(), canvas.data());
    height = v.height(), width = v.width();
    return canvas;
  }
  // A vector observation has no picture: the network alone (the canvas's left square).
  const std::vector<uint8_t> blank(static_cast<size_t>(e.image_bytes()), 0);
  v.compose(e, blank.data(), canvas.data());
  const int32_t side = kOverviewPx;
  std::vector<uint8_t> square(static_cast<size_t>(side) * side);
  for (int32_t y = 0; y < side; ++y) {
    std::copy_n(canvas.data() + static_cast<size_t>(y) * v.width(), side,
                square.data() + static_cast<size_t>(y) * side);
  }
  height = width = side;
  return square;
}

}  // namespace mtc::python

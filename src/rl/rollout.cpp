#include "rl/rollout.h"

#include <algorithm>
#include <cmath>

#include "rl/gaussian.h"
#include "sim/rng.h"

namespace mtc::rl {

Rollout::Rollout(env::VecEnv& vec, ActorCritic model, double action_low, double action_high,
                 uint64_t seed, int64_t first_env, int64_t total_envs, int blocks,
                 bool precise_state)
    : vec_(vec),
      model_(std::move(model)),
      low_(action_low),
      high_(action_high),
      seed_(seed),
      first_env_(first_env),
      n_(vec.size()),
      a_dim_(vec.num_slots()) {
  const auto n = static_cast<size_t>(n_);
  if (vec.image_observation()) {
    images_.resize(n * vec.image_bytes());
    input_.resize(n * frame_channels(vec.image_bytes()) * kPaddedSide * kPaddedSide);
  }
  // A precise critic's input or a teacher's: the envs write their precise state beside the
  // frames.
  if (!vec.image_observation() || model_->precise_critic() || precise_state) {
    vectors_.resize(n * vec.vector_dim());
  }
  rewards_.resize(n), terminated_.resize(n), truncated_.resize(n);
  env_actions_.resize(n * a_dim_), raw_.resize(n * a_dim_), dist_.resize(n * 2 * a_dim_);
  logp_.resize(n), values_.resize(n);
  batch_.images = images_.empty() ? nullptr : images_.data();
  batch_.vectors = vectors_.empty() ? nullptr : vectors_.data();
  batch_.rewards = rewards_.data();
  batch_.terminated = terminated_.data();
  batch_.truncated = truncated_.data();
  const int64_t total = total_envs > 0 ? total_envs : n_;
  for (int64_t b = 0; b < blocks; ++b) {
    const int64_t lo = b * total / blocks, hi = (b + 1) * total / blocks;
    if (lo >= first_env && hi <= first_env + n_) {
      blocks_.emplace_back(lo - first_env, hi - lo);
    } else if (hi > first_env && lo < first_env + n_) {
      throw std::invalid_argument("a process's envs are not whole train.rollout_blocks");
    }
  }
}

std::vector<torch::Tensor> Rollout::by_blocks(
    const torch::Tensor& x,
    const std::function<std::vector<torch::Tensor>(const torch::Tensor&)>& f) const {
  if (blocks_.size() == 1) return f(x);
  std::vector<std::vector<torch::Tensor>> parts;  // [output][block]
  for (const auto& [lo, n] : blocks_) {
    std::vector<torch::Tensor> out = f(x.narrow(0, lo, n));
    parts.resize(out.size());
    for (size_t k = 0; k < out.size(); ++k) parts[k].push_back(std::move(out[k]));
  }
  std::vector<torch::Tensor> joined;
  for (auto& p : parts) joined.push_back(torch::cat(p));
  return joined;
}

std::pair<torch::Tensor, torch::Tensor> Rollout::policy(const torch::Tensor& x) {
  auto o = by_blocks(x, [this](const torch::Tensor& t) -> std::vector<torch::Tensor> {
    auto [m, s] = model_->policy(t);
    return {m, s};
  });
  return {o[0], o[1]};
}

torch::Tensor Rollout::value(const torch::Tensor& x) {
  return by_blocks(x, [this](const torch::Tensor& t) -> std::vector<torch::Tensor> {
    return {model_->value(t)};
  })[0];
}

std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> Rollout::policy_and_value(
    const torch::Tensor& x) {
  auto o = by_blocks(x, [this](const torch::Tensor& t) -> std::vector<torch::Tensor> {
    auto [m, s, v] = model_->policy_and_value(t);
    return {m, s, v};
  });
  return {o[0], o[1], o[2]};
}

torch::Tensor Rollout::input() {
  if (vec_.image_observation()) {
    const int64_t c = frame_channels(vec_.image_bytes());
    frames_to_input(images_.data(), n_, c, input_.data());
    return torch::from_blob(input_.data(), {n_, c, kPaddedSide, kPaddedSide}, torch::kFloat32);
  }
  return torch::from_blob(vectors_.data(), {n_, vec_.vector_dim()}, torch::kFloat32);
}

torch::Tensor Rollout::critic_input() {
  if (!model_->precise_critic()) return input();
  return torch::from_blob(vectors_.data(), {n_, vec_.vector_dim()}, torch::kFloat32);
}

void Rollout::act(uint64_t noise_key, bool deterministic, float* env_actions, float* raw,
                  float* dist, float* logp, float* values) {
  torch::InferenceMode guard;
  auto x = input();
  // A shared trunk computes the values in the same pass (separate networks: a second one).
  torch::Tensor mean_t, log_std_t, value_t;
  if (values && model_->spec().shared_trunk) {
    std::tie(mean_t, log_std_t, value_t) = policy_and_value(x);
  } else {
    std::tie(mean_t, log_std_t) = policy(x);
  }
  mean_t = mean_t.contiguous(), log_std_t = log_std_t.contiguous();
  const float* mean = mean_t.data_ptr<float>();
  const float* log_std = log_std_t.data_ptr<float>();
  const sim::CounterRng rng(seed_);
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  for (int64_t i = 0; i < n_; ++i) {
    double lp = 0.0;
    for (int64_t a = 0; a < a_dim_; ++a) {
      const int64_t k = i * a_dim_ + a;
      double eps = 0.0;
      if (!deterministic) {
        const int64_t counter = (first_env_ + i) * a_dim_ + a;
        eps = rng.normal(sim::Stream::kPolicyAction, noise_key, static_cast<uint32_t>(counter));
      }
      const double sample = mean[k] + std::exp(static_cast<double>(log_std[k])) * eps;
      lp += -0.5 * eps * eps - log_std[k] - half_log_2pi;
      // RLlib's normalize_actions: [-1, 1] onto [low, high], then clipped to the box.
      const double u = std::clamp(sample, -1.0, 1.0);
      env_actions[k] = static_cast<float>(low_ + (u + 1.0) * 0.5 * (high_ - low_));
      if (raw) raw[k] = static_cast<float>(sample);
      if (dist) {
        dist[i * 2 * a_dim_ + a] = mean[k];
        dist[i * 2 * a_dim_ + a_dim_ + a] = log_std[k];
      }
    }
    if (logp) logp[i] = static_cast<float>(lp);
  }
  if (values) {
    auto v = (value_t.defined() ? value_t : value(model_->precise_critic() ? critic_input() : x))
                 .contiguous();
    std::copy_n(v.data_ptr<float>(), n_, values);
  }
}

void Rollout::collect(int64_t steps, uint64_t iteration, int64_t first_episode, bool deterministic,
                      SampleBatch& out, RolloutStats& stats) {
  out.resize(n_, steps, vec_.image_observation() ? vec_.image_bytes() : 0,
             vectors_.empty() ? 0 : vec_.vector_dim(), a_dim_);
  vec_.set_next_episode(first_episode);
  vec_.reset(batch_);
  stats.episodes.clear();
  stats.finished_step.clear();
  for (int64_t t = 0; t < steps; ++t) {
    // Copy the observation each env acts on into its row of the batch.
    for (int64_t i = 0; i < n_; ++i) {
      const int64_t s = i * steps + t;
      if (out.image_bytes > 0) {
        std::copy_n(images_.data() + i * out.image_bytes, out.image_bytes,
                    out.images.data() + s * out.image_bytes);
      }
      // The precise observation, or a precise critic's input beside the frames.
      if (out.vector_dim > 0) {
        std::copy_n(vectors_.data() + i * out.vector_dim, out.vector_dim,
                    out.vectors.data() + s * out.vector_dim);
      }
    }
    act(iteration * static_cast<uint64_t>(steps) + static_cast<uint64_t>(t), deterministic,
        env_actions_.data(), raw_.data(), dist_.data(), logp_.data(), values_.data());
    vec_.step(env_actions_.data(), batch_);
    for (int64_t i = 0; i < n_; ++i) {
      const int64_t s = i * steps + t;
      std::copy_n(raw_.data() + i * a_dim_, a_dim_, out.actions.data() + s * a_dim_);
      std::copy_n(dist_.data() + i * 2 * a_dim_, 2 * a_dim_,
                  out.dist_inputs.data() + s * 2 * a_dim_);
      out.logp[s] = logp_[i];
      out.values[s] = values_[i];
      out.rewards[s] = rewards_[i];
      // FLOW ends an episode at the horizon with done = True, so RLlib did not bootstrap
      // there; a crash ends it too.
      const bool horizon_cut = bootstrap_horizon_ && truncated_[i] && !terminated_[i];
      out.done[s] = (terminated_[i] || truncated_[i]) && !horizon_cut;
      out.cut[s] = horizon_cut;
      // The next observation already is the next episode's: V(s_T) ~ V(s_{T-1}), 0.1-0.5 s apart.
      out.next_values[s] = horizon_cut ? values_[i] : 0.0f;
    }
    for (auto& f : vec_.take_finished()) {
      stats.episodes.push_back(std::move(f));
      stats.finished_step.push_back(t);
    }
  }
  // The segment ends mid-episode wherever the last step did not end one: bootstrap there.
  {
    torch::InferenceMode guard;
    auto v = value(critic_input()).contiguous();
    for (int64_t i = 0; i < n_; ++i) {
      const int64_t s = i * steps + steps - 1;
      if (!out.done[s] && !out.cut[s]) {
        out.cut[s] = 1;
        out.next_values[s] = v.data_ptr<float>()[i];
      }
    }
  }
  stats.env_steps = n_ * steps;
}

}  // namespace mtc::rl

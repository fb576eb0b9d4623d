#include "rl/ppo.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <numeric>

#include "rl/advantage.h"
#include "rl/allocator.h"
#include "rl/gaussian.h"
#include "rl/shard_adam.h"
#include "sim/fan_out.h"
#include "sim/rng.h"

namespace mtc::rl {

std::vector<int64_t> permutation(int64_t n, uint64_t seed, uint64_t key, uint32_t pass) {
  // Fisher-Yates with counter-based uniforms: no generator state to checkpoint.
  std::vector<int64_t> p(static_cast<size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  const sim::CounterRng rng(seed);
  for (int64_t i = n - 1; i > 0; --i) {
    const double u =
        rng.uniform(sim::Stream::kMinibatch, key * 1024 + pass, static_cast<uint32_t>(i));
    const auto j = std::min<int64_t>(i, static_cast<int64_t>(u * static_cast<double>(i + 1)));
    std::swap(p[i], p[j]);
  }
  return p;
}

Ppo::Ppo(ActorCritic model, const TrainConfig& cfg, int threads)
    : model_(std::move(model)),
      cfg_(cfg),
      threads_(std::max(1, threads)),
      kl_(cfg.kl_coeff, cfg.kl_target) {
  reuse_large_allocations();
  opt_ =
      std::make_unique<torch::optim::Adam>(model_->parameters(), torch::optim::AdamOptions(cfg.lr));
  // (0 = auto is resolved by the trainer; a direct caller gets one shard.)
  for (int s = 0; s < std::max(1, cfg.sgd_shards); ++s) {
    NetSpec spec = model_->spec();
    spec.channels_last = spec.model == "cnn" && cfg.precision == "fp32" && cfg.channels_last;
    replicas_.push_back(ActorCritic(spec, model_->action_dim()));
    // bf16: the replicas compute in bfloat16 (AVX512-BF16 doubles the dot-product rate);
    // the master weights, their gradients and Adam stay fp32.
    if (cfg.precision == "bf16") replicas_.back()->to(torch::kBFloat16);
  }
  scratch_.resize(replicas_.size());
  scratch16_.resize(replicas_.size());
}

void Ppo::compute_advantages(SampleBatch& b) const {
  for (int64_t e = 0; e < b.envs; ++e) {
    const size_t o = static_cast<size_t>(e * b.steps);
    // next_values: the following sample's value inside the segment, the bootstrap at a cut.
    std::vector<float> next(b.next_values.begin() + o, b.next_values.begin() + o + b.steps);
    for (int64_t t = 0; t + 1 < b.steps; ++t) {
      if (!b.cut[o + t]) next[t] = b.values[o + t + 1];
    }
    // The value function learns scaled returns (train.reward_scale); at 1 the rewards are
    // used as they are, without a copy.
    const float* rewards = b.rewards.data() + o;
    std::vector<float> scaled;
    if (cfg_.reward_scale != 1.0) {
      scaled.assign(rewards, rewards + b.steps);
      for (float& r : scaled) r = static_cast<float>(r * cfg_.reward_scale);
      rewards = scaled.data();
    }
    // A cut continues the episode: compute_gae bootstraps "truncated" steps from next_values.
    GaeInput in{rewards,          b.values.data() + o, b.done.data() + o,
                b.cut.data() + o, next.data(),         static_cast<size_t>(b.steps)};
    compute_gae(in, static_cast<float>(cfg_.gamma), static_cast<float>(cfg_.lambda),
                b.advantages.data() + o, b.value_targets.data() + o);
  }
  standardize(b.advantages.data(), static_cast<size_t>(b.size()));
}

namespace {

// Image samples idx[0..n) as padded network input of element type T in `scratch`.
template <typename T>
torch::Tensor gather_frames(const SampleBatch& b, const int64_t* idx, int64_t n,
                            std::vector<T>& scratch, torch::ScalarType dtype) {
  const int64_t channels = frame_channels(b.image_bytes);
  const int64_t per = channels * kPaddedSide * kPaddedSide;
  scratch.resize(static_cast<size_t>(n * per));
  for (int64_t i = 0; i < n; ++i) {
    frames_to_input(b.images.data() + idx[i] * b.image_bytes, 1, channels,
                    scratch.data() + i * per);
  }
  return torch::from_blob(scratch.data(), {n, channels, kPaddedSide, kPaddedSide}, dtype);
}

}  // namespace

torch::Tensor Ppo::gather_obs(const SampleBatch& b, const int64_t* idx, int64_t n,
                              std::vector<float>& scratch) {
  if (b.image_bytes > 0) return gather_frames(b, idx, n, scratch, torch::kFloat32);
  scratch.resize(static_cast<size_t>(n * b.vector_dim));
  for (int64_t i = 0; i < n; ++i) {
    std::copy_n(b.vectors.data() + idx[i] * b.vector_dim, b.vector_dim,
                scratch.data() + i * b.vector_dim);
  }
  return torch::from_blob(scratch.data(), {n, b.vector_dim}, torch::kFloat32);
}

torch::Tensor Ppo::gather_images_bf16(const SampleBatch& b, const int64_t* idx, int64_t n,
                                      std::vector<c10::BFloat16>& scratch) {
  return gather_frames(b, idx, n, scratch, torch::kBFloat16);
}

namespace {

// Rows idx of a [size, width] float buffer as a tensor.
torch::Tensor gather_rows(const std::vector<float>& src, int64_t width, const int64_t* idx,
                          int64_t n) {
  auto t = torch::empty({n, width}, torch::kFloat32);
  float* dst = t.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i) std::copy_n(src.data() + idx[i] * width, width, dst + i * width);
  return t;
}

}  // namespace

Ppo::ShardSums Ppo::shard_grad(const SampleBatch& b, const int64_t* idx, int64_t n,
                               int64_t minibatch, size_t r) {
  // The replica holds the master weights: broadcast at the start of update(), then written
  // by every optimizer step.
  for (auto& p : replicas_[r]->parameters()) p.mutable_grad() = torch::Tensor();
  // train.micro_batch: the part in chunks, each backward adding to .grad(); one chunk (the
  // default) is the whole part at once.
  const int64_t chunk = cfg_.micro_batch > 0 ? std::min<int64_t>(cfg_.micro_batch, n) : n;
  ShardSums out;
  for (int64_t at = 0; at < n; at += chunk) {
    out += chunk_grad(b, idx + at, std::min(chunk, n - at), minibatch, r);
  }
  return out;
}

Ppo::ShardSums Ppo::chunk_grad(const SampleBatch& b, const int64_t* idx, int64_t n,
                               int64_t minibatch, size_t r) {
  ActorCritic& net = replicas_[r];
  const int64_t a_dim = b.action_dim;
  const double clip = cfg_.clip, vf_clip = cfg_.vf_clip;
  const bool bf16 = cfg_.precision == "bf16";
  torch::Tensor obs;
  if (bf16 && b.image_bytes > 0) {
    obs = gather_images_bf16(b, idx, n, scratch16_[r]);
  } else {
    obs = gather_obs(b, idx, n, scratch_[r]);
    if (bf16) obs = obs.to(torch::kBFloat16);
  }
  auto actions = gather_rows(b.actions, a_dim, idx, n);
  auto dist_old = gather_rows(b.dist_inputs, 2 * a_dim, idx, n);
  auto logp_old = gather_rows(b.logp, 1, idx, n).squeeze(1);
  auto vpred_old = gather_rows(b.values, 1, idx, n).squeeze(1);
  auto adv = gather_rows(b.advantages, 1, idx, n).squeeze(1);
  auto vtarg = gather_rows(b.value_targets, 1, idx, n).squeeze(1);

  // A precise critic reads the precise state stored beside the frames.
  torch::Tensor critic_obs;
  if (net->precise_critic()) {
    critic_obs = gather_rows(b.vectors, b.vector_dim, idx, n);
    if (bf16) critic_obs = critic_obs.to(torch::kBFloat16);
  }
  auto [mean_raw, log_std_raw, v_raw] =
      critic_obs.defined() ? net->policy_and_value(obs, critic_obs) : net->policy_and_value(obs);
  auto mean = mean_raw.to(torch::kFloat32), log_std = log_std_raw.to(torch::kFloat32);
  auto logp = gaussian_logp(mean, log_std, actions);
  auto ratio = torch::exp(logp - logp_old);
  auto kl =
      gaussian_kl(dist_old.narrow(1, 0, a_dim), dist_old.narrow(1, a_dim, a_dim), mean, log_std);
  auto entropy = gaussian_entropy(log_std);
  auto surrogate = torch::min(adv * ratio, adv * torch::clamp(ratio, 1.0 - clip, 1.0 + clip));
  auto v = v_raw.to(torch::kFloat32);
  auto vf1 = (v - vtarg).pow(2);
  auto v_clipped = vpred_old + torch::clamp(v - vpred_old, -vf_clip, vf_clip);
  auto vf_loss = torch::max(vf1, (v_clipped - vtarg).pow(2));
  // Distillation (train.teacher_run): the policy's outputs regressed onto the teacher's in
  // place of the surrogate, KL and entropy terms; the value network trains as in PPO.
  torch::Tensor distill;
  if (!b.teacher_dist.empty()) {
    auto target = gather_rows(b.teacher_dist, 2 * a_dim, idx, n);
    distill = ((mean - target.narrow(1, 0, a_dim)).pow(2) +
               (log_std - target.narrow(1, a_dim, a_dim)).pow(2))
                  .sum(1);
  }
  auto per_sample = distill.defined() ? distill + cfg_.vf_coeff * vf_loss
                                      : -surrogate + kl_.coeff() * kl + cfg_.vf_coeff * vf_loss -
                                            cfg_.entropy_coeff * entropy;
  // Summed over the shard and divided by the minibatch: the shards' gradients add up to the
  // gradient of the minibatch mean.
  auto loss = per_sample.sum() / static_cast<double>(minibatch);
  loss.backward();
  ShardSums out;
  out.total = per_sample.sum().item<double>();
  // progress.csv's policy_loss: the distillation loss when distilling.
  out.policy = (distill.defined() ? distill : -surrogate).sum().item<double>();
  out.vf = vf_loss.sum().item<double>();
  out.kl = kl.sum().item<double>();
  out.entropy = entropy.sum().item<double>();
  return out;
}

void Ppo::torch_adam_step(const std::vector<torch::Tensor>& params,
                          const std::vector<std::vector<torch::Tensor>>& replica_params) {
  {
    torch::NoGradGuard no_grad;
    for (size_t i = 0; i < params.size(); ++i) {
      torch::Tensor g = replica_params[0][i].grad().to(torch::kFloat32, false, true);
      for (size_t s = 1; s < replica_params.size(); ++s)
        g.add_(replica_params[s][i].grad().to(torch::kFloat32));
      params[i].mutable_grad() = g;
    }
  }
  opt_->step();
  broadcast_weights(params, replica_params);
}

void Ppo::summed_torch_adam_step(const std::vector<torch::Tensor>& params,
                                 const std::vector<std::vector<torch::Tensor>>& replica_params) {
  {
    torch::NoGradGuard no_grad;
    size_t at = 0;
    for (const auto& p : params) {
      p.mutable_grad() = torch::from_blob(summed_.data() + at, p.sizes(), torch::kFloat32).clone();
      at += static_cast<size_t>(p.numel());
    }
  }
  opt_->step();
  broadcast_weights(params, replica_params);
}

void Ppo::set_group(ProcessGroup* group) {
  if (group && group->world() > static_cast<int>(replicas_.size())) {
    throw std::invalid_argument(fmt::format(
        "train.sgd_shards is {} but {} processes share the update: use --set "
        "train.sgd_shards={} or more (the one-process run it should equal needs the same)",
        replicas_.size(), group->world(), group->world()));
  }
  if (group && !cfg_.fused_adam && cfg_.grad_clip > 0) {
    // That path scales every shard's gradient before the sum, which the ordered all-reduce
    // (it sums first) does not reproduce.
    throw std::invalid_argument(
        "train.fused_adam: false with train.grad_clip runs in one process only");
  }
  group_ = group;
  reducer_ = group ? std::make_unique<ShardReducer>(*group, static_cast<int64_t>(replicas_.size()))
                   : nullptr;
}

namespace {
constexpr size_t kSumFloats = 10;  // ShardSums' five doubles, bit for bit
}  // namespace

void Ppo::ShardSums::to(float* dst) const {
  const double v[5] = {total, policy, vf, kl, entropy};
  std::memcpy(dst, v, sizeof v);
}

void Ppo::ShardSums::from(const float* src) {
  double v[5];
  std::memcpy(v, src, sizeof v);
  total = v[0], policy = v[1], vf = v[2], kl = v[3], entropy = v[4];
}

void Ppo::reduce_shards(std::vector<ShardSums>& sums,
                        const std::vector<std::vector<torch::Tensor>>& replica_params) {
  torch::NoGradGuard no_grad;
  size_t numel = 0;
  for (const auto& p : replica_params[0]) numel += static_cast<size_t>(p.numel());
  const int me = group_->rank();
  const int64_t first = reducer_->first(me), last = reducer_->first(me + 1);
  flat_.resize(static_cast<size_t>(last - first));
  std::vector<const float*> local;
  for (int64_t s = first; s < last; ++s) {
    std::vector<float>& f = flat_[static_cast<size_t>(s - first)];
    f.resize(numel + kSumFloats);
    float* dst = f.data();
    for (const auto& p : replica_params[s]) {
      // In logical order, as the one-process sum reads it; a bf16 gradient exactly.
      const torch::Tensor g = p.grad().to(torch::kFloat32).contiguous();
      std::memcpy(dst, g.data_ptr<float>(), sizeof(float) * static_cast<size_t>(g.numel()));
      dst += g.numel();
    }
    sums[s].to(dst);
    local.push_back(f.data());
  }
  reducer_->reduce(local, numel, kSumFloats, summed_, extras_);
  for (size_t s = 0; s < sums.size(); ++s) sums[s].from(extras_.data() + s * kSumFloats);
}

void Ppo::set_lr(double lr) {
  for (auto& g : opt_->param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
}

void Ppo::set_log_std_max(double v) {
  model_->set_log_std_max(v);
  for (auto& r : replicas_) r->set_log_std_max(v);
}

namespace {

// Runs shards first..last-1, `threads` at a time (the calling thread takes the first of each
// group).
template <class Run>
void run_shards(int64_t first, int64_t last, int threads, const Run& run) {
  const int64_t width = std::min<int64_t>(threads, last - first);
  for (int64_t s0 = first; s0 < last; s0 += width) {
    sim::fan_out(static_cast<int>(std::min(last - s0, width)), [&run, s0](int t) {
      // OpenMP settings are per thread: libtorch, oneDNN and OpenBLAS run single-threaded
      // on the started threads, as on the calling thread (the trainer pins it), so a
      // shard's arithmetic never depends on the thread count.
      if (t > 0) at::set_num_threads(1);
      run(s0 + t);
    });
  }
}

// Multiplies every replica's gradients by scale (gradient-norm clipping on libtorch's Adam).
void scale_grads(std::vector<std::vector<torch::Tensor>>& replica_params, float scale) {
  torch::NoGradGuard no_grad;
  for (auto& r : replica_params) {
    for (auto& p : r) {
      if (p.grad().defined()) p.mutable_grad().mul_(scale);
    }
  }
}

}  // namespace

PpoStats Ppo::update(const SampleBatch& b, uint64_t shuffle_key) {
  const int64_t n = b.size(), mb = cfg_.minibatch;
  const int64_t per_pass = n / mb;
  const auto shards = static_cast<int64_t>(replicas_.size());
  std::vector<ShardSums> sums(replicas_.size());
  auto params = model_->parameters();
  std::vector<std::vector<torch::Tensor>> replica_params;
  for (auto& r : replicas_) replica_params.push_back(r->parameters());
  // The master weights may have changed since the last update (construction, a checkpoint).
  broadcast_weights(params, replica_params);
  // The statistics are those of the last pass run (partial when train.kl_stop ended it);
  // steps, stopped and grad_norm_max cover all passes.
  PpoStats pass_stats;
  int64_t steps = 0;
  bool stopped = false;
  double grad_norm_max = 0.0;
  for (int pass = 0; pass < cfg_.sgd_iters && !stopped; ++pass) {
    const std::vector<int64_t> perm =
        permutation(n, static_cast<uint64_t>(cfg_.seed), shuffle_key, static_cast<uint32_t>(pass));
    pass_stats = PpoStats{};
    for (int64_t m = 0; m < per_pass; ++m) {
      const int64_t* idx = perm.data() + m * mb;
      // Shard s holds samples [s mb / S, (s + 1) mb / S) of the minibatch.
      auto run = [&](int64_t s) {
        const int64_t lo = s * mb / shards, hi = (s + 1) * mb / shards;
        sums[s] = shard_grad(b, idx + lo, hi - lo, mb, static_cast<size_t>(s));
      };
      // This process's shards (all of them without a group).
      const int me = group_ ? group_->rank() : 0;
      const int64_t first = reducer_ ? reducer_->first(me) : 0;
      const int64_t last = reducer_ ? reducer_->first(me + 1) : shards;
      run_shards(first, last, threads_, run);
      if (reducer_) reduce_shards(sums, replica_params);
      double mb_kl = 0.0;
      for (const auto& x : sums) {
        pass_stats.total_loss += x.total, pass_stats.policy_loss += x.policy;
        pass_stats.vf_loss += x.vf, pass_stats.kl += x.kl, pass_stats.entropy += x.entropy;
        mb_kl += x.kl;
      }
      ++pass_stats.minibatches;
      // train.kl_stop: this minibatch's policy already moved too far from the sampling one;
      // its step is not taken, and neither are the rest of the iteration's.
      if (cfg_.kl_stop > 0 && mb_kl / static_cast<double>(mb) > cfg_.kl_stop) {
        stopped = true;
        break;
      }
      float scale = 1.0f;
      if (cfg_.grad_clip > 0) {
        const double norm = reducer_ ? flat_grad_norm(summed_) : summed_grad_norm(replica_params);
        grad_norm_max = std::max(grad_norm_max, norm);
        if (norm > cfg_.grad_clip) scale = static_cast<float>(cfg_.grad_clip / (norm + 1e-6));
      }
      if (cfg_.fused_adam) {
        shard_adam_step(*opt_, params, replica_params, threads_, scale,
                        reducer_ ? summed_.data() : nullptr);
      } else if (reducer_) {
        summed_torch_adam_step(params, replica_params);
      } else {
        if (scale != 1.0f) scale_grads(replica_params, scale);
        torch_adam_step(params, replica_params);
      }
      ++steps;
    }
  }
  PpoStats stats = pass_stats;
  stats.kl_coeff = kl_.coeff();
  stats.steps = steps, stats.stopped_early = stopped, stats.grad_norm_max = grad_norm_max;
  if (stats.minibatches > 0) {
    const double k = 1.0 / static_cast<double>(stats.minibatches * mb);
    stats.total_loss *= k, stats.policy_loss *= k, stats.vf_loss *= k;
    stats.kl *= k, stats.entropy *= k;
  }
  kl_.update(stats.kl);
  return stats;
}

}  // namespace mtc::rl

#include "rl/networks.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mtc::rl {
namespace {

// RLlib's normc initializer: Gaussian rows scaled to norm `std` (one row per output unit).
void normc_(torch::Tensor w, double std) {
  torch::NoGradGuard no_grad;
  w.normal_(0.0, 1.0);
  w.mul_(std / w.pow(2).sum(1, /*keepdim=*/true).sqrt());
}

}  // namespace

NetImpl::NetImpl(const NetSpec& spec, int64_t outputs, double head_init_std) : spec_(spec) {
  if (spec.model == "cnn") {
    conv1_ = register_module(
        "conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(spec.channels, 16, 8).stride(4)));
    conv2_ =
        register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(16, 32, 4).stride(2)));
    fc_ = register_module("fc", torch::nn::Linear(32 * 11 * 11, 256));
    head_ = register_module("head", torch::nn::Linear(256, outputs));
    // The reference's convolutions (the 256x11x11 and 1x1 ones included): Xavier-uniform
    // weights, zero biases.
    for (auto* w : {&conv1_->weight, &conv2_->weight, &fc_->weight, &head_->weight}) {
      torch::nn::init::xavier_uniform_(*w);
    }
    for (auto* b : {&conv1_->bias, &conv2_->bias, &fc_->bias, &head_->bias}) {
      torch::nn::init::zeros_(*b);
    }
    if (spec.channels_last) {
      torch::NoGradGuard no_grad;
      for (auto* w : {&conv1_->weight, &conv2_->weight}) {
        w->set_data(w->contiguous(at::MemoryFormat::ChannelsLast));
      }
    }
  } else if (spec.model == "mlp") {
    fc_ = register_module("fc", torch::nn::Linear(spec.input_dim, spec.hidden));
    fc2_ = register_module("fc2", torch::nn::Linear(spec.hidden, spec.hidden));
    head_ = register_module("head", torch::nn::Linear(spec.hidden, outputs));
    normc_(fc_->weight, 1.0);
    normc_(fc2_->weight, 1.0);
    normc_(head_->weight, head_init_std);
    for (auto* b : {&fc_->bias, &fc2_->bias, &head_->bias}) torch::nn::init::zeros_(*b);
  } else {
    throw std::invalid_argument("unknown model '" + spec.model + "' (cnn or mlp)");
  }
}

void NetImpl::init_head_normc(double std) {
  normc_(head_->weight, std);
  torch::NoGradGuard no_grad;
  head_->bias.zero_();
}

void NetImpl::init_head_bias(int64_t n, double value) {
  torch::NoGradGuard no_grad;
  head_->bias.narrow(0, 0, n).fill_(value);
}

torch::Tensor NetImpl::features(const torch::Tensor& x) {
  if (spec_.model == "cnn") {
    const auto layout =
        spec_.channels_last ? at::MemoryFormat::ChannelsLast : at::MemoryFormat::Contiguous;
    auto h = torch::relu(conv1_->forward(x.contiguous(layout)));  // [N, 16, 21, 21]
    // TensorFlow's "same" for 4x4/2 on 21: one row/column before, two after.
    h = torch::constant_pad_nd(h, {1, 2, 1, 2}).contiguous(layout);
    h = torch::relu(conv2_->forward(h));  // [N, 32, 11, 11]
    return torch::relu(fc_->forward(h.flatten(1)));
  }
  auto h = torch::tanh(fc_->forward(x));
  return torch::tanh(fc2_->forward(h));
}

ActorCriticImpl::ActorCriticImpl(const NetSpec& spec, int64_t action_dim)
    : spec_(spec), action_dim_(action_dim) {
  pi_ = register_module("pi", Net(spec, spec.free_log_std ? action_dim : 2 * action_dim, 0.01));
  if (spec.shared_trunk) {
    // Initialised as the separate value network's output layer is: Xavier-uniform for the
    // CNN, normc 0.01 for the MLP; zero bias.
    vf_head_ = register_module("vf_head", torch::nn::Linear(pi_->feature_dim(), 1));
    if (spec.model == "cnn") {
      torch::nn::init::xavier_uniform_(vf_head_->weight);
    } else {
      normc_(vf_head_->weight, 0.01);
    }
    torch::nn::init::zeros_(vf_head_->bias);
  } else if (spec.critic_input_dim > 0) {
    NetSpec critic;
    critic.model = "mlp";
    critic.input_dim = spec.critic_input_dim;
    critic.hidden = spec.hidden;
    vf_ = register_module("vf", Net(critic, 1, 0.01));
  } else {
    vf_ = register_module("vf", Net(spec, 1, 0.01));
  }
  if (spec.model == "cnn" && spec.small_policy_head) pi_->init_head_normc(0.01);
  // The mean outputs come first in the head (split_policy).
  if (spec.mean_init != 0.0) pi_->init_head_bias(action_dim, spec.mean_init);
  // Initial std exp(log_std_init) in the normalised action units (0: std 1, CleanRL's).
  if (spec.free_log_std) {
    log_std_ = register_parameter("log_std", torch::full({action_dim}, spec.log_std_init));
  }
}

std::pair<torch::Tensor, torch::Tensor> ActorCriticImpl::policy(const torch::Tensor& x) {
  return split_policy(pi_->forward(x));
}

std::pair<torch::Tensor, torch::Tensor> ActorCriticImpl::split_policy(const torch::Tensor& out) {
  torch::Tensor mean, log_std;
  if (spec_.free_log_std) {
    mean = out;
    log_std = log_std_.unsqueeze(0).expand({out.size(0), action_dim_});
  } else {
    mean = out.narrow(1, 0, action_dim_);
    log_std = out.narrow(1, action_dim_, action_dim_);
  }
  if (spec_.log_std_min > kNoLogStdFloor) log_std = torch::clamp_min(log_std, spec_.log_std_min);
  // The ceiling after the floor: where the schedule has gone below the floor, it wins.
  if (std::isfinite(log_std_max_)) log_std = torch::clamp_max(log_std, log_std_max_);
  return {mean, log_std};
}

torch::Tensor ActorCriticImpl::value(const torch::Tensor& x) {
  if (spec_.shared_trunk) return vf_head_->forward(pi_->features(x)).squeeze(1);
  return vf_->forward(x).squeeze(1);
}

std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> ActorCriticImpl::policy_and_value(
    const torch::Tensor& x) {
  if (!spec_.shared_trunk) {
    auto [mean, log_std] = policy(x);
    return {mean, log_std, value(x)};
  }
  const auto h = pi_->features(x);
  auto [mean, log_std] = split_policy(pi_->forward_head(h));
  return {mean, log_std, vf_head_->forward(h).squeeze(1)};
}

std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> ActorCriticImpl::policy_and_value(
    const torch::Tensor& x, const torch::Tensor& critic_x) {
  if (!precise_critic()) return policy_and_value(x);
  auto [mean, log_std] = policy(x);
  return {mean, log_std, value(critic_x)};
}

NetSpec net_spec(const RunConfig& r, int64_t image_bytes, int64_t vector_dim) {
  NetSpec spec;
  spec.model = resolved_model(r);
  spec.hidden = r.train.mlp_hidden;
  if (image_bytes > 0) {
    spec.channels = frame_channels(image_bytes);
  } else {
    spec.input_dim = vector_dim;
  }
  spec.free_log_std = r.train.free_log_std;
  spec.log_std_min = r.train.log_std_min;
  spec.log_std_init = r.train.log_std_init;
  spec.small_policy_head = r.train.policy_head_init == "small";
  spec.mean_init = r.train.policy_mean_init;
  spec.shared_trunk = r.train.shared_trunk;
  if (image_bytes > 0 && r.train.critic_obs == "precise") spec.critic_input_dim = vector_dim;
  return spec;
}

ActorCritic make_actor_critic(const NetSpec& spec, int64_t action_dim, uint64_t seed) {
  torch::manual_seed(seed);
  return ActorCritic(spec, action_dim);
}

namespace {

// Writes each plane's zero border and its pixels through `lut` (one value per byte): only
// the border is zeroed, since the interior is overwritten anyway.
template <typename T>
void pad_frames(const uint8_t* frames, int64_t planes, const T* lut, T* out) {
  constexpr int64_t kSide = kFrameSide, kPad = 2, kP = kPaddedSide;
  const T zero = T(0.0f);
  for (int64_t p = 0; p < planes; ++p) {
    const uint8_t* src = frames + p * kSide * kSide;
    T* plane = out + p * kP * kP;
    std::fill(plane, plane + kPad * kP, zero);                      // top rows
    std::fill(plane + (kPad + kSide) * kP, plane + kP * kP, zero);  // bottom rows
    for (int64_t y = 0; y < kSide; ++y) {
      T* row = plane + (kPad + y) * kP;
      row[0] = row[1] = row[kP - 2] = row[kP - 1] = zero;
      for (int64_t x = 0; x < kSide; ++x) row[kPad + x] = lut[src[y * kSide + x]];
    }
  }
}

template <typename T>
const T* byte_lut() {
  static const auto lut = [] {
    std::array<T, 256> t{};
    for (int v = 0; v < 256; ++v) t[v] = T(static_cast<float>(v) * (1.0f / 255.0f));
    return t;
  }();
  return lut.data();
}

}  // namespace

void frames_to_input(const uint8_t* frames, int64_t n, int64_t channels, float* out) {
  pad_frames(frames, n * channels, byte_lut<float>(), out);
}

void frames_to_input(const uint8_t* frames, int64_t n, int64_t channels, c10::BFloat16* out) {
  pad_frames(frames, n * channels, byte_lut<c10::BFloat16>(), out);
}

}  // namespace mtc::rl

#pragma once
// The policy and value networks. Image observations: the paper's CNN over K stacked 84x84
// frames, conv 16x8x8/4 "same" -> conv 32x4x4/2 "same" -> 256 units over the 11x11 map
// (the reference's 256x11x11 "valid" conv, written as the fully connected layer it is)
// -> the output layer (the reference's 1x1 conv). Those last two are the paper's "two fully
// connected layers". Precise and position observations: MLP 256-256 tanh. The value
// function is a separate network of the same shape (vf_share_layers False), or, with
// NetSpec::shared_trunk, one more linear output on the policy's trunk, or, with
// NetSpec::critic_input_dim, an MLP over the precise state (an image policy's critic).
#include <torch/torch.h>

#include <limits>
#include <string>
#include <tuple>

#include "rl/train_config.h"

namespace mtc::rl {

struct NetSpec {
  std::string model = "mlp";  // cnn | mlp
  int64_t channels = 1;       // cnn: stacked frames
  int64_t input_dim = 0;      // mlp: observation size
  int64_t hidden = 256;       // mlp width
  // cnn: convolutions in channels-last layout (oneDNN's fast fp32 path on this CPU; the
  // bf16 path is faster in the default layout). Changes rounding, not the function.
  bool channels_last = false;
  // Policy log-std: false (the reference, RLlib's free_log_std False): an output of the
  // policy network, per state; true: one learned parameter per action (CleanRL), the same in
  // every state, so a rare image cannot make the policy near-deterministic there.
  bool free_log_std = false;
  double log_std_init = 0.0;  // its initial value (with free_log_std)
  // cnn: the policy's output layer initialised as RLlib's fully connected nets do (normc,
  // std 0.01: every state starts with mean ~0 and log-std ~0) instead of Xavier-uniform
  // (the reference's VisionNet), whose random initial means and stds differ per seed.
  bool small_policy_head = false;
  double mean_init = 0.0;  // the policy head's initial mean bias (train.policy_mean_init)
  // A floor under the log-std (train.log_std_min; <= kNoLogStdFloor: none). Bounds how
  // sharply the policy can peak, and so the KL a small change of the mean can cause.
  double log_std_min = -20.0;
  // The value function a linear head on the policy network's trunk (RLlib's
  // vf_share_layers True, CleanRL's Atari PPO) instead of a second network: one trunk's
  // forward and backward per sample instead of two (train.shared_trunk).
  bool shared_trunk = false;
  // > 0: the value network is an MLP (hidden-hidden tanh) over this many precise-state floats
  // instead of a copy of the policy network over its observation (train.critic_obs: precise).
  int64_t critic_input_dim = 0;
};
inline constexpr double kNoLogStdFloor = -20.0;

// One trunk (`features`) + linear head with `outputs` units.
class NetImpl : public torch::nn::Module {
 public:
  NetImpl(const NetSpec& spec, int64_t outputs, double head_init_std);
  // cnn: x is [N, C, 88, 88] floats in [0, 1], already zero-padded by 2 on every side
  // (conv1's "same" padding, folded into the uint8 -> float conversion); mlp: [N, D].
  torch::Tensor forward(const torch::Tensor& x) { return forward_head(features(x)); }
  torch::Tensor forward_head(const torch::Tensor& h) { return head_->forward(h); }
  // Everything before the output layer: [N, 256] for the CNN, [N, hidden] for the MLP.
  torch::Tensor features(const torch::Tensor& x);
  int64_t feature_dim() const { return head_->options.in_features(); }
  // Re-initialises the output layer: normc weights of row norm `std`, zero bias.
  void init_head_normc(double std);
  // The head's first n biases set to `value` (the policy's mean outputs).
  void init_head_bias(int64_t n, double value);

 private:
  NetSpec spec_;
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
  torch::nn::Linear fc_{nullptr}, fc2_{nullptr}, head_{nullptr};
};
TORCH_MODULE(Net);

// Policy (2A outputs: means then log-stds; A means and a free log-std parameter with
// spec.free_log_std) and value (1 output) networks.
class ActorCriticImpl : public torch::nn::Module {
 public:
  ActorCriticImpl(const NetSpec& spec, int64_t action_dim);
  // Returns {mean [N, A], log_std [N, A]}.
  std::pair<torch::Tensor, torch::Tensor> policy(const torch::Tensor& x);
  // [N]; x is the critic's input: the policy's observation, or with a precise critic the
  // precise state [N, critic_input_dim].
  torch::Tensor value(const torch::Tensor& x);
  // Both at once, {mean, log_std, value}: with a shared trunk, one trunk pass for the two.
  std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> policy_and_value(const torch::Tensor& x);
  // The same where the critic has its own input (critic_x: the precise state).
  std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> policy_and_value(
      const torch::Tensor& x, const torch::Tensor& critic_x);
  bool precise_critic() const { return spec_.critic_input_dim > 0; }
  int64_t action_dim() const { return action_dim_; }
  const NetSpec& spec() const { return spec_; }
  // A ceiling on the log-std from now on (train.std_ceiling_final's schedule; +inf: none).
  // Not a weight: the trainer sets it per iteration from the config, a checkpoint's reader
  // from the checkpoint's iteration.
  void set_log_std_max(double v) { log_std_max_ = v; }

 private:
  NetSpec spec_;
  int64_t action_dim_;
  // The policy network's output as {mean, log_std} (floor and ceiling applied).
  std::pair<torch::Tensor, torch::Tensor> split_policy(const torch::Tensor& out);
  Net pi_{nullptr}, vf_{nullptr};       // vf_ without a shared trunk
  torch::nn::Linear vf_head_{nullptr};  // with a shared trunk
  torch::Tensor log_std_;               // [A], with spec.free_log_std
  double log_std_max_ = std::numeric_limits<double>::infinity();
};
TORCH_MODULE(ActorCritic);

// The networks a run's config asks for, over observations of image_bytes (images) or
// vector_dim floats (precise).
NetSpec net_spec(const RunConfig& r, int64_t image_bytes, int64_t vector_dim);

// Initial weights are a pure function of the seed (torch's generator is seeded here).
ActorCritic make_actor_critic(const NetSpec& spec, int64_t action_dim, uint64_t seed);

// One observation frame is 84 x 84 bytes; the pre-padded CNN input side is 84 + 2 x 2.
inline constexpr int64_t kFrameSide = 84;
inline constexpr int64_t kFramePixels = kFrameSide * kFrameSide;
inline constexpr int64_t kPaddedSide = kFrameSide + 4;

// Stacked frames in an image observation of `image_bytes`.
inline int64_t frame_channels(int64_t image_bytes) { return image_bytes / kFramePixels; }

// uint8 frames [N, C, 84, 84] -> floats [N, C, 88, 88] / 255 with a zero border of 2.
void frames_to_input(const uint8_t* frames, int64_t n, int64_t channels, float* out);
// The same rounded to bfloat16 (as the float tensor's .to(kBFloat16) would be), for the
// bf16 SGD shards: half the bytes, and no float copy to convert.
void frames_to_input(const uint8_t* frames, int64_t n, int64_t channels, c10::BFloat16* out);

}  // namespace mtc::rl

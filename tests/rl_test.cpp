// The trainer's torch parts: the Gaussian's formulas, the CNN input, PPO learning a toy
// task, checkpoint round trips, and the update's independence of the thread count.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "env/baseline.h"
#include "env/env_spec.h"
#include "rl/checkpoint.h"
#include "rl/evaluation.h"
#include "rl/gaussian.h"
#include "rl/networks.h"
#include "rl/ppo.h"
#include "rl/rollout.h"
#include "rl/shard_adam.h"
#include "rl/work_queue.h"
#include "sim/rng.h"

namespace mtc::rl {
namespace {

TEST(Gaussian, LogProbEntropyAndKlMatchTheClosedForms) {
  auto mean = torch::tensor({{0.5f, -1.0f}});
  auto log_std = torch::tensor({{std::log(2.0f), 0.0f}});
  auto x = torch::tensor({{1.5f, -1.0f}});
  // log N(1.5; 0.5, 2) + log N(-1; -1, 1)
  const double expect =
      (-0.5 * 0.25 - std::log(2.0) - 0.5 * std::log(2 * M_PI)) + (-0.5 * std::log(2 * M_PI));
  EXPECT_NEAR(gaussian_logp(mean, log_std, x).item<double>(), expect, 1e-6);
  EXPECT_NEAR(gaussian_entropy(log_std).item<double>(), std::log(2.0) + 1.0 + std::log(2 * M_PI),
              1e-6);
  EXPECT_NEAR(gaussian_kl(mean, log_std, mean, log_std).item<double>(), 0.0, 1e-7);
  // KL(N(0,1) || N(1,1)) = 1/2 per dimension.
  auto z = torch::zeros({1, 1});
  EXPECT_NEAR(gaussian_kl(z, z, z + 1, z).item<double>(), 0.5, 1e-6);
}

TEST(Networks, CnnInputIsPaddedByTwoAndScaled) {
  std::vector<uint8_t> frame(84 * 84, 0);
  frame[0] = 255;            // top-left pixel
  frame[83 * 84 + 83] = 51;  // bottom-right pixel
  std::vector<float> out(kPaddedSide * kPaddedSide, -1.0f);
  frames_to_input(frame.data(), 1, 1, out.data());
  EXPECT_EQ(out[0], 0.0f);                            // border
  EXPECT_EQ(out[2 * kPaddedSide + 2], 1.0f);          // pixel (0, 0)
  EXPECT_FLOAT_EQ(out[85 * kPaddedSide + 85], 0.2f);  // pixel (83, 83)
  EXPECT_EQ(out[87 * kPaddedSide + 87], 0.0f);
}

// The bf16 shards' input is the float input rounded, bit for bit, and every border pixel
// is zero even in a reused buffer (only the border is written there, not memset).
TEST(Networks, Bf16CnnInputIsTheFloatInputRounded) {
  std::vector<uint8_t> frames(2 * 84 * 84);
  uint32_t x = 3;
  for (auto& p : frames) p = static_cast<uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
  const int64_t plane = kPaddedSide * kPaddedSide;
  std::vector<float> f(2 * plane, -1.0f);
  std::vector<c10::BFloat16> h(2 * plane, c10::BFloat16(-1.0f));
  frames_to_input(frames.data(), 1, 2, f.data());
  frames_to_input(frames.data(), 1, 2, h.data());
  const auto rounded = torch::from_blob(f.data(), {2 * plane}).to(torch::kBFloat16);
  const auto direct = torch::from_blob(h.data(), {2 * plane}, torch::kBFloat16);
  EXPECT_TRUE(torch::equal(rounded, direct));
  // The border of both planes: the first two and last two rows and columns.
  const auto img = torch::from_blob(f.data(), {2, kPaddedSide, kPaddedSide});
  EXPECT_EQ(img.narrow(1, 0, 2).abs().max().item<float>(), 0.0f);
  EXPECT_EQ(img.narrow(1, kPaddedSide - 2, 2).abs().max().item<float>(), 0.0f);
  EXPECT_EQ(img.narrow(2, 0, 2).abs().max().item<float>(), 0.0f);
  EXPECT_EQ(img.narrow(2, kPaddedSide - 2, 2).abs().max().item<float>(), 0.0f);
  EXPECT_GT(img.min().item<float>(), -0.5f);  // nothing left of the -1 fill
}

TEST(Networks, CnnShapesFollowThePaper) {
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 5;
  ActorCritic ac = make_actor_critic(spec, 5, 0);
  auto x = torch::zeros({3, 5, kPaddedSide, kPaddedSide});
  auto [mean, log_std] = ac->policy(x);
  EXPECT_EQ(mean.sizes(), (std::vector<int64_t>{3, 5}));
  EXPECT_EQ(log_std.sizes(), (std::vector<int64_t>{3, 5}));
  EXPECT_EQ(ac->value(x).sizes(), (std::vector<int64_t>{3}));
  // conv1 16x5x8x8, conv2 32x16x4x4, 256 units over 32x11x11, head 256 -> 10.
  int64_t n = 0;
  for (const auto& p : ac->parameters()) n += p.numel();
  const int64_t per_net_trunk = (16 * 5 * 64 + 16) + (32 * 16 * 16 + 32) + (3872 * 256 + 256);
  EXPECT_EQ(n, 2 * per_net_trunk + (256 * 10 + 10) + (256 * 1 + 1));
}

// train.shared_trunk: one CNN trunk, a policy head and a value head on it. The combined
// pass gives what the two separate calls give, and the value loss reaches the trunk.
TEST(Networks, SharedTrunkIsOneNetworkWithTwoHeads) {
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  spec.shared_trunk = true;
  ActorCritic ac = make_actor_critic(spec, 1, 0);
  int64_t n = 0;
  for (const auto& p : ac->parameters()) n += p.numel();
  const int64_t trunk = (16 * 2 * 64 + 16) + (32 * 16 * 16 + 32) + (3872 * 256 + 256);
  EXPECT_EQ(n, trunk + (256 * 2 + 2) + (256 * 1 + 1));
  auto x = torch::rand({3, 2, kPaddedSide, kPaddedSide});
  auto [mean, log_std, v] = ac->policy_and_value(x);
  auto [mean1, log_std1] = ac->policy(x);
  EXPECT_TRUE(torch::equal(mean, mean1));
  EXPECT_TRUE(torch::equal(log_std, log_std1));
  EXPECT_TRUE(torch::equal(v, ac->value(x)));
  ac->value(x).sum().backward();
  const auto& conv1 = ac->named_parameters()["pi.conv1.weight"];
  ASSERT_TRUE(conv1.grad().defined());
  EXPECT_GT(conv1.grad().abs().sum().item<double>(), 0.0);
  // Without the switch, the value's gradient stays out of the policy network.
  spec.shared_trunk = false;
  ActorCritic separate = make_actor_critic(spec, 1, 0);
  separate->value(x).sum().backward();
  EXPECT_FALSE(separate->named_parameters()["pi.conv1.weight"].grad().defined());
  auto [m2, s2, v2] = separate->policy_and_value(x);
  auto [m3, s3] = separate->policy(x);
  EXPECT_TRUE(torch::equal(m2, m3));
  EXPECT_TRUE(torch::equal(s2, s3));
  EXPECT_TRUE(torch::equal(v2, separate->value(x)));
}

// train.critic_obs: precise: the value network is an MLP over the precise state, the policy
// the CNN over frames; the value's gradient stays out of the policy network.
TEST(Networks, PreciseCriticIsAnMlpOverThePreciseState) {
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  spec.hidden = 32;
  spec.critic_input_dim = 3;
  ActorCritic ac = make_actor_critic(spec, 1, 0);
  ASSERT_TRUE(ac->precise_critic());
  auto params = ac->named_parameters();
  EXPECT_EQ(params["vf.fc.weight"].sizes(), (std::vector<int64_t>{32, 3}));
  EXPECT_EQ(params.find("vf.conv1.weight"), nullptr);
  auto x = torch::rand({4, 2, kPaddedSide, kPaddedSide});
  auto state = torch::rand({4, 3});
  auto [mean, log_std, v] = ac->policy_and_value(x, state);
  auto [mean1, log_std1] = ac->policy(x);
  EXPECT_TRUE(torch::equal(mean, mean1));
  EXPECT_TRUE(torch::equal(log_std, log_std1));
  EXPECT_TRUE(torch::equal(v, ac->value(state)));
  EXPECT_EQ(v.sizes(), (std::vector<int64_t>{4}));
  ac->value(state).sum().backward();
  EXPECT_FALSE(params["pi.conv1.weight"].grad().defined());
  EXPECT_GT(params["vf.fc.weight"].grad().abs().sum().item<double>(), 0.0);
}

// A one-step continuous control toy: observe x ~ U(-1, 1), act a, reward -(a - x)^2.
// The optimal policy's mean is a = x; a fresh policy (mean ~ 0, std 1) earns about -1.33.
struct Toy {
  SampleBatch batch;
  double mean_reward = 0.0;
};

Toy collect_toy(ActorCritic& model, int64_t n, uint64_t key) {
  Toy toy;
  toy.batch.resize(1, n, 0, 1, 1);
  const sim::CounterRng rng(99);
  SampleBatch& b = toy.batch;
  for (int64_t i = 0; i < n; ++i) {
    b.vectors[i] = static_cast<float>(2.0 * rng.uniform(sim::Stream::kScenario, key, i) - 1.0);
  }
  torch::NoGradGuard no_grad;
  auto x = torch::from_blob(b.vectors.data(), {n, 1}, torch::kFloat32);
  auto [mean_t, log_std_t] = model->policy(x);
  auto mean_c = mean_t.contiguous(), log_std_c = log_std_t.contiguous();
  auto v_c = model->value(x).contiguous();
  const float* mean = mean_c.data_ptr<float>();
  const float* log_std = log_std_c.data_ptr<float>();
  const float* v = v_c.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i) {
    const double m = mean[i], ls = log_std[i];
    const double eps = rng.normal(sim::Stream::kPolicyAction, key, i);
    const double a = m + std::exp(ls) * eps;
    b.actions[i] = static_cast<float>(a);
    b.dist_inputs[2 * i] = static_cast<float>(m);
    b.dist_inputs[2 * i + 1] = static_cast<float>(ls);
    b.logp[i] = static_cast<float>(-0.5 * eps * eps - ls - 0.5 * std::log(2 * M_PI));
    b.values[i] = v[i];
    b.rewards[i] = static_cast<float>(-(a - b.vectors[i]) * (a - b.vectors[i]));
    b.done[i] = 1;
    toy.mean_reward += b.rewards[i] / static_cast<double>(n);
  }
  return toy;
}

TrainConfig toy_config() {
  TrainConfig c;
  c.lr = 3e-3;
  c.sgd_iters = 4;
  c.minibatch = 64;
  c.sgd_shards = 2;
  return c;
}

TEST(Ppo, SolvesAContinuousToyInSeconds) {
  at::set_num_threads(1);
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 32;
  const TrainConfig cfg = toy_config();
  Ppo ppo(make_actor_critic(spec, 1, 3), cfg, 2);
  const double before = collect_toy(ppo.model(), 512, 1000).mean_reward;
  double after = 0.0;
  for (uint64_t it = 0; it < 60; ++it) {
    Toy toy = collect_toy(ppo.model(), 512, it);
    ppo.compute_advantages(toy.batch);
    ppo.update(toy.batch, it);
  }
  after = collect_toy(ppo.model(), 512, 1000).mean_reward;
  EXPECT_LT(before, -0.9);
  // The mean reward rises by at least 0.7 (to better than -0.4) in 60 iterations.
  EXPECT_GT(after, before + 0.7) << "before " << before << " after " << after;
}

TEST(Ppo, KlCoefficientAdaptsAfterEachUpdate) {
  at::set_num_threads(1);
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 16;
  TrainConfig cfg = toy_config();
  cfg.lr = 1e-7;  // nearly no policy change: KL far below half the target
  Ppo ppo(make_actor_critic(spec, 1, 3), cfg, 1);
  Toy toy = collect_toy(ppo.model(), 256, 0);
  ppo.compute_advantages(toy.batch);
  const PpoStats s = ppo.update(toy.batch, 0);
  EXPECT_LT(s.kl, 0.5 * cfg.kl_target);
  EXPECT_DOUBLE_EQ(s.kl_coeff, 0.2);
  EXPECT_DOUBLE_EQ(ppo.kl().coeff(), 0.1);
}

std::string train_toy(int threads, uint64_t seed, int iterations, const std::string& save = "",
                      const std::string& load = "") {
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 16;
  TrainConfig cfg = toy_config();
  cfg.seed = static_cast<int>(seed);
  Ppo ppo(make_actor_critic(spec, 1, seed), cfg, threads);
  int start = 0;
  if (!load.empty()) start = static_cast<int>(load_checkpoint(load, ppo).iteration);
  for (int it = start; it < iterations; ++it) {
    Toy toy = collect_toy(ppo.model(), 256, it);
    ppo.compute_advantages(toy.batch);
    ppo.update(toy.batch, it);
    if (!save.empty() && it == 1) save_checkpoint(save, ppo, {it + 1, 0, 0.0});
  }
  return weights_digest(ppo.model());
}

TEST(Ppo, SameSeedSameWeightsForAnyThreadCountAnotherSeedOthers) {
  at::set_num_threads(1);
  const std::string one = train_toy(1, 7, 3);
  EXPECT_EQ(one, train_toy(2, 7, 3));
  EXPECT_EQ(one, train_toy(3, 7, 3));
  EXPECT_NE(one, train_toy(1, 8, 3));
}

// The CNN after PPO updates on a fixed random batch (2 passes of 2 minibatches, 2 shards).
ActorCritic cnn_updated(int threads, const std::string& precision, bool fused_adam = true,
                        double grad_clip = 0.0, PpoStats* stats = nullptr,
                        bool shared_trunk = false, int micro_batch = 0) {
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  spec.shared_trunk = shared_trunk;
  TrainConfig cfg;
  cfg.grad_clip = grad_clip;
  cfg.sgd_iters = 2;
  cfg.minibatch = 16;
  cfg.sgd_shards = 2;
  cfg.precision = precision;
  cfg.fused_adam = fused_adam;
  cfg.micro_batch = micro_batch;
  Ppo ppo(make_actor_critic(spec, 2, 5), cfg, threads);
  SampleBatch b;
  b.resize(1, 32, 2 * 84 * 84, 0, 2);
  uint32_t x = 1;
  for (auto& p : b.images) p = static_cast<uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
  for (int64_t i = 0; i < 32; ++i) {
    b.advantages[i] = (i % 3) - 1.0f;
    b.value_targets[i] = 0.5f;
    b.logp[i] = -2.0f;
    b.actions[2 * i] = 0.3f, b.actions[2 * i + 1] = -0.2f;
  }
  const PpoStats s = ppo.update(b, 0);
  if (stats) *stats = s;
  return ppo.model();
}

std::string cnn_update(int threads, const std::string& precision) {
  ActorCritic net = cnn_updated(threads, precision);
  return weights_digest(net);
}

torch::Tensor flat_weights(ActorCritic net) {
  std::vector<torch::Tensor> parts;
  for (const auto& p : net->parameters()) parts.push_back(p.detach().flatten());
  return torch::cat(parts);
}

// The weights cnn_updated() starts from, flat.
torch::Tensor cnn_initial_weights() {
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  return flat_weights(make_actor_critic(spec, 2, 5));
}

// The CNN's SGD passes (channels-last fp32 and bf16 replicas) give the same weights on one
// and on two threads.
TEST(Ppo, CnnUpdateIsThreadCountInvariantInFp32AndBf16) {
  at::set_num_threads(1);
  for (const char* precision : {"fp32", "bf16"}) {
    const std::string one = cnn_update(1, precision);
    EXPECT_EQ(one, cnn_update(2, precision)) << precision;
  }
  EXPECT_NE(cnn_update(1, "fp32"), cnn_update(1, "bf16"));
}

// A shared trunk's update is as thread-count invariant as two networks' are, and it moves
// the weights (cnn_updated starts from the seed-5 network).
TEST(Ppo, SharedTrunkUpdateIsThreadCountInvariant) {
  at::set_num_threads(1);
  auto digest = [](int threads) {
    ActorCritic net = cnn_updated(threads, "fp32", true, 0.0, nullptr, true);
    return weights_digest(net);
  };
  const std::string one = digest(1);
  EXPECT_EQ(one, digest(2));
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  spec.shared_trunk = true;
  ActorCritic initial = make_actor_critic(spec, 2, 5);
  EXPECT_NE(one, weights_digest(initial));
}

// With the value head on the policy's trunk, PPO still learns the toy.
TEST(Ppo, SharedTrunkSolvesTheToy) {
  at::set_num_threads(1);
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 32;
  spec.shared_trunk = true;
  Ppo ppo(make_actor_critic(spec, 1, 3), toy_config(), 2);
  const double before = collect_toy(ppo.model(), 512, 1000).mean_reward;
  for (uint64_t it = 0; it < 60; ++it) {
    Toy toy = collect_toy(ppo.model(), 512, it);
    ppo.compute_advantages(toy.batch);
    ppo.update(toy.batch, it);
  }
  const double after = collect_toy(ppo.model(), 512, 1000).mean_reward;
  EXPECT_GT(after, before + 0.7) << "before " << before << " after " << after;
}

// train.micro_batch: each shard's 8 samples in chunks of 3, 3 and 2 give the whole part's
// gradient up to rounding, the same weights on one and two threads, and a chunk as large as
// the part is the default's update bit for bit.
TEST(Ppo, MicroBatchesSumToThePartsGradient) {
  at::set_num_threads(1);
  const torch::Tensor w0 = cnn_initial_weights();
  PpoStats whole_stats, micro_stats;
  ActorCritic whole = cnn_updated(2, "fp32", true, 0.0, &whole_stats);
  ActorCritic micro = cnn_updated(2, "fp32", true, 0.0, &micro_stats, false, 3);
  const double moved = (flat_weights(whole) - w0).abs().max().item<double>();
  const double diff = (flat_weights(micro) - flat_weights(whole)).abs().max().item<double>();
  std::printf("moved %.3g, chunks of 3 vs whole parts %.3g\n", moved, diff);
  EXPECT_GT(moved, 1e-4);
  // Adam divides each step by the gradient's running scale, so a weight whose gradient is
  // near zero moves by lr whatever its rounding: 1 % of the largest move (measured: 0.12 %).
  EXPECT_LT(diff, 1e-2 * moved);
  EXPECT_GT(diff, 0.0) << "the chunks were not used: their sums round differently";
  EXPECT_NEAR(micro_stats.policy_loss, whole_stats.policy_loss, 1e-5);
  EXPECT_NEAR(micro_stats.vf_loss, whole_stats.vf_loss, 1e-5);
  EXPECT_NEAR(micro_stats.kl, whole_stats.kl, 1e-6);
  ActorCritic micro_one_thread = cnn_updated(1, "fp32", true, 0.0, nullptr, false, 3);
  EXPECT_EQ(weights_digest(micro), weights_digest(micro_one_thread));
  ActorCritic one_chunk = cnn_updated(2, "fp32", true, 0.0, nullptr, false, 8);
  EXPECT_EQ(weights_digest(whole), weights_digest(one_chunk));
}

// The fused optimizer step (rl/shard_adam.h) is libtorch's Adam up to rounding: after four
// steps of lr 5e-5 each weight moved by up to ~2e-4, and the two paths differ by far less.
TEST(Ppo, FusedAdamStepMatchesLibtorchAdam) {
  at::set_num_threads(1);
  const torch::Tensor w0 = cnn_initial_weights();
  for (const char* precision : {"fp32", "bf16"}) {
    const torch::Tensor fused = flat_weights(cnn_updated(2, precision, true));
    const torch::Tensor torch_adam = flat_weights(cnn_updated(2, precision, false));
    const double moved = (torch_adam - w0).abs().max().item<double>();
    const double diff = (fused - torch_adam).abs().max().item<double>();
    std::printf("%s: moved %.3g, fused vs libtorch %.3g\n", precision, moved, diff);
    EXPECT_GT(moved, 1e-4) << precision;
    EXPECT_LT(diff, 1e-3 * moved) << precision;
  }
}

TEST(Checkpoint, RoundTripContinuesExactlyLikeAnUninterruptedRun) {
  at::set_num_threads(1);
  const std::string path =
      (std::filesystem::temp_directory_path() / "mtc_rl_test_checkpoint.pt").string();
  const std::string uninterrupted = train_toy(1, 11, 5, path);
  // A new process's view: fresh networks and optimizer, state from the checkpoint.
  EXPECT_EQ(train_toy(1, 11, 5, "", path), uninterrupted);
  EXPECT_NE(train_toy(1, 11, 2), uninterrupted);
  std::filesystem::remove(path);
  EXPECT_THROW(train_toy(1, 11, 5, "", path), std::runtime_error);
}

// A checkpoint from before format 2 (the bare libtorch archive: no checksum) damaged in its
// TorchScript text: libtorch's parser throws a many-line std::runtime_error, not a c10::Error
// (found by fuzzing libtorch's loader, docs/reliability.md). It must be one line naming the file.
TEST(Checkpoint, DamagedLegacyArchiveIsOneLineNamingTheFile) {
  at::set_num_threads(1);
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "mtc_rl_test_legacy_src.pt").string();
  train_toy(1, 11, 2, path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string payload = bytes.substr(bytes.find('\n', bytes.find("\nfnv1a64 ") + 1) + 1);
  ASSERT_EQ(payload.rfind("PK\x03\x04", 0), 0u);
  const size_t at = payload.find("exp_avg_sq : Tensor");
  ASSERT_NE(at, std::string::npos);
  payload[at + 5] = '\'';
  const std::string legacy = (dir / "mtc_rl_test_legacy.pt").string();
  std::ofstream(legacy, std::ios::binary) << payload;
  std::string msg;
  try {
    train_toy(1, 11, 5, "", legacy);
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("cannot read checkpoint '" + legacy + "'"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  std::filesystem::remove(path);
  std::filesystem::remove(legacy);
}

// --- the stability switches (train.grad_clip, kl_stop, free_log_std, log_std_min,
// lr_schedule; docs/paper-vs-reference.md) ---

TEST(Networks, FreeLogStdIsOneLearnedVectorForEveryState) {
  NetSpec spec;
  spec.input_dim = 3;
  spec.hidden = 8;
  spec.free_log_std = true;
  ActorCritic ac = make_actor_critic(spec, 2, 1);
  auto x = torch::randn({4, 3});
  auto [mean, log_std] = ac->policy(x);
  EXPECT_EQ(mean.sizes(), (std::vector<int64_t>{4, 2}));
  EXPECT_EQ(log_std.sizes(), (std::vector<int64_t>{4, 2}));
  EXPECT_EQ(log_std.abs().max().item<float>(), 0.0f);  // std 1 at the start
  // The policy head has the means only; the log-std is a parameter of its own.
  int64_t log_std_params = 0;
  for (const auto& item : ac->named_parameters()) {
    if (item.key() == "log_std") log_std_params += item.value().numel();
  }
  EXPECT_EQ(log_std_params, 2);
  EXPECT_GT((mean.select(0, 0) - mean.select(0, 1)).abs().max().item<float>(), 0.0f);
  spec.log_std_init = -1.25;
  auto [m2, ls2] = make_actor_critic(spec, 2, 1)->policy(x);
  EXPECT_FLOAT_EQ(ls2.min().item<float>(), -1.25f);
  EXPECT_FLOAT_EQ(ls2.max().item<float>(), -1.25f);
}

TEST(Networks, SmallCnnPolicyHeadStartsNearZeroMeanAndUnitStd) {
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  auto x = torch::rand({3, 2, kPaddedSide, kPaddedSide});
  auto [m0, ls0] = make_actor_critic(spec, 2, 1)->policy(x);  // Xavier: O(0.1-1) outputs
  spec.small_policy_head = true;
  auto [m1, ls1] = make_actor_critic(spec, 2, 1)->policy(x);
  EXPECT_LT(m1.abs().max().item<float>(), 0.05f);
  EXPECT_LT(ls1.abs().max().item<float>(), 0.05f);
  EXPECT_GT(torch::cat({m0, ls0}).abs().max().item<float>(), 0.05f);
}

// train.policy_mean_init: with the small head the mean starts at the given value in every
// state, for both the state-dependent and the free log-std, and the log-std is untouched.
TEST(Networks, PolicyMeanInitSetsTheInitialMeanEverywhere) {
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  spec.small_policy_head = true;
  spec.mean_init = 0.6;
  auto x = torch::rand({3, 2, kPaddedSide, kPaddedSide});
  for (bool free_log_std : {false, true}) {
    spec.free_log_std = free_log_std;
    auto [mean, log_std] = make_actor_critic(spec, 15, 1)->policy(x);
    EXPECT_LT((mean - 0.6).abs().max().item<float>(), 0.05f) << free_log_std;
    EXPECT_LT(log_std.abs().max().item<float>(), 0.05f) << free_log_std;
  }
  RunConfig r;
  r.train.policy_mean_init = 0.6;
  EXPECT_DOUBLE_EQ(net_spec(r, 0, 4).mean_init, 0.6);
}

// A one-input MLP policy with a log-std floor of -1.5 whose output biases (means and
// log-stds) are all `bias`, so that its outputs sit far from the usual ~0.
ActorCritic policy_with_head_bias(float bias) {
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 8;
  spec.log_std_min = -1.5;
  ActorCritic ac = make_actor_critic(spec, 1, 1);
  for (auto& item : ac->named_parameters()) {
    torch::NoGradGuard no_grad;
    if (item.key() == "pi.head.bias") item.value().fill_(bias);
  }
  return ac;
}

TEST(Networks, LogStdFloorHoldsWhateverTheHeadSays) {
  ActorCritic ac = policy_with_head_bias(-6.0f);  // means and log-stds far below the floor
  auto [mean, log_std] = ac->policy(torch::zeros({2, 1}));
  EXPECT_FLOAT_EQ(log_std.min().item<float>(), -1.5f);
  EXPECT_LT(mean.max().item<float>(), -5.0f);  // the floor is on the log-std only
}

TEST(Networks, StdCeilingFallsLogLinearlyAndWinsOverTheFloor) {
  TrainConfig t;
  t.iterations = 11;
  EXPECT_TRUE(std::isinf(log_std_ceiling(t, 0)));  // off by default
  t.std_ceiling_final = 0.1;
  EXPECT_DOUBLE_EQ(log_std_ceiling(t, 0), 0.0);  // std 1 at the first iteration
  EXPECT_NEAR(log_std_ceiling(t, 5), 0.5 * std::log(0.1), 1e-12);
  EXPECT_NEAR(log_std_ceiling(t, 10), std::log(0.1), 1e-12);
  EXPECT_NEAR(log_std_ceiling(t, 20), std::log(0.1), 1e-12);  // past the end: stays there

  ActorCritic ac = policy_with_head_bias(3.0f);  // means and log-stds high
  const auto x = torch::zeros({2, 1});
  EXPECT_GT(ac->policy(x).second.min().item<float>(), 2.0f);  // no ceiling yet
  ac->set_log_std_max(-0.5);
  auto [mean, log_std] = ac->policy(x);
  EXPECT_FLOAT_EQ(log_std.max().item<float>(), -0.5f);
  EXPECT_GT(mean.min().item<float>(), 2.0f);  // the ceiling is on the log-std only
  ac->set_log_std_max(-2.3);                  // below the floor of -1.5: the ceiling wins
  EXPECT_FLOAT_EQ(ac->policy(x).second.max().item<float>(), -2.3f);
}

TEST(Ppo, StdCeilingReachesEveryShardReplica) {
  at::set_num_threads(1);
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 16;
  Ppo ppo(make_actor_critic(spec, 1, 3), toy_config(), 1);  // 2 shards
  ppo.set_log_std_max(-2.0);
  Toy toy = collect_toy(ppo.model(), 256, 0);
  EXPECT_FLOAT_EQ(toy.batch.dist_inputs[1], -2.0f);  // the rollout's model
  ppo.compute_advantages(toy.batch);
  // The update's entropy is computed on the replicas: at the ceiling in every sample.
  const PpoStats st = ppo.update(toy.batch, 0);
  EXPECT_NEAR(st.entropy, -2.0 + 0.5 + 0.5 * std::log(2.0 * M_PI), 1e-5);
}

TEST(Ppo, KlStopEndsThePassesAtTheFirstMinibatchOverTheLimit) {
  at::set_num_threads(1);
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 16;
  TrainConfig cfg = toy_config();  // 4 passes of 4 minibatches over 256 samples
  auto run = [&](double kl_stop) {
    cfg.kl_stop = kl_stop;
    Ppo ppo(make_actor_critic(spec, 1, 3), cfg, 1);
    Toy toy = collect_toy(ppo.model(), 256, 0);
    ppo.compute_advantages(toy.batch);
    return ppo.update(toy.batch, 0);
  };
  const PpoStats all = run(0.0);
  EXPECT_EQ(all.steps, 16);
  EXPECT_FALSE(all.stopped_early);
  // The first minibatch's KL is 0 (the sampling policy itself), every later one's is not.
  const PpoStats one = run(1e-6);
  EXPECT_EQ(one.steps, 1);
  EXPECT_TRUE(one.stopped_early);
}

TEST(Ppo, GradClipMeasuresTheSummedNormAndBothAdamPathsAgree) {
  at::set_num_threads(1);
  NetSpec spec;
  spec.model = "cnn";
  spec.channels = 2;
  const torch::Tensor w0 = flat_weights(make_actor_critic(spec, 2, 5));
  PpoStats st;
  const torch::Tensor unclipped = flat_weights(cnn_updated(2, "fp32", true, 0.0, &st));
  EXPECT_EQ(st.grad_norm_max, 0.0);  // measured only when clipping
  const torch::Tensor fused = flat_weights(cnn_updated(2, "fp32", true, 1e-3, &st));
  EXPECT_GT(st.grad_norm_max, 1e-3);  // so every step was clipped
  const torch::Tensor torch_adam = flat_weights(cnn_updated(2, "fp32", false, 1e-3));
  const double moved = (torch_adam - w0).abs().max().item<double>();
  EXPECT_GT(moved, 1e-5);
  EXPECT_LT((fused - torch_adam).abs().max().item<double>(), 1e-3 * moved);
  // Adam divides the scale out of its first step, but not out of later ones.
  EXPECT_GT((fused - unclipped).abs().max().item<double>(), 1e-3 * moved);
  ActorCritic bf16_1 = cnn_updated(1, "bf16", true, 1e-3);
  ActorCritic bf16_2 = cnn_updated(2, "bf16", true, 1e-3);
  EXPECT_EQ(weights_digest(bf16_1), weights_digest(bf16_2));
}

TEST(Ppo, SummedGradNormIsTheNormOfTheShardsSum) {
  auto a = torch::tensor({1.0f, 2.0f}), b = torch::tensor({3.0f, -1.0f});
  auto c = torch::tensor({0.5f}), d = torch::tensor({1.5f});
  a.mutable_grad() = torch::tensor({1.0f, 2.0f}), b.mutable_grad() = torch::tensor({3.0f, -1.0f});
  c.mutable_grad() = torch::tensor({0.5f}), d.mutable_grad() = torch::tensor({1.5f});
  // parameters {x (2 elements), y (1)} on two shards: sums (4, 1) and (2).
  const double n = summed_grad_norm({{a, c}, {b, d}});
  EXPECT_DOUBLE_EQ(n, std::sqrt(16.0 + 1.0 + 4.0));
}

// A distributed run hands the optimizer step the shards' sum (rl/shard_reduce.h) instead
// of the shards' gradients: the same weights bit for bit, replicas included, and the same
// clipping norm.
TEST(Ppo, AdamFromThePreSummedGradientIsTheShardPathsStep) {
  torch::manual_seed(3);
  const std::vector<torch::Tensor> init = {torch::randn({5, 3}), torch::randn({7})};
  auto params = [&] {
    std::vector<torch::Tensor> p;
    for (const auto& t : init) p.push_back(t.clone().requires_grad_(true));
    return p;
  };
  std::vector<torch::Tensor> m1 = params(), m2 = params();
  std::vector<std::vector<torch::Tensor>> r1 = {params(), params()}, r2 = {params(), params()};
  torch::optim::Adam o1(m1, torch::optim::AdamOptions(1e-2)),
      o2(m2, torch::optim::AdamOptions(1e-2));
  for (int step = 0; step < 3; ++step) {
    std::vector<float> summed;
    for (size_t i = 0; i < init.size(); ++i) {
      const torch::Tensor g0 = torch::randn_like(init[i]), g1 = torch::randn_like(init[i]) * 1e-3;
      r1[0][i].mutable_grad() = g0.clone(), r1[1][i].mutable_grad() = g1.clone();
      const torch::Tensor sum = g0 + g1;  // in shard order, element by element
      summed.insert(summed.end(), sum.data_ptr<float>(), sum.data_ptr<float>() + sum.numel());
    }
    EXPECT_EQ(flat_grad_norm(summed), summed_grad_norm(r1));
    shard_adam_step(o1, m1, r1, 1, 0.5f);
    shard_adam_step(o2, m2, r2, 2, 0.5f, summed.data());
    for (size_t i = 0; i < init.size(); ++i) {
      EXPECT_TRUE(torch::equal(m1[i], m2[i])) << "step " << step << " parameter " << i;
      EXPECT_TRUE(torch::equal(r2[1][i], m2[i]));
      EXPECT_FALSE(torch::equal(m1[i], init[i]));
    }
  }
}

TEST(Ppo, SwitchesKeepSameSeedSameWeightsForAnyThreadCount) {
  at::set_num_threads(1);
  auto train = [](int threads) {
    NetSpec spec;
    spec.input_dim = 1;
    spec.hidden = 16;
    spec.free_log_std = true;
    spec.log_std_min = -2.0;
    TrainConfig cfg = toy_config();
    cfg.grad_clip = 0.5;
    cfg.kl_stop = 0.05;
    Ppo ppo(make_actor_critic(spec, 1, 4), cfg, threads);
    for (int it = 0; it < 3; ++it) {
      Toy toy = collect_toy(ppo.model(), 256, it);
      ppo.compute_advantages(toy.batch);
      ppo.set_lr(scheduled_lr(cfg, it));
      ppo.update(toy.batch, it);
    }
    return weights_digest(ppo.model());
  };
  EXPECT_EQ(train(1), train(2));
}

TEST(TrainConfig, LinearScheduleFallsFromLrToZero) {
  TrainConfig t;
  t.lr = 1e-3;
  t.iterations = 4;
  EXPECT_DOUBLE_EQ(scheduled_lr(t, 2), 1e-3);  // constant by default (the reference)
  t.lr_schedule = "linear";
  EXPECT_DOUBLE_EQ(scheduled_lr(t, 0), 1e-3);
  EXPECT_DOUBLE_EQ(scheduled_lr(t, 2), 0.5e-3);
  EXPECT_DOUBLE_EQ(scheduled_lr(t, 4), 0.0);
  EXPECT_DOUBLE_EQ(scheduled_lr(t, 9), 0.0);  // a resumed run past its end
}

}  // namespace
}  // namespace mtc::rl

namespace mtc::rl {
namespace {

// train.bootstrap_horizon: a step cut by the horizon bootstraps from the value of the state
// its action was taken in (cut, not done); without it the return ends there (done), as FLOW
// + RLlib did. A segment's last step keeps that bootstrap too.
// train.select_by grid_min_gain: the score is the worst evaluation-grid setting's mean (speed
// with the waiting vehicles at 0) over all-HV's there, each setting evaluated as a
// one-setting evaluation would be; the same episodes every time it runs.
TEST(TrainingEvaluation, GridMinGainIsTheWorstSettingsRatioToAllHv) {
  RunConfig cfg;
  cfg.env = env::default_config("merge");
  cfg.env.observation = "precise";
  cfg.env.horizon_steps = 60;
  cfg.train.eval_every = 1;
  cfg.train.eval_envs = 1;
  cfg.train.seed = 3;
  cfg.train.select_by = "grid_min_gain";
  env::VecEnv probe(cfg.env, 1, 1, 1);
  NetSpec spec;
  spec.input_dim = probe.vector_dim();
  const ActorCritic model = make_actor_critic(spec, probe.num_slots(), 4);
  TrainingEvaluation grid(cfg, model, 1, true);
  ASSERT_TRUE(grid.enabled());
  const double score = grid.run(cfg, "grid_min_gain");
  EXPECT_EQ(grid.run(cfg, "grid_min_gain"), score);

  double worst = INFINITY;
  const auto settings = env::grid_settings(env::environment_spec("merge").grids.front());
  ASSERT_EQ(settings.size(), 5u);
  std::vector<double> ratios;
  for (const env::BaselineSetting& setting : settings) {
    RunConfig one = cfg;
    one.env = env::at_setting(cfg.env, setting);
    one.train.select_by = "mean_speed_with_backlog";
    TrainingEvaluation single(one, model, 1, true);
    env::EnvConfig hv = one.env;
    hv.all_hv = true;
    const double ref =
        env::run_baseline(hv, "eval", setting, 10, 3 + 2000003).mean_speed_with_backlog.mean;
    ratios.push_back(single.run(one, "mean_speed_with_backlog") / ref);
    worst = std::min(worst, ratios.back());
  }
  EXPECT_EQ(score, worst);
  // The settings differ, so the minimum is a choice among them, not one setting repeated.
  EXPECT_NE(*std::max_element(ratios.begin(), ratios.end()), worst);
  EXPECT_FALSE(TrainingEvaluation(cfg, model, 1, false).enabled());
}

TEST(Rollout, HorizonCutsBootstrapOnlyWhenAskedTo) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.warmup_steps = 10;
  c.horizon_steps = 20;
  for (const bool on : {false, true}) {
    env::VecEnv vec(c, 2, 3, 1);
    NetSpec spec;
    spec.input_dim = vec.vector_dim();
    Rollout ro(vec, make_actor_critic(spec, 1, 4), c.action_range[0], c.action_range[1], 5);
    ro.set_bootstrap_horizon(on);
    SampleBatch b;
    RolloutStats stats;
    ro.collect(40, 0, 0, false, b, stats);
    ASSERT_EQ(stats.episodes.size(), 4u);
    for (int64_t e = 0; e < 2; ++e) {
      for (int64_t t = 0; t < 40; ++t) {
        const int64_t s = e * 40 + t;
        const bool horizon = t % 20 == 19;
        EXPECT_EQ(b.done[s], horizon && !on) << s;
        EXPECT_EQ(b.cut[s], horizon && on) << s;
        if (horizon && on) {
          EXPECT_EQ(b.next_values[s], b.values[s]) << s;
        }
      }
    }
  }
}

}  // namespace
}  // namespace mtc::rl

namespace mtc::rl {
namespace {

// train.reward_scale: the value targets are the returns of the scaled rewards (so, with
// values of 0, exactly scaled), the rewards in the batch stay as they were, and scale 1
// changes nothing.
TEST(Ppo, RewardScaleScalesValueTargetsNotTheBatch) {
  at::set_num_threads(1);
  NetSpec spec;
  spec.input_dim = 1;
  spec.hidden = 8;
  TrainConfig cfg = toy_config();
  Ppo base(make_actor_critic(spec, 1, 3), cfg, 2);
  cfg.reward_scale = 0.25;
  Ppo scaled(make_actor_critic(spec, 1, 3), cfg, 2);
  Toy a = collect_toy(base.model(), 64, 7), b = a;
  std::fill(a.batch.values.begin(), a.batch.values.end(), 0.0f);
  std::fill(b.batch.values.begin(), b.batch.values.end(), 0.0f);
  const std::vector<float> rewards = b.batch.rewards;
  base.compute_advantages(a.batch);
  scaled.compute_advantages(b.batch);
  EXPECT_EQ(b.batch.rewards, rewards);
  for (size_t i = 0; i < rewards.size(); ++i) {
    EXPECT_FLOAT_EQ(b.batch.value_targets[i], 0.25f * a.batch.value_targets[i]) << i;
    EXPECT_NEAR(b.batch.advantages[i], a.batch.advantages[i], 1e-5) << i;  // standardised
  }
}

}  // namespace
// Without a job the queue hands out every job once, in order, and returns what was put in
// job order (the distributed path is tests/distributed_jobs_test.sh).
TEST(WorkQueue, OneProcessClaimsEveryJobInOrderAndKeepsResults) {
  rl::WorkQueue q(nullptr, "test");
  EXPECT_TRUE(q.lead());
  std::vector<int64_t> claimed;
  for (int64_t k; (k = q.claim(3)) >= 0;) {
    claimed.push_back(k);
    if (k != 1) q.put(k, "r" + std::to_string(k));
  }
  EXPECT_EQ(claimed, (std::vector<int64_t>{0, 1, 2}));
  EXPECT_EQ(q.claim(3), -1);
  EXPECT_EQ(q.finish(3), (std::vector<std::string>{"r0", "", "r2"}));
}

}  // namespace mtc::rl

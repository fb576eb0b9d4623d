#include "train_cases.h"

#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <string>

#include "rl/ppo.h"

namespace mtc::bench {
namespace {

// A batch of random frames and plausible PPO inputs: the update's cost does not depend on
// the values, only on the shapes.
rl::SampleBatch random_batch(int64_t channels, int64_t action_dim, int64_t n, int64_t vector_dim) {
  rl::SampleBatch b;
  b.resize(1, n, channels * rl::kFramePixels, vector_dim, action_dim);
  uint32_t x = 12345;
  for (auto& p : b.images) p = static_cast<uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
  for (auto& v : b.vectors) v = static_cast<float>((x = x * 1664525u + 1013904223u) >> 24) / 256;
  for (int64_t i = 0; i < n; ++i) {
    b.logp[i] = -1.0f;
    b.values[i] = 0.0f;
    b.advantages[i] = (i % 2) ? 1.0f : -1.0f;
    b.value_targets[i] = 1.0f;
    for (int64_t a = 0; a < action_dim; ++a) {
      b.actions[i * action_dim + a] = 0.1f;
      b.dist_inputs[i * 2 * action_dim + a] = 0.0f;
      b.dist_inputs[i * 2 * action_dim + action_dim + a] = 0.0f;
    }
  }
  return b;
}

// Removes `suffix` from the end of `s`; whether it was there.
bool strip_suffix(std::string& s, const std::string& suffix) {
  if (s.size() <= suffix.size() || s.compare(s.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  s.resize(s.size() - suffix.size());
  return true;
}

// variant: "libtorch_fp32" = one shard, libtorch's own 2 intra-op threads and its Adam (the
// baseline); "sharded_fp32" / "sharded_bf16" = two single-threaded shards on 2 threads with
// the fused optimizer step (mtc's update); "sharded_bf16_torch_adam" = the bf16 shards with
// libtorch's Adam (what the fused step saves); "sharded_fp32_shared_trunk" = mtc's fp32 update
// with the value head on the policy's trunk (train.shared_trunk: one CNN instead of two);
// "sharded_fp32_precise_critic" = the same with the value network an MLP over the ring's 3
// precise-state floats (train.critic_obs: precise; registered for one frame, the ring).
// A "_mb512" suffix runs the variant with the fast profile's minibatch of 512 instead of the
// reference's 128: a minibatch's activations grow with it (with 15 channels, a shard's 256
// padded input frames alone are 119 MB), so the per-sample cost may too. "_micro64" then
// computes each shard's part in chunks of 64 (train.micro_batch: the same gradient).
void ppo_update(benchmark::State& bs, int64_t channels, std::string variant) {
  constexpr int64_t kBatch = 1024;
  const int64_t action_dim = channels;  // ring 1 RV, merge 5 slots, bottleneck 15
  rl::TrainConfig cfg;
  cfg.sgd_iters = 1;
  cfg.minibatch = 128;
  if (strip_suffix(variant, "_micro64")) cfg.micro_batch = 64;
  if (strip_suffix(variant, "_mb512")) cfg.minibatch = 512;
  const bool baseline = variant == "libtorch_fp32";
  cfg.sgd_shards = baseline ? 1 : 2;
  cfg.precision = variant.rfind("sharded_bf16", 0) == 0 ? "bf16" : "fp32";  // the rest: fp32
  cfg.fused_adam = !baseline && variant != "sharded_bf16_torch_adam";
  cfg.channels_last = !baseline;  // the baseline is libtorch's default layout
  rl::NetSpec spec;
  spec.model = "cnn";
  spec.channels = channels;
  spec.shared_trunk = variant == "sharded_fp32_shared_trunk";
  constexpr int64_t kRingPreciseDim = 3;  // the ring's headway observation
  if (variant == "sharded_fp32_precise_critic") spec.critic_input_dim = kRingPreciseDim;
  rl::Ppo ppo(rl::make_actor_critic(spec, action_dim, 1), cfg, baseline ? 1 : 2);
  const rl::SampleBatch b = random_batch(channels, action_dim, kBatch, spec.critic_input_dim);
  // The baseline's shard runs on this thread; let libtorch use both cores inside it. The
  // sharded variants pin libtorch to one thread per shard themselves.
  if (baseline) at::set_num_threads(2);
  uint64_t key = 0;
  for (auto _ : bs) {
    ppo.update(b, key++);
  }
  at::set_num_threads(1);
  bs.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(kBatch),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

void register_train_cases() {
  for (int64_t c : {1, 5, 15}) {
    for (const char* v :
         {"libtorch_fp32", "sharded_fp32", "sharded_fp32_shared_trunk", "sharded_bf16",
          "sharded_bf16_torch_adam", "sharded_fp32_mb512", "sharded_fp32_mb512_micro64",
          "sharded_fp32_shared_trunk_mb512", "sharded_fp32_shared_trunk_mb512_micro64"}) {
      benchmark::RegisterBenchmark(
          ("ppo_update/" + std::string(v) + "/c" + std::to_string(c)).c_str(),
          [c, v](benchmark::State& s) { ppo_update(s, c, v); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  benchmark::RegisterBenchmark(
      "ppo_update/sharded_fp32_precise_critic/c1",
      [](benchmark::State& s) { ppo_update(s, 1, "sharded_fp32_precise_critic"); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace mtc::bench

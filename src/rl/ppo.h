#pragma once
// The PPO update as RLlib 1.5's torch policy computes it: clipped surrogate, adaptive KL
// penalty, clipped value loss, entropy bonus; Adam; `sgd_iters` passes over the batch in
// shuffled minibatches (a fresh permutation per pass; a last partial minibatch is dropped);
// the KL coefficient adapts once per iteration from the last pass's mean KL.
//
// Determinism for any thread count: each minibatch is split into a fixed number of shards
// (train.sgd_shards, part of the config), each shard's loss and gradient are computed by a
// single-threaded libtorch on its own replica of the networks, and the gradients are summed
// in shard order. Threads only decide which shards run at the same time.
//
// Across processes (set_group): rank r of N computes shards [r S / N, (r + 1) S / N), and
// per minibatch one fixed-order all-reduce of one flat buffer (rl/shard_reduce.h) sums
// every rank's shards in shard order; every rank then takes the same Adam step from the
// same sum: N processes x T threads give the weights of one process with the same S.
#include <torch/torch.h>

#include <cstdint>
#include <memory>

#include "rl/kl_controller.h"
#include "rl/networks.h"
#include "rl/process_group.h"
#include "rl/sample_batch.h"
#include "rl/shard_reduce.h"
#include "rl/train_config.h"

namespace mtc::rl {

struct PpoStats {
  double total_loss = 0.0, policy_loss = 0.0, vf_loss = 0.0;
  double kl = 0.0;  // mean over the last pass's minibatches
  double entropy = 0.0;
  double kl_coeff = 0.0;       // the coefficient used during this update
  int64_t minibatches = 0;     // in the last pass (the statistics above are its means)
  int64_t steps = 0;           // optimizer steps taken, all passes
  bool stopped_early = false;  // train.kl_stop ended the passes
  double grad_norm_max = 0.0;  // largest minibatch gradient norm (with train.grad_clip)
};

class Ppo {
 public:
  // threads: how many shards run at once (results do not depend on it).
  Ppo(ActorCritic model, const TrainConfig& cfg, int threads = 1);

  // GAE over each env's steps, then advantages standardised over the batch.
  void compute_advantages(SampleBatch& b) const;
  // sgd_iters passes; `shuffle_key` addresses the permutations (e.g. the iteration).
  PpoStats update(const SampleBatch& b, uint64_t shuffle_key);
  // Adam's learning rate from now on (train.lr_schedule).
  void set_lr(double lr);
  // The policy's log-std ceiling from now on, in the model and every shard replica
  // (train.std_ceiling_final).
  void set_log_std_max(double v);
  // Shares the update with the other ranks of `group` (nullptr: this process alone).
  // Needs at least as many shards as ranks.
  void set_group(ProcessGroup* group);

  ActorCritic& model() { return model_; }
  torch::optim::Adam& optimizer() { return *opt_; }
  KlController& kl() { return kl_; }

  // Converts samples idx[0..n) of b into the network input (uint8 frames -> padded floats)
  // in `scratch`.
  static torch::Tensor gather_obs(const SampleBatch& b, const int64_t* idx, int64_t n,
                                  std::vector<float>& scratch);
  // Image samples straight into bfloat16 (the bf16 shards' input).
  static torch::Tensor gather_images_bf16(const SampleBatch& b, const int64_t* idx, int64_t n,
                                          std::vector<c10::BFloat16>& scratch);

 private:
  struct ShardSums {
    double total = 0, policy = 0, vf = 0, kl = 0, entropy = 0;
    void to(float* dst) const;  // as 10 floats' bytes (an exchange buffer's slot)
    void from(const float* src);
    ShardSums& operator+=(const ShardSums& o) {
      total += o.total, policy += o.policy, vf += o.vf, kl += o.kl, entropy += o.entropy;
      return *this;
    }
  };
  // Loss and gradient of samples idx[0..n) on replica r, scaled by 1 / minibatch, in chunks
  // of train.micro_batch.
  ShardSums shard_grad(const SampleBatch& b, const int64_t* idx, int64_t n, int64_t minibatch,
                       size_t r);
  // One chunk's loss sums; its gradient is added to replica r's .grad().
  ShardSums chunk_grad(const SampleBatch& b, const int64_t* idx, int64_t n, int64_t minibatch,
                       size_t r);

  // train.fused_adam false: sum the gradients into the master's .grad(), libtorch's Adam
  // step, then copy the weights into the replicas.
  void torch_adam_step(const std::vector<torch::Tensor>& params,
                       const std::vector<std::vector<torch::Tensor>>& replica_params);
  // The same with the gradient summed across ranks (summed_).
  void summed_torch_adam_step(const std::vector<torch::Tensor>& params,
                              const std::vector<std::vector<torch::Tensor>>& replica_params);
  // This rank's shards' gradients and loss sums into the ordered all-reduce: summed_ holds
  // the minibatch's gradient (every parameter, flat, fp32), sums every shard's sums.
  void reduce_shards(std::vector<ShardSums>& sums,
                     const std::vector<std::vector<torch::Tensor>>& replica_params);

  ActorCritic model_;
  TrainConfig cfg_;
  int threads_;
  std::unique_ptr<torch::optim::Adam> opt_;
  KlController kl_;
  std::vector<ActorCritic> replicas_;                  // one per shard
  std::vector<std::vector<float>> scratch_;            // one per shard
  std::vector<std::vector<c10::BFloat16>> scratch16_;  // one per shard (bf16 images)
  ProcessGroup* group_ = nullptr;
  std::unique_ptr<ShardReducer> reducer_;  // with a group
  std::vector<std::vector<float>> flat_;   // this rank's shards, flat (reduce_shards)
  std::vector<float> summed_, extras_;
};

// A permutation of 0..n-1, a pure function of (seed, key, pass).
std::vector<int64_t> permutation(int64_t n, uint64_t seed, uint64_t key, uint32_t pass);

}  // namespace mtc::rl

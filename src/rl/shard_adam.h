#pragma once
// The optimizer step of the sharded PPO update, fused: sum the shards' gradients (in shard
// order), take one Adam step on the fp32 master weights, and write the new weights into
// every shard's replica (rounded to bf16 where the replica computes in bf16), in one pass
// over memory, split across threads. libtorch's Adam makes seven passes over each tensor
// on one thread, and the reduction and the replicas' copies three more: at minibatch 128
// those serial passes took a quarter of an update's time (docs/training.md).
//
// The state (exp_avg, exp_avg_sq, step) and hyperparameters stay torch::optim::Adam's own,
// so checkpoints are unchanged. Every element is computed alone, so the result does not
// depend on the thread count.
#include <torch/torch.h>

#include <vector>

namespace mtc::rl {

// master[i] is the fp32 master tensor of parameter i; replicas[s][i] the same parameter on
// shard s, whose .grad() holds the shard's gradient.
// grad_scale multiplies the summed gradient (global-norm clipping; 1 leaves it exact).
// summed: when not null, the shards' gradient already summed (a distributed run's,
// rl/shard_reduce.h), every parameter in order, flat fp32; the replicas' gradients are then
// not read.
void shard_adam_step(torch::optim::Adam& opt, const std::vector<torch::Tensor>& master,
                     const std::vector<std::vector<torch::Tensor>>& replicas, int threads,
                     float grad_scale = 1.0f, const float* summed = nullptr);

// The global L2 norm of the shards' summed gradient, over every parameter: summed per
// element in shard order, squares accumulated in double in parameter order (one thread, so
// the same for any thread count).
double summed_grad_norm(const std::vector<std::vector<torch::Tensor>>& replicas);
// The same norm of an already summed gradient (the same additions in the same order).
double flat_grad_norm(const std::vector<float>& summed);

// Copies the master weights into every replica (after construction or a checkpoint load).
void broadcast_weights(const std::vector<torch::Tensor>& master,
                       const std::vector<std::vector<torch::Tensor>>& replicas);

}  // namespace mtc::rl

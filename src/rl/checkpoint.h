#pragma once
// Checkpoints: weights, Adam state, the KL coefficient and the counters, in libtorch's
// archive inside a self-describing, checksummed file (rl/checkpoint_file.h), replaced
// atomically (io/atomic_file.h), so a run killed at any moment leaves the previous
// checkpoint intact. Nothing else is needed to resume bit-exactly: rollout noise and
// minibatch shuffles are counter-based (seed, iteration).
#include <cmath>
#include <cstdint>
#include <string>

#include "rl/checkpoint_file.h"
#include "rl/networks.h"
#include "rl/ppo.h"
#include "rl/train_config.h"

namespace mtc::rl {

struct CheckpointMeta {
  int64_t iteration = 0;         // iterations completed
  int64_t env_steps = 0;         // RL steps sampled so far
  double wall_s = 0.0;           // training seconds so far (across resumes)
  double best_eval = -INFINITY;  // best deterministic evaluation so far (-inf: none)
  int64_t best_iteration = 0;    // its iteration (0: none, or a checkpoint from before format 2)
  bool legacy = false;           // read from a bare libtorch archive (no header, no checksum)
};

// What a checkpoint of this run must say about itself: environment, observation, model and
// its parameter shapes, the run config (the counters are left at zero).
CheckpointHeader run_identity(const RunConfig& cfg, const NetSpec& spec, int64_t slots,
                              ActorCritic& model);

// Writes path atomically and returns the bytes written (best.pt is the same bytes).
// `identity` describes the run (run_identity); empty fields are left empty in the header.
// Throws one line naming the file on any failure (a full disk included).
std::string save_checkpoint(const std::string& path, Ppo& ppo, const CheckpointMeta& meta,
                            const CheckpointHeader& identity = {});
// The bytes save_checkpoint writes, without writing them (rank 0 sends its start state to
// the other ranks of a distributed run as these).
std::string checkpoint_bytes(Ppo& ppo, const CheckpointMeta& meta,
                             const CheckpointHeader& identity = {});
// Loads checkpoint bytes (checksum checked; `source` names them in errors).
CheckpointMeta load_checkpoint_bytes(const std::string& bytes, const std::string& source, Ppo& ppo);
// Checks the file (checksum, and against `expect` when given: env, observation, model,
// config) before loading anything; throws std::runtime_error with one line naming the path.
CheckpointMeta load_checkpoint(const std::string& path, Ppo& ppo,
                               const CheckpointHeader* expect = nullptr);
// Loads only the weights (evaluation), with the same checks.
CheckpointMeta load_weights(const std::string& path, ActorCritic& model,
                            const CheckpointHeader* expect = nullptr);
// The header of a checkpoint file (checksum verified), or legacy = true for a bare archive.
CheckpointFile read_checkpoint_file(const std::string& path);

// FNV-1a over every parameter's bytes, in registration order: equal weights, equal digest.
std::string weights_digest(ActorCritic& model);

}  // namespace mtc::rl

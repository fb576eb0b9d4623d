#pragma once
// The checkpoint file around libtorch's archive (torch-free, so it can be checked and fuzzed
// without libtorch):
//
//   mtc-checkpoint 2\n
//   {"env": ..., "observation": ..., "model": ..., "config": <run config YAML>, ...}\n
//   fnv1a64 <16 hex digits>\n          <- over the two lines above and the payload
//   <payload: libtorch's archive of weights, Adam state and KL coefficient>
//
// The header says what the weights are for (environment, observation, model shape, the run
// config they were trained with) and where training stood (iteration, best evaluation), so a
// checkpoint that does not belong to a run is refused in one line before anything is touched,
// and any flipped byte is found before libtorch parses the payload. Files from before this
// format (a bare libtorch zip archive, "PK\3\4") still load, unchecked (`legacy`).
#include <cmath>
#include <cstdint>
#include <string>

namespace mtc::rl {

struct CheckpointHeader {
  std::string env, observation;
  std::string model;         // "cnn" | "mlp"
  std::string shape;         // human summary of the network (mismatch messages)
  std::string shape_digest;  // digest of every parameter's name and size
  std::string config;        // the run config (YAML) the weights were trained with
  int64_t iteration = 0;     // iterations completed
  int64_t env_steps = 0;     // RL steps sampled so far
  double wall_s = 0.0;       // training seconds so far (across resumes)
  // The best deterministic evaluation so far and its iteration (0: none yet): best.pt must
  // hold that iteration, and is rebuilt from this file when a kill came in between.
  double best_eval = -INFINITY;
  int64_t best_iteration = 0;
  std::string weights_digest;  // weights_digest() of the model in the payload
};

struct CheckpointFile {
  CheckpointHeader header;
  std::string payload;  // libtorch's archive
  bool legacy = false;  // a bare archive from before format 2: no header, no checksum
};

// The file's bytes for header + payload.
std::string encode_checkpoint(const CheckpointHeader& h, const std::string& payload);
// Parses and verifies the bytes of `path` (for messages). Throws std::runtime_error with one
// line naming the file: not a checkpoint, truncated, checksum mismatch, unknown format.
CheckpointFile decode_checkpoint(const std::string& bytes, const std::string& path);

// FNV-1a 64 of bytes, as 16 hex digits.
std::string fnv1a64_hex(const std::string& bytes);

// The first way in which `found` (a checkpoint's header) does not belong to the run that
// `expected` describes (env, observation, model, shape, config except train.iterations), as
// one line naming `path`; "" when it belongs.
std::string checkpoint_mismatch(const CheckpointHeader& found, const CheckpointHeader& expected,
                                const std::string& path);

}  // namespace mtc::rl

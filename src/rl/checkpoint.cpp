#include "rl/checkpoint.h"

#include <fmt/format.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "sim/fnv.h"

namespace mtc::rl {
namespace {

// Kept inside the archive too, so that its payload alone is a complete old-style checkpoint.
void write_meta(torch::serialize::OutputArchive& ar, const CheckpointMeta& m) {
  ar.write("meta_iteration", torch::tensor(m.iteration, torch::kInt64));
  ar.write("meta_env_steps", torch::tensor(m.env_steps, torch::kInt64));
  ar.write("meta_wall_s", torch::tensor(m.wall_s, torch::kFloat64));
}

CheckpointMeta read_meta(torch::serialize::InputArchive& ar) {
  CheckpointMeta m;
  torch::Tensor t;
  ar.read("meta_iteration", t), m.iteration = t.item<int64_t>();
  ar.read("meta_env_steps", t), m.env_steps = t.item<int64_t>();
  ar.read("meta_wall_s", t), m.wall_s = t.item<double>();
  m.legacy = true;
  return m;
}

CheckpointMeta meta_of(const CheckpointHeader& h) {
  return {h.iteration, h.env_steps, h.wall_s, h.best_eval, h.best_iteration, false};
}

// Every parameter's and buffer's name and size: what libtorch's load must find.
std::string shape_digest(ActorCritic& model) {
  std::string s;
  for (const auto& p : model->named_parameters()) {
    s += p.key() + ":";
    for (const int64_t d : p.value().sizes()) s += std::to_string(d) + ",";
    s += ";";
  }
  return fnv1a64_hex(s);
}

// Decodes, then checks shape and run before libtorch sees a byte of the payload.
CheckpointFile open_checked(const std::string& path, ActorCritic& model,
                            const CheckpointHeader* expect) {
  CheckpointFile f = read_checkpoint_file(path);
  if (f.legacy) return f;
  if (expect) {
    const std::string why = checkpoint_mismatch(f.header, *expect, path);
    if (!why.empty()) throw std::runtime_error(why);
  } else if (f.header.shape_digest != shape_digest(model)) {
    throw std::runtime_error("checkpoint '" + path + "' holds a " + f.header.model + " (" +
                             f.header.shape + ") that does not fit this model");
  }
  return f;
}

torch::serialize::InputArchive archive_of(const CheckpointFile& f, const std::string& path) {
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(f.payload.data(), f.payload.size());
  } catch (const std::exception&) {
    // Not only c10::Error: a damaged TorchScript part of the archive throws a many-line
    // std::runtime_error from libtorch's parser (found by fuzzing libtorch's loader with a
    // clang build; docs/reliability.md). Only pre-format-2 files and forged ones get here.
    throw std::runtime_error("cannot read checkpoint '" + path +
                             "' (damaged or not an mtc checkpoint)");
  }
  return ar;
}

void check_weights(const CheckpointFile& f, ActorCritic& model, const std::string& path) {
  if (!f.legacy && weights_digest(model) != f.header.weights_digest) {
    throw std::runtime_error("checkpoint '" + path +
                             "' loaded other weights than its header names");
  }
}

}  // namespace

CheckpointHeader run_identity(const RunConfig& cfg, const NetSpec& spec, int64_t slots,
                              ActorCritic& model) {
  CheckpointHeader h;
  h.env = cfg.env.env;
  h.observation = cfg.env.observation;
  h.model = spec.model;
  h.shape = spec.model == "cnn"
                ? fmt::format("{} frame(s) of 84x84, {} slot(s)", spec.channels, slots)
                : fmt::format("{} inputs, {}-{} tanh, {} slot(s)", spec.input_dim, spec.hidden,
                              spec.hidden, slots);
  if (spec.shared_trunk) h.shape += ", value head on the policy's trunk";
  if (spec.critic_input_dim > 0) {
    h.shape += fmt::format(", value net over {} precise inputs", spec.critic_input_dim);
  }
  h.shape_digest = shape_digest(model);
  h.config = to_yaml(cfg);
  return h;
}

namespace {

std::string encode_state(const std::string& path, Ppo& ppo, const CheckpointMeta& meta,
                         const CheckpointHeader& identity) {
  std::ostringstream payload;
  try {
    torch::serialize::OutputArchive ar;
    ppo.model()->save(ar);
    torch::serialize::OutputArchive opt;
    ppo.optimizer().save(opt);
    ar.write("optimizer", opt);
    ar.write("kl_coeff", torch::tensor(ppo.kl().coeff(), torch::kFloat64));
    write_meta(ar, meta);
    ar.save_to(payload);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot serialize checkpoint '" + path + "' (libtorch failed)");
  }
  CheckpointHeader h = identity;
  if (h.shape_digest.empty()) h.shape_digest = shape_digest(ppo.model());
  h.iteration = meta.iteration, h.env_steps = meta.env_steps, h.wall_s = meta.wall_s;
  h.best_eval = meta.best_eval, h.best_iteration = meta.best_iteration;
  h.weights_digest = weights_digest(ppo.model());
  return encode_checkpoint(h, payload.str());
}

// The archive's weights, optimizer and KL coefficient into ppo.
CheckpointMeta load_state(const CheckpointFile& f, const std::string& path, Ppo& ppo) {
  auto ar = archive_of(f, path);
  try {
    ppo.model()->load(ar);
    torch::serialize::InputArchive opt;
    ar.read("optimizer", opt);
    ppo.optimizer().load(opt);
    torch::Tensor t;
    ar.read("kl_coeff", t);
    ppo.kl().set_coeff(t.item<double>());
    const CheckpointMeta legacy = read_meta(ar);
    check_weights(f, ppo.model(), path);
    return f.legacy ? legacy : meta_of(f.header);
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint '" + path + "' does not fit this run's model");
  }
}

}  // namespace

std::string save_checkpoint(const std::string& path, Ppo& ppo, const CheckpointMeta& meta,
                            const CheckpointHeader& identity) {
  std::string bytes = encode_state(path, ppo, meta, identity);
  io::write_file_atomic(path, bytes, "checkpoint");
  return bytes;
}

std::string checkpoint_bytes(Ppo& ppo, const CheckpointMeta& meta,
                             const CheckpointHeader& identity) {
  return encode_state("(in memory)", ppo, meta, identity);
}

CheckpointMeta load_checkpoint_bytes(const std::string& bytes, const std::string& source,
                                     Ppo& ppo) {
  return load_state(decode_checkpoint(bytes, source), source, ppo);
}

CheckpointFile read_checkpoint_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("no checkpoint at '" + path + "'");
  return decode_checkpoint(io::read_file(path, "checkpoint"), path);
}

CheckpointMeta load_checkpoint(const std::string& path, Ppo& ppo, const CheckpointHeader* expect) {
  return load_state(open_checked(path, ppo.model(), expect), path, ppo);
}

CheckpointMeta load_weights(const std::string& path, ActorCritic& model,
                            const CheckpointHeader* expect) {
  const CheckpointFile f = open_checked(path, model, expect);
  auto ar = archive_of(f, path);
  try {
    model->load(ar);
    const CheckpointMeta legacy = read_meta(ar);
    check_weights(f, model, path);
    return f.legacy ? legacy : meta_of(f.header);
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint '" + path + "' does not fit this run's model");
  }
}

std::string weights_digest(ActorCritic& model) {
  uint64_t h = sim::kFnvOffsetBasis;
  for (const auto& p : model->parameters()) {
    auto c = p.detach().contiguous();
    h = sim::fnv1a(c.data_ptr(), static_cast<size_t>(c.nbytes()), h);
  }
  return fmt::format("{:016x}", h);
}

}  // namespace mtc::rl

#include "rl/checkpoint.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace mtc::rl {
namespace {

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
  return m;
}

torch::serialize::InputArchive open(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("no checkpoint at '" + path + "'");
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot read checkpoint '" + path +
                             "' (damaged or not an mtc checkpoint)");
  }
  return ar;
}

}  // namespace

void save_checkpoint(const std::string& path, Ppo& ppo, const CheckpointMeta& meta) {
  torch::serialize::OutputArchive ar;
  ppo.model()->save(ar);
  torch::serialize::OutputArchive opt;
  ppo.optimizer().save(opt);
  ar.write("optimizer", opt);
  ar.write("kl_coeff", torch::tensor(ppo.kl().coeff(), torch::kFloat64));
  write_meta(ar, meta);
  const std::string tmp = path + ".tmp";
  ar.save_to(tmp);
  std::filesystem::rename(tmp, path);
}

CheckpointMeta load_checkpoint(const std::string& path, Ppo& ppo) {
  auto ar = open(path);
  try {
    ppo.model()->load(ar);
    torch::serialize::InputArchive opt;
    ar.read("optimizer", opt);
    ppo.optimizer().load(opt);
    torch::Tensor t;
    ar.read("kl_coeff", t);
    ppo.kl().set_coeff(t.item<double>());
    return read_meta(ar);
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint '" + path + "' does not fit this run's model");
  }
}

CheckpointMeta load_weights(const std::string& path, ActorCritic& model) {
  auto ar = open(path);
  try {
    model->load(ar);
    return read_meta(ar);
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint '" + path + "' does not fit this run's model");
  }
}

std::string weights_digest(ActorCritic& model) {
  uint64_t h = 1469598103934665603ull;
  for (const auto& p : model->parameters()) {
    auto c = p.detach().contiguous();
    const auto* bytes = static_cast<const uint8_t*>(c.data_ptr());
    for (size_t i = 0; i < static_cast<size_t>(c.nbytes()); ++i) {
      h = (h ^ bytes[i]) * 1099511628211ull;
    }
  }
  return fmt::format("{:016x}", h);
}

}  // namespace mtc::rl

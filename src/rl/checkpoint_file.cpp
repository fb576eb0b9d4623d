#include "rl/checkpoint_file.h"

#include <fmt/format.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "io/config.h"
#include "sim/fnv.h"

namespace mtc::rl {
namespace {

constexpr const char* kMagic = "mtc-checkpoint 2\n";
constexpr const char* kChecksumTag = "fnv1a64 ";

uint64_t fnv1a64(uint64_t h, const std::string& bytes) {
  return sim::fnv1a(bytes.data(), bytes.size(), h);
}
constexpr uint64_t kFnvBasis = sim::kFnvOffsetBasis;

// JSON has no infinities: "no evaluation yet" is written as null.
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json to_json(const CheckpointHeader& h) {
  return {{"env", h.env},
          {"observation", h.observation},
          {"model", h.model},
          {"shape", h.shape},
          {"shape_digest", h.shape_digest},
          {"iteration", h.iteration},
          {"env_steps", h.env_steps},
          {"wall_s", h.wall_s},
          {"best_eval", number_or_null(h.best_eval)},
          {"best_iteration", h.best_iteration},
          {"weights_digest", h.weights_digest},
          {"config", h.config}};
}

// Counters are whole numbers >= 0 in JSON's integer form: nlohmann's get<int64_t> would
// convert 1e300 with undefined behaviour, and a negative count means nothing to a resume.
int64_t count(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  // nlohmann keeps a non-negative integer as unsigned, a negative one as signed.
  const bool ok = v.is_number_unsigned() ? v.get<uint64_t>() <= uint64_t{INT64_MAX}
                                         : v.is_number_integer() && v.get<int64_t>() >= 0;
  if (!ok) throw std::invalid_argument(std::string("'") + key + "' is not a count");
  return v.get<int64_t>();
}

double finite(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw std::invalid_argument(std::string("'") + key + "' is not a finite number");
  }
  return v.get<double>();
}

CheckpointHeader from_json(const nlohmann::json& j) {
  CheckpointHeader h;
  h.env = j.at("env").get<std::string>();
  h.observation = j.at("observation").get<std::string>();
  h.model = j.at("model").get<std::string>();
  h.shape = j.at("shape").get<std::string>();
  h.shape_digest = j.at("shape_digest").get<std::string>();
  h.iteration = count(j, "iteration");
  h.env_steps = count(j, "env_steps");
  h.wall_s = finite(j, "wall_s");
  h.best_eval = j.at("best_eval").is_null() ? -INFINITY : finite(j, "best_eval");
  h.best_iteration = count(j, "best_iteration");
  h.weights_digest = j.at("weights_digest").get<std::string>();
  h.config = j.at("config").get<std::string>();
  return h;
}

[[noreturn]] void damaged(const std::string& path, const std::string& why) {
  throw std::runtime_error("checkpoint '" + path + "' is damaged (" + why +
                           "); restore it from a copy or start a new run");
}

}  // namespace

std::string fnv1a64_hex(const std::string& bytes) {
  return fmt::format("{:016x}", fnv1a64(kFnvBasis, bytes));
}

std::string encode_checkpoint(const CheckpointHeader& h, const std::string& payload) {
  const std::string head = std::string(kMagic) + to_json(h).dump() + "\n";
  const uint64_t sum = fnv1a64(fnv1a64(kFnvBasis, head), payload);
  return head + fmt::format("{}{:016x}\n", kChecksumTag, sum) + payload;
}

CheckpointFile decode_checkpoint(const std::string& bytes, const std::string& path) {
  CheckpointFile f;
  if (bytes.rfind("PK\x03\x04", 0) == 0) {  // libtorch's zip archive: written before format 2
    f.legacy = true;
    f.payload = bytes;
    return f;
  }
  if (bytes.rfind("mtc-checkpoint ", 0) != 0) {
    throw std::runtime_error("'" + path + "' is not an mtc checkpoint");
  }
  if (bytes.rfind(kMagic, 0) != 0) {
    throw std::runtime_error("checkpoint '" + path +
                             "' has a format this mtc does not know (a newer mtc wrote it?)");
  }
  const size_t head_end = bytes.find('\n', std::string(kMagic).size());
  if (head_end == std::string::npos) damaged(path, "truncated header");
  const size_t sum_end = bytes.find('\n', head_end + 1);
  const size_t tag = head_end + 1, tag_len = std::string(kChecksumTag).size();
  if (sum_end == std::string::npos || sum_end != tag + tag_len + 16 ||
      bytes.compare(tag, tag_len, kChecksumTag) != 0) {
    damaged(path, "no checksum line");
  }
  const std::string head = bytes.substr(0, head_end + 1);
  f.payload = bytes.substr(sum_end + 1);
  const std::string want = bytes.substr(tag + tag_len, 16);
  const std::string got = fmt::format("{:016x}", fnv1a64(fnv1a64(kFnvBasis, head), f.payload));
  if (want != got) damaged(path, "checksum " + got + ", header says " + want);
  try {
    f.header = from_json(nlohmann::json::parse(head.substr(std::string(kMagic).size())));
  } catch (const nlohmann::json::exception& e) {
    damaged(path, std::string("header: ") + e.what());
  } catch (const std::invalid_argument& e) {
    damaged(path, std::string("header: ") + e.what());
  }
  // The run config is compared key by key with the run's (checkpoint_mismatch): one that does
  // not parse is damage of this file, not a YAML error without a file name (found by
  // tests/fuzz/checkpoint_fuzz.cpp).
  std::string duplicate;
  try {
    io::top_level_scalar(f.header.config, "config", "env");
    duplicate = io::first_duplicate_yaml_key(f.header.config);
  } catch (const io::ConfigError& e) {
    damaged(path, std::string("header: run ") + e.what());
  }
  if (!duplicate.empty()) damaged(path, "header: run config sets " + duplicate + " twice");
  return f;
}

std::string checkpoint_mismatch(const CheckpointHeader& found, const CheckpointHeader& expected,
                                const std::string& path) {
  const std::string pre = "checkpoint '" + path + "' ";
  if (found.env != expected.env || found.observation != expected.observation) {
    return pre + fmt::format("is for {} with {} observations, this run is {} with {}", found.env,
                             found.observation, expected.env, expected.observation);
  }
  if (found.model != expected.model || found.shape_digest != expected.shape_digest) {
    return pre + fmt::format("holds a {} ({}), this run builds a {} ({})", found.model, found.shape,
                             expected.model, expected.shape);
  }
  const io::YamlDifference d =
      io::first_yaml_difference(found.config, expected.config, {"train.iterations"});
  if (!d.key.empty()) {
    return pre + fmt::format(
                     "was trained with {}: {}, this run has {}: {} (config.yaml was edited, or "
                     "the checkpoint comes from another run)",
                     d.key, d.a, d.key, d.b);
  }
  return "";
}

}  // namespace mtc::rl

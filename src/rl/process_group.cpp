#include "rl/process_group.h"

#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

namespace mtc::rl {
namespace {

std::string first_line(const std::string& s) {
  const std::string line = s.substr(0, s.find('\n'));
  // c10d's own messages carry "Exception raised from ..." trailers after the first line.
  return line.substr(0, line.find(" Exception raised from"));
}

const char* env_or_null(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

int env_int(const char* name, int lo, int hi) {
  const char* v = env_or_null(name);
  if (!v) throw std::invalid_argument(std::string("distributed training needs ") + name);
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  if (*end != '\0' || x < lo || x > hi) {
    throw std::invalid_argument(
        fmt::format("{}={} is not an integer from {} to {}", name, v, lo, hi));
  }
  return static_cast<int>(x);
}

bool is_loopback(const std::string& addr) {
  return addr == "localhost" || addr.rfind("127.", 0) == 0 || addr == "::1";
}

std::string at_key(int rank) { return "mtc-at-" + std::to_string(rank); }

}  // namespace

std::optional<DistSpec> dist_spec_from_environment(double timeout_s) {
  DistSpec s;
  s.timeout_s = timeout_s;
  if (env_or_null("WORLD_SIZE")) {
    s.world = env_int("WORLD_SIZE", 1, 65536);
    s.rank = env_int("RANK", 0, s.world - 1);
  } else if (env_or_null("SLURM_NTASKS")) {
    s.world = env_int("SLURM_NTASKS", 1, 65536);
    s.rank = env_int("SLURM_PROCID", 0, s.world - 1);
  } else {
    return std::nullopt;
  }
  if (s.world == 1) return std::nullopt;
  if (const char* addr = env_or_null("MASTER_ADDR")) {
    s.master_addr = addr;
    s.master_port = env_int("MASTER_PORT", 1, 65535);
  } else if (const char* file = env_or_null("MTC_STORE_FILE")) {
    s.store_file = file;
  } else {
    throw std::invalid_argument(
        "distributed training needs MASTER_ADDR and MASTER_PORT (a TCPStore on rank 0) or "
        "MTC_STORE_FILE (a FileStore on a file every rank sees)");
  }
  if (const char* ifname = env_or_null("GLOO_SOCKET_IFNAME")) s.interface = ifname;
  return s;
}

struct ProcessGroup::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> pg;
};

ProcessGroup::ProcessGroup(const DistSpec& spec) : spec_(spec), impl_(std::make_unique<Impl>()) {
  const auto timeout =
      std::chrono::milliseconds(static_cast<int64_t>(std::max(0.001, spec.timeout_s) * 1000));
  const std::string where =
      spec.master_addr.empty()
          ? "the FileStore '" + spec.store_file + "'"
          : fmt::format("the master {}:{}", spec.master_addr, spec.master_port);
  try {
    if (!spec.master_addr.empty()) {
      c10d::TCPStoreOptions o;
      o.port = static_cast<uint16_t>(spec.master_port);
      o.isServer = spec.rank == 0;
      o.numWorkers = static_cast<size_t>(spec.world);
      o.waitWorkers = false;  // the process group's rendezvous waits for everyone
      o.timeout = timeout;
      impl_->store = c10::make_intrusive<c10d::TCPStore>(spec.master_addr, o);
    } else {
      impl_->store = c10::make_intrusive<c10d::FileStore>(spec.store_file, spec.world);
      impl_->store->setTimeout(timeout);
    }
  } catch (const std::exception& e) {
    const std::string why = first_line(e.what());
    if (why.find("Address already in use") != std::string::npos) {
      throw std::runtime_error(fmt::format(
          "rank 0 cannot serve the TCPStore on port {}: the port is in use (pick another "
          "MASTER_PORT)",
          spec.master_port));
    }
    throw std::runtime_error(fmt::format("rank {} cannot reach {} within {} s: {}", spec.rank,
                                         where, spec.timeout_s, why));
  }
  auto opts = c10d::ProcessGroupGloo::Options::create();
  opts->timeout = timeout;
  try {
    if (!spec.interface.empty()) {
      opts->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(spec.interface));
    } else if (spec.master_addr.empty() || is_loopback(spec.master_addr)) {
      opts->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    } else {
      opts->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    }
    impl_->pg =
        c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, spec.rank, spec.world, opts);
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("rank {} of {}: the ranks did not all meet through {} within {} s: {}",
                    spec.rank, spec.world, where, spec.timeout_s, first_line(e.what())));
  }
}

ProcessGroup::~ProcessGroup() = default;

void ProcessGroup::fail(const char* what, const std::string& cause) {
  // Which ranks had not reached this collective? Ask the store, briefly: a dead rank 0
  // takes the TCPStore with it.
  std::string culprits;
  const std::lock_guard<std::mutex> lock(store_mutex_);
  try {
    impl_->store->setTimeout(std::chrono::milliseconds(2000));
    for (int r = 0; r < spec_.world; ++r) {
      if (r == spec_.rank) continue;
      uint64_t at = 0;
      if (impl_->store->check({at_key(r)})) {
        const auto v = impl_->store->get(at_key(r));
        at = std::stoull(std::string(v.begin(), v.end()));
      }
      if (at < seq_) {
        culprits +=
            fmt::format("{}rank {} (at collective {})", culprits.empty() ? "" : ", ", r, at);
      }
    }
    culprits = culprits.empty() ? "every rank reached it; one failed inside it"
                                : culprits + " did not reach it: died or hung";
  } catch (const std::exception&) {
    culprits = spec_.master_addr.empty() ? "the FileStore is unreachable"
                                         : "rank 0 (it serves the TCPStore) is gone";
  }
  throw std::runtime_error(fmt::format("rank {} of {}: {} (collective {}) failed: {} ({})",
                                       spec_.rank, spec_.world, what, seq_, culprits,
                                       first_line(cause)));
}

void ProcessGroup::run(const char* what, const std::function<void()>& collective) {
  ++seq_;
  try {
    const std::string at = std::to_string(seq_);
    const std::lock_guard<std::mutex> lock(store_mutex_);
    impl_->store->set(at_key(spec_.rank), std::vector<uint8_t>(at.begin(), at.end()));
  } catch (const std::exception& e) {
    fail(what, e.what());
  }
  try {
    collective();
  } catch (const std::exception& e) {
    fail(what, e.what());
  }
}

void ProcessGroup::allgather(const void* in, size_t bytes, void* out, const char* what) {
  run(what, [&] {
    const auto n = static_cast<int64_t>(bytes);
    std::vector<at::Tensor> input{torch::from_blob(const_cast<void*>(in), {n}, torch::kUInt8)};
    std::vector<std::vector<at::Tensor>> output(1);
    auto* dst = static_cast<uint8_t*>(out);
    for (int r = 0; r < spec_.world; ++r) {
      output[0].push_back(
          torch::from_blob(dst + static_cast<size_t>(r) * bytes, {n}, torch::kUInt8));
    }
    impl_->pg->allgather(output, input)->wait();
    // Gloo gathers into its own buffers when the outputs are not one flat tensor: copy back
    // where they are not ours.
    for (int r = 0; r < spec_.world; ++r) {
      if (output[0][r].data_ptr() != dst + static_cast<size_t>(r) * bytes) {
        std::memcpy(dst + static_cast<size_t>(r) * bytes, output[0][r].data_ptr(), bytes);
      }
    }
  });
  bytes_in_ += bytes;
  bytes_out_ += bytes * static_cast<uint64_t>(spec_.world);
}

void ProcessGroup::alltoall(const void* in, size_t bytes, void* out, const char* what) {
  const auto total = static_cast<int64_t>(bytes) * spec_.world;
  run(what, [&] {
    at::Tensor input = torch::from_blob(const_cast<void*>(in), {total}, torch::kUInt8);
    at::Tensor output = torch::from_blob(out, {total}, torch::kUInt8);
    std::vector<int64_t> equal_splits;  // empty: world equal blocks
    impl_->pg->alltoall_base(output, input, equal_splits, equal_splits)->wait();
  });
  bytes_in_ += static_cast<uint64_t>(total);
  bytes_out_ += static_cast<uint64_t>(total);
}

std::vector<std::string> ProcessGroup::allgather_strings(const std::string& mine,
                                                         const char* what) {
  const uint64_t len = mine.size();
  std::vector<uint64_t> lens(static_cast<size_t>(spec_.world));
  allgather(&len, sizeof len, lens.data(), what);
  uint64_t most = 0;
  for (uint64_t l : lens) most = std::max(most, l);
  std::string padded = mine;
  padded.resize(std::max<uint64_t>(most, 1));
  std::string all(padded.size() * static_cast<size_t>(spec_.world), '\0');
  allgather(padded.data(), padded.size(), all.data(), what);
  std::vector<std::string> out;
  for (int r = 0; r < spec_.world; ++r) out.push_back(all.substr(r * padded.size(), lens[r]));
  return out;
}

std::string ProcessGroup::broadcast(const std::string& mine, const char* what) {
  uint64_t len = spec_.rank == 0 ? mine.size() : 0;
  auto bcast = [&](void* data, size_t bytes) {
    run(what, [&] {
      std::vector<at::Tensor> t{
          torch::from_blob(data, {static_cast<int64_t>(bytes)}, torch::kUInt8)};
      c10d::BroadcastOptions o;
      o.rootRank = 0;
      impl_->pg->broadcast(t, o)->wait();
    });
  };
  bcast(&len, sizeof len);
  std::string out = spec_.rank == 0 ? mine : std::string(len, '\0');
  if (len > 0) bcast(out.data(), len);
  bytes_in_ += spec_.rank == 0 ? len : 0;
  bytes_out_ += len;
  return out;
}

void ProcessGroup::store_failed(const std::exception& e) {
  throw std::runtime_error(fmt::format("rank {} of {}: {} ({})", spec_.rank, spec_.world,
                                       spec_.master_addr.empty()
                                           ? "the FileStore is unreachable"
                                           : "rank 0 (it serves the TCPStore) is gone",
                                       first_line(e.what())));
}

int64_t ProcessGroup::store_add(const std::string& key, int64_t delta) {
  const std::lock_guard<std::mutex> lock(store_mutex_);
  try {
    return impl_->store->add(key, delta);
  } catch (const std::exception& e) {
    store_failed(e);
  }
}

void ProcessGroup::store_set(const std::string& key, const std::string& value) {
  const std::lock_guard<std::mutex> lock(store_mutex_);
  try {
    impl_->store->set(key, std::vector<uint8_t>(value.begin(), value.end()));
  } catch (const std::exception& e) {
    store_failed(e);
  }
}

std::optional<std::string> ProcessGroup::store_get(const std::string& key) {
  const std::lock_guard<std::mutex> lock(store_mutex_);
  try {
    if (!impl_->store->check({key})) return std::nullopt;
    const std::vector<uint8_t> v = impl_->store->get(key);
    return std::string(v.begin(), v.end());
  } catch (const std::exception& e) {
    store_failed(e);
  }
}

}  // namespace mtc::rl

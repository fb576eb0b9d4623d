#include "rl/batch_gather.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace mtc::rl {

EnvSlice env_slice(int32_t envs, int rank, int world) {
  const auto lo = static_cast<int32_t>(static_cast<int64_t>(rank) * envs / world);
  const auto hi = static_cast<int32_t>(static_cast<int64_t>(rank + 1) * envs / world);
  return {lo, hi - lo};
}

namespace {

// One env's samples in every per-sample buffer, in a fixed order (advantages and value
// targets are computed after the gather, on every rank).
template <typename Batch, typename F>
void for_each_field(Batch& b, F&& f) {
  f(b.images, b.image_bytes);
  f(b.vectors, b.vector_dim);
  f(b.actions, b.action_dim);
  f(b.dist_inputs, 2 * b.action_dim);
  f(b.logp, 1);
  f(b.values, 1);
  f(b.rewards, 1);
  f(b.done, 1);
  f(b.cut, 1);
  f(b.next_values, 1);
}

size_t env_bytes(const SampleBatch& b) {
  size_t n = 0;
  for_each_field(b, [&](const auto& v, int64_t width) {
    n += sizeof(v[0]) * static_cast<size_t>(width * b.steps);
  });
  return n;
}

}  // namespace

void gather_batch(ProcessGroup& g, int32_t envs, const SampleBatch& mine, SampleBatch& full) {
  full.resize(envs, mine.steps, mine.image_bytes, mine.vector_dim, mine.action_dim);
  const int world = g.world();
  int32_t most = 0;
  for (int r = 0; r < world; ++r) most = std::max(most, env_slice(envs, r, world).count);
  const size_t per_env = env_bytes(mine);
  const size_t per_rank = per_env * static_cast<size_t>(most);
  std::vector<uint8_t> send(per_rank, 0), recv(per_rank * static_cast<size_t>(world));
  // Field by field, each field's envs contiguous (env-major, as in the batch).
  {
    uint8_t* dst = send.data();
    for_each_field(mine, [&](const auto& v, int64_t width) {
      const size_t n = sizeof(v[0]) * static_cast<size_t>(width * mine.steps);
      std::memcpy(dst, v.data(), n * static_cast<size_t>(mine.envs));
      dst += n * static_cast<size_t>(most);
    });
  }
  g.allgather(send.data(), per_rank, recv.data(), "rollout all-gather");
  for (int r = 0; r < world; ++r) {
    const EnvSlice sl = env_slice(envs, r, world);
    const uint8_t* src = recv.data() + static_cast<size_t>(r) * per_rank;
    auto write = [&](auto& v, int64_t width) {
      const size_t n = sizeof(v[0]) * static_cast<size_t>(width * mine.steps);
      std::memcpy(reinterpret_cast<uint8_t*>(v.data()) + n * static_cast<size_t>(sl.first), src,
                  n * static_cast<size_t>(sl.count));
      src += n * static_cast<size_t>(most);
    };
    for_each_field(full, write);
  }
}

std::vector<EpisodeResult> gather_episodes(ProcessGroup& g,
                                           const std::vector<EpisodeResult>& mine) {
  std::string bytes(mine.size() * sizeof(EpisodeResult), '\0');
  if (!mine.empty()) std::memcpy(bytes.data(), mine.data(), bytes.size());
  std::vector<EpisodeResult> all;
  for (const std::string& part : g.allgather_strings(bytes, "episode all-gather")) {
    const size_t n = part.size() / sizeof(EpisodeResult);
    const size_t at = all.size();
    all.resize(at + n);
    if (n > 0) std::memcpy(all.data() + at, part.data(), n * sizeof(EpisodeResult));
  }
  std::stable_sort(all.begin(), all.end(), [](const EpisodeResult& a, const EpisodeResult& b) {
    return a.step != b.step ? a.step < b.step : a.env < b.env;
  });
  return all;
}

}  // namespace mtc::rl

#include "rl/shard_reduce.h"

#include <algorithm>
#include <cstring>

namespace mtc::rl {

ShardReducer::ShardReducer(ProcessGroup& group, int64_t shards) : group_(group), shards_(shards) {}

int64_t ShardReducer::first(int r) const {
  return static_cast<int64_t>(r) * shards_ / group_.world();
}

void ShardReducer::reduce(const std::vector<const float*>& local, size_t numel, size_t extra,
                          std::vector<float>& summed, std::vector<float>& extras) {
  const int world = group_.world(), me = group_.rank();
  auto chunk_begin = [&](int q) { return numel * static_cast<size_t>(q) / world; };
  size_t most_chunk = 0;
  int64_t most_shards = 0;
  for (int q = 0; q < world; ++q) {
    most_chunk = std::max(most_chunk, chunk_begin(q + 1) - chunk_begin(q));
    most_shards = std::max(most_shards, first(q + 1) - first(q));
  }
  // The all-to-all's block for rank q: this rank's shards' chunk q, each followed by its
  // extras, padded to the largest chunk and shard count.
  const size_t slot = most_chunk + extra;
  const size_t block = slot * static_cast<size_t>(most_shards);
  send_.assign(block * static_cast<size_t>(world), 0.0f);
  recv_.resize(block * static_cast<size_t>(world));
  for (int q = 0; q < world; ++q) {
    const size_t lo = chunk_begin(q), n = chunk_begin(q + 1) - lo;
    for (size_t j = 0; j < local.size(); ++j) {
      float* dst = send_.data() + static_cast<size_t>(q) * block + j * slot;
      std::memcpy(dst, local[j] + lo, n * sizeof(float));
      std::memcpy(dst + most_chunk, local[j] + numel, extra * sizeof(float));
    }
  }
  group_.alltoall(send_.data(), block * sizeof(float), recv_.data(), "gradient reduce-scatter");

  // This rank's chunk, summed in shard order as one process sums every element.
  const size_t lo = chunk_begin(me), n = chunk_begin(me + 1) - lo;
  chunk_.assign(most_chunk, 0.0f);
  extras.resize(static_cast<size_t>(shards_) * extra);
  for (int64_t s = 0; s < shards_; ++s) {
    int r = 0;
    while (first(r + 1) <= s) ++r;
    const float* src =
        recv_.data() + static_cast<size_t>(r) * block + static_cast<size_t>(s - first(r)) * slot;
    if (s == 0) {
      std::copy_n(src, n, chunk_.data());
    } else {
      for (size_t e = 0; e < n; ++e) chunk_[e] += src[e];
    }
    std::memcpy(extras.data() + static_cast<size_t>(s) * extra, src + most_chunk,
                extra * sizeof(float));
  }
  gathered_.resize(most_chunk * static_cast<size_t>(world));
  group_.allgather(chunk_.data(), most_chunk * sizeof(float), gathered_.data(),
                   "gradient all-gather");
  summed.resize(numel);
  for (int q = 0; q < world; ++q) {
    std::copy_n(gathered_.data() + static_cast<size_t>(q) * most_chunk,
                chunk_begin(q + 1) - chunk_begin(q), summed.data() + chunk_begin(q));
  }
}

}  // namespace mtc::rl

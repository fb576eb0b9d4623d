#pragma once
// The sum of S gradient shards spread over the ranks of a ProcessGroup, bit-identical to one
// process summing them in shard order, with the traffic of an all-reduce: a fixed-order
// reduce-scatter (one all-to-all: rank q receives every shard's chunk q of the flat
// gradient and sums it in shard order, s = 0..S-1, exactly as one process sums each
// element) and an all-gather of the summed chunks. Gloo's own all-reduce sums in an order
// that depends on the ring and the chunking, so its float result depends on N.
//
// Per minibatch and rank: about (S / N + 1) x P x (N - 1) / N floats each way for P
// parameters (2 P (N - 1) / N at S = N, a ring all-reduce's), in two collectives.
#include <cstdint>
#include <vector>

#include "rl/process_group.h"

namespace mtc::rl {

class ShardReducer {
 public:
  ShardReducer(ProcessGroup& group, int64_t shards);

  // Shards [first(r), first(r + 1)) belong to rank r.
  int64_t first(int r) const;

  // local[j]: shard first(rank) + j as `numel` floats to be summed, then `extra` floats
  // carried to every rank unchanged (the shard's loss sums). summed: the shards' sum
  // (numel floats), extras: every shard's extra floats (S x extra), on every rank.
  void reduce(const std::vector<const float*>& local, size_t numel, size_t extra,
              std::vector<float>& summed, std::vector<float>& extras);

 private:
  ProcessGroup& group_;
  int64_t shards_;
  std::vector<float> send_, recv_, chunk_, gathered_;  // kept across minibatches
};

}  // namespace mtc::rl

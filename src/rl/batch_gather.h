#pragma once
// A distributed iteration's rollout, put back together: every rank collected its slice of
// the run's envs (env_slice), and one all-gather gives every rank the whole SampleBatch in
// env order, as one process would have collected it, so that the advantages, the
// minibatch shuffles and the update are the same computation on every rank. The finished
// episodes come to every rank too, in one process's order (step, then env).
#include <cstdint>
#include <vector>

#include "rl/process_group.h"
#include "rl/sample_batch.h"

namespace mtc::rl {

// Envs [first, first + count) of `envs` belong to rank `rank` of `world`.
struct EnvSlice {
  int32_t first = 0, count = 0;
};
EnvSlice env_slice(int32_t envs, int rank, int world);

// What the progress log needs of an episode, gathered from every rank.
struct EpisodeResult {
  int64_t step = 0;  // of the rollout it ended at
  int32_t env = 0;   // among all the run's envs
  double episode_return = 0.0, paper_metric = 0.0;
};

// mine: this rank's slice (rank r's envs); full: the whole batch (envs in order), sized here.
void gather_batch(ProcessGroup& g, int32_t envs, const SampleBatch& mine, SampleBatch& full);

// Every rank's episodes, sorted as one process finds them: by step, then env.
std::vector<EpisodeResult> gather_episodes(ProcessGroup& g, const std::vector<EpisodeResult>& mine);

}  // namespace mtc::rl

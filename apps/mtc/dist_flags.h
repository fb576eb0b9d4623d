#pragma once
// The distributed-job flags that train, reproduce and sweep share (docs/distributed.md):
// --nproc N starts N local ranks of the same command; a launcher's RANK / WORLD_SIZE or
// SLURM_PROCID / SLURM_NTASKS join a job instead.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

#include "rl/process_group.h"

namespace mtc::app {

struct DistFlags {
  int nproc = 1;
  std::string store = "file";
  int master_port = 0;
  double dist_timeout = 300;
};

// `what`: what the ranks share, for --nproc's help.
void add_dist_flags(CLI::App* cmd, DistFlags& f, const std::string& what);

// The job this process is a rank of, or null for one process. Without a job around it,
// --nproc N > 1 starts the N ranks (this command again, each told its rank), waits for
// them, sets *launched and returns null: the caller then returns, its work done by the ranks.
std::unique_ptr<rl::ProcessGroup> join_job(const DistFlags& f, bool* launched);

// Runs body; in a job (group not null) a failure ends this rank at once with its one-line
// message and exit status 1: c10d's Gloo threads may still wait on a dead or hung peer, and
// tearing them down can block. What is on disk is as safe as after a SIGKILL
// (docs/reliability.md); the launcher or the scheduler sees the exit status.
void run_as_rank(const rl::ProcessGroup* group, const std::function<void()>& body);

}  // namespace mtc::app

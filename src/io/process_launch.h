#pragma once
// `--nproc N` on one host: N copies of this very command, each told its rank the way any
// launcher tells it (RANK, WORLD_SIZE, LOCAL_RANK and the rendezvous variables), watched
// until they end. The first rank to fail is named (its exit status or signal); the others
// get `grace_s` to notice and fail on their own (their collectives do), then are killed and
// named too, so a job never outlives a dead or hung rank by more than the grace.
#include <string>
#include <utility>
#include <vector>

namespace mtc::io {

struct LaunchSpec {
  int nproc = 1;
  std::vector<std::string> argv;                         // what every rank runs
  std::vector<std::pair<std::string, std::string>> env;  // set in every rank (rendezvous)
  std::vector<std::string> unset;                        // removed from every rank's
  double grace_s = 10;
};

// Runs the ranks; returns "" when every rank exited 0, else one line naming the first
// failure (what happened to each rank is printed to stderr as it happens).
std::string launch_local(const LaunchSpec& spec);

// This process's own command line (/proc/self/cmdline), to start its copies with.
std::vector<std::string> own_command_line();

// A TCP port on 127.0.0.1 that was free a moment ago (the kernel's pick).
int free_local_port();

}  // namespace mtc::io

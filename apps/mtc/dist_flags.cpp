#include "dist_flags.h"

#include <fmt/format.h>
#include <stdlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "io/process_launch.h"

namespace mtc::app {
namespace {

// --nproc N without a job around it: start the N ranks and wait for them.
void launch_ranks(const DistFlags& f) {
  io::LaunchSpec l;
  l.nproc = f.nproc;
  l.argv = io::own_command_line();
  l.grace_s = 10;
  char dir[] = "/tmp/mtc-store-XXXXXX";
  if (f.store == "tcp") {
    const int port = f.master_port > 0 ? f.master_port : io::free_local_port();
    l.env = {{"MASTER_ADDR", "127.0.0.1"}, {"MASTER_PORT", std::to_string(port)}};
    l.unset = {"MTC_STORE_FILE"};
  } else {
    if (!::mkdtemp(dir)) throw std::runtime_error("cannot create a folder for the FileStore");
    l.env = {{"MTC_STORE_FILE", std::string(dir) + "/store"}};
    l.unset = {"MASTER_ADDR", "MASTER_PORT"};
  }
  const std::string failed = io::launch_local(l);
  if (f.store != "tcp") std::filesystem::remove_all(dir);
  if (!failed.empty()) throw std::runtime_error(failed);
}

}  // namespace

void add_dist_flags(CLI::App* cmd, DistFlags& f, const std::string& what) {
  cmd->add_option("--nproc", f.nproc,
                  "processes on this host (" + what +
                      "); a launcher's RANK / WORLD_SIZE or SLURM_PROCID / SLURM_NTASKS join a "
                      "job instead")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--store", f.store,
                  "with --nproc: rendezvous through a FileStore (file) or a TCPStore on "
                  "127.0.0.1 (tcp)")
      ->check(CLI::IsMember({"file", "tcp"}));
  cmd->add_option("--master-port", f.master_port,
                  "with --nproc --store tcp: the TCPStore's port (default: a free one)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--dist-timeout", f.dist_timeout,
                  "seconds a rank waits for the others at start-up and at each exchange before "
                  "the job fails naming the missing rank")
      ->check(CLI::Range(0.1, 86400.0));
}

std::unique_ptr<rl::ProcessGroup> join_job(const DistFlags& f, bool* launched) {
  *launched = false;
  const std::optional<rl::DistSpec> job = rl::dist_spec_from_environment(f.dist_timeout);
  if (f.nproc > 1 && !job) {
    launch_ranks(f);
    *launched = true;
    return nullptr;
  }
  if (job && f.nproc > 1 && job->world != f.nproc) {
    throw std::invalid_argument(
        fmt::format("--nproc {} inside a job of {} ranks (WORLD_SIZE)", f.nproc, job->world));
  }
  if (!job) return nullptr;
  return std::make_unique<rl::ProcessGroup>(*job);
}

void run_as_rank(const rl::ProcessGroup* group, const std::function<void()>& body) {
  if (!group) return body();
  try {
    body();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    fmt::print(stderr, "mtc: {}\n", what.substr(0, what.find('\n')));
    std::fflush(stderr);
    std::_Exit(1);
  }
}

}  // namespace mtc::app

#include "io/process_launch.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

namespace mtc::io {
namespace {

// The ranks' pids, for the signal handler (a SIGTERM or SIGHUP to the launcher ends them
// too; SIGINT from a terminal reaches them directly, they share its process group).
constexpr int kMaxRanks = 4096;
volatile pid_t g_pids[kMaxRanks];
volatile int g_count = 0;

void forward_signal(int sig) {
  for (int i = 0; i < g_count; ++i) {
    if (g_pids[i] > 0) ::kill(g_pids[i], sig);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

std::string describe(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return fmt::format("was killed by signal {} ({})", sig, ::strsignal(sig));
  }
  return fmt::format("exited with status {}", WEXITSTATUS(status));
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::vector<std::string> own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> argv;
  size_t at = 0;
  while (at < all.size()) {
    const size_t end = all.find('\0', at);
    argv.push_back(all.substr(at, end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  if (argv.empty()) throw std::runtime_error("cannot read this process's command line");
  return argv;
}

int free_local_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("cannot find a free TCP port: " + why);
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

std::string launch_local(const LaunchSpec& spec) {
  if (spec.nproc < 1 || spec.nproc > kMaxRanks) throw std::invalid_argument("--nproc: 1..4096");
  std::vector<pid_t> pids;
  for (int r = 0; r < spec.nproc; ++r) {
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (pid_t p : pids) ::kill(p, SIGKILL);
      throw std::runtime_error(std::string("cannot start a rank: ") + std::strerror(errno));
    }
    if (pid == 0) {
      for (const auto& name : spec.unset) ::unsetenv(name.c_str());
      for (const auto& [k, v] : spec.env) ::setenv(k.c_str(), v.c_str(), 1);
      ::setenv("RANK", std::to_string(r).c_str(), 1);
      ::setenv("LOCAL_RANK", std::to_string(r).c_str(), 1);
      ::setenv("WORLD_SIZE", std::to_string(spec.nproc).c_str(), 1);
      std::vector<char*> argv;
      for (const auto& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv("/proc/self/exe", argv.data());
      fmt::print(stderr, "mtc: rank {}: cannot run {}: {}\n", r, spec.argv[0],
                 std::strerror(errno));
      ::_exit(127);
    }
    pids.push_back(pid);
    g_pids[r] = pid;
    g_count = r + 1;
  }
  ::signal(SIGTERM, forward_signal);
  ::signal(SIGHUP, forward_signal);

  std::string first;     // the first failure, one line
  double deadline = -1;  // once a rank failed: when the rest are killed
  int running = spec.nproc;
  std::vector<bool> killed(pids.size(), false);
  while (running > 0) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, deadline < 0 ? 0 : WNOHANG);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) break;
    if (pid == 0) {
      if (now_s() >= deadline) {
        for (size_t r = 0; r < pids.size(); ++r) {
          if (pids[r] > 0 && !killed[r]) {
            fmt::print(stderr,
                       "mtc: rank {} (pid {}) still runs {:.0f} s after the failure: killed\n", r,
                       pids[r], spec.grace_s);
            ::kill(pids[r], SIGKILL);
            killed[r] = true;
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    size_t r = 0;
    while (r < pids.size() && pids[r] != pid) ++r;
    if (r == pids.size()) continue;
    pids[r] = -1;
    g_pids[r] = -1;
    --running;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok || killed[r]) continue;
    fmt::print(stderr, "mtc: rank {} of {} (pid {}) {}\n", r, spec.nproc, pid, describe(status));
    if (first.empty()) {
      first = fmt::format("rank {} of {} {}; the job stopped", r, spec.nproc, describe(status));
      deadline = now_s() + spec.grace_s;
    }
  }
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGHUP, SIG_DFL);
  g_count = 0;
  return first;
}

}  // namespace mtc::io

#include "test_hooks.h"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>

namespace mtc::app {

std::function<void(int64_t)> fault_hook_from_environment(int rank) {
  const char* only = std::getenv("MTC_TEST_RANK");
  if (only && std::atoi(only) != rank) return nullptr;
  const char* kill_at = std::getenv("MTC_TEST_KILL_AT_ITERATION");
  const char* hang_at = std::getenv("MTC_TEST_HANG_AT_ITERATION");
  if (!kill_at && !hang_at) return nullptr;
  const int64_t kill_it = kill_at ? std::atoll(kill_at) : -1;
  const int64_t hang_it = hang_at ? std::atoll(hang_at) : -1;
  return [kill_it, hang_it](int64_t it) {
    if (it == kill_it) ::kill(::getpid(), SIGKILL);
    if (it == hang_it) {
      for (;;) ::pause();
    }
  };
}

}  // namespace mtc::app

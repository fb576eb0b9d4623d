#pragma once
// Fault injection for the shell tests (tests/distributed*_test.sh, docs/distributed.md),
// read from the environment by the command line only, never by the libraries:
// MTC_TEST_KILL_AT_ITERATION=N SIGKILLs the process half-way through training iteration N
// (after its rollout), MTC_TEST_HANG_AT_ITERATION=N makes it stop there for good; with
// MTC_TEST_RANK=r only the process that is rank r of its job does.
#include <cstdint>
#include <functional>

namespace mtc::app {

// rank: this process's rank in its job (0 without one). Empty when no hook is asked for.
std::function<void(int64_t iteration)> fault_hook_from_environment(int rank);

}  // namespace mtc::app

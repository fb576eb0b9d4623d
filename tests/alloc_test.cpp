// sim::step never allocates (step.h): its memory is the State's, sized when the state is
// made. Global operator new is replaced in this binary (its own, so that no other test
// runs with it) by one that counts calls while counting is switched on.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/build.h"
#include "scenarios/registry.h"
#include "sim/step.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<int64_t> g_allocations{0};

void* counted_alloc(std::size_t n, std::size_t align) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  if (n == 0) n = 1;
  void* p = align > alignof(std::max_align_t)
                ? std::aligned_alloc(align, (n + align - 1) / align * align)
                : std::malloc(n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n, 0); }
void* operator new[](std::size_t n) { return counted_alloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return counted_alloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_alloc(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_alloc(n, 0);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_alloc(n, 0);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace mtc {
namespace {

// Allocations made by fn() on any thread.
template <class Fn>
int64_t allocations_in(Fn&& fn) {
  g_allocations = 0;
  g_counting = true;
  fn();
  g_counting = false;
  return g_allocations.load();
}

TEST(StepAllocations, TheCounterSeesAnAllocation) {
  std::vector<int> v;
  EXPECT_GE(allocations_in([&] { v.resize(1000); }), 1);
}

// Steps `steps` times on a thread that has never stepped before (as a VecEnv's pool may
// do), counting the allocations of those steps only (not the thread's start).
int64_t step_allocations(const scenarios::Scenario& sc, sim::State& s, int steps) {
  std::atomic<bool> go{false}, done{false};
  std::thread worker([&] {
    while (!go) std::this_thread::yield();
    for (int t = 0; t < steps; ++t) sim::step(sc.network, sc.params, s);
    done = true;
  });
  const int64_t n = allocations_in([&] {
    go = true;
    while (!done) std::this_thread::yield();
  });
  worker.join();
  return n;
}

// From the first step on, over 2000 steps (200 s: the inflow networks fill up, vehicles
// arrive and their slots are reused), every environment's step allocates nothing.
TEST(StepAllocations, StepNeverAllocates) {
  for (const auto& e : scenarios::environments()) {
    if (!e.implemented) continue;
    scenarios::Scenario sc = scenarios::build_scenario(e.name, {}, 5);
    sim::State s = sc.initial;
    const int64_t n = step_allocations(sc, s, 2000);
    EXPECT_EQ(n, 0) << e.name << ": sim::step allocated " << n << " times";
    EXPECT_GT(s.num_active, 0) << e.name;
    EXPECT_EQ(s.step, 2000) << e.name;
  }
}

// refresh() (after placing vehicles by hand) shares the step's phases and work space.
TEST(StepAllocations, RefreshNeverAllocates) {
  for (const auto& e : scenarios::environments()) {
    if (!e.implemented) continue;
    scenarios::Scenario sc = scenarios::build_scenario(e.name, {}, 6);
    sim::State s = sc.initial;
    for (int t = 0; t < 300; ++t) sim::step(sc.network, sc.params, s);
    EXPECT_EQ(allocations_in([&] { sim::refresh(sc.network, sc.params, s); }), 0) << e.name;
  }
}

}  // namespace
}  // namespace mtc

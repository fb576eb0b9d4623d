#pragma once
// SplitMix64 (Steele, Lea, Flood 2014), the one seed mixer of mtc: derived seeds (an env's
// in a VecEnv, an episode's scenario, an evaluation rollout's) are the finalizer of a
// linear combination of their inputs, so nearby inputs give unrelated seeds.
#include <cstdint>

namespace mtc::sim {

inline constexpr uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

// SplitMix64's output function (a bijection of 64-bit words).
inline uint64_t splitmix64_finalize(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The generator's next output from state x (one step: x + gamma, then the finalizer).
inline uint64_t splitmix64(uint64_t x) { return splitmix64_finalize(x + kGoldenGamma); }

}  // namespace mtc::sim

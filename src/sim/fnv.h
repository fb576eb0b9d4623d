#pragma once
// FNV-1a (64 bit), the one byte hash of mtc: sim::hash(State) and the golden tables
// (tests/golden_test.cpp) chain it over their fields.
#include <cstddef>
#include <cstdint>

namespace mtc::sim {

inline constexpr uint64_t kFnvOffsetBasis = 1469598103934665603ull;

// Hashes n bytes on top of h, so calls chain: fnv1a(b, nb, fnv1a(a, na)) hashes a then b.
inline uint64_t fnv1a(const void* data, size_t n, uint64_t h = kFnvOffsetBasis) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (size_t k = 0; k < n; ++k) {
    h ^= b[k];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace mtc::sim

#pragma once
// Counter-based random numbers (Philox4x32-10, Salmon et al., SC'11).
//
// Every draw is a pure function of (key, counter): the noise a vehicle gets at a step
// depends only on the environment seed, the step and the vehicle (its ordinal, state.h),
// never on thread schedule, call order or the slot the vehicle occupies. Normal variates use our
// own Box-Muller so results do not depend on which standard library implements
// std::normal_distribution.
#include <cmath>
#include <cstdint>

namespace mtc::sim {

struct Philox4x32 {
  static constexpr uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  static constexpr uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;

  // Returns four 32-bit words for counter (c0..c3) under key (k0, k1).
  static void generate(uint32_t k0, uint32_t k1, uint32_t c0, uint32_t c1, uint32_t c2, uint32_t c3,
                       uint32_t out[4]) {
    for (int round = 0; round < 10; ++round) {
      const uint64_t p0 = uint64_t{kM0} * c0;
      const uint64_t p1 = uint64_t{kM1} * c2;
      const uint32_t n0 = static_cast<uint32_t>(p1 >> 32) ^ c1 ^ k0;
      const uint32_t n2 = static_cast<uint32_t>(p0 >> 32) ^ c3 ^ k1;
      c1 = static_cast<uint32_t>(p1);
      c3 = static_cast<uint32_t>(p0);
      c0 = n0;
      c2 = n2;
      k0 += kW0;
      k1 += kW1;
    }
    out[0] = c0;
    out[1] = c1;
    out[2] = c2;
    out[3] = c3;
  }
};

// Streams separate independent uses of one seed (noise, speed factors, demand, ...).
enum class Stream : uint32_t {
  kDriverNoise = 1,
  kSpeedFactor = 2,
  kDemand = 3,
  kScenario = 4,
  kZigguratTail = 5,  // extra words for the ziggurat's rare slow path (see normal4)
  kPolicyAction = 6,  // the trainer's Gaussian action samples
  kMinibatch = 7,     // the trainer's minibatch shuffles
};

// Tables of the 128-layer ziggurat (Marsaglia & Tsang, J. Stat. Software 5(8), 2000),
// built once from the paper's constants r = 3.442619855899, v = 9.91256303526217e-3.
struct ZigguratTables {
  uint32_t k[128];
  double w[128];
  double f[128];
  static const ZigguratTables& get();
};

// A keyed generator: draws are addressed by (stream, a, b), e.g. (noise, step, vehicle).
class CounterRng {
 public:
  explicit CounterRng(uint64_t seed = 0)
      : key0_(static_cast<uint32_t>(seed)), key1_(static_cast<uint32_t>(seed >> 32)) {}

  // Uniform in (0, 1): 53 random bits, offset by half an ulp so log() never sees 0.
  double uniform(Stream stream, uint64_t a, uint32_t b) const {
    uint32_t w[4];
    draw(stream, a, b, w);
    return to_open_unit(w[0], w[1]);
  }

  // Standard normal N(0, 1) by Box-Muller from one Philox block.
  double normal(Stream stream, uint64_t a, uint32_t b) const {
    uint32_t w[4];
    draw(stream, a, b, w);
    const double u1 = to_open_unit(w[0], w[1]);
    const double u2 = to_open_unit(w[2], w[3]);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }

  // Four standard normals from one Philox block by the ziggurat method: each 32-bit word
  // is one sample on the fast path (98.8 %); the rest draw extra words from the
  // kZigguratTail stream at the same (a, b), so every sample stays a pure function of
  // (seed, stream, a, b). ~5x cheaper than Box-Muller, which needs log and sincos.
  void normal4(Stream stream, uint64_t a, uint32_t b, double out[4]) const {
    uint32_t w[4];
    draw(stream, a, b, w);
    const ZigguratTables& z = ZigguratTables::get();
    for (int j = 0; j < 4; ++j) {
      const auto hz = static_cast<int32_t>(w[j]);
      const uint32_t iz = w[j] & 127u;
      const uint32_t mag = hz < 0 ? 0u - static_cast<uint32_t>(hz) : static_cast<uint32_t>(hz);
      out[j] = mag < z.k[iz] ? hz * z.w[iz]
                             : ziggurat_slow(a, b * 4u + static_cast<uint32_t>(j), hz, iz);
    }
  }

  uint64_t seed() const { return (uint64_t{key1_} << 32) | key0_; }

 private:
  static constexpr double kTwoPi = 6.283185307179586476925286766559;

  void draw(Stream stream, uint64_t a, uint32_t b, uint32_t w[4]) const {
    Philox4x32::generate(key0_, key1_, static_cast<uint32_t>(a), static_cast<uint32_t>(a >> 32), b,
                         static_cast<uint32_t>(stream), w);
  }
  static double to_open_unit(uint32_t hi, uint32_t lo) {
    const uint64_t bits = ((uint64_t{hi} << 32) | lo) >> 11;  // 53 bits
    return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
  }

  // The ziggurat's wedge and tail cases, with uniforms from the tail stream.
  double ziggurat_slow(uint64_t a, uint32_t b, int32_t hz, uint32_t iz) const;

  uint32_t key0_, key1_;
};

}  // namespace mtc::sim

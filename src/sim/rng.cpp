#include "sim/rng.h"

namespace mtc::sim {

const ZigguratTables& ZigguratTables::get() {
  static const ZigguratTables tables = [] {
    ZigguratTables t{};
    const double m1 = 2147483648.0;  // 2^31
    double dn = 3.442619855899, tn = dn;
    const double vn = 9.91256303526217e-3;
    const double q = vn / std::exp(-0.5 * dn * dn);
    t.k[0] = static_cast<uint32_t>((dn / q) * m1);
    t.k[1] = 0;
    t.w[0] = q / m1;
    t.w[127] = dn / m1;
    t.f[0] = 1.0;
    t.f[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
      t.k[i + 1] = static_cast<uint32_t>((dn / tn) * m1);
      tn = dn;
      t.f[i] = std::exp(-0.5 * dn * dn);
      t.w[i] = dn / m1;
    }
    return t;
  }();
  return tables;
}

double CounterRng::ziggurat_slow(uint64_t a, uint32_t b, int32_t hz, uint32_t iz) const {
  constexpr double kR = 3.442619855899;
  const ZigguratTables& z = ZigguratTables::get();
  uint32_t words[4];
  int used = 4;
  uint32_t attempt = 0;
  auto next_word = [&]() {
    if (used == 4) {
      Philox4x32::generate(key0_, key1_, static_cast<uint32_t>(a), static_cast<uint32_t>(a >> 32),
                           b, static_cast<uint32_t>(Stream::kZigguratTail) | (attempt++ << 8),
                           words);
      used = 0;
    }
    return words[used++];
  };
  auto uniform = [&]() { return (static_cast<double>(next_word()) + 0.5) * 0x1.0p-32; };
  for (;;) {
    const double x = hz * z.w[iz];
    if (iz == 0) {  // the tail beyond r (Marsaglia's exponential rejection)
      double xt = 0.0, yt = 0.0;
      do {
        xt = -std::log(uniform()) / kR;
        yt = -std::log(uniform());
      } while (yt + yt < xt * xt);
      return hz > 0 ? kR + xt : -kR - xt;
    }
    if (z.f[iz] + uniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x)) return x;
    hz = static_cast<int32_t>(next_word());
    iz = static_cast<uint32_t>(hz) & 127u;
    const uint32_t mag = hz < 0 ? 0u - static_cast<uint32_t>(hz) : static_cast<uint32_t>(hz);
    if (mag < z.k[iz]) return hz * z.w[iz];
  }
}

}  // namespace mtc::sim

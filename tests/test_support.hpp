// tests/test_support.hpp: what the affine, dual and shared API tests share: a
// portable seeded random source, and the nine implicit surfaces of the
// paper's Table 1 (the catalog's, which run on double, long double,
// interval, affine and dual) with their gradients derived by hand in long
// double for the tests' references.
#pragma once

#include <array>
#include <cstdint>

#include "sanitizer.hpp"

#include <rangecast/scalar.hpp>
#include <rangecast/surfaces.hpp>

namespace rctest {

/// xoshiro256++ seeded by splitmix64: the same sequence on every platform,
/// unlike the standard library's distributions, and cheap.
class rng {
public:
  explicit rng(std::uint64_t seed) {
    for (std::uint64_t& w : s_) {
      std::uint64_t z = (seed += 0x9e3779b97f4a7c15ull);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      w = z ^ (z >> 31);
    }
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * 0x1p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  bool coin(double p) { return uniform() < p; }
  /// Uniform in [0, n), by multiply and shift (no division).
  int below(int n) { return int(((next() >> 32) * std::uint64_t(n)) >> 32); }
  double sign() { return coin(0.5) ? 1.0 : -1.0; }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

} // namespace rctest

namespace table1 {

using ld = long double;

// ---- h(x, y, z): the catalog's own call operators (surfaces.hpp), under
// the names the tests use ----

inline constexpr rangecast::surfaces::sphere sphere{};
inline constexpr rangecast::surfaces::drop drop{};
inline constexpr rangecast::surfaces::drop_plus drop_expanded{};
inline constexpr rangecast::surfaces::torus torus{};
inline constexpr rangecast::surfaces::double_torus double_torus{};
inline constexpr rangecast::surfaces::double_torus_plus double_torus_expanded{};
inline constexpr rangecast::surfaces::mitchell mitchell{};
inline constexpr rangecast::surfaces::six_peak six_peak{};
inline constexpr rangecast::surfaces::steiner steiner{};

// ---- grad h, by hand (independent of rangecast::dual) ----

using vec = std::array<ld, 3>;

inline vec sphere_grad(ld x, ld y, ld z) { return {2 * x, 2 * y, 2 * z}; }
inline vec drop_grad(ld x, ld y, ld z) {
  // d/dz of -(1 + z)(1 - z)^3 = (1 - z)^2 (2 + 4z).
  return {8 * x, 8 * y, (1 - z) * (1 - z) * (2 + 4 * z)};
}
inline vec drop_expanded_grad(ld x, ld y, ld z) {
  return {8 * x, 8 * y, 2 - 6 * z * z + 4 * z * z * z};
}
inline vec torus_grad(ld x, ld y, ld z) {
  const ld s = x * x + y * y + z * z - 1.25L;
  return {4 * x * s - 8 * x, 4 * y * s - 8 * y, 4 * z * s};
}
inline vec double_torus_grad(ld x, ld y, ld z) {
  const ld q = 4 * x * x * (1 - x * x) - y * y;
  return {2 * q * (8 * x - 16 * x * x * x), -4 * q * y, 2 * z};
}
inline vec double_torus_expanded_grad(ld x, ld y, ld z) {
  const ld x2 = x * x, y2 = y * y;
  return {x * (64 * x2 - 192 * x2 * x2 - 16 * y2 + 128 * x2 * x2 * x2 + 32 * x2 * y2),
          y * (-16 * x2 + 16 * x2 * x2 + 4 * y2), 2 * z};
}
inline vec mitchell_grad(ld x, ld y, ld z) {
  const ld w = y * y + z * z;
  return {16 * x * x * x + 34 * x * w - 40 * x, 16 * w * y + 34 * x * x * y - 40 * y,
          16 * w * z + 34 * x * x * z - 40 * z};
}
inline vec six_peak_grad(ld x, ld y, ld z) {
  (void)z;
  const ld p = 3 * x * x - y * y, s = x * x + y * y, s3 = s * s * s;
  return {12 * x * p * y * y - 8 * x * s3, -4 * p * y * y * y + 2 * p * p * y - 8 * y * s3, -1};
}
inline vec steiner_grad(ld x, ld y, ld z) {
  return {2 * x * y * y + 2 * x * z * z + y * z, 2 * y * x * x + 2 * y * z * z + x * z,
          2 * z * y * y + 2 * z * x * x + x * y};
}

} // namespace table1

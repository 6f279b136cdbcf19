// Tests for rangecast/rounding.hpp: the bit-level next_up/next_down and the
// rounding policies built on them.
#include "catch.hpp"

#include <rangecast/rounding.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>

using namespace rangecast;

namespace {

template <class T>
using uint_for = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

template <class T>
uint_for<T> bits_of(T x) {
  return std::bit_cast<uint_for<T>>(x);
}

/// The same number bit for bit (so +0 and -0 differ), or both NaN.
template <class T>
bool same(T a, T b) {
  return (std::isnan(a) && std::isnan(b)) || bits_of(a) == bits_of(b);
}

template <class T>
std::string hex(T x) {
  std::ostringstream os;
  os << std::hexfloat << x << " (bits 0x" << std::hex << bits_of(x) << ')';
  return os.str();
}

template <class T>
constexpr T inf = std::numeric_limits<T>::infinity();
template <class T>
constexpr T max_v = std::numeric_limits<T>::max();
template <class T>
constexpr T denorm = std::numeric_limits<T>::denorm_min();
template <class T>
constexpr T eps = std::numeric_limits<T>::epsilon();

/// Random bit patterns: a third fully random (NaNs and infinities included),
/// a third subnormal or zero, a third with an exponent field at the edges of
/// the range (smallest normals, largest finites, infinities and NaNs).
template <class T>
class pattern_source {
public:
  using U = uint_for<T>;
  static constexpr int mant_bits = std::numeric_limits<T>::digits - 1;
  static constexpr U mant_mask = (U(1) << mant_bits) - 1;
  static constexpr U exp_all = U(sizeof(T) == 4 ? 0xff : 0x7ff);

  explicit pattern_source(std::uint64_t seed) : rng_(seed) {}

  T next() {
    const U r = static_cast<U>(rng_());
    const U sign = r & (U(1) << (sizeof(U) * 8 - 1));
    const U mant = r & mant_mask;
    switch (rng_() % 3) {
    case 0:
      return std::bit_cast<T>(r);
    case 1:
      // Exponent field 0: zeros and subnormals; sometimes a tiny mantissa.
      return std::bit_cast<T>(U(sign | ((rng_() & 1) ? mant : (mant & 0xf))));
    default: {
      const U edges[] = {0, 1, 2, exp_all - 2, exp_all - 1, exp_all};
      const U e = edges[rng_() % 6];
      // A mantissa at its own edges now and then: all zeros, all ones.
      const U m = (rng_() % 4 == 0) ? ((rng_() & 1) ? U(0) : mant_mask) : mant;
      return std::bit_cast<T>(U(sign | (e << mant_bits) | m));
    }
    }
  }

private:
  std::mt19937_64 rng_;
};

struct missing_libm {
  static constexpr bool encloses = true;
  static double down(double x) { return x; }
  static double up(double x) { return x; }
};
struct wrong_return_type {
  static constexpr bool encloses = true;
  static float down(double x) { return float(x); }
  static double up(double x) { return x; }
  static double down_libm(double x) { return x; }
  static double up_libm(double x) { return x; }
};

} // namespace

TEMPLATE_TEST_CASE("next_up and next_down: known answers", "[rounding]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T min_normal = std::numeric_limits<T>::min();
  const T largest_subnormal = min_normal - denorm<T>;

  SECTION("around one and two") {
    CHECK(next_up(T(1)) == T(1) + eps<T>);
    CHECK(next_down(T(1)) == T(1) - eps<T> / 2);
    CHECK(next_up(T(-1)) == T(-1) + eps<T> / 2);
    CHECK(next_down(T(-1)) == T(-1) - eps<T>);
    CHECK(next_down(T(2)) == T(2) - eps<T>);
    CHECK(next_up(T(2) - eps<T>) == T(2));
    CHECK(next_up(next_down(T(3))) == T(3));
    CHECK(next_down(next_up(T(-3))) == T(-3));
  }
  SECTION("zeros step to the smallest subnormal") {
    CHECK(same(next_up(T(0)), denorm<T>));
    CHECK(same(next_up(T(-0.0)), denorm<T>));
    CHECK(same(next_down(T(0)), -denorm<T>));
    CHECK(same(next_down(T(-0.0)), -denorm<T>));
  }
  SECTION("the smallest subnormals step to zeros of their own sign") {
    const T up = next_up(-denorm<T>);
    CHECK(up == 0);
    CHECK(std::signbit(up));
    const T down = next_down(denorm<T>);
    CHECK(down == 0);
    CHECK_FALSE(std::signbit(down));
    CHECK(same(next_up(denorm<T>), T(2) * denorm<T>));
    CHECK(same(next_down(-denorm<T>), T(-2) * denorm<T>));
  }
  SECTION("the subnormal/normal boundary") {
    CHECK(same(next_up(largest_subnormal), min_normal));
    CHECK(same(next_down(min_normal), largest_subnormal));
    CHECK(same(next_down(-largest_subnormal), -min_normal));
    CHECK(same(next_up(-min_normal), -largest_subnormal));
  }
  SECTION("overflow and infinities") {
    CHECK(same(next_up(max_v<T>), inf<T>));
    CHECK(same(next_down(-max_v<T>), -inf<T>));
    CHECK(same(next_up(inf<T>), inf<T>));
    CHECK(same(next_down(-inf<T>), -inf<T>));
    CHECK(same(next_up(-inf<T>), -max_v<T>));
    CHECK(same(next_down(inf<T>), max_v<T>));
    CHECK(next_down(max_v<T>) < max_v<T>);
    CHECK(next_up(next_down(max_v<T>)) == max_v<T>);
  }
  SECTION("NaN stays NaN") {
    CHECK(std::isnan(next_up(nan)));
    CHECK(std::isnan(next_down(nan)));
    CHECK(std::isnan(next_up(-nan)));
    CHECK(std::isnan(next_down(-nan)));
    CHECK(std::isnan(next_up(std::numeric_limits<T>::signaling_NaN())));
  }
  SECTION("usable in constant expressions") {
    static_assert(next_up(T(1)) == T(1) + std::numeric_limits<T>::epsilon());
    static_assert(next_down(T(1)) == T(1) - std::numeric_limits<T>::epsilon() / 2);
    static_assert(next_up(T(0)) == std::numeric_limits<T>::denorm_min());
    static_assert(next_up(std::numeric_limits<T>::max()) == std::numeric_limits<T>::infinity());
    SUCCEED("static_asserts compiled");
  }
}

TEMPLATE_TEST_CASE("next_up and next_down agree with std::nextafter on random bit patterns",
                   "[rounding][random]", float, double) {
  using T = TestType;
  pattern_source<T> source(sizeof(T) == 4 ? 0x5eed'f10a7ULL : 0x5eed'd0b1eULL);
  constexpr int n = 1'000'000;
  int up_mismatches = 0, down_mismatches = 0, subnormals = 0, nans = 0;
  std::string first;
  for (int i = 0; i < n; ++i) {
    const T x = source.next();
    if (std::fpclassify(x) == FP_SUBNORMAL) ++subnormals;
    if (std::isnan(x)) ++nans;
    const T up = next_up(x), want_up = std::nextafter(x, inf<T>);
    const T down = next_down(x), want_down = std::nextafter(x, -inf<T>);
    if (!same(up, want_up)) {
      if (up_mismatches++ == 0) first = "next_up(" + hex(x) + ") = " + hex(up);
    }
    if (!same(down, want_down)) {
      if (down_mismatches++ == 0 && first.empty())
        first = "next_down(" + hex(x) + ") = " + hex(down);
    }
  }
  INFO(first);
  CHECK(up_mismatches == 0);
  CHECK(down_mismatches == 0);
  // The source really exercised the awkward patterns.
  CHECK(subnormals > n / 10);
  CHECK(nans > n / 100);
}

TEMPLATE_TEST_CASE("rounding policies: outward steps away, none is the identity", "[rounding]",
                   float, double) {
  using T = TestType;
  using rounding::none;
  using rounding::outward;

  SECTION("flags and the concept") {
    static_assert(outward::encloses);
    static_assert(!none::encloses);
    static_assert(rounding_policy<outward>);
    static_assert(rounding_policy<none>);
    static_assert(!rounding_policy<int>);
    static_assert(!rounding_policy<missing_libm>);
    static_assert(!rounding_policy<wrong_return_type>);
    static_assert(outward::up(T(1)) == next_up(T(1)));
    static_assert(none::up(T(1)) == T(1));
    static_assert([] {
      T lo = 1, hi = 0; // out of order, as an empty set's
      outward::round_bounds(lo, hi);
      return lo == next_down(T(1)) && hi == denorm<T>;
    }()); // the compile-time path
    SUCCEED("static_asserts compiled");
  }

  SECTION("known answers") {
    CHECK(outward::down(T(1)) == T(1) - eps<T> / 2);
    CHECK(outward::up(T(1)) == T(1) + eps<T>);
    CHECK(outward::down_libm(T(1)) == T(1) - eps<T>);
    CHECK(outward::up_libm(T(1)) == T(1) + 2 * eps<T>);
    CHECK(same(outward::down(T(0)), -denorm<T>));
    CHECK(same(outward::up(T(-0.0)), denorm<T>));
    CHECK(same(outward::up(max_v<T>), inf<T>));
    CHECK(same(outward::down(inf<T>), max_v<T>));
    CHECK(same(outward::up(inf<T>), inf<T>));
    CHECK(same(outward::down(-inf<T>), -inf<T>));
    CHECK(same(outward::up_libm(-inf<T>), next_up(-max_v<T>)));
    CHECK(std::isnan(outward::down(std::numeric_limits<T>::quiet_NaN())));
    CHECK(same(none::down(T(-0.0)), T(-0.0)));
    CHECK(same(none::up_libm(inf<T>), inf<T>));
    CHECK(std::isnan(none::up(std::numeric_limits<T>::quiet_NaN())));
  }

  SECTION("random patterns") {
    pattern_source<T> source(0xc0ffeeULL + sizeof(T));
    constexpr int n = 200'000;
    int failures = 0;
    std::string first;
    const auto fail = [&](const char* what, T x) {
      if (failures++ == 0) first = std::string(what) + " at " + hex(x);
    };
    T previous = 0;
    for (int i = 0; i < n; ++i) {
      const T x = source.next();
      // Both bounds at once (the SSE2 path for double) as one at a time, bit
      // for bit; pairs of ordinary, tiny, infinite and NaN patterns mixed.
      T lo = previous, hi = x, lo_none = previous, hi_none = x;
      outward::round_bounds(lo, hi);
      none::round_bounds(lo_none, hi_none);
      if (!same(lo, outward::down(previous)) || !same(hi, outward::up(x)))
        fail("outward::round_bounds", x);
      if (!same(lo_none, previous) || !same(hi_none, x)) fail("none::round_bounds", x);
      previous = x;
      if (!same(outward::down(x), next_down(x))) fail("outward::down", x);
      if (!same(outward::up(x), next_up(x))) fail("outward::up", x);
      if (!same(outward::down_libm(x), next_down(next_down(x)))) fail("outward::down_libm", x);
      if (!same(outward::up_libm(x), next_up(next_up(x)))) fail("outward::up_libm", x);
      if (!same(none::down(x), x) || !same(none::up(x), x)) fail("none", x);
      if (!same(none::down_libm(x), x) || !same(none::up_libm(x), x)) fail("none libm", x);
      if (std::isfinite(x)) {
        // Strictly outward, and the libm variants by a further step.
        if (!(outward::down(x) < x && x < outward::up(x))) fail("outward strictness", x);
        if (!(outward::down_libm(x) < outward::down(x)) && x != -max_v<T>)
          fail("down_libm strictness", x);
        if (!(outward::up(x) < outward::up_libm(x)) && x != max_v<T>) fail("up_libm strictness", x);
      }
    }
    INFO(first);
    CHECK(failures == 0);
  }
}

#if defined(RANGECAST_TEST_EXPECT_CONTRACTION) && RANGECAST_TEST_EXPECT_CONTRACTION
TEST_CASE("the native build fuses a*b + c, so its tests run on contracted code", "[rounding]") {
  // (1 + 2^-30)(1 - 2^-30) = 1 - 2^-60: 1 when rounded, so a*b - 1 is 0 as
  // two operations and -2^-60 as one fused multiply-add. Volatile: no folding.
  volatile double va = 1 + 0x1p-30, vb = 1 - 0x1p-30, vc = -1;
  const double a = va, b = vb, c = vc;
  CHECK(a * b + c == -0x1p-60);
}
#endif

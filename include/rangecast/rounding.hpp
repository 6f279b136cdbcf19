// rangecast/rounding.hpp: rounding policies for interval and affine arithmetic.
//
// A policy says how a computed bound relates to the exact real result:
//   rounding::outward  every computed bound moves one ulp away from the
//                      enclosed set (two for libm functions), so the result
//                      encloses the exact real value. The library default.
//   rounding::none     bounds are the floating-point results of the formulas,
//                      as in the paper: fastest, but an enclosure may miss the
//                      exact value by half an ulp.
// Both are stateless: no FPU rounding-mode switch, so they are thread-safe,
// cheap and free of the "forgot to restore the mode" class of bugs.
#pragma once

#include <bit>
#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "detail/config.hpp"

namespace rangecast {

// ---- bit-level neighbours of a floating-point number ----

namespace detail {

template <class T>
struct float_bits;
template <>
struct float_bits<float> {
  using type = std::uint32_t;
  using signed_type = std::int32_t;
};
template <>
struct float_bits<double> {
  using type = std::uint64_t;
  using signed_type = std::int64_t;
};

} // namespace detail

/// The smallest floating-point number greater than x (IEEE nextUp).
/// next_up(+inf) = +inf and NaN stays NaN. Written on the bits because
/// std::nextafter is a library call and slow in the hot path.
template <std::floating_point T>
constexpr T next_up(T x) noexcept {
  using U = typename detail::float_bits<T>::type;
  using S = typename detail::float_bits<T>::signed_type;
  if (!(x < std::numeric_limits<T>::infinity())) return x; // +inf or NaN
  // x + 0 turns -0 into +0, so both zeros step to the smallest subnormal.
  const auto u = std::bit_cast<U>(static_cast<T>(x + T(0)));
  // Positive numbers grow in magnitude, negative ones shrink: step by +1 or -1.
  const U step = static_cast<U>((static_cast<S>(u) >> (sizeof(U) * 8 - 1)) | 1);
  return std::bit_cast<T>(static_cast<U>(u + step));
}

/// The largest floating-point number less than x (IEEE nextDown).
template <std::floating_point T>
constexpr T next_down(T x) noexcept {
  return -next_up(-x);
}

namespace rounding {

/// Every computed bound is widened outward: the library default, so that a
/// plain interval<double> encloses the exact real result.
struct outward {
  /// Results enclose the exact real result.
  static constexpr bool encloses = true;

private:
  template <class T>
  static constexpr T eps = std::numeric_limits<T>::epsilon();
  template <class T>
  static constexpr T phi = eps<T> / 2 * (1 + eps<T>);
  /// Above this, phi |x| is a normal number (2^-968 for double).
  template <class T>
  static constexpr T tiny = std::numeric_limits<T>::min() / eps<T> * 4;
  template <class T>
  static constexpr T inf = std::numeric_limits<T>::infinity();

public:
  /// A lower bound for an exactly rounded (<= 1/2 ulp) operation result.
  ///
  /// Computed as x - phi |x|, phi = u(1 + 2u) (Rump, Zimmermann, Boldo and
  /// Melquiond, BIT 2009, without their subnormal eta): with 2^e <= |x|,
  /// fl(phi |x|) >= u 2^e (1 + 2u), a number just above half an ulp of x, so
  /// x - fl(phi |x|) rounds to next_down(x) or below: two FP instructions,
  /// no trip through the integer unit, no subnormal operand (which some CPUs
  /// handle in microcode), and still a bound when the compiler contracts the
  /// two into one fused multiply-add (that only skips the product's
  /// rounding). Tiny, infinite and NaN x take the bit-level path.
  template <std::floating_point T>
  RANGECAST_INLINE static constexpr T down(T x) noexcept {
    const T a = x < 0 ? -x : x;
    if (!(a > tiny<T> && a < inf<T>)) [[unlikely]]
      return next_down(x);
    return x - a * phi<T>;
  }
  /// An upper bound for an exactly rounded operation result: x + phi |x|,
  /// the mirror image of down.
  template <std::floating_point T>
  RANGECAST_INLINE static constexpr T up(T x) noexcept {
    const T a = x < 0 ? -x : x;
    if (!(a > tiny<T> && a < inf<T>)) [[unlikely]]
      return next_up(x);
    return x + a * phi<T>;
  }
  /// Both bounds of one result, lo rounded down and hi up, as down(lo) and
  /// up(hi) would, bit for bit. With SSE2 (every x86-64) the two share one
  /// instruction per step: an interval operation's rounding then costs the
  /// latency of one bound, on the critical path of every evaluation.
  template <std::floating_point T>
  RANGECAST_INLINE static constexpr void round_bounds(T& lo, T& hi) noexcept {
#if defined(__SSE2__)
    if constexpr (std::same_as<T, double>) {
      if (!std::is_constant_evaluated()) {
        const __m128d x = _mm_set_pd(hi, lo);
        const __m128d a = _mm_andnot_pd(_mm_set1_pd(-0.0), x);
        const __m128d in_range =
            _mm_and_pd(_mm_cmpgt_pd(a, _mm_set1_pd(tiny<T>)), _mm_cmplt_pd(a, _mm_set1_pd(inf<T>)));
        if (_mm_movemask_pd(in_range) == 3) [[likely]] {
          const __m128d r = _mm_add_pd(x, _mm_mul_pd(a, _mm_set_pd(phi<T>, -phi<T>)));
          lo = _mm_cvtsd_f64(r);
          hi = _mm_cvtsd_f64(_mm_unpackhi_pd(r, r));
          return;
        }
      }
    }
#endif
    lo = down(lo);
    hi = up(hi);
  }
  /// Bounds for libm results (exp, log, sin, cos): glibc documents errors of
  /// up to one ulp for these, so one step could land exactly on the true
  /// value's far side; two steps leave a margin.
  template <std::floating_point T>
  static constexpr T down_libm(T x) noexcept {
    return next_down(next_down(x));
  }
  /// The upper bound of a libm result, likewise two steps up.
  template <std::floating_point T>
  static constexpr T up_libm(T x) noexcept {
    return next_up(next_up(x));
  }
};

/// No rounding control: the paper's setting. Fast, but results may miss the
/// exact value by rounding error. Use it to reproduce the paper's timings, or
/// where a rendering glitch is an acceptable price.
struct none {
  /// Results enclose the floating-point result of the formulas, not always
  /// the exact real one.
  static constexpr bool encloses = false;

  /// @name The policy's maps, all identities
  ///@{

  /// Bounds as computed: no rounding.
  template <std::floating_point T>
  RANGECAST_INLINE static constexpr void round_bounds(T&, T&) noexcept {}
  template <std::floating_point T>
  RANGECAST_INLINE static constexpr T down(T x) noexcept {
    return x;
  }
  template <std::floating_point T>
  RANGECAST_INLINE static constexpr T up(T x) noexcept {
    return x;
  }
  template <std::floating_point T>
  static constexpr T down_libm(T x) noexcept {
    return x;
  }
  template <std::floating_point T>
  static constexpr T up_libm(T x) noexcept {
    return x;
  }
  ///@}
};

} // namespace rounding

/// A rounding policy: static down/up maps for exact operations and for libm,
/// and round_bounds for both bounds of one result.
template <class R>
concept rounding_policy = requires(double x, double& lo, double& hi) {
  { R::encloses } -> std::convertible_to<bool>;
  { R::down(x) } -> std::same_as<double>;
  { R::up(x) } -> std::same_as<double>;
  R::round_bounds(lo, hi);
  { R::down_libm(x) } -> std::same_as<double>;
  { R::up_libm(x) } -> std::same_as<double>;
};

} // namespace rangecast

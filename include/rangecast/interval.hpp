// rangecast/interval.hpp: interval arithmetic (IA), the classical inclusion
// function (Moore 1966; the paper's Section 3).
//
// interval<T, Rounding> is a closed set [lower, upper] of reals that encloses
// every value a computation can take. With rounding::outward (the default)
// each computed bound is widened outward, so the enclosure holds against the
// exact real result; with rounding::none it holds up to rounding error, as in
// the paper. Limits: no FPU rounding mode is touched, constants are taken as
// the nearest T to what you wrote, and libm functions are trusted to one ulp.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>

#include "rounding.hpp"
#include "scalar.hpp"

namespace rangecast {

/// A closed interval [lower(), upper()] of real numbers.
///
/// States (all explicit, none of them NaN):
/// - ordinary: lower() <= upper(), bounds may be infinite ([1, +inf] is fine);
/// - entire(): [-inf, +inf], "could be anything"; every NaN that an operation
///   would produce (0/0, inf-inf, a NaN input) becomes entire, so a doubtful
///   result never looks like a narrow one;
/// - empty(): no real value at all (lower() = +inf > upper() = -inf), e.g.
///   sqrt of [-2, -1]. Every operation with an empty operand gives empty()
///   (IEEE 1788), pow(x, 0) and empty * entire included; hull(empty(), y)
///   is y, a union. The bounds do the work: the empty set's +inf > -inf
///   falls through the same branches as an ordinary interval and lands on
///   bounds out of order, so only the rare slow paths look at operands.
/// Invariant: no bound is ever NaN, so `contains(x, 0.0)` never wrongly says
/// "no" (a NaN bound would make every comparison false: a lost root).
template <std::floating_point T = double, rounding_policy Rounding = rounding::outward>
class interval {
public:
  using value_type = T;           ///< the bounds' type
  using rounding_type = Rounding; ///< how each computed bound is rounded

  /// [0, 0].
  constexpr interval() noexcept = default;

  /// The point x as [x, x]; a NaN x gives entire().
  constexpr interval(T x) noexcept : lo_(x), hi_(x) {
    if (x != x) *this = entire();
  }

  /// The interval between a and b, in either order: the constructor orders its
  /// bounds. A NaN bound gives entire().
  constexpr interval(T a, T b) noexcept : lo_(a < b ? a : b), hi_(a < b ? b : a) {
    if (a != a || b != b) *this = entire();
  }

  /// The empty set: lower() = +inf, upper() = -inf.
  static constexpr interval empty() noexcept { return {inf, -inf, raw}; }
  /// All reals: [-inf, +inf].
  static constexpr interval entire() noexcept { return {-inf, inf, raw}; }

  constexpr T lower() const noexcept { return lo_; }             ///< +inf for empty()
  constexpr T upper() const noexcept { return hi_; }             ///< -inf for empty()
  constexpr bool is_empty() const noexcept { return lo_ > hi_; } ///< no real value at all
  constexpr bool is_entire() const noexcept { return lo_ == -inf && hi_ == inf; } ///< [-inf, +inf]
  /// Non-empty with both bounds finite.
  constexpr bool is_bounded() const noexcept { return -inf < lo_ && lo_ <= hi_ && hi_ < inf; }

  /// Set equality: the same bounds (two empties are equal).
  friend constexpr bool operator==(const interval& x, const interval& y) noexcept {
    return (x.lo_ == y.lo_ && x.hi_ == y.hi_) || (x.is_empty() && y.is_empty());
  }

  /// @name Arithmetic: each computed bound goes through Rounding
  ///@{

  /// The operation over all values of the operands. Each computed bound is
  /// rounded by Rounding, so that under rounding::outward the result encloses
  /// the exact one.
  friend constexpr interval operator+(const interval& x) noexcept { return x; }
  friend RANGECAST_INLINE constexpr interval operator-(const interval& x) noexcept {
    return {-x.hi_, -x.lo_, raw};
  }

  friend RANGECAST_INLINE constexpr interval operator+(const interval& x,
                                                       const interval& y) noexcept {
    return checked(x.lo_ + y.lo_, x.hi_ + y.hi_, x, y);
  }
  friend RANGECAST_INLINE constexpr interval operator-(const interval& x,
                                                       const interval& y) noexcept {
    return checked(x.lo_ - y.hi_, x.hi_ - y.lo_, x, y);
  }
  friend RANGECAST_INLINE constexpr interval operator+(const interval& x, T c) noexcept {
    return checked(x.lo_ + c, x.hi_ + c, x);
  }
  friend RANGECAST_INLINE constexpr interval operator+(T c, const interval& x) noexcept {
    return x + c;
  }
  friend RANGECAST_INLINE constexpr interval operator-(const interval& x, T c) noexcept {
    return checked(x.lo_ - c, x.hi_ - c, x);
  }
  friend RANGECAST_INLINE constexpr interval operator-(T c, const interval& x) noexcept {
    return checked(c - x.hi_, c - x.lo_, x);
  }

  /// [a,b]*[c,d]: by the signs of the factors, the two end products that
  /// bound it (the classic nine cases; four products only when both
  /// straddle 0). An infinite bound stands for a huge finite real, so
  /// 0 * inf counts as 0 there; but entire times anything, zero included,
  /// stays entire. A NaN product (0 * inf) or an empty factor, both shown
  /// by bounds out of order, takes the careful path.
  friend RANGECAST_INLINE constexpr interval operator*(const interval& x,
                                                       const interval& y) noexcept {
    const T a = x.lo_, b = x.hi_, c = y.lo_, d = y.hi_;
    T lo, hi;
    if (a >= 0) {
      if (c >= 0) // b < 0 here only for an empty x: then -inf, so that empty * empty is empty
        lo = a * c, hi = b < 0 ? b : b * d;
      else if (d <= 0)
        lo = b * c, hi = a * d;
      else
        lo = b * c, hi = b * d;
    } else if (b <= 0) {
      if (c >= 0)
        lo = a * d, hi = b * c;
      else if (d <= 0)
        lo = b * d, hi = a * c;
      else
        lo = a * d, hi = a * c;
    } else {
      if (c >= 0)
        lo = a * d, hi = b * d;
      else if (d <= 0)
        lo = b * c, hi = a * c;
      else
        lo = std::min(a * d, b * c), hi = std::max(a * c, b * d);
    }
    if (!(lo <= hi)) [[unlikely]]
      return multiply_with_infinities(x, y);
    Rounding::round_bounds(lo, hi);
    return {lo, hi, raw};
  }
  friend RANGECAST_INLINE constexpr interval operator*(const interval& x, T c) noexcept {
    // A constant's sign is known at compile time: one product per bound.
    if (c > 0 && c < inf) return checked(x.lo_ * c, x.hi_ * c, x);
    if (c < 0 && c > -inf) return checked(x.hi_ * c, x.lo_ * c, x);
    return multiply_slow(x, c);
  }
  friend RANGECAST_INLINE constexpr interval operator*(T c, const interval& x) noexcept {
    return x * c;
  }

  /// Division by an interval that contains 0 gives entire(): the quotient is
  /// unbounded or undefined there, and entire is the one answer that can
  /// never hide a root. Otherwise two quotients, chosen by sign.
  friend constexpr interval operator/(const interval& x, const interval& y) noexcept {
    if (x.is_empty() || y.is_empty()) return empty();
    if (y.lo_ <= 0 && y.hi_ >= 0) return entire();
    if (y.lo_ > 0) // y positive: small numerators over the large denominator
      return checked(x.lo_ >= 0 ? x.lo_ / y.hi_ : x.lo_ / y.lo_,
                     x.hi_ >= 0 ? x.hi_ / y.lo_ : x.hi_ / y.hi_, x, y);
    return checked(x.hi_ >= 0 ? x.hi_ / y.hi_ : x.hi_ / y.lo_,
                   x.lo_ >= 0 ? x.lo_ / y.lo_ : x.lo_ / y.hi_, x, y);
  }
  friend RANGECAST_INLINE constexpr interval operator/(const interval& x, T c) noexcept {
    // By the sign of c, so that the empty set's bounds stay out of order.
    if (c > 0) return checked(x.lo_ / c, x.hi_ / c, x);
    if (c < 0) return checked(x.hi_ / c, x.lo_ / c, x);
    return x.is_empty() ? empty() : entire(); // 0 or NaN
  }
  friend constexpr interval operator/(T c, const interval& x) noexcept { return interval(c) / x; }
  ///@}

  ///@{

  /// *this = *this op y.
  constexpr interval& operator+=(const interval& y) noexcept { return *this = *this + y; }
  constexpr interval& operator-=(const interval& y) noexcept { return *this = *this - y; }
  constexpr interval& operator*=(const interval& y) noexcept { return *this = *this * y; }
  constexpr interval& operator/=(const interval& y) noexcept { return *this = *this / y; }
  ///@}

  /// @name Powers
  ///@{

  /// x^2, tight: [-1, 2]^2 = [0, 4], where x*x would give [-2, 4].
  friend RANGECAST_INLINE constexpr interval sqr(const interval& x) noexcept {
    const T a = x.lo_ * x.lo_, b = x.hi_ * x.hi_;
    if (x.lo_ >= 0 || x.hi_ <= 0) {
      // hi * |hi| is hi^2 for x >= 0, and -inf for the empty set (lo = +inf
      // takes this branch): its bounds stay out of order.
      T lo = x.lo_ >= 0 ? a : b, hi = x.lo_ >= 0 ? x.hi_ * std::abs(x.hi_) : a;
      Rounding::round_bounds(lo, hi);
      return {std::max(T(0), lo), hi, raw};
    }
    return {T(0), Rounding::up(std::max(a, b)), raw};
  }

  /// x^n for any integer n, tight: even powers start at the magnitude
  /// minimum, negative powers are monotone pieces of 1/x^|n|.
  /// pow(x, 0) = [1, 1] for every non-empty x, [0,0] and entire included.
  /// A negative power of an interval containing 0 is unbounded there:
  /// - even n: [1/mag^|n|, +inf] (mag = max |x|; x^-2 is positive on both
  ///   sides of 0), and entire() for x = [0, 0], where it has no value;
  /// - odd n: [1/b^|n|, +inf] for x = [0, b], [-inf, -1/|a|^|n|] for
  ///   x = [a, 0], and entire() when 0 is interior or x = [0, 0].
  /// A power that overflows counts as the largest double, so its reciprocal's
  /// bound nearest 0 is about 1/DBL_MAX, not the smallest subnormal: still an
  /// enclosure, 2^50 ulps wide at x = [DBL_MAX, DBL_MAX], n = -2 (the ITF1788
  /// test counts these).
  friend constexpr interval pow(const interval& x, int n) noexcept {
    if (x.is_empty()) return x;
    if (n == 0) return interval(T(1));
    if (n == 1) return x;
    if (n == 2) return sqr(x);
    if (n == 4) return sqr(sqr(x)); // as tight: the square of a non-negative interval
    const unsigned m = n > 0 ? unsigned(n) : 0u - unsigned(n);
    const bool even = (m % 2) == 0;
    const T a = x.lo_, b = x.hi_;
    if (n > 0) {
      if (even) {
        const T mig = a >= 0 ? a : (b <= 0 ? -b : T(0));
        return pow_nonnegative(mig, std::max(-a, b), m);
      }
      if (a >= 0) return pow_nonnegative(a, b, m);
      return {-pow_up(-a, m), b >= 0 ? pow_up(b, m) : -pow_down(-b, m), raw};
    }
    // Negative exponent: x^-m = 1 / x^m on each sign piece of x.
    if (even) {
      const T mag = std::max(-a, b);
      if (mag == 0) return entire();
      const T mig = a > 0 ? a : (b < 0 ? -b : T(0));
      const T lo = nonnegative_down(T(1) / pow_up(mag, m));
      if (mig == 0) return {lo, inf, raw};
      return {lo, Rounding::up(T(1) / pow_down(mig, m)), raw};
    }
    if (a > 0)
      return {nonnegative_down(T(1) / pow_up(b, m)), Rounding::up(T(1) / pow_down(a, m)), raw};
    if (b < 0) return -pow(-x, n);
    if (a == 0 && b > 0) return {nonnegative_down(T(1) / pow_up(b, m)), inf, raw};
    if (b == 0 && a < 0) return {-inf, -nonnegative_down(T(1) / pow_up(-a, m)), raw};
    return entire(); // 0 interior, or x = [0, 0]
  }
  ///@}

  /// @name Elementary functions
  ///@{

  /// sqrt on the part of x where it is real: [-1, 4] gives [0, 2]; a wholly
  /// negative x gives empty().
  friend interval sqrt(const interval& x) noexcept {
    if (x.hi_ < 0) return empty();
    if (x.lo_ < 0) ++detail::domain_clips;
    const T lo = x.lo_ <= 0 ? T(0) : nonnegative_down(std::sqrt(x.lo_));
    return {lo, Rounding::up(std::sqrt(x.hi_)), raw};
  }

  /// e^x: the end values, rounded as libm results.
  friend interval exp(const interval& x) noexcept {
    if (x.is_empty()) return x;
    return {std::max(T(0), Rounding::down_libm(std::exp(x.lo_))),
            Rounding::up_libm(std::exp(x.hi_)), raw};
  }

  /// log on the part of x where it is real: [0, e] gives [-inf, 1]; x <= 0
  /// everywhere gives empty().
  friend interval log(const interval& x) noexcept {
    if (!(x.hi_ > 0)) return empty();
    const T lo = x.lo_ > 0 ? Rounding::down_libm(std::log(x.lo_)) : -inf;
    return {lo, Rounding::up_libm(std::log(x.hi_)), raw};
  }

  /// sin: the end values, widened to +-1 wherever an extremum may lie inside.
  friend interval sin(const interval& x) noexcept { return trig(x, false); }
  /// cos, likewise.
  friend interval cos(const interval& x) noexcept { return trig(x, true); }

  /// |x|, exact: [-3, 2] gives [0, 3].
  friend constexpr interval abs(const interval& x) noexcept {
    if (x.lo_ >= 0) return x;
    if (x.hi_ <= 0) return -x;
    return {T(0), std::max(-x.lo_, x.hi_), raw};
  }

  /// The least of every pair of values: the bounds' minima.
  friend constexpr interval min(const interval& x, const interval& y) noexcept {
    if (x.is_empty() || y.is_empty()) [[unlikely]]
      return empty(); // the bounds' min would mix the two: [-inf, -inf] from entire
    return {std::min(x.lo_, y.lo_), std::min(x.hi_, y.hi_), raw};
  }
  /// The greatest of every pair of values: the bounds' maxima.
  friend constexpr interval max(const interval& x, const interval& y) noexcept {
    if (x.is_empty() || y.is_empty()) [[unlikely]]
      return empty();
    return {std::max(x.lo_, y.lo_), std::max(x.hi_, y.hi_), raw};
  }
  ///@}

  /// @name Measures
  ///@{

  /// The midpoint, always inside x: 0 for entire(), the finite end's
  /// neighbourhood (+-max) for half-infinite intervals, NaN for empty().
  friend constexpr T mid(const interval& x) noexcept {
    if (x.is_empty()) return std::numeric_limits<T>::quiet_NaN();
    if (x.lo_ == -inf) return x.hi_ == inf ? T(0) : (x.hi_ < -max_finite ? x.hi_ : -max_finite);
    if (x.hi_ == inf) return x.lo_ > max_finite ? x.lo_ : max_finite;
    const T m = x.lo_ + x.hi_;
    // Halving the sum is exact unless it overflowed or is subnormal.
    const T c = std::abs(m) < inf ? m / 2 : x.lo_ / 2 + x.hi_ / 2;
    return std::clamp(c, x.lo_, x.hi_);
  }
  /// The radius about mid(x), rounded up: [mid - rad, mid + rad] contains x.
  friend constexpr T rad(const interval& x) noexcept {
    if (x.is_empty()) return std::numeric_limits<T>::quiet_NaN();
    if (x.lo_ == x.hi_) return T(0); // points, [inf, inf] included
    const T m = mid(x);
    return std::max(rounding::outward::up(m - x.lo_), rounding::outward::up(x.hi_ - m));
  }
  /// upper - lower, rounded up (0 for a point); NaN for empty().
  friend constexpr T width(const interval& x) noexcept {
    if (x.is_empty()) return std::numeric_limits<T>::quiet_NaN();
    if (x.lo_ == x.hi_) return T(0); // points, [inf, inf] included
    return rounding::outward::up(x.hi_ - x.lo_);
  }
  ///@}

  /// @name Set operations
  ///@{

  /// v lies in x.
  friend RANGECAST_INLINE constexpr bool contains(const interval& x, T v) noexcept {
    return x.lo_ <= v && v <= x.hi_;
  }
  /// y is a subset of x (the empty set is a subset of everything).
  friend constexpr bool contains(const interval& x, const interval& y) noexcept {
    return y.is_empty() || (x.lo_ <= y.lo_ && y.hi_ <= x.hi_);
  }
  /// The smallest interval that holds x and y: a union, so hull(empty(), y) is y.
  friend RANGECAST_INLINE constexpr interval hull(const interval& x, const interval& y) noexcept {
    return {std::min(x.lo_, y.lo_), std::max(x.hi_, y.hi_), raw};
  }
  /// The common part of x and y; empty() where they do not meet.
  friend RANGECAST_INLINE constexpr interval intersect(const interval& x,
                                                       const interval& y) noexcept {
    const T lo = std::max(x.lo_, y.lo_), hi = std::min(x.hi_, y.hi_);
    return lo <= hi ? interval(lo, hi, raw) : empty();
  }
  /// The bridge every number type offers: an interval that encloses it.
  friend constexpr interval to_interval(const interval& x) noexcept { return x; }
  ///@}

  /// @name Comparisons
  ///@{

  // Twelve relations of one shape, each a comparison of ends: spelled out,
  // since each is a different comparison.
  /// The relation: "certainly" for every pair of values, "possibly" for at
  /// least one. There is deliberately no operator< that hides which.
  friend constexpr bool certainly_lt(const interval& x, const interval& y) noexcept {
    return x.hi_ < y.lo_;
  }
  friend constexpr bool certainly_le(const interval& x, const interval& y) noexcept {
    return x.hi_ <= y.lo_;
  }
  friend constexpr bool certainly_gt(const interval& x, const interval& y) noexcept {
    return x.lo_ > y.hi_;
  }
  friend constexpr bool certainly_ge(const interval& x, const interval& y) noexcept {
    return x.lo_ >= y.hi_;
  }
  friend constexpr bool certainly_eq(const interval& x, const interval& y) noexcept {
    return x.lo_ == x.hi_ && y.lo_ == y.hi_ && x.lo_ == y.lo_;
  }
  friend constexpr bool certainly_ne(const interval& x, const interval& y) noexcept {
    return !possibly_eq(x, y);
  }
  friend constexpr bool possibly_lt(const interval& x, const interval& y) noexcept {
    return x.lo_ < y.hi_;
  }
  friend constexpr bool possibly_le(const interval& x, const interval& y) noexcept {
    return x.lo_ <= y.hi_;
  }
  friend constexpr bool possibly_gt(const interval& x, const interval& y) noexcept {
    return x.hi_ > y.lo_;
  }
  friend constexpr bool possibly_ge(const interval& x, const interval& y) noexcept {
    return x.hi_ >= y.lo_;
  }
  friend constexpr bool possibly_eq(const interval& x, const interval& y) noexcept {
    return x.lo_ <= y.hi_ && y.lo_ <= x.hi_;
  }
  friend constexpr bool possibly_ne(const interval& x, const interval& y) noexcept {
    return !certainly_eq(x, y);
  }
  ///@}

private:
  static constexpr T inf = std::numeric_limits<T>::infinity();
  static constexpr T max_finite = std::numeric_limits<T>::max();
  struct raw_tag {};
  static constexpr raw_tag raw{};
  constexpr interval(T lo, T hi, raw_tag) noexcept : lo_(lo), hi_(hi) {}

  /// Bounds fresh from an operation on x (and y), rounded here (lo down, hi
  /// up, together) and checked: lo > hi can only come
  /// from an empty operand; a NaN from one (empty + entire) or from
  /// infinite points ([inf, inf] + [-inf, 0]). Empty operands give empty(),
  /// any other NaN entire(): the operands are looked at on this slow path only.
  RANGECAST_INLINE static constexpr interval checked(T lo, T hi, const interval& x,
                                                     const interval& y = interval()) noexcept {
    Rounding::round_bounds(lo, hi);
    if (!(lo <= hi)) [[unlikely]]
      return settle(lo, hi, x.lo_ > x.hi_ || y.lo_ > y.hi_);
    return {lo, hi, raw};
  }
  /// By value: operands passed by reference to a call would live in memory
  /// on the hot path too.
  [[gnu::cold]] static constexpr interval settle(T lo, T hi, bool empty_operand) noexcept {
    if (empty_operand) return empty();
    return (lo != lo || hi != hi) ? entire() : empty();
  }

  /// A lower bound of a non-negative result, never below zero.
  RANGECAST_INLINE static constexpr T nonnegative_down(T v) noexcept {
    return std::max(T(0), Rounding::down(v));
  }

  /// [lo^m, hi^m] for 0 <= lo <= hi, as {pow_down(lo, m), pow_up(hi, m)}
  /// bit for bit, the two chains in step: each step rounds both at once.
  RANGECAST_INLINE static constexpr interval pow_nonnegative(T lo, T hi, unsigned m) noexcept {
    const auto times = [](T& l, T& h, T l2, T h2) {
      l *= l2, h *= h2;
      Rounding::round_bounds(l, h);
      l = std::max(T(0), l);
    };
    for (; !(m & 1); m >>= 1) // start at the lowest set bit: no rounding of 1 * v
      times(lo, hi, lo, hi);
    T result_lo = lo, result_hi = hi;
    for (m >>= 1; m != 0; m >>= 1) {
      times(lo, hi, lo, hi);
      if (m & 1) times(result_lo, result_hi, lo, hi);
    }
    return {result_lo, result_hi, raw};
  }
  /// v^m for v >= 0, rounded down (up) at every step: the bound of a product
  /// of non-negative factors is the product of their bounds.
  static constexpr T pow_down(T v, unsigned m) noexcept {
    for (; !(m & 1); m >>= 1) // start at the lowest set bit: no rounding of 1 * v
      v = nonnegative_down(v * v);
    T result = v;
    for (m >>= 1; m != 0; m >>= 1) {
      v = nonnegative_down(v * v);
      if (m & 1) result = nonnegative_down(result * v);
    }
    return result;
  }
  static constexpr T pow_up(T v, unsigned m) noexcept {
    for (; !(m & 1); m >>= 1)
      v = Rounding::up(v * v);
    T result = v;
    for (m >>= 1; m != 0; m >>= 1) {
      v = Rounding::up(v * v);
      if (m & 1) result = Rounding::up(result * v);
    }
    return result;
  }

  /// x * c for c zero, infinite or NaN: out of line, so that the common case inlines.
  [[gnu::cold, gnu::noinline]] static constexpr interval multiply_slow(const interval& x,
                                                                       T c) noexcept {
    return x * interval(c);
  }
  static constexpr interval multiply_with_infinities(const interval& x,
                                                     const interval& y) noexcept {
    if (x.is_empty() || y.is_empty()) return empty();
    if (x.is_entire() || y.is_entire()) return entire();
    const auto times = [](T u, T v) { return (u == 0 || v == 0) ? T(0) : u * v; };
    const T p1 = times(x.lo_, y.lo_), p2 = times(x.lo_, y.hi_), p3 = times(x.hi_, y.lo_),
            p4 = times(x.hi_, y.hi_);
    return {Rounding::down(std::min(std::min(p1, p2), std::min(p3, p4))),
            Rounding::up(std::max(std::max(p1, p2), std::max(p3, p4))), raw};
  }

  /// sin or cos on x: the end values, widened to +-1 wherever an extremum
  /// may lie inside. Extrema of cos sit at k*pi, of sin at (k + 1/2)*pi; a
  /// maximum for even k, a minimum for odd k. The search for k carries a
  /// margin, so rounding can only add an extremum, never drop one.
  static interval trig(const interval& x, bool is_cos) noexcept {
    if (x.is_empty()) return x;
    const double a = x.lo_, b = x.hi_;
    constexpr double pi = std::numbers::pi;
    // Wide or huge arguments: the whole range (also catches infinities).
    if (!(b - a < 6.0 && std::abs(a) < 1e9 && std::abs(b) < 1e9)) return {T(-1), T(1), raw};
    const T fa = is_cos ? std::cos(x.lo_) : std::sin(x.lo_);
    const T fb = is_cos ? std::cos(x.hi_) : std::sin(x.hi_);
    T lo = std::max(T(-1), Rounding::down_libm(std::min(fa, fb)));
    T hi = std::min(T(1), Rounding::up_libm(std::max(fa, fb)));
    const double shift = is_cos ? 0.0 : 0.5;
    const double ka = a / pi - shift, kb = b / pi - shift;
    const double margin = 1e-9 * std::max(1.0, std::abs(ka) + std::abs(kb));
    for (double k = std::ceil(ka - margin); k <= std::floor(kb + margin); ++k) {
      if (std::fmod(k, 2.0) == 0)
        hi = T(1);
      else
        lo = T(-1);
    }
    return {lo, hi, raw};
  }

  T lo_ = 0;
  T hi_ = 0;
};

/// The library default, spelled out: an interval that encloses.
template <std::floating_point T = double>
using safe_interval = interval<T, rounding::outward>;
/// The paper's setting: no rounding control, fastest.
template <std::floating_point T = double>
using fast_interval = interval<T, rounding::none>;

/// Satisfied by every interval<T, R>.
template <class X>
concept interval_number = requires {
  typename X::value_type;
  typename X::rounding_type;
}
&&std::same_as<X, interval<typename X::value_type, typename X::rounding_type>>;

} // namespace rangecast

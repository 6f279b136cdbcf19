// rangecast/reduced_affine.hpp: reduced affine arithmetic (Messine's AF1,
// Knoll et al.'s RAA) as a small type of its own, with the interval API:
// the "reduced AA" of the docs and the renderer's `raa` (reduced_affine<T, 1>;
// affine<T, 1> computes the same ranges, up to rounding, with symbol ids).
//
// reduced_affine<T, K> is the form  x0 + x_1 e_1 + ... + x_K e_K + d e_rest:
// K tracked noise symbols at fixed positions and one condensed error term,
// in a fixed layout with no symbol ids and no merge loop, so an operation is
// a few straight-line floating-point instructions (affine<T, N> tracks up to
// N symbols of any identity, at the price of a sorted merge per operation).
//
// The symbols are positional: symbol k of one form is symbol k of every form
// it meets, so they stand for the K inputs of one computation: the ray
// parameter t of a root search (K = 1, the default), or a beam's depth and
// image coordinates (K = 3). Make inputs with reduced_affine(center, radius,
// k); everything else, an interval converted to a form included, goes to the
// condensed term d, which is independent per form (sound: it only loses
// correlation). With rounding::outward every rounding error goes into d, so
// a form encloses the exact real result. Limits: forms from two
// computations whose symbol k means different things must not be mixed.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>

#include "detail/forms.hpp"
#include "detail/linearize.hpp"
#include "interval.hpp"

namespace rangecast {

/// A reduced affine form with K positional noise symbols.
///
/// States: ordinary (finite center, coefficients and d); entire() (d = +inf,
/// or any NaN or infinity met on the way: to_interval gives [-inf, +inf]);
/// empty() (d = -inf, e.g. sqrt of a wholly negative form). Every operation
/// with an empty operand gives empty() (IEEE 1788; scalar operands finite),
/// as in affine: one test of the result's d, whose slow path alone looks
/// at the operands.
///
/// The shared API's functions built from the operations below (c + x,
/// x / y, pow, sqrt, exp, log, sin, cos, abs, min, max, to_interval, the
/// comparisons, ...) are affine's, written once for both forms
/// (detail/forms.hpp); see affine.
template <std::floating_point T = double, std::size_t K = 1,
          rounding_policy Rounding = rounding::outward,
          approximation_policy Approx = approx::chebyshev>
class reduced_affine
    : public detail::forms::common<reduced_affine<T, K, Rounding, Approx>, T, Rounding, Approx> {
  // The base, shared with affine (so that this head and the type names
  // below read alike), holds every function and comparison built from the
  // operations below (c + x, c / x, x / y, pow, sqrt, ..., min, max,
  // to_interval, certainly_lt, ...) and the rounding helpers.
  using common = detail::forms::common<reduced_affine, T, Rounding, Approx>;
  friend common;
  using common::eps, common::floor_error, common::inf, common::unary, common::with_error;

  static_assert(K >= 1 && K <= 8, "reduced_affine tracks 1 to 8 symbols");

public:
  using value_type = T;                        ///< the coefficients' type
  using rounding_type = Rounding;              ///< how each computed coefficient is rounded
  using approximation = Approx;                ///< how non-affine functions are linearized
  using interval_type = interval<T, Rounding>; ///< what to_interval returns
  using symbol_type = std::size_t;             ///< symbols are positions 0 .. K - 1
  static constexpr std::size_t symbols = K;    ///< the number of symbols, K

  /// The constant 0.
  constexpr reduced_affine() noexcept = default;

  /// The constant c (no noise); a NaN or infinite c gives entire().
  constexpr reduced_affine(T c) noexcept : x0_(c) {
    if (!(std::abs(c) < inf)) *this = entire();
  }

  /// center + radius * e_k: input k of the computation.
  constexpr reduced_affine(T center, T radius, symbol_type k) noexcept : x0_(center) {
    if (!(std::abs(center) < inf && std::abs(radius) < inf) || k >= K)
      *this = entire();
    else
      c_[k] = radius;
  }

  /// The interval as mid +- rad on the condensed term: an input that shares
  /// no symbol with anything. Explicit, as for affine.
  explicit constexpr reduced_affine(const interval_type& x) noexcept {
    if (x.is_empty())
      *this = empty();
    else if (!x.is_bounded())
      *this = entire();
    else
      *this = from_range(x);
  }

  /// All reals: d = +inf, so that to_interval gives [-inf, +inf].
  static constexpr reduced_affine entire() noexcept { return with_error(inf); }
  /// The empty set: d = -inf, which every operation propagates.
  static constexpr reduced_affine empty() noexcept { return with_error(-inf); }

  /// x0.
  constexpr T center() const noexcept { return x0_; }
  /// d, the condensed term.
  constexpr T error() const noexcept { return d_; }
  /// The coefficient on symbol k.
  constexpr T coefficient(symbol_type k) const noexcept { return k < K ? c_[k] : T(0); }
  /// An upper bound of sum |x_k| + d (rounded up under outward).
  constexpr T radius() const noexcept { return bound<K + 2>(abs_sum() + d_); }
  /// The same without symbol k: the half-height of the paper's parallelogram.
  constexpr T radius_excluding(symbol_type k) const noexcept {
    T r = d_;
    for (std::size_t i = 0; i < K; ++i)
      if (i != k) r += std::abs(c_[i]);
    return bound<K + 2>(r);
  }

  /// @name Affine operations: exact up to rounding
  /// Under rounding::outward each coefficient's rounding error goes into d;
  /// x / 0 gives entire() (empty() for an empty x).
  ///@{

  /// The operation coefficient by coefficient.
  friend constexpr reduced_affine operator-(const reduced_affine& x) noexcept {
    reduced_affine z;
    z.x0_ = -x.x0_;
    for (std::size_t k = 0; k < K; ++k)
      z.c_[k] = -x.c_[k];
    z.d_ = x.d_;
    return z;
  }

  friend RANGECAST_INLINE constexpr reduced_affine operator+(const reduced_affine& x,
                                                             const reduced_affine& y) noexcept {
    return sum<false>(x, y);
  }
  friend RANGECAST_INLINE constexpr reduced_affine operator-(const reduced_affine& x,
                                                             const reduced_affine& y) noexcept {
    return sum<true>(x, y);
  }
  friend RANGECAST_INLINE constexpr reduced_affine operator+(const reduced_affine& x,
                                                             T c) noexcept {
    reduced_affine z = x;
    z.x0_ = x.x0_ + c;
    if constexpr (Rounding::encloses) z.d_ = bound<3>(x.d_ + eps * std::abs(z.x0_));
    return z;
  }
  friend RANGECAST_INLINE constexpr reduced_affine operator*(const reduced_affine& x,
                                                             T c) noexcept {
    return scale<false>(x, c);
  }
  friend RANGECAST_INLINE constexpr reduced_affine operator*(T c,
                                                             const reduced_affine& x) noexcept {
    return scale<false>(x, c);
  }
  friend constexpr reduced_affine operator/(const reduced_affine& x, T c) noexcept {
    if (!(c > 0 || c < 0)) return x.is_empty_form() ? empty() : entire();
    return scale<true>(x, c);
  }
  ///@}

  // ---- multiplication ----

  /// x*y with the tighter rule of affine: the shared symbols' e_k^2 lie in
  /// [0, 1], so sum x_k y_k e_k^2 = sum x_k y_k / 2 +- sum |x_k y_k| / 2, and
  /// the other cross terms are bounded by rx*ry - sum |x_k y_k|.
  friend RANGECAST_INLINE constexpr reduced_affine operator*(const reduced_affine& x,
                                                             const reduced_affine& y) noexcept {
    reduced_affine z;
    const T x0 = x.x0_, y0 = y.x0_;
    T shared = 0, shared_abs = 0, rounded = 0, abs_z = 0;
    for (std::size_t k = 0; k < K; ++k) {
      const T p = x.c_[k] * y.c_[k];
      shared += p;
      shared_abs += std::abs(p);
      const T ya = y0 * x.c_[k], xb = x0 * y.c_[k];
      if constexpr (Rounding::encloses) rounded += std::abs(ya) + std::abs(xb);
      z.c_[k] = ya + xb;
      abs_z += std::abs(z.c_[k]);
    }
    const T x0y0 = x0 * y0;
    z.x0_ = x0y0 + shared / 2;
    T e = x.radius() * y.radius() - shared_abs / 2 + std::abs(x0) * y.d_ + std::abs(y0) * x.d_;
    if constexpr (Rounding::encloses)
      e += eps * (rounded + abs_z + std::abs(x0y0) + std::abs(z.x0_) + T(K + 2) * shared_abs) +
           T(2 * K + 2) * floor_error;
    z.d_ = bound<16>(e);
    if (!(z.d_ >= 0)) [[unlikely]] // an empty operand (-inf or NaN), or an infinity met
      z.d_ = settle(z.d_, x.d_, y.d_);
    return z;
  }

  // ---- the square (common's pow squares with it) ----

  /// x^2. Chebyshev (the default): the quadratic part (sum x_k e_k + d)^2
  /// lies in [0, r^2], so x0^2 + r^2/2 + 2 x0 sum x_k e_k +- r^2/2 (and
  /// 2 |x0| d). Never x*x. min_range: IA's range, one slope.
  friend RANGECAST_INLINE constexpr reduced_affine sqr(const reduced_affine& x) noexcept {
    if constexpr (detail::is_min_range<Approx>) {
      return unary(
          x, [](const interval_type& iv) { return sqr(iv); },
          [](T a, T b) { return detail::sqr_line<interval_type>(a, b); });
    } else {
      reduced_affine z;
      const T two_x0 = 2 * x.x0_;
      T abs_z = 0;
      for (std::size_t k = 0; k < K; ++k) {
        z.c_[k] = two_x0 * x.c_[k];
        abs_z += std::abs(z.c_[k]);
      }
      const T r = x.radius();
      const T half_r2 = r * r / 2;
      const T x0sq = x.x0_ * x.x0_;
      z.x0_ = x0sq + half_r2;
      T e = half_r2 + std::abs(two_x0) * x.d_;
      if constexpr (Rounding::encloses) e += eps * (abs_z + x0sq + z.x0_) + T(K + 3) * floor_error;
      z.d_ = bound<12>(e);
      if (!(z.d_ >= 0)) [[unlikely]]
        z.d_ = settle(z.d_, x.d_, x.d_);
      return z;
    }
  }

private:
  /// The d of a result whose d is not >= 0: -inf (empty) if an operand is
  /// empty, else d as it is (a NaN d reads as entire). All by value, so that
  /// no form is taken to memory on the hot path.
  static constexpr T settle(T d, T x_d, T y_d) noexcept { return x_d < 0 || y_d < 0 ? -inf : d; }

  constexpr T abs_sum() const noexcept {
    T s = 0;
    for (std::size_t k = 0; k < K; ++k)
      s += std::abs(c_[k]);
    return s;
  }

  /// Error terms are summed in round-to-nearest from non-negative parts, with
  /// fewer than M - 1 roundings, so they fall short of the exact sum by less
  /// than a relative (M - 1) u; one multiplication by 1 + M eps lifts them
  /// above it (as in affine, which says why each form has its own). 0 stays
  /// exactly 0.
  template <std::size_t M>
  static constexpr T bound(T v) noexcept {
    if constexpr (Rounding::encloses)
      return v * (T(1) + T(M) * eps);
    else
      return v;
  }

  /// x + y or x - y: only the sums round (by u|z_k| each).
  template <bool Subtract>
  RANGECAST_INLINE static constexpr reduced_affine sum(const reduced_affine& x,
                                                       const reduced_affine& y) noexcept {
    reduced_affine z;
    T abs_z = 0;
    for (std::size_t k = 0; k < K; ++k) {
      z.c_[k] = Subtract ? x.c_[k] - y.c_[k] : x.c_[k] + y.c_[k];
      abs_z += std::abs(z.c_[k]);
    }
    z.x0_ = Subtract ? x.x0_ - y.x0_ : x.x0_ + y.x0_;
    T d = x.d_ + y.d_;
    if constexpr (Rounding::encloses) d += eps * (abs_z + std::abs(z.x0_));
    z.d_ = bound<K + 5>(d);
    if (!(z.d_ >= 0)) [[unlikely]] // -inf: an empty operand; NaN: maybe empty + entire
      z.d_ = settle(z.d_, x.d_, y.d_);
    return z;
  }

  /// x * c, or x / c (dividing each coefficient rounds once): affine's rule,
  /// on a fixed layout.
  template <bool Divide>
  RANGECAST_INLINE static constexpr reduced_affine scale(const reduced_affine& x, T c) noexcept {
    if (!(std::abs(c) < inf)) return x.is_empty_form() ? empty() : entire();
    reduced_affine z;
    T abs_z = 0;
    for (std::size_t k = 0; k < K; ++k) {
      z.c_[k] = Divide ? x.c_[k] / c : x.c_[k] * c;
      abs_z += std::abs(z.c_[k]);
    }
    z.x0_ = Divide ? x.x0_ / c : x.x0_ * c;
    T d = Divide ? x.d_ / std::abs(c) : x.d_ * std::abs(c);
    if constexpr (Rounding::encloses)
      d += eps * (abs_z + std::abs(z.x0_) + d) + T(K + 1) * floor_error;
    z.d_ = bound<10>(d);
    if (!(z.d_ >= 0)) [[unlikely]] // empty * 0 is NaN
      z.d_ = settle(z.d_, x.d_, x.d_);
    return z;
  }

  /// alpha x + residual, the residual's radius into the condensed term.
  static constexpr reduced_affine linear_plus(const reduced_affine& x, T alpha,
                                              const interval_type& residual) noexcept {
    if (alpha == 0) return from_range(residual);
    reduced_affine z;
    T abs_z = 0;
    for (std::size_t k = 0; k < K; ++k) {
      z.c_[k] = alpha * x.c_[k];
      abs_z += std::abs(z.c_[k]);
    }
    const T ax0 = alpha * x.x0_;
    z.x0_ = ax0 + mid(residual);
    T e = rad(residual) + std::abs(alpha) * x.d_;
    if constexpr (Rounding::encloses)
      e += eps * (abs_z + std::abs(ax0) + std::abs(z.x0_)) + T(K + 2) * floor_error;
    z.d_ = bound<10>(e);
    return z;
  }

  /// An interval result as a form: mid +- rad on the condensed term.
  static constexpr reduced_affine from_range(const interval_type& r) noexcept {
    if (r.is_empty()) return empty();
    if (!r.is_bounded()) return entire();
    reduced_affine z(mid(r));
    z.d_ = r.lower() == r.upper() ? T(0) : rad(r);
    return z;
  }

  T x0_ = 0;
  std::array<T, K> c_{}; // the coefficients of symbols 0 .. K - 1
  T d_ = 0;              // the condensed term, a bound
};

/// Satisfied by every reduced_affine<T, K, R, A> (as affine_number for affine).
template <class X>
concept reduced_affine_number = requires {
  typename X::value_type;
  typename X::rounding_type;
  typename X::approximation;
  X::symbols;
}
&&std::same_as<X, reduced_affine<typename X::value_type, X::symbols, typename X::rounding_type,
                                 typename X::approximation>>;

} // namespace rangecast

// rangecast/reduced_affine.hpp: reduced affine arithmetic (Messine's AF1,
// Knoll et al.'s RAA) as a small type of its own, with the interval API.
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

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>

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
template <std::floating_point T = double, std::size_t K = 1,
          rounding_policy Rounding = rounding::outward,
          approximation_policy Approx = approx::chebyshev>
class reduced_affine {
  static_assert(K >= 1 && K <= 8, "reduced_affine tracks 1 to 8 symbols");

public:
  using value_type = T;
  using rounding_type = Rounding;
  using approximation = Approx;
  using interval_type = interval<T, Rounding>;
  /// Symbols are positions 0 .. K - 1.
  using symbol_type = std::size_t;
  static constexpr std::size_t symbols = K;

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

  static constexpr reduced_affine entire() noexcept { return with_error(inf); }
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

  /// The range [x0 - r, x0 + r]: the bridge to interval.
  friend constexpr interval_type to_interval(const reduced_affine& x) noexcept {
    if (x.d_ < 0) return interval_type::empty();
    const T r = x.radius();
    if (!(r < inf && std::abs(x.x0_) < inf)) return interval_type::entire();
    if (r == 0) return interval_type(x.x0_);
    return interval_type(Rounding::down(x.x0_ - r), Rounding::up(x.x0_ + r));
  }

  // ---- affine operations: exact up to rounding ----

  friend constexpr reduced_affine operator+(const reduced_affine& x) noexcept { return x; }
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
  friend constexpr reduced_affine operator+(T c, const reduced_affine& x) noexcept { return x + c; }
  friend constexpr reduced_affine operator-(const reduced_affine& x, T c) noexcept {
    return x + (-c);
  }
  friend constexpr reduced_affine operator-(T c, const reduced_affine& x) noexcept {
    return (-x) + c;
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
  friend reduced_affine operator/(T c, const reduced_affine& x) noexcept { return inverse(x) * c; }

  reduced_affine& operator+=(const reduced_affine& y) noexcept { return *this = *this + y; }
  reduced_affine& operator-=(const reduced_affine& y) noexcept { return *this = *this - y; }
  reduced_affine& operator*=(const reduced_affine& y) noexcept { return *this = *this * y; }
  reduced_affine& operator/=(const reduced_affine& y) noexcept { return *this = *this / y; }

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

  friend reduced_affine operator/(const reduced_affine& x, const reduced_affine& y) noexcept {
    return x * inverse(y);
  }

  // ---- powers ----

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

  /// x^n by repeated squaring on sqr (even powers use the one-sided square
  /// rule); negative n through 1/x. pow(x, 0) = 1.
  friend constexpr reduced_affine pow(const reduced_affine& x, int n) noexcept {
    if (x.is_empty_form()) return empty(); // pow(empty, 0) too
    if (n >= 0) return power(x, unsigned(n));
    return inverse(power(x, 0u - unsigned(n)));
  }

  // ---- elementary functions: alpha*x + zeta +- delta on the range [a, b] ----

  /// sqrt on the part of the range where it is real; empty() if none is.
  friend reduced_affine sqrt(const reduced_affine& x) noexcept {
    return unary(
        x, [](const interval_type& iv) { return sqrt(iv); },
        [](T a, T b) { return detail::sqrt_line<interval_type, Approx>(std::max(a, T(0)), b); },
        T(0));
  }
  friend reduced_affine exp(const reduced_affine& x) noexcept {
    return unary(
        x, [](const interval_type& iv) { return exp(iv); },
        [](T a, T b) { return detail::exp_line<interval_type, Approx>(a, b); });
  }
  /// log on the part of the range where it is real; empty() if none is, and
  /// entire() when the range reaches 0 (log is unbounded there).
  friend reduced_affine log(const reduced_affine& x) noexcept {
    const interval_type iv = to_interval(x);
    if (iv.is_empty() || !(iv.upper() > 0)) return empty();
    if (!(iv.lower() > 0)) return entire();
    return unary(
        x, [](const interval_type& v) { return log(v); },
        [](T a, T b) { return detail::log_line<interval_type, Approx>(a, b); });
  }
  friend reduced_affine sin(const reduced_affine& x) noexcept {
    return trig(x, [](const interval_type& v) { return sin(v); });
  }
  friend reduced_affine cos(const reduced_affine& x) noexcept {
    return trig(x, [](const interval_type& v) { return cos(v); });
  }
  /// |x|: x or -x when the sign is certain; across zero, the linearization.
  friend reduced_affine abs(const reduced_affine& x) noexcept {
    const interval_type iv = to_interval(x);
    if (iv.lower() >= 0) return x;
    if (iv.upper() <= 0) return -x;
    return unary(
        x, [](const interval_type& v) { return abs(v); },
        [](T a, T b) { return detail::abs_line<interval_type, Approx>(a, b); });
  }
  /// min and max keep correlation: min(x, y) = (x + y - |x - y|) / 2.
  friend reduced_affine min(const reduced_affine& x, const reduced_affine& y) noexcept {
    if (x.is_empty_form() || y.is_empty_form()) return empty();
    if (certainly_le(x, y)) return x;
    if (certainly_le(y, x)) return y;
    return (x + y - abs(x - y)) * T(0.5);
  }
  friend reduced_affine max(const reduced_affine& x, const reduced_affine& y) noexcept {
    if (x.is_empty_form() || y.is_empty_form()) return empty();
    if (certainly_ge(x, y)) return x;
    if (certainly_ge(y, x)) return y;
    return (x + y + abs(x - y)) * T(0.5);
  }

  // ---- measures and comparisons, through the range ----

  friend constexpr T mid(const reduced_affine& x) noexcept { return mid(to_interval(x)); }
  friend constexpr T rad(const reduced_affine& x) noexcept { return rad(to_interval(x)); }
  friend constexpr T width(const reduced_affine& x) noexcept { return width(to_interval(x)); }
  friend constexpr bool contains(const reduced_affine& x, T v) noexcept {
    return contains(to_interval(x), v);
  }
  // Comparing two forms looks at the range of x - y, so shared symbols count.
  friend constexpr bool certainly_lt(const reduced_affine& x, const reduced_affine& y) noexcept {
    return to_interval(x - y).upper() < 0;
  }
  friend constexpr bool certainly_le(const reduced_affine& x, const reduced_affine& y) noexcept {
    return to_interval(x - y).upper() <= 0;
  }
  friend constexpr bool certainly_gt(const reduced_affine& x, const reduced_affine& y) noexcept {
    return to_interval(x - y).lower() > 0;
  }
  friend constexpr bool certainly_ge(const reduced_affine& x, const reduced_affine& y) noexcept {
    return to_interval(x - y).lower() >= 0;
  }
  friend constexpr bool certainly_eq(const reduced_affine& x, const reduced_affine& y) noexcept {
    const interval_type d = to_interval(x - y);
    return d.lower() == 0 && d.upper() == 0;
  }
  friend constexpr bool certainly_ne(const reduced_affine& x, const reduced_affine& y) noexcept {
    return !possibly_eq(x, y);
  }
  friend constexpr bool possibly_lt(const reduced_affine& x, const reduced_affine& y) noexcept {
    return !certainly_ge(x, y);
  }
  friend constexpr bool possibly_le(const reduced_affine& x, const reduced_affine& y) noexcept {
    return !certainly_gt(x, y);
  }
  friend constexpr bool possibly_gt(const reduced_affine& x, const reduced_affine& y) noexcept {
    return !certainly_le(x, y);
  }
  friend constexpr bool possibly_ge(const reduced_affine& x, const reduced_affine& y) noexcept {
    return !certainly_lt(x, y);
  }
  friend constexpr bool possibly_eq(const reduced_affine& x, const reduced_affine& y) noexcept {
    return contains(to_interval(x - y), T(0));
  }
  friend constexpr bool possibly_ne(const reduced_affine& x, const reduced_affine& y) noexcept {
    return !certainly_eq(x, y);
  }

private:
  static constexpr T inf = std::numeric_limits<T>::infinity();
  static constexpr T eps = std::numeric_limits<T>::epsilon();
  /// The absolute error of a product that underflows is at most half the
  /// smallest subnormal; the bound uses the smallest normal number instead:
  /// far too big to matter, and no subnormal operand, which some CPUs
  /// handle in microcode a hundred times slower (with FMA, on every add).
  static constexpr T floor_error = std::numeric_limits<T>::min();

  static constexpr reduced_affine with_error(T d) noexcept {
    reduced_affine z;
    z.d_ = d;
    return z;
  }
  constexpr bool is_empty_form() const noexcept { return d_ < 0; }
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
  /// above it (as in affine). 0 stays exactly 0.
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

  /// x * c, or x / c (dividing each coefficient rounds once).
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

  /// x^m by the binary method on sqr.
  static constexpr reduced_affine power(const reduced_affine& x, unsigned m) noexcept {
    switch (m) {
    case 0:
      return reduced_affine(T(1));
    case 1:
      return x;
    case 2:
      return sqr(x);
    case 3:
      return x * sqr(x);
    default:
      return m % 2 == 0 ? sqr(power(x, m / 2)) : x * sqr(power(x, m / 2));
    }
  }

  /// f(x) ~ alpha x + residual on the operand's range; IA's range on the
  /// condensed term when the range is unbounded or the linearization is not
  /// finite. `domain_floor` clips the range from below (sqrt's domain).
  template <class IntervalF, class Linearize>
  static reduced_affine unary(const reduced_affine& x, IntervalF interval_f, Linearize linearize,
                              T domain_floor = -inf) noexcept {
    const interval_type iv = to_interval(x);
    if (iv.is_empty() || iv.upper() < domain_floor) return empty();
    if (!iv.is_bounded()) return from_range(interval_f(iv));
    if (iv.lower() < domain_floor) ++detail::domain_clips;
    const T a = std::max(iv.lower(), domain_floor), b = iv.upper();
    if (a == b) return from_range(interval_f(interval_type(a)));
    const detail::linearization<interval_type> lin = linearize(a, b);
    if (!(std::abs(lin.alpha) < inf) || !lin.residual.is_bounded())
      return from_range(interval_f(iv));
    return linear_plus(x, lin.alpha, lin.residual);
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

  /// 1/x: convex on a positive range, odd. entire() across zero.
  static reduced_affine inverse(const reduced_affine& x) noexcept {
    const interval_type iv = to_interval(x);
    if (iv.is_empty()) return empty();
    if (iv.lower() <= 0 && iv.upper() >= 0) return entire();
    if (iv.upper() < 0) return -inverse(-x);
    return unary(
        x, [](const interval_type& v) { return T(1) / v; },
        [](T a, T b) { return detail::inverse_line<interval_type, Approx>(a, b); });
  }

  /// sin and cos: the Chebyshev secant where it beats IA's range, else that range.
  template <class IntervalF>
  static reduced_affine trig(const reduced_affine& x, IntervalF interval_f) noexcept {
    const interval_type iv = to_interval(x);
    if (iv.is_empty()) return empty();
    const interval_type ia = interval_f(iv);
    if (const auto lin = detail::trig_line<interval_type, Approx>(iv, ia, interval_f))
      return linear_plus(x, lin->alpha, lin->residual);
    return from_range(ia);
  }

  T x0_ = 0;
  std::array<T, K> c_{}; // the coefficients of symbols 0 .. K - 1
  T d_ = 0;              // the condensed term, a bound
};

/// Satisfied by every reduced_affine<T, K, R, A>.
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

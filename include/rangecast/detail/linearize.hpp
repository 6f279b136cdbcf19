// rangecast/detail/linearize.hpp: the affine approximations of the
// non-affine functions, f(x) ~ alpha x + residual on the operand's range
// [a, b] (Stolfi and de Figueiredo 1997), shared by affine and
// reduced_affine. I is the interval type (its rounding bounds the residual),
// A the approximation policy (approx::chebyshev or approx::min_range).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <optional>

#include "../interval.hpp"

namespace rangecast {

/// How a non-affine function f is replaced by alpha*x + zeta +- delta on the
/// operand's range [a, b] (Stolfi and de Figueiredo 1997):
namespace approx {
/// alpha = the secant slope: the smallest delta, the tightest result on
/// average, but the range may exceed IA's (and go negative for sqr).
struct chebyshev {};
/// alpha = the end slope of smaller magnitude: the range never exceeds IA's
/// (up to rounding), keeping what correlation that slope carries.
struct min_range {};
} // namespace approx

template <class A>
concept approximation_policy =
    std::same_as<A, approx::chebyshev> || std::same_as<A, approx::min_range>;

namespace detail {

/// The slope and the residual range of f(x) - alpha x on [a, b].
template <class I>
struct linearization {
  typename I::value_type alpha;
  I residual;
};

template <class A>
inline constexpr bool is_min_range = std::same_as<A, approx::min_range>;

/// x^2 under min_range: the slope at the end nearest zero (0 across zero).
template <class I>
linearization<I> sqr_line(typename I::value_type a, typename I::value_type b) {
  using T = typename I::value_type;
  const T alpha = a >= 0 ? 2 * a : (b <= 0 ? 2 * b : T(0));
  const auto r = [alpha](T v) { return sqr(I(v)) - alpha * I(v); };
  // Across zero (alpha = 0) the residual x^2 is least at 0, not at an end.
  const I ends = hull(r(a), r(b));
  return {alpha, a < 0 && b > 0 ? hull(ends, I(T(0))) : ends};
}

/// sqrt on [a, b], a >= 0.
template <class I, class A>
linearization<I> sqrt_line(typename I::value_type a, typename I::value_type b) {
  using T = typename I::value_type;
  using R = typename I::rounding_type;
  const auto r = [](T alpha, T v) { return sqrt(I(v)) - alpha * I(v); };
  const T sa = std::sqrt(a), sb = std::sqrt(b);
  if constexpr (is_min_range<A>) {
    // Slope at b, rounded down: sqrt(x) - alpha x then rises on [a, b].
    const T alpha = R::down(T(1) / R::up(2 * sb));
    return {alpha, hull(r(alpha, a), r(alpha, b))};
  } else {
    // Concave residual: least at an end, greatest 1/(4 alpha) at x = 1/(4 alpha^2).
    const T alpha = T(1) / (sa + sb);
    const I top = T(1) / (T(4) * I(alpha));
    return {alpha, hull(hull(r(alpha, a), r(alpha, b)), I(top.upper()))};
  }
}

template <class I, class A>
linearization<I> exp_line(typename I::value_type a, typename I::value_type b) {
  using T = typename I::value_type;
  using R = typename I::rounding_type;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const auto r = [](T alpha, T v) { return exp(I(v)) - alpha * I(v); };
  if constexpr (is_min_range<A>) {
    const T alpha = R::down(std::exp(a)) * (1 - 4 * eps); // below e^a
    return {alpha, hull(r(alpha, a), r(alpha, b))};
  } else {
    // Convex residual: greatest at an end, least alpha(1 - log alpha) at x = log alpha.
    const T alpha = (std::exp(b) - std::exp(a)) / (b - a);
    if (!(alpha > 0)) return {T(0), exp(I(a, b))};
    const I ia(alpha);
    const I bottom = ia * (T(1) - log(ia));
    return {alpha, hull(hull(r(alpha, a), r(alpha, b)), I(bottom.lower()))};
  }
}

/// log on [a, b], a > 0.
template <class I, class A>
linearization<I> log_line(typename I::value_type a, typename I::value_type b) {
  using T = typename I::value_type;
  using R = typename I::rounding_type;
  const auto r = [](T alpha, T v) { return log(I(v)) - alpha * I(v); };
  if constexpr (is_min_range<A>) {
    const T alpha = R::down(T(1) / R::up(b));
    return {alpha, hull(r(alpha, a), r(alpha, b))};
  } else {
    // Concave residual: least at an end, greatest -log(alpha) - 1 at x = 1/alpha.
    const T alpha = (std::log(b) - std::log(a)) / (b - a);
    if (!(alpha > 0)) return {T(0), log(I(a, b))};
    const I top = -log(I(alpha)) - T(1);
    return {alpha, hull(hull(r(alpha, a), r(alpha, b)), I(top.upper()))};
  }
}

/// |x| on [a, b] with a < 0 < b: Chebyshev uses the secant (|x| - alpha x
/// lies in [0, r(a)]), min_range the constant slope 0.
template <class I, class A>
linearization<I> abs_line(typename I::value_type a, typename I::value_type b) {
  using T = typename I::value_type;
  if constexpr (is_min_range<A>) {
    return {T(0), I(T(0), std::max(-a, b))};
  } else {
    const T alpha = (a + b) / (b - a); // |alpha| <= 1, so the residual is >= 0
    const auto r = [alpha](T v) { return abs(I(v)) - alpha * I(v); };
    return {alpha, hull(I(T(0)), hull(r(a), r(b)))};
  }
}

/// 1/x on [a, b], 0 < a: convex.
template <class I, class A>
linearization<I> inverse_line(typename I::value_type a, typename I::value_type b) {
  using T = typename I::value_type;
  using R = typename I::rounding_type;
  const auto r = [](T alpha, T v) { return T(1) / I(v) - alpha * I(v); };
  if constexpr (is_min_range<A>) {
    // Slope at b, rounded toward zero: 1/x - alpha x then falls on [a, b].
    const T alpha = -R::down(R::down(T(1) / b) / b);
    return {alpha, hull(r(alpha, a), r(alpha, b))};
  } else {
    // Convex residual: greatest at an end, least 2 sqrt(-alpha) at x = 1/sqrt(-alpha).
    const T alpha = -(T(1) / a) / b;
    const I bottom = T(2) * sqrt(I(-alpha));
    return {alpha, hull(hull(r(alpha, a), r(alpha, b)), I(bottom.lower()))};
  }
}

/// sin and cos on iv: |f''| <= 1, so the secant line errs by at most w^2/8.
/// Chebyshev takes that line when its range is no wider than IA's (ia);
/// nullopt otherwise, and always for min_range: the caller uses IA's range.
template <class I, class A, class IntervalF>
std::optional<linearization<I>> trig_line(const I& iv, const I& ia, IntervalF interval_f) {
  using T = typename I::value_type;
  if constexpr (!is_min_range<A>) {
    if (iv.is_bounded() && iv.lower() < iv.upper()) {
      const T a = iv.lower(), b = iv.upper();
      const I fa = interval_f(I(a)), fb = interval_f(I(b));
      const I slope = (fb - fa) / (I(b) - I(a));
      const T alpha = mid(slope);
      const auto r = [&](T v, const I& fv) { return fv - alpha * I(v); };
      const I w = I(b) - I(a);
      const I bend = sqr(w) / T(8);
      const I residual = hull(r(a, fa), r(b, fb)) + I(-bend.upper(), bend.upper());
      const I range = alpha * iv + residual;
      if (std::abs(alpha) < std::numeric_limits<T>::infinity() && width(range) <= width(ia))
        return linearization<I>{alpha, residual};
    }
  }
  return std::nullopt;
}

} // namespace detail

} // namespace rangecast

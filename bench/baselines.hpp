// bench/baselines.hpp: the point methods that interval methods replace,
// written only for bench/stability. Each is a plain textbook version on
// doubles, kept as naive as such code usually is, so that the study shows
// their real failure modes: no enclosures, no proofs, a sign test or a step
// size as the only evidence of a root.
//
// Every method searches f(t) on [a, b] for a root and says how it ended; f
// must be a generic callable (Newton calls it on dual<double> for f').
#pragma once

#include <cmath>
#include <cstddef>

#include <rangecast/dual.hpp>

namespace bench::baselines {

/// How a point method ended.
enum class ending {
  root,   ///< it reports t as a root
  none,   ///< it reports that there is no root
  budget, ///< it gave up after its iteration limit (Newton)
  error,  ///< it met NaN, divided by zero, or would never have stopped
};

struct result {
  ending end = ending::none;
  double t = 0;                ///< the root, when end is root
  std::size_t evaluations = 0; ///< calls of f (one dual call gives f and f')
};

/// Bisection halvings after which a loop on doubles can only be stuck: any
/// bracket of finite doubles is down to adjacent numbers within about 2100.
inline constexpr int stuck_after = 4096;

/// Newton's iteration limit unless a caller gives another.
inline constexpr int newton_iterations = 50;

namespace detail {

/// Classical bisection of the bracket [lo, hi], whose ends' values differ in
/// sign (f_lo at lo), until it is narrower than tol. With tol below the
/// spacing of doubles there the loop never ends on its own: that is reported
/// as an error, the one a real caller would see as a hang.
template <class F>
result bisect(F& f, double lo, double hi, double f_lo, double tol, std::size_t evaluations) {
  for (int halving = 0; hi - lo > tol; ++halving) {
    if (halving == stuck_after) return {ending::error, 0, evaluations};
    const double m = 0.5 * (lo + hi);
    const double fm = f(m);
    ++evaluations;
    if (std::isnan(fm)) return {ending::error, 0, evaluations};
    if (fm == 0) return {ending::root, m, evaluations};
    if ((fm < 0) == (f_lo < 0))
      lo = m, f_lo = fm;
    else
      hi = m;
  }
  return {ending::root, 0.5 * (lo + hi), evaluations};
}

inline bool signs_differ(double x, double y) { return (x < 0 && y > 0) || (x > 0 && y < 0); }

} // namespace detail

/// Uniform ray marching: f at a + k (b - a) / steps for k = 0..steps; the
/// first sample that is exactly 0, or the first pair of neighbours whose
/// signs differ, is refined by bisection. A NaN sample has no sign, so no
/// pair with it brackets anything. Roots that come in pairs closer than a
/// step cancel out unseen.
template <class F>
result march_bisect(F&& f, double a, double b, int steps, double tol) {
  const double step = (b - a) / steps;
  double t_prev = a, f_prev = f(a);
  std::size_t evaluations = 1;
  if (f_prev == 0) return {ending::root, a, evaluations};
  for (int k = 1; k <= steps; ++k) {
    const double t = a + k * step;
    const double ft = f(t);
    ++evaluations;
    if (ft == 0) return {ending::root, t, evaluations};
    if (detail::signs_differ(f_prev, ft))
      return detail::bisect(f, t_prev, t, f_prev, tol, evaluations);
    t_prev = t, f_prev = ft;
  }
  return {ending::none, 0, evaluations};
}

/// Newton's method from the near end a: t -= f(t) / f'(t), at most
/// max_iterations times, stopping once a step is shorter than tol. It finds
/// the root its basin leads to, which need not be the first, nor in [a, b]
/// (then it reports none), nor a root at all (a step can be short near a
/// minimum of |f| that does not reach 0).
template <class F>
result newton(F&& f, double a, double b, double tol, int max_iterations = newton_iterations) {
  using d = rangecast::dual<double>;
  double t = a;
  std::size_t evaluations = 0;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const d v = f(d::variable(t));
    ++evaluations;
    const double step = v.value() / v.derivative();
    if (!std::isfinite(step)) return {ending::error, 0, evaluations};
    t -= step;
    if (std::abs(step) < tol)
      return a <= t && t <= b ? result{ending::root, t, evaluations}
                              : result{ending::none, 0, evaluations};
  }
  return {ending::budget, 0, evaluations};
}

/// Classical bisection on the whole domain: it needs the signs at a and b to
/// differ, and then finds a root, not necessarily the first; equal signs
/// mean "no root" to it, whatever lies between.
template <class F>
result bisection(F&& f, double a, double b, double tol) {
  const double fa = f(a), fb = f(b);
  if (std::isnan(fa) || std::isnan(fb)) return {ending::error, 0, 2};
  if (fa == 0) return {ending::root, a, 2};
  if (fb == 0) return {ending::root, b, 2};
  if (!detail::signs_differ(fa, fb)) return {ending::none, 0, 2};
  return detail::bisect(f, a, b, fa, tol, 2);
}

} // namespace bench::baselines

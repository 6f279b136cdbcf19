// rangecast/detail/forms.hpp: what affine and reduced_affine have in
// common, written once: everything built from a form's own arithmetic, and
// the rounding constants that arithmetic uses.
//
// The two forms store their noise terms differently, so each writes its own
// +, -, * (by a form and by a scalar), sqr, x / c, and the two builders the
// functions here end in: linear_plus (alpha x + an interval residual) and
// from_range (an interval as a form). From those, forms::common gives both
// the scalar-first operators, division by a form, the compound assignments,
// pow, sqrt, exp, log, sin, cos, abs, min, max, the range and the
// comparisons. Each form derives from it and befriends it; the functions are
// hidden friends of the base, which ADL finds through the form as it found
// the form's own.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "linearize.hpp"

// Nothing but common<> may live in this namespace: as the namespace of every
// form's base it is searched by ADL on every form, so any other function
// here would join the overload set of unqualified calls on forms.
namespace rangecast::detail::forms {

/// The shared part of the affine form Form on T, with its rounding and
/// approximation policies (Form itself is incomplete where this class is
/// instantiated, so its declarations use these alone). Form provides
/// radius(), entire(), empty() and its own arithmetic (above), and, to this
/// class, its members x0_ and d_ (center and condensed term), linear_plus(x,
/// alpha, residual) and from_range(interval).
template <class Form, class T, class Rounding, class Approx>
class common {
  using I = interval<T, Rounding>;

public:
  /// The range [x0 - r, x0 + r]: the bridge to interval. Non-finite parts give
  /// entire(), the empty form gives empty().
  friend constexpr I to_interval(const Form& x) noexcept {
    if (d_of(x) < 0) return I::empty();
    const T r = x.radius();
    if (!(r < inf && std::abs(x0_of(x)) < inf)) return I::entire();
    if (r == 0) return I(x0_of(x)); // no noise: the value is x0 exactly
    return I(Rounding::down(x0_of(x) - r), Rounding::up(x0_of(x) + r));
  }

  // ---- the operations that follow from the form's own ----

  friend constexpr Form operator+(const Form& x) noexcept { return x; }
  friend constexpr Form operator+(T c, const Form& x) noexcept { return x + c; }
  friend constexpr Form operator-(const Form& x, T c) noexcept { return x + (-c); }
  friend constexpr Form operator-(T c, const Form& x) noexcept { return (-x) + c; }
  friend Form operator/(T c, const Form& x) noexcept { return inverse(x) * c; }
  friend Form operator/(const Form& x, const Form& y) noexcept { return x * inverse(y); }

  Form& operator+=(const Form& y) noexcept { return self() = self() + y; }
  Form& operator-=(const Form& y) noexcept { return self() = self() - y; }
  Form& operator*=(const Form& y) noexcept { return self() = self() * y; }
  Form& operator/=(const Form& y) noexcept { return self() = self() / y; }

  // ---- powers ----

  /// x^n by repeated squaring on sqr (so even powers use the one-sided square
  /// rule); negative n through 1/x. pow(x, 0) = 1.
  friend constexpr Form pow(const Form& x, int n) noexcept {
    if (x.is_empty_form()) return Form::empty(); // pow(empty, 0) too
    if (n >= 0) return power(x, unsigned(n));
    return inverse(power(x, 0u - unsigned(n)));
  }

  // ---- elementary functions: alpha*x + zeta +- delta on the range [a, b] ----

  /// sqrt on the part of the range where it is real; empty() if none is.
  friend Form sqrt(const Form& x) noexcept {
    return unary(
        x, [](const I& iv) { return sqrt(iv); },
        [](T a, T b) { return sqrt_line<I, Approx>(std::max(a, T(0)), b); }, T(0));
  }

  friend Form exp(const Form& x) noexcept {
    return unary(
        x, [](const I& iv) { return exp(iv); }, [](T a, T b) { return exp_line<I, Approx>(a, b); });
  }

  /// log on the part of the range where it is real; empty() if none is, and
  /// entire() when the range reaches 0 (log is unbounded there).
  friend Form log(const Form& x) noexcept {
    const I iv = to_interval(x);
    if (iv.is_empty() || !(iv.upper() > 0)) return Form::empty();
    if (!(iv.lower() > 0)) return Form::entire();
    return unary(
        x, [](const I& v) { return log(v); }, [](T a, T b) { return log_line<I, Approx>(a, b); });
  }

  friend Form sin(const Form& x) noexcept {
    return trig(x, [](const I& v) { return sin(v); });
  }
  friend Form cos(const Form& x) noexcept {
    return trig(x, [](const I& v) { return cos(v); });
  }

  /// |x|: x or -x when the sign is certain; across zero, Chebyshev uses the
  /// secant (|x| - alpha x lies in [0, r(a)]), min_range the constant slope 0.
  friend Form abs(const Form& x) noexcept {
    const I iv = to_interval(x);
    if (iv.lower() >= 0) return x;
    if (iv.upper() <= 0) return -x;
    return unary(
        x, [](const I& v) { return abs(v); }, [](T a, T b) { return abs_line<I, Approx>(a, b); });
  }

  /// min and max keep correlation: min(x, y) = (x + y - |x - y|) / 2.
  friend Form min(const Form& x, const Form& y) noexcept {
    if (x.is_empty_form() || y.is_empty_form()) return Form::empty();
    if (certainly_le(x, y)) return x;
    if (certainly_le(y, x)) return y;
    return (x + y - abs(x - y)) * T(0.5);
  }
  friend Form max(const Form& x, const Form& y) noexcept {
    if (x.is_empty_form() || y.is_empty_form()) return Form::empty();
    if (certainly_ge(x, y)) return x;
    if (certainly_ge(y, x)) return y;
    return (x + y + abs(x - y)) * T(0.5);
  }

  // ---- measures and comparisons, through the range ----

  friend constexpr T mid(const Form& x) noexcept { return mid(to_interval(x)); }
  friend constexpr T rad(const Form& x) noexcept { return rad(to_interval(x)); }
  friend constexpr T width(const Form& x) noexcept { return width(to_interval(x)); }
  friend constexpr bool contains(const Form& x, T v) noexcept {
    return contains(to_interval(x), v);
  }

  // Comparing two forms looks at the range of x - y, so shared symbols count:
  // x < x + 1 is certain even when x is wide.
  friend constexpr bool certainly_lt(const Form& x, const Form& y) noexcept {
    return to_interval(x - y).upper() < 0;
  }
  friend constexpr bool certainly_le(const Form& x, const Form& y) noexcept {
    return to_interval(x - y).upper() <= 0;
  }
  friend constexpr bool certainly_gt(const Form& x, const Form& y) noexcept {
    return to_interval(x - y).lower() > 0;
  }
  friend constexpr bool certainly_ge(const Form& x, const Form& y) noexcept {
    return to_interval(x - y).lower() >= 0;
  }
  friend constexpr bool certainly_eq(const Form& x, const Form& y) noexcept {
    const I d = to_interval(x - y);
    return d.lower() == 0 && d.upper() == 0;
  }
  friend constexpr bool certainly_ne(const Form& x, const Form& y) noexcept {
    return !possibly_eq(x, y);
  }
  friend constexpr bool possibly_lt(const Form& x, const Form& y) noexcept {
    return !certainly_ge(x, y);
  }
  friend constexpr bool possibly_le(const Form& x, const Form& y) noexcept {
    return !certainly_gt(x, y);
  }
  friend constexpr bool possibly_gt(const Form& x, const Form& y) noexcept {
    return !certainly_le(x, y);
  }
  friend constexpr bool possibly_ge(const Form& x, const Form& y) noexcept {
    return !certainly_lt(x, y);
  }
  friend constexpr bool possibly_eq(const Form& x, const Form& y) noexcept {
    return contains(to_interval(x - y), T(0));
  }
  friend constexpr bool possibly_ne(const Form& x, const Form& y) noexcept {
    return !certainly_eq(x, y);
  }

protected:
  static constexpr T inf = std::numeric_limits<T>::infinity();
  static constexpr T eps = std::numeric_limits<T>::epsilon();
  /// The absolute error of a product that underflows is at most half the
  /// smallest subnormal; the bound uses the smallest normal number instead:
  /// far too big to matter, and no subnormal operand, which some CPUs
  /// handle in microcode a hundred times slower (with FMA, on every add).
  static constexpr T floor_error = std::numeric_limits<T>::min();

  /// The form with condensed term d and nothing else (entire and empty).
  static constexpr Form with_error(T d) noexcept {
    Form z;
    z.d_ = d;
    return z;
  }

  /// d = -inf, the empty set (e.g. sqrt of a wholly negative form).
  constexpr bool is_empty_form() const noexcept { return static_cast<const Form&>(*this).d_ < 0; }

  /// f(x) ~ alpha x + residual on the operand's range; falls back to IA's
  /// range (from_range) when the range is unbounded or the linearization is
  /// not finite. `domain_floor` clips the range from below (sqrt's domain);
  /// below it the function has no real value.
  template <class IntervalF, class Linearize>
  static Form unary(const Form& x, IntervalF interval_f, Linearize linearize,
                    T domain_floor = -inf) noexcept {
    const I iv = to_interval(x);
    if (iv.is_empty() || iv.upper() < domain_floor) return Form::empty();
    if (!iv.is_bounded()) return Form::from_range(interval_f(iv));
    if (iv.lower() < domain_floor) ++domain_clips;
    const T a = std::max(iv.lower(), domain_floor), b = iv.upper();
    if (a == b) return Form::from_range(interval_f(I(a)));
    const linearization<I> lin = linearize(a, b);
    if (!(std::abs(lin.alpha) < inf) || !lin.residual.is_bounded())
      return Form::from_range(interval_f(iv));
    return Form::linear_plus(x, lin.alpha, lin.residual);
  }

private:
  // x.d_ and x.x0_ for the functions above, which as friends of this class
  // have no access of their own. Forced inline, so that they compile as the
  // forms' own reads of the members did: through center() and error() GCC
  // weighs to_interval differently and compiles the evaluations to other
  // code (bench/arith).
  RANGECAST_INLINE static constexpr T d_of(const Form& x) noexcept { return x.d_; }
  RANGECAST_INLINE static constexpr T x0_of(const Form& x) noexcept { return x.x0_; }

  Form& self() noexcept { return static_cast<Form&>(*this); }

  /// x^m by the binary method on sqr, recursively so that every
  /// intermediate is a returned value (no copies of the term arrays).
  static constexpr Form power(const Form& x, unsigned m) noexcept {
    switch (m) {
    case 0:
      return Form(T(1));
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

  /// 1/x: convex on a positive range, odd. entire() across zero.
  static Form inverse(const Form& x) noexcept {
    const I iv = to_interval(x);
    if (iv.is_empty()) return Form::empty();
    if (iv.lower() <= 0 && iv.upper() >= 0) return Form::entire();
    if (iv.upper() < 0) return -inverse(-x);
    return unary(
        x, [](const I& v) { return T(1) / v; },
        [](T a, T b) { return inverse_line<I, Approx>(a, b); });
  }

  /// sin and cos: the Chebyshev secant where it beats IA's range, else that range.
  template <class IntervalF>
  static Form trig(const Form& x, IntervalF interval_f) noexcept {
    const I iv = to_interval(x);
    if (iv.is_empty()) return Form::empty();
    const I ia = interval_f(iv);
    if (const auto lin = trig_line<I, Approx>(iv, ia, interval_f))
      return Form::linear_plus(x, lin->alpha, lin->residual);
    return Form::from_range(ia);
  }
};

} // namespace rangecast::detail::forms

// tests/shared_api_suite.hpp: the shared-API suite, one randomized
// containment suite for every number type (interval, affine at several
// capacities and both approximations, dual over interval and affine); each
// shared_api_*_test.cpp runs it on a group of types. For every operation and
// every Table 1 surface, the exact value at random points of the input boxes
// (computed in long double) must lie in to_interval(result); for dual types
// the derivative part must also enclose the true derivative. No bound is
// ever NaN.
#pragma once

#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/reduced_affine.hpp>

#include "test_support.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace rc = rangecast;
using ld = long double;

namespace {

// ---- the number types under test ----

/// How to make a number of type X from a box [lo, hi] (for dual, with the
/// derivative seed k), and whether it carries a derivative.
template <class X>
struct number;

template <class T, class R>
struct number<rc::interval<T, R>> {
  using scalar = T;
  static constexpr bool is_dual = false;
  static rc::interval<T, R> make(T lo, T hi, T, int = 0) { return {lo, hi}; }
};

template <class T, std::size_t N, class R, class A>
struct number<rc::affine<T, N, R, A>> {
  using X = rc::affine<T, N, R, A>;
  using scalar = T;
  static constexpr bool is_dual = false;
  static X make(T lo, T hi, T, int = 0) { return X(typename X::interval_type(lo, hi)); }
};

/// Reduced forms put independent operand `which` on symbol `which` (its
/// symbols are positions), or on the condensed term once they run out.
template <class T, std::size_t K, class R, class A>
struct number<rc::reduced_affine<T, K, R, A>> {
  using X = rc::reduced_affine<T, K, R, A>;
  using scalar = T;
  static constexpr bool is_dual = false;
  static X make(T lo, T hi, T, int which = 0) {
    const rc::interval<T> box(lo, hi);
    if (std::size_t(which) >= K || !box.is_bounded() || lo == hi)
      return X(typename X::interval_type(lo, hi));
    return X(mid(box), rad(box), std::size_t(which));
  }
};

template <class Y>
struct number<rc::dual<Y>> {
  using scalar = typename number<Y>::scalar;
  static constexpr bool is_dual = true;
  static rc::dual<Y> make(scalar lo, scalar hi, scalar k, int which = 0) {
    return {number<Y>::make(lo, hi, 0, which), Y(k)};
  }
};

/// Input boxes per operation and per Table 1 surface, for every type; each
/// result is checked at two points. (The whole suite: about 12 s of CPU in
/// Release, a quarter of the cases under ASan/UBSan; lower surface_cases
/// for a dear new type.)
template <class X>
constexpr long basic_cases = 100000 / rctest::sanitizer_divisor;
template <class X>
constexpr long surface_cases = 100000 / rctest::sanitizer_divisor;

using rctest::rng;

template <class T>
struct box {
  T lo, hi;
};

template <class T>
T clamp_finite(ld v) {
  constexpr ld m = std::numeric_limits<T>::max();
  return T(std::clamp(v, -m, m));
}

/// (1 + u) 2^e, e uniform in [lo, hi): log-uniform. Normal doubles are
/// assembled from their bits (ldexp is the generators' bottleneck).
ld log_uniform(rng& g, int lo, int hi) {
  const int e = lo + g.below(hi - lo);
  const std::uint64_t mantissa = g.next() >> 12;
  if (e < -1022 || e > 1023) return std::ldexp(1.0L + ld(mantissa) * 0x1p-52L, e);
  return std::bit_cast<double>((std::uint64_t(e + 1023) << 52) | mantissa);
}

/// A magnitude from subnormal to near overflow, mostly moderate.
template <class T>
ld magnitude(rng& g) {
  using lim = std::numeric_limits<T>;
  const double u = g.uniform();
  if (u < 0.6) return log_uniform(g, -20, 20);
  if (u < 0.85) return log_uniform(g, -lim::max_exponent / 2, lim::max_exponent / 2);
  return log_uniform(g, lim::min_exponent - lim::digits, lim::max_exponent);
}

/// A random box: points, narrow and wide boxes about a centre of any
/// magnitude, boxes straddling or touching zero, small integers.
template <class T>
box<T> random_box(rng& g) {
  const ld c = g.sign() * magnitude<T>(g);
  ld lo = c, hi = c;
  switch (g.below(10)) {
  case 0: // a point
    break;
  case 1:
  case 2:
  case 3: { // narrow: a relative width down to one ulp
    const ld r = std::abs(c) * log_uniform(g, -std::numeric_limits<T>::digits, -6);
    lo = c - r, hi = c + r * ld(g.uniform(0.1, 1));
    break;
  }
  case 4:
  case 5: { // wide, straddling zero when r > |c|
    const ld r = std::abs(c) * log_uniform(g, -3, 3);
    lo = c - r, hi = c + r * ld(g.uniform(0.1, 1));
    break;
  }
  case 6:
  case 7: // straddling zero, independent ends
    lo = -magnitude<T>(g), hi = magnitude<T>(g);
    break;
  case 8: // touching zero
    if (g.coin(0.5))
      lo = 0, hi = magnitude<T>(g);
    else
      lo = -magnitude<T>(g), hi = 0;
    break;
  default: // small integers, zero included
    lo = g.below(7) - 3, hi = g.below(7) - 3;
    break;
  }
  T a = clamp_finite<T>(lo), b = clamp_finite<T>(hi);
  if (a > b) std::swap(a, b);
  return {a, b};
}

/// A random constant: any magnitude, either sign, now and then 0 or +-1.
template <class T>
T random_constant(rng& g) {
  if (g.coin(0.05)) return T(g.below(3) - 1);
  return clamp_finite<T>(g.sign() * magnitude<T>(g));
}

/// A derivative seed: a nonzero multiple of 1/4 in [-3, 3].
template <class T>
T random_slope(rng& g) {
  const int k = g.below(24) - 12;
  return T(k >= 0 ? k + 1 : k) / 4;
}

/// A point of [lo, hi] (long double, so usually not a T): an end now and then.
ld random_point(rng& g, ld lo, ld hi) {
  const double u = g.uniform();
  if (u < 0.1) return lo;
  if (u < 0.2) return hi;
  return std::clamp(lo + (hi - lo) * ld(g.uniform()), lo, hi);
}

/// Where the operand x must lie for the function to be real.
enum class domain { all, nonnegative, positive };

/// An operand box for the domain: mostly inside it, now and then partly or
/// wholly outside (the result must clip to the valid part, or be empty).
template <class T>
box<T> domain_box(rng& g, domain dom) {
  box<T> b = random_box<T>(g);
  if (dom != domain::all && g.coin(0.8)) {
    // |[lo, hi]|
    const T lo = b.lo >= 0 ? b.lo : (b.hi <= 0 ? -b.hi : T(0));
    b = {lo, std::max(-b.lo, b.hi)};
  }
  return b;
}

// ---- checking ----

/// The derivative reference: f'(x-) * k and f'(x+) * k, equal where f is
/// smooth. At a kink both one-sided slopes that reach into the box must be
/// enclosed; with `either` (min and max at a tie, where the box decides which
/// operand wins) one of them. NaN or infinite: not checked.
struct deriv {
  ld left, right;
  bool either = false;
};
deriv slope_is(ld a) { return {a, a}; }

template <class I>
bool has_nan(const I& r) {
  return std::isnan(r.lower()) || std::isnan(r.upper());
}
template <class I>
bool encloses(const I& r, ld v) {
  return ld(r.lower()) <= v && v <= ld(r.upper());
}

std::string show(ld v) {
  std::ostringstream os;
  os.precision(21);
  os << v;
  return os.str();
}
template <class I>
std::string show_range(const I& r) {
  return '[' + show(ld(r.lower())) + ", " + show(ld(r.upper())) + ']';
}
template <class T>
std::string show_box(const box<T>& b) {
  return '[' + show(ld(b.lo)) + ", " + show(ld(b.hi)) + ']';
}

/// The count of cases, of checked points, and what went wrong first.
struct tally {
  long cases = 0, points = 0, empties = 0, violations = 0, nan_bounds = 0;
  std::string first_failure;

  void fail(const std::string& what) {
    if (violations++ == 0) first_failure = what;
  }
  void nan(const std::string& what) {
    if (nan_bounds++ == 0 && violations == 0) first_failure = what;
  }
};

/// Checks the result r at the point p of the box [lo, hi] (of the operand
/// the kinks are in): value v, derivative d. where() describes the case; it
/// is called only on failure.
template <class X, class Where>
void check_point(tally& t, const X& r, ld v, deriv d, ld p, ld lo, ld hi, Where where) {
  if (!std::isfinite(v)) return; // 0/0, 1/0 and friends: nothing to enclose
  ++t.points;
  const auto range = to_interval(r);
  if (!encloses(range, v)) t.fail(where() + ": value " + show(v) + " not in " + show_range(range));
  if constexpr (number<X>::is_dual) {
    const auto drange = to_interval(r.derivative());
    const auto ok = [&](ld dv) { return !std::isfinite(dv) || encloses(drange, dv); };
    const bool good =
        d.either ? ok(d.left) || ok(d.right)
                 : (ok(d.left) || (p == lo && lo < hi)) && (ok(d.right) || (p == hi && lo < hi));
    if (!good)
      t.fail(where() + ": derivative " + show(d.left) + " / " + show(d.right) + " not in " +
             show_range(drange) + " (value range " + show_range(range) + ")");
  }
}
template <class X, class Where>
void check_point(tally& t, const X& r, ld v, ld dv, Where where) {
  check_point(t, r, v, slope_is(dv), 0, 0, 0, where);
}

/// False (and counted) when the result has a NaN bound.
template <class X, class Where>
bool check_sane(tally& t, const X& r, Where where) {
  bool nan = has_nan(to_interval(r));
  if constexpr (number<X>::is_dual) nan = nan || has_nan(to_interval(r.derivative()));
  if (nan) t.nan(where() + ": NaN bound");
  return !nan;
}

void report(const std::string& name, const tally& t, long cases) {
  INFO(name << ": " << t.cases << " cases, " << t.points << " points checked, " << t.empties
            << " empty results checked\n"
            << t.first_failure);
  CHECK(t.violations == 0);
  CHECK(t.nan_bounds == 0);
  CHECK(t.cases >= cases);
  CHECK(t.points >= t.cases); // two points per case, few skipped: not vacuous
}

/// Which operands an operation reads.
enum class operands { x, x_y, x_c };

/// One operation of the shared API on operand x (in `dom`), operand y and
/// constant c: f(x, y, c) on numbers, ref(px, py, c) its value in long
/// double, dref(px, py, c, kx, ky) its derivative for seeds kx, ky.
template <class X, class F, class Ref, class DRef>
void run_op(const std::string& name, std::uint64_t seed, operands use, domain dom, F f, Ref ref,
            DRef dref) {
  using N = number<X>;
  using T = typename N::scalar;
  const long cases = basic_cases<X>;
  rng g(seed);
  tally t;
  for (long i = 0; i < cases; ++i) {
    const box<T> bx = domain_box<T>(g, dom);
    const box<T> by = use == operands::x_y ? random_box<T>(g) : box<T>{0, 0};
    const T c = use == operands::x_c ? random_constant<T>(g) : T(0);
    const T kx = random_slope<T>(g), ky = random_slope<T>(g);
    const X x = N::make(bx.lo, bx.hi, kx);
    const X y = use == operands::x_y ? N::make(by.lo, by.hi, ky, 1) : X();
    const X r = f(x, y, c);
    ++t.cases;
    const auto where = [&] {
      std::ostringstream os;
      os.precision(21);
      os << name << " on x = " << show_box(bx);
      if (use == operands::x_y) os << ", y = " << show_box(by);
      if (use == operands::x_c) os << ", c = " << c;
      return os.str();
    };
    if (!check_sane(t, r, where)) continue;
    if (dom != domain::all) {
      // Nowhere real on the operand's range (which may be wider than the
      // box, rounded): the result must be empty.
      const auto xr = to_interval(x);
      if (xr.upper() < 0 || (dom == domain::positive && xr.upper() <= 0)) {
        if (!to_interval(r).is_empty())
          t.fail(where() + ": expected empty, got " + show_range(to_interval(r)));
        ++t.empties;
        continue;
      }
    }
    // The part of the box where the function is real (maybe none).
    const ld xlo = dom == domain::all ? ld(bx.lo) : std::max(ld(bx.lo), 0.0L), xhi = bx.hi;
    if (xhi < xlo || (dom == domain::positive && xhi <= 0)) continue;
    for (int j = 0; j < 2; ++j) {
      ld px = random_point(g, xlo, xhi);
      if (dom == domain::positive && px <= 0) px = xhi * ld(g.uniform(0.5, 1));
      const ld py = random_point(g, by.lo, by.hi);
      check_point(t, r, ref(px, py, ld(c)), dref(px, py, ld(c), ld(kx), ld(ky)), px, xlo, xhi,
                  [&] { return where() + " at (" + show(px) + ", " + show(py) + ")"; });
    }
  }
  report(name, t, cases);
}

/// |x|' * k: -k left of 0, +k right of it.
deriv sign_slope(ld p, ld k) { return p > 0 ? slope_is(k) : (p < 0 ? slope_is(-k) : deriv{-k, k}); }

// ---- the Table 1 surfaces ----

template <class H, class Grad>
struct surface {
  const char* name;
  H h;
  Grad grad;
};
template <class H, class Grad>
surface(const char*, H, Grad) -> surface<H, Grad>;

const auto surfaces = std::make_tuple(
    surface{"sphere", table1::sphere, table1::sphere_grad},
    surface{"drop", table1::drop, table1::drop_grad},
    surface{"drop+", table1::drop_expanded, table1::drop_expanded_grad},
    surface{"torus", table1::torus, table1::torus_grad},
    surface{"double torus", table1::double_torus, table1::double_torus_grad},
    surface{"double torus+", table1::double_torus_expanded, table1::double_torus_expanded_grad},
    surface{"mitchell", table1::mitchell, table1::mitchell_grad},
    surface{"six-peak", table1::six_peak, table1::six_peak_grad},
    surface{"steiner", table1::steiner, table1::steiner_grad});

ld dot(const table1::vec& a, const table1::vec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// h(E + t v) for t in a random sub-interval of [0, 12], the ray caster's
/// evaluation: x, y and z are correlated through t. E lies outside the
/// surfaces, v points at the origin's neighbourhood; now and then a
/// direction component is exactly zero.
template <class X, class S>
void run_surface_on_rays(const S& s, std::uint64_t seed) {
  using N = number<X>;
  using T = typename N::scalar;
  const long cases = surface_cases<X>;
  rng g(seed);
  tally t;
  for (long i = 0; i < cases; ++i) {
    T e[3], v[3];
    const double dist = g.uniform(2, 6);
    for (int k = 0; k < 3; ++k)
      e[k] = T(dist * g.uniform(-1, 1));
    for (int k = 0; k < 3; ++k)
      v[k] = T((g.uniform(-1.5, 1.5) - e[k]) / dist);
    if (g.coin(0.1)) v[g.below(3)] = 0;
    const T tlo = T(g.uniform(0, 8));
    const T thi = std::max(tlo, T(tlo + log_uniform(g, -33, 2)));
    const X tt = N::make(tlo, thi, T(1));
    const X r = s.h(e[0] + tt * v[0], e[1] + tt * v[1], e[2] + tt * v[2]);
    ++t.cases;
    const auto where = [&] {
      std::ostringstream os;
      os.precision(21);
      os << s.name << " on the ray (" << e[0] << ", " << e[1] << ", " << e[2] << ") + t (" << v[0]
         << ", " << v[1] << ", " << v[2] << "), t in [" << tlo << ", " << thi << "]";
      return os.str();
    };
    if (!check_sane(t, r, where)) continue;
    for (int j = 0; j < 2; ++j) {
      const ld tp = random_point(g, tlo, thi);
      const ld px = e[0] + tp * v[0], py = e[1] + tp * v[1], pz = e[2] + tp * v[2];
      const ld dv = dot(s.grad(px, py, pz), {ld(v[0]), ld(v[1]), ld(v[2])});
      check_point(t, r, s.h(px, py, pz), dv, [&] { return where() + " at t = " + show(tp); });
    }
  }
  report(s.name, t, cases);
}

/// A box for the surfaces' independent-operand test: mostly near the
/// surfaces (|x| < 3), narrow to wide; now and then huge (overflow).
template <class T>
box<T> surface_box(rng& g) {
  const double u = g.uniform();
  ld lo, hi;
  if (u < 0.8) {
    const ld c = g.uniform(-2.5, 2.5), r = log_uniform(g, -40, 1);
    lo = c - r * ld(g.uniform(0, 1)), hi = c + r * ld(g.uniform(0, 1));
  } else if (u < 0.95) {
    lo = -log_uniform(g, -10, 7), hi = log_uniform(g, -10, 7);
  } else {
    lo = g.sign() * log_uniform(g, 0, 133);
    hi = lo + std::abs(lo) * ld(g.uniform(0, 1));
  }
  T a = clamp_finite<T>(lo), b = clamp_finite<T>(hi);
  if (a > b) std::swap(a, b);
  return {a, b};
}

/// h(x, y, z) on three independent boxes.
template <class X, class S>
void run_surface_on_boxes(const S& s, std::uint64_t seed) {
  using N = number<X>;
  using T = typename N::scalar;
  const long cases = surface_cases<X>;
  rng g(seed);
  tally t;
  for (long i = 0; i < cases; ++i) {
    box<T> b[3];
    T k[3];
    for (int j = 0; j < 3; ++j)
      b[j] = surface_box<T>(g), k[j] = random_slope<T>(g);
    const X r = s.h(N::make(b[0].lo, b[0].hi, k[0], 0), N::make(b[1].lo, b[1].hi, k[1], 1),
                    N::make(b[2].lo, b[2].hi, k[2], 2));
    ++t.cases;
    const auto where = [&] {
      return std::string(s.name) + " on " + show_box(b[0]) + " x " + show_box(b[1]) + " x " +
             show_box(b[2]);
    };
    if (!check_sane(t, r, where)) continue;
    for (int j = 0; j < 2; ++j) {
      ld p[3];
      for (int q = 0; q < 3; ++q)
        p[q] = random_point(g, b[q].lo, b[q].hi);
      const ld dv = dot(s.grad(p[0], p[1], p[2]), {ld(k[0]), ld(k[1]), ld(k[2])});
      check_point(t, r, s.h(p[0], p[1], p[2]), dv, [&] {
        return where() + " at (" + show(p[0]) + ", " + show(p[1]) + ", " + show(p[2]) + ")";
      });
    }
  }
  report(s.name, t, cases);
}

} // namespace

// ---- the suites, one function per TEST_CASE ----

namespace {

template <class TestType>
void suite_arithmetic() {
  using X = TestType;
  const auto xy = operands::x_y, xc = operands::x_c;
  const auto all = domain::all;
  run_op<X>(
      "x + y", 11, xy, all, [](X x, X y, auto) { return x + y; },
      [](ld x, ld y, ld) { return x + y; },
      [](ld, ld, ld, ld kx, ld ky) { return slope_is(kx + ky); });
  run_op<X>(
      "x - y", 12, xy, all, [](X x, X y, auto) { return x - y; },
      [](ld x, ld y, ld) { return x - y; },
      [](ld, ld, ld, ld kx, ld ky) { return slope_is(kx - ky); });
  run_op<X>(
      "x * y", 13, xy, all, [](X x, X y, auto) { return x * y; },
      [](ld x, ld y, ld) { return x * y; },
      [](ld x, ld y, ld, ld kx, ld ky) { return slope_is(kx * y + x * ky); });
  run_op<X>(
      "x / y", 14, xy, all, [](X x, X y, auto) { return x / y; },
      [](ld x, ld y, ld) { return x / y; },
      [](ld x, ld y, ld, ld kx, ld ky) { return slope_is((kx * y - x * ky) / (y * y)); });
  run_op<X>(
      "x + c", 15, xc, all, [](X x, X, auto c) { return x + c; },
      [](ld x, ld, ld c) { return x + c; }, [](ld, ld, ld, ld kx, ld) { return slope_is(kx); });
  run_op<X>(
      "c + x", 16, xc, all, [](X x, X, auto c) { return c + x; },
      [](ld x, ld, ld c) { return c + x; }, [](ld, ld, ld, ld kx, ld) { return slope_is(kx); });
  run_op<X>(
      "x - c", 17, xc, all, [](X x, X, auto c) { return x - c; },
      [](ld x, ld, ld c) { return x - c; }, [](ld, ld, ld, ld kx, ld) { return slope_is(kx); });
  run_op<X>(
      "c - x", 18, xc, all, [](X x, X, auto c) { return c - x; },
      [](ld x, ld, ld c) { return c - x; }, [](ld, ld, ld, ld kx, ld) { return slope_is(-kx); });
  run_op<X>(
      "x * c", 19, xc, all, [](X x, X, auto c) { return x * c; },
      [](ld x, ld, ld c) { return x * c; },
      [](ld, ld, ld c, ld kx, ld) { return slope_is(kx * c); });
  run_op<X>(
      "c * x", 20, xc, all, [](X x, X, auto c) { return c * x; },
      [](ld x, ld, ld c) { return c * x; },
      [](ld, ld, ld c, ld kx, ld) { return slope_is(c * kx); });
  run_op<X>(
      "x / c", 21, xc, all, [](X x, X, auto c) { return x / c; },
      [](ld x, ld, ld c) { return x / c; },
      [](ld, ld, ld c, ld kx, ld) { return slope_is(kx / c); });
  run_op<X>(
      "c / x", 22, xc, all, [](X x, X, auto c) { return c / x; },
      [](ld x, ld, ld c) { return c / x; },
      [](ld x, ld, ld c, ld kx, ld) { return slope_is(-c * kx / (x * x)); });
  run_op<X>(
      "-x", 23, operands::x, all, [](X x, X, auto) { return -x; }, [](ld x, ld, ld) { return -x; },
      [](ld, ld, ld, ld kx, ld) { return slope_is(-kx); });
}

template <class TestType>
void suite_powers() {
  using X = TestType;
  run_op<X>(
      "sqr(x)", 31, operands::x, domain::all, [](X x, X, auto) { return sqr(x); },
      [](ld x, ld, ld) { return x * x; },
      [](ld x, ld, ld, ld kx, ld) { return slope_is(2 * x * kx); });
  for (int n = -3; n <= 6; ++n) {
    run_op<X>(
        "pow(x, " + std::to_string(n) + ")", std::uint64_t(40 + n), operands::x, domain::all,
        [n](X x, X, auto) { return pow(x, n); }, [n](ld x, ld, ld) { return rc::pow(x, n); },
        [n](ld x, ld, ld, ld kx, ld) { return slope_is(n == 0 ? 0 : n * rc::pow(x, n - 1) * kx); });
  }
}

template <class TestType>
void suite_functions() {
  using X = TestType;
  const auto x = operands::x;
  run_op<X>(
      "sqrt(x)", 51, x, domain::nonnegative, [](X x, X, auto) { return sqrt(x); },
      [](ld x, ld, ld) { return std::sqrt(x); },
      [](ld x, ld, ld, ld kx, ld) { return slope_is(kx / (2 * std::sqrt(x))); });
  run_op<X>(
      "exp(x)", 52, x, domain::all, [](X x, X, auto) { return exp(x); },
      [](ld x, ld, ld) { return std::exp(x); },
      [](ld x, ld, ld, ld kx, ld) { return slope_is(std::exp(x) * kx); });
  run_op<X>(
      "log(x)", 53, x, domain::positive, [](X x, X, auto) { return log(x); },
      [](ld x, ld, ld) { return std::log(x); },
      [](ld x, ld, ld, ld kx, ld) { return slope_is(kx / x); });
  run_op<X>(
      "sin(x)", 54, x, domain::all, [](X x, X, auto) { return sin(x); },
      [](ld x, ld, ld) { return std::sin(x); },
      [](ld x, ld, ld, ld kx, ld) { return slope_is(std::cos(x) * kx); });
  run_op<X>(
      "cos(x)", 55, x, domain::all, [](X x, X, auto) { return cos(x); },
      [](ld x, ld, ld) { return std::cos(x); },
      [](ld x, ld, ld, ld kx, ld) { return slope_is(-std::sin(x) * kx); });
  run_op<X>(
      "abs(x)", 56, x, domain::all, [](X x, X, auto) { return abs(x); },
      [](ld x, ld, ld) { return std::abs(x); },
      [](ld x, ld, ld, ld kx, ld) { return sign_slope(x, kx); });
  run_op<X>(
      "min(x, y)", 57, operands::x_y, domain::all, [](X x, X y, auto) { return min(x, y); },
      [](ld x, ld y, ld) { return std::min(x, y); },
      [](ld x, ld y, ld, ld kx, ld ky) {
        return x < y ? slope_is(kx) : (y < x ? slope_is(ky) : deriv{kx, ky, true});
      });
  run_op<X>(
      "max(x, y)", 58, operands::x_y, domain::all, [](X x, X y, auto) { return max(x, y); },
      [](ld x, ld y, ld) { return std::max(x, y); },
      [](ld x, ld y, ld, ld kx, ld ky) {
        return x > y ? slope_is(kx) : (y > x ? slope_is(ky) : deriv{kx, ky, true});
      });
}

template <class TestType>
void suite_table1_rays() {
  std::uint64_t seed = 100;
  std::apply([&](const auto&... s) { (run_surface_on_rays<TestType>(s, seed++), ...); }, surfaces);
}

template <class TestType>
void suite_table1_boxes() {
  std::uint64_t seed = 200;
  std::apply([&](const auto&... s) { (run_surface_on_boxes<TestType>(s, seed++), ...); }, surfaces);
}

template <class TestType>
void suite_degenerate() {
  using X = TestType;
  using N = number<X>;
  using T = typename N::scalar;
  constexpr T inf = std::numeric_limits<T>::infinity(), big = std::numeric_limits<T>::max(),
              tiny = std::numeric_limits<T>::denorm_min(),
              nan = std::numeric_limits<T>::quiet_NaN();
  const box<T> boxes[] = {{0, 0},      {-inf, inf}, {-inf, 0},    {0, inf},      {big, inf},
                          {-big, big}, {big, big},  {tiny, tiny}, {-tiny, tiny}, {nan, nan},
                          {nan, 1},    {-1, 1},     {1, 2},       {-2, -1},      {-inf, -big}};
  const T constants[] = {0, 1, -1, inf, -inf, big, tiny, nan};
  // The operands: those boxes, and two empty results (sqrt, log of x < 0).
  std::vector<std::pair<X, std::string>> operands;
  for (const box<T>& b : boxes)
    operands.emplace_back(N::make(b.lo, b.hi, 1), show_box(b));
  operands.emplace_back(sqrt(N::make(-2, -1, 1)), "sqrt([-2, -1])");
  operands.emplace_back(log(N::make(-2, -1, 1)), "log([-2, -1])");
  CHECK(to_interval(operands.back().first).is_empty());
  long results = 0;
  tally t;
  const auto sane = [&](const X& r, const std::string& what) {
    ++results;
    check_sane(t, r, [&] { return what; });
  };
  for (const auto& [x, wx] : operands) {
    for (const auto& [y, wy] : operands) {
      const std::string w = wx + " with " + wy;
      sane(x + y, w + " +"), sane(x - y, w + " -"), sane(x * y, w + " *"), sane(x / y, w + " /"),
          sane(min(x, y), w + " min"), sane(max(x, y), w + " max");
    }
    for (const T c : constants) {
      const std::string w = wx + " with c = " + show(c);
      sane(x + c, w + " x+c"), sane(c + x, w + " c+x"), sane(x - c, w + " x-c"),
          sane(c - x, w + " c-x"), sane(x * c, w + " x*c"), sane(c * x, w + " c*x"),
          sane(x / c, w + " x/c"), sane(c / x, w + " c/x");
    }
    const std::string& w = wx;
    sane(-x, w + " -"), sane(sqr(x), w + " sqr"), sane(sqrt(x), w + " sqrt"),
        sane(exp(x), w + " exp"), sane(log(x), w + " log"), sane(sin(x), w + " sin"),
        sane(cos(x), w + " cos"), sane(abs(x), w + " abs");
    for (int n = -3; n <= 6; ++n)
      sane(pow(x, n), w + " pow " + std::to_string(n));
    sane(table1::mitchell(x, x, x), w + " mitchell");
    sane(table1::six_peak(x, -x, x), w + " six-peak");
  }
  INFO(t.first_failure);
  CHECK(t.nan_bounds == 0);
  CHECK(results == long(operands.size() * (operands.size() * 6 + 8 * 8 + 8 + 10 + 2)));
}

} // namespace

/// Registers the suite's test cases for the types of one group.
#define RANGECAST_SHARED_API_SUITE(group, types)                                                   \
  TEMPLATE_LIST_TEST_CASE("shared API (" group "): + - * / enclose", "[shared][arithmetic]",       \
                          types) {                                                                 \
    suite_arithmetic<TestType>();                                                                  \
  }                                                                                                \
  TEMPLATE_LIST_TEST_CASE("shared API (" group "): sqr and pow enclose", "[shared][powers]",       \
                          types) {                                                                 \
    suite_powers<TestType>();                                                                      \
  }                                                                                                \
  TEMPLATE_LIST_TEST_CASE("shared API (" group "): elementary functions enclose",                  \
                          "[shared][functions]", types) {                                          \
    suite_functions<TestType>();                                                                   \
  }                                                                                                \
  TEMPLATE_LIST_TEST_CASE("shared API (" group "): Table 1 surfaces enclose along rays",           \
                          "[shared][table1]", types) {                                             \
    suite_table1_rays<TestType>();                                                                 \
  }                                                                                                \
  TEMPLATE_LIST_TEST_CASE("shared API (" group "): Table 1 surfaces enclose on boxes",             \
                          "[shared][table1]", types) {                                             \
    suite_table1_boxes<TestType>();                                                                \
  }                                                                                                \
  TEMPLATE_LIST_TEST_CASE("shared API (" group "): degenerate operands never give NaN",            \
                          "[shared][degenerate]", types) {                                         \
    suite_degenerate<TestType>();                                                                  \
  }

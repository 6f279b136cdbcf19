// Tests for rangecast/scalar.hpp's qualified spelling: every function of the
// shared API compiles and gives the same answer as rangecast::f(x) and as
// f(x) found by ADL, for every number type (issue 14: qualified calls did
// not compile, the functions being hidden friends only).
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/reduced_affine.hpp>

#include <cmath>
#include <tuple>

namespace rc = rangecast;

namespace {

template <class X>
struct make;
template <class T, class R>
struct make<rc::interval<T, R>> {
  static rc::interval<T, R> from(double lo, double hi) { return {T(lo), T(hi)}; }
};
template <class T, std::size_t N, class R, class A>
struct make<rc::affine<T, N, R, A>> {
  using X = rc::affine<T, N, R, A>;
  static X from(double lo, double hi) { return X(typename X::interval_type(T(lo), T(hi))); }
};
template <class T, std::size_t K, class R, class A>
struct make<rc::reduced_affine<T, K, R, A>> {
  using X = rc::reduced_affine<T, K, R, A>;
  static X from(double lo, double hi) { return X((lo + hi) / 2, (hi - lo) / 2, 0); }
};
template <class X>
struct make<rc::dual<X>> {
  static rc::dual<X> from(double lo, double hi) {
    return rc::dual<X>::variable(make<X>::from(lo, hi));
  }
};

/// The same range: forms made twice hold different fresh symbols, so
/// compare what they enclose.
template <class X>
auto range(const X& x) {
  if constexpr (std::floating_point<X>)
    return x;
  else
    return rc::to_interval(x);
}

} // namespace

using types = std::tuple<rc::interval<double>, rc::interval<float>, rc::fast_interval<double>,
                         rc::affine<double>, rc::affine<double, 1>, rc::reduced_affine<double>,
                         rc::reduced_affine<double, 3>, rc::dual<rc::interval<double>>,
                         rc::dual<rc::affine<double>>, rc::dual<rc::reduced_affine<double>>>;

TEMPLATE_LIST_TEST_CASE("the shared API: rangecast::f(x) and f(x) agree", "[qualified][api]",
                        types) {
  using X = TestType;
  const X x = make<X>::from(0.5, 2), y = make<X>::from(1, 3);
  CHECK(range(rc::sqr(x)) == range(sqr(x)));
  CHECK(range(rc::pow(x, 3)) == range(pow(x, 3)));
  CHECK(range(rc::pow(x, -2)) == range(pow(x, -2)));
  CHECK(range(rc::sqrt(x)) == range(sqrt(x)));
  CHECK(range(rc::exp(x)) == range(exp(x)));
  CHECK(range(rc::log(x)) == range(log(x)));
  CHECK(range(rc::sin(x)) == range(sin(x)));
  CHECK(range(rc::cos(x)) == range(cos(x)));
  CHECK(range(rc::abs(x - 1.0)) == range(abs(x - 1.0)));
  CHECK(range(rc::min(x, y)) == range(min(x, y)));
  CHECK(range(rc::max(x, y)) == range(max(x, y)));
  CHECK(rc::mid(x) == mid(x));
  CHECK(rc::rad(x) == rad(x));
  CHECK(rc::width(x) == width(x));
  CHECK(rc::contains(x, 1.0) == contains(x, 1.0));
  CHECK(rc::contains(x, 1.0));
  CHECK_FALSE(rc::contains(x, 5.0));
  CHECK(rc::to_interval(x) == to_interval(x));
  CHECK(rc::certainly_lt(x, y + 2.0) == certainly_lt(x, y + 2.0));
  CHECK(rc::certainly_lt(x, y + 2.0));
  CHECK(rc::certainly_le(x, y) == certainly_le(x, y));
  CHECK(rc::certainly_gt(y + 2.0, x));
  CHECK(rc::certainly_ge(y + 2.0, x) == certainly_ge(y + 2.0, x));
  CHECK(rc::possibly_lt(x, y) == possibly_lt(x, y));
  CHECK(rc::possibly_le(x, y));
  CHECK(rc::possibly_gt(y, x) == possibly_gt(y, x));
  CHECK(rc::possibly_ge(y, x));
  // A constant where the friend takes the type, by the friend's conversion.
  CHECK(range(rc::min(x, X(1.0))) == range(min(x, X(1.0))));
}

TEMPLATE_TEST_CASE("the interval-only and form-only functions, qualified", "[qualified][api]",
                   rc::interval<double>, rc::interval<float>) {
  using I = TestType;
  using T = typename I::value_type;
  const I x(1, 3), y(2, 5);
  CHECK(rc::hull(x, y) == hull(x, y));
  CHECK(rc::hull(x, y) == I(1, 5));
  CHECK(rc::intersect(x, y) == intersect(x, y));
  CHECK(rc::intersect(x, y) == I(2, 3));
  CHECK(rc::contains(y, I(3, 4)) == contains(y, I(3, 4)));
  CHECK(rc::certainly_eq(I(2), I(2)) == certainly_eq(I(2), I(2)));
  CHECK(rc::certainly_ne(x, I(4)));
  CHECK(rc::possibly_eq(x, y) == possibly_eq(x, y));
  CHECK(rc::possibly_ne(x, y));
  // A scalar where the friend takes an interval: the friend's own conversion.
  CHECK(rc::min(x, T(2)) == min(x, I(T(2))));
  CHECK(rc::max(T(2), x) == max(I(T(2)), x));
  using A = rc::affine<double>;
  const A a(rc::interval<double>(1, 3));
  CHECK(rc::certainly_eq(a, a) == certainly_eq(a, a));
  CHECK(rc::possibly_ne(a, a + 1.0));
}

TEST_CASE("the shared API on plain numbers and dual<double>, qualified", "[qualified][api]") {
  CHECK(rc::sqr(3.0) == 9.0);
  CHECK(rc::pow(2.0, 10) == 1024.0);
  CHECK(rc::sqrt(4.0) == 2.0);
  CHECK(rc::min(1.0f, 2.0f) == 1.0f);
  CHECK(rc::abs(-2.0) == 2.0);
  CHECK(rc::certainly_lt(1.0, 2.0));
  const rc::dual<double> t(2.0, 1.0);
  CHECK(rc::sqr(t).derivative() == sqr(t).derivative());
  CHECK(rc::sqrt(t).value() == sqrt(t).value());
  CHECK(rc::mid(t) == 2.0);
  // Where no hidden friend exists, the qualified spelling is not viable
  // either (dual<double> has no range): a clean substitution failure.
  const auto has_range = []<class D>(const D& d) {
    return requires { rc::to_interval(d); };
  };
  CHECK_FALSE(has_range(t));
  CHECK(has_range(rc::interval<double>(1)));
}

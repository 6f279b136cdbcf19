// Tests for rangecast/interval.hpp: known answers for every operation, for
// float and double, with and without outward rounding.
#include "catch.hpp"

#include "interval_support.hpp"

// ---------------------------------------------------------------------------
// Known answers
// ---------------------------------------------------------------------------

TEST_CASE("interval types and aliases", "[interval]") {
  static_assert(std::is_same_v<interval<>, interval<double, rounding::outward>>);
  static_assert(std::is_same_v<safe_interval<float>, interval<float, rounding::outward>>);
  static_assert(std::is_same_v<fast_interval<>, interval<double, rounding::none>>);
  static_assert(interval_number<interval<float, rounding::none>>);
  static_assert(!interval_number<double>);
  // The simple operations are usable in constant expressions.
  static_assert((interval<double>(1, 2) + interval<double>(3, 4)).lower() < 4);
  static_assert((fast_interval<double>(1, 2) - 1.0).upper() == 1);
  static_assert(sqr(fast_interval<double>(-1, 2)).upper() == 4);
  SUCCEED("static_asserts compiled");
}

TEMPLATE_TEST_CASE("the paper's x(4 - x): IA and the dependency problem", "[interval]", float_out,
                   float_none, double_out, double_none) {
  using I = TestType;
  using T = typename I::value_type;

  SECTION("x in [1, 3] gives [1, 9]") {
    const I x(1, 3);
    const I y = x * (T(4) - x);
    require_near(y, T(1), T(9));
    CHECK(x * (I(4) - x) == y);
    // The exact range is [3, 4]: IA overestimates it (the dependency problem).
    CHECK(contains(y, I(3, 4)));
    CHECK(y.lower() < 3);
    CHECK(y.upper() > 4);
    // The same generic formula runs on plain numbers.
    const auto f = [](const auto& v) { return v * (T(4) - v); };
    CHECK(f(T(1)) == 3);
    CHECK(contains(f(x), f(T(2))));
  }

  SECTION("x in [2 - u, 2 + u] gives width 8u where the exact width is u^2") {
    for (const T u : {T(0.5), T(0.25), T(0x1p-6)}) {
      INFO("u = " << u);
      const I x(2 - u, 2 + u);
      const I y = x * (T(4) - x);
      require_near(y, (2 - u) * (2 - u), (2 + u) * (2 + u));
      CHECK(width(y) >= 8 * u);
      CHECK(width(y) <= 8 * u + 128 * eps<T>);
      CHECK(contains(y, I(4 - u * u, 4)));
      CHECK(width(y) > 7 * u); // several u, not u^2
    }
    // An inexact u: still close to 8u.
    const T u = T(0.1);
    const I y = I(2 - u, 2 + u) * (T(4) - I(2 - u, 2 + u));
    CHECK(width(y) == Approx(8 * u).epsilon(1e-5));
    CHECK(contains(y, I(4 - u * u, 4)));
  }
}

TEMPLATE_TEST_CASE("+, -, * known answers", "[interval]", float_out, float_none, double_out,
                   double_none) {
  using I = TestType;
  using T = typename I::value_type;
  require_near(I(1, 2) + I(3, 4), 4, 6);
  require_near(I(1, 2) - I(3, 4), -3, -1);
  require_near(I(1, 2) * I(3, 4), 3, 8);
  require_near(I(-1, 2) * I(3, 4), -4, 8);
  require_near(I(-1, 2) * I(-3, 4), -6, 8);
  require_near(I(-2, -1) * I(-4, -3), 3, 8);
  require_near(I(-2, -1) * I(3, 4), -8, -3);
  require_near(I(1, 2) + T(1), 2, 3);
  require_near(T(1) + I(1, 2), 2, 3);
  require_near(I(1, 2) - T(5), -4, -3);
  require_near(T(5) - I(1, 2), 3, 4);
  require_near(I(1, 2) * T(-2), -4, -2);
  require_near(T(-2) * I(1, 2), -4, -2);
  require_near(T(3) * I(-1, 2), -3, 6);
  CHECK(-I(1, 2) == I(-2, -1));
  CHECK(+I(1, 2) == I(1, 2));
  CHECK(-I::entire() == I::entire());
  CHECK((-I::empty()).is_empty());

  I a(1, 2);
  a += I(3, 4);
  CHECK(a == I(1, 2) + I(3, 4));
  a -= I(1, 1);
  CHECK(a == I(1, 2) + I(3, 4) - I(1, 1));
  a *= I(-1, 2);
  CHECK(a == (I(1, 2) + I(3, 4) - I(1, 1)) * I(-1, 2));
  a /= I(2, 4);
  CHECK(a == (I(1, 2) + I(3, 4) - I(1, 1)) * I(-1, 2) / I(2, 4));
}

TEMPLATE_TEST_CASE("division known answers", "[interval]", float_out, float_none, double_out,
                   double_none) {
  using I = TestType;
  using T = typename I::value_type;
  SECTION("a divisor containing zero gives entire") {
    CHECK((I(1, 2) / I(-1, 1)).is_entire());
    CHECK((I(1, 2) / I(0, 1)).is_entire());
    CHECK((I(1, 2) / I(-1, 0)).is_entire());
    CHECK((I(1, 2) / I(0, 0)).is_entire());
    CHECK((I(1, 2) / I(T(-0.0))).is_entire());
    CHECK((I(-2, -1) / I(T(-0.0), T(0))).is_entire());
    CHECK((I(0, 0) / I(0, 0)).is_entire());
    CHECK((I(1, 2) / T(0)).is_entire());
    CHECK((I(1, 2) / T(-0.0)).is_entire());
    CHECK((I(1, 2) / nan_v<T>).is_entire());
    CHECK((T(1) / I(-1, 1)).is_entire());
    CHECK((T(0) / I(0, 3)).is_entire());
    CHECK((I::entire() / I(-inf<T>, 0)).is_entire());
  }
  SECTION("quotients chosen by sign") {
    require_near(I(1, 2) / I(2, 4), T(0.25), 1);
    require_near(I(-2, 1) / I(2, 4), -1, T(0.5));
    require_near(I(-2, -1) / I(2, 4), -1, T(-0.25));
    require_near(I(1, 2) / I(-4, -2), -1, T(-0.25));
    require_near(I(-2, -1) / I(-4, -2), T(0.25), 1);
    require_near(I(-2, 1) / I(-4, -2), T(-0.5), 1);
    require_near(T(1) / I(2, 4), T(0.25), T(0.5));
    require_near(T(-1) / I(2, 4), T(-0.5), T(-0.25));
    require_near(I(1, 2) / T(2), T(0.5), 1);
    require_near(I(1, 2) / T(-2), -1, T(-0.5));
    require_near(I(-1, 2) / T(-4), T(-0.5), T(0.25));
    require_near(I(1, inf<T>) / I(2, 4), T(0.25), inf<T>);
    require_near(I(1, 2) / I(1, inf<T>), 0, 2);
    CHECK((I::entire() / I(1, 2)).is_entire());
  }
}

TEMPLATE_TEST_CASE("sqr and pow known answers", "[interval]", float_out, float_none, double_out,
                   double_none) {
  using I = TestType;
  using T = typename I::value_type;

  SECTION("sqr is tight where x*x is not") {
    require_near(sqr(I(-1, 2)), 0, 4);
    CHECK(sqr(I(-1, 2)).lower() == 0);
    require_near(I(-1, 2) * I(-1, 2), -2, 4);
    require_near(sqr(I(2, 3)), 4, 9);
    require_near(sqr(I(-3, -2)), 4, 9);
    require_near(sqr(I(-3, 2)), 0, 9);
    require_near(sqr(I(0)), 0, 0);
    CHECK(sqr(I(0)).lower() == 0);
    CHECK(sqr(I::entire()) == I(0, inf<T>));
    require_near(sqr(I(-inf<T>, -1)), 1, inf<T>);
    CHECK(sqr(I(1, 2)) == pow(I(1, 2), 2));
  }

  SECTION("pow(x, 0) is [1, 1], for [0, 0] and entire too") {
    for (const I x : {I(0), I(T(-0.0)), I::entire(), I(-3, 2), I(2, 5), I(-inf<T>, -1),
                      I(0, inf<T>), I(max_v<T>), I(denorm<T>)}) {
      INFO("x = " << str(x));
      CHECK(pow(x, 0) == I(1));
      CHECK(pow(x, 1) == x);
      CHECK(pow(x, 2) == sqr(x));
    }
    for (const int n : {-3, -2, -1, 0, 1, 2, 3})
      CHECK(pow(I::empty(), n).is_empty());
  }

  SECTION("odd powers") {
    require_near(pow(I(2, 3), 3), 8, 27, 8);
    require_near(pow(I(-3, -2), 3), -27, -8, 8);
    require_near(pow(I(-2, 3), 3), -8, 27, 8);
    require_near(pow(I(-3, 2), 5), -243, 32, 8);
    require_near(pow(I(-2, T(0.5)), 7), -128, T(0x1p-7), 8);
    require_near(pow(I(-2), 11), -2048, -2048, 16);
    require_near(pow(I(0), 3), 0, 0);
  }

  SECTION("even powers") {
    require_near(pow(I(-3, -2), 4), 16, 81, 8);
    require_near(pow(I(-2, 3), 4), 0, 81, 8);
    require_near(pow(I(-3, 2), 4), 0, 81, 8);
    require_near(pow(I(-3, 2), 6), 0, 729, 8);
    CHECK(pow(I(-2, 3), 4).lower() == 0);
    require_near(pow(I(2), 10), 1024, 1024, 16);
    CHECK(pow(I::entire(), 4) == I(0, inf<T>));
  }

  SECTION("negative powers") {
    require_near(pow(I(2, 4), -1), T(0.25), T(0.5), 16);
    require_near(pow(I(2, 4), -2), T(1) / 16, T(0.25), 16);
    require_near(pow(I(2, 4), -3), T(1) / 64, T(1) / 8, 16);
    require_near(pow(I(-4, -2), -1), T(-0.5), T(-0.25), 16);
    require_near(pow(I(-4, -2), -2), T(1) / 16, T(0.25), 16);
    require_near(pow(I(-4, -2), -3), T(-1) / 8, T(-1) / 64, 16);
    require_near(pow(I(T(0.5), 2), -10), T(0x1p-10), T(0x1p10), 32);
    // A zero end: unbounded on that side.
    require_near(pow(I(0, 2), -1), T(0.5), inf<T>, 16);
    require_near(pow(I(0, 2), -2), T(0.25), inf<T>, 16);
    require_near(pow(I(-2, 0), -1), -inf<T>, T(-0.5), 16);
    require_near(pow(I(-2, 0), -3), -inf<T>, T(-0.125), 16);
    require_near(pow(I(-2, 0), -2), T(0.25), inf<T>, 16);
    // Zero inside: odd powers could be anything, even ones are positive.
    CHECK(pow(I(-1, 2), -1).is_entire());
    CHECK(pow(I(-2, 3), -3).is_entire());
    require_near(pow(I(-1, 2), -2), T(0.25), inf<T>, 16);
    require_near(pow(I(-2, 3), -2), T(1) / 9, inf<T>, 16);
    CHECK(pow(I(0), -1).is_entire());
    CHECK(pow(I(0), -2).is_entire());
    CHECK(pow(I(T(-0.0), T(0)), -3).is_entire());
    CHECK(pow(I::entire(), -1).is_entire());
    CHECK(pow(I::entire(), -2) == I(0, inf<T>));
  }
}

TEMPLATE_TEST_CASE("sqrt, log, exp known answers", "[interval]", float_out, float_none, double_out,
                   double_none) {
  using I = TestType;
  using T = typename I::value_type;
  SECTION("sqrt clips to x >= 0") {
    require_near(sqrt(I(4, 9)), 2, 3);
    require_near(sqrt(I(-1, 4)), 0, 2);
    CHECK(sqrt(I(-1, 4)).lower() == 0);
    require_near(sqrt(I(-inf<T>, 0)), 0, 0);
    CHECK(sqrt(I::entire()) == I(0, inf<T>));
    CHECK(sqrt(I(-2, -1)).is_empty());
    CHECK(sqrt(I(-inf<T>, -denorm<T>)).is_empty());
    CHECK(sqrt(I::empty()).is_empty());
  }
  SECTION("log clips to x > 0") {
    require_near(log(I(1)), 0, 0);
    for (const I x : {I(-1, 1), I(0, 1), I(T(-0.0), 1)}) {
      const I l = log(x);
      INFO("log" << str(x) << " = " << str(l));
      CHECK(l.lower() == -inf<T>);
      CHECK(l.upper() >= 0);
      CHECK(l.upper() <= steps_up(T(0), 4));
    }
    CHECK(log(I(0, inf<T>)) == I::entire());
    const I e = log(I(1, std::numbers::e_v<T>));
    CHECK(e.lower() <= 0);
    CHECK(e.upper() == Approx(1).epsilon(1e-6));
    CHECK(log(I(-2, -1)).is_empty());
    CHECK(log(I(-1, 0)).is_empty());
    CHECK(log(I(0)).is_empty());
    CHECK(log(I(T(-0.0), T(0))).is_empty());
    CHECK(log(I::empty()).is_empty());
  }
  SECTION("exp") {
    require_near(exp(I(0)), 1, 1);
    const I lo = exp(I(-inf<T>, 0));
    CHECK(lo.lower() == 0);
    CHECK(lo.upper() >= 1);
    CHECK(lo.upper() <= steps_up(T(1), 4));
    CHECK(exp(I::entire()) == I(0, inf<T>));
    CHECK(exp(I::empty()).is_empty());
    const I e = exp(I(-1, 1));
    CHECK(e.lower() == Approx(1 / std::numbers::e_v<T>).epsilon(1e-6));
    CHECK(e.upper() == Approx(std::numbers::e_v<T>).epsilon(1e-6));
    if constexpr (I::rounding_type::encloses) {
      CHECK(e.lower() < T(1 / std::numbers::e));
      CHECK(e.upper() > T(std::numbers::e));
    }
    // Overflow and underflow.
    const I big = exp(I(max_v<T> / 2, max_v<T>));
    CHECK(big.upper() == inf<T>);
    CHECK(big.lower() >= max_v<T> / 2);
    const I tiny = exp(I(-max_v<T>, -max_v<T> / 2));
    CHECK(tiny.lower() == 0);
    CHECK(tiny.upper() <= 2 * denorm<T>);
  }
}

TEMPLATE_TEST_CASE("sin and cos known answers", "[interval]", float_out, float_none, double_out,
                   double_none) {
  using I = TestType;
  using T = typename I::value_type;
  const T pi = std::numbers::pi_v<T>;
  const I s = sin(I(0, pi));
  CHECK(s.upper() == 1);
  CHECK(s.lower() <= 0);
  CHECK(s.lower() > T(-1e-6));
  CHECK(cos(I(0, pi)) == I(-1, 1));
  CHECK(sin(I(-2, 2)) == I(-1, 1));
  CHECK(sin(I(0, 7)) == I(-1, 1));
  CHECK(cos(I::entire()) == I(-1, 1));
  CHECK(sin(I(-inf<T>, 0)) == I(-1, 1));
  CHECK(sin(I(T(1e10))) == I(-1, 1));
  CHECK(sin(I::empty()).is_empty());
  CHECK(cos(I::empty()).is_empty());
  const I c0 = cos(I(0));
  CHECK(c0.upper() == 1);
  CHECK(c0.lower() == Approx(1));
  CHECK(c0.lower() <= 1);
  // No extremum inside: the end values.
  const I s12 = sin(I(T(0.1), T(0.2)));
  CHECK(s12.lower() == Approx(std::sin(0.1)).epsilon(1e-6));
  CHECK(s12.upper() == Approx(std::sin(0.2)).epsilon(1e-6));
  const I c12 = cos(I(T(1), T(2)));
  CHECK(c12.lower() == Approx(std::cos(2.0)).epsilon(1e-6));
  CHECK(c12.upper() == Approx(std::cos(1.0)).epsilon(1e-6));
  // A minimum of sin at 3pi/2 and a maximum of cos at 2pi inside.
  CHECK(sin(I(4, 5)).lower() == -1);
  CHECK(cos(I(6, 7)).upper() == 1);
  CHECK(cos(I(-7, -6)).upper() == 1);
  CHECK(cos(I(-4, -3)).lower() == -1);
  if constexpr (I::rounding_type::encloses) {
    CHECK(static_cast<long double>(s12.lower()) <= std::sin(static_cast<long double>(T(0.1))));
    CHECK(static_cast<long double>(s12.upper()) >= std::sin(static_cast<long double>(T(0.2))));
  }
}

TEMPLATE_TEST_CASE("abs, min, max, measures and set operations", "[interval]", float_out,
                   float_none, double_out, double_none) {
  using I = TestType;
  using T = typename I::value_type;

  SECTION("abs, min, max are exact") {
    CHECK(abs(I(-3, 2)) == I(0, 3));
    CHECK(abs(I(-2, 3)) == I(0, 3));
    CHECK(abs(I(-3, -2)) == I(2, 3));
    CHECK(abs(I(1, 2)) == I(1, 2));
    CHECK(abs(I::entire()) == I(0, inf<T>));
    CHECK(abs(I(-inf<T>, -1)) == I(1, inf<T>));
    CHECK(abs(I::empty()).is_empty());
    CHECK(min(I(1, 4), I(2, 3)) == I(1, 3));
    CHECK(max(I(1, 4), I(2, 3)) == I(2, 4));
    CHECK(min(I(-inf<T>, 0), I(1, 2)) == I(-inf<T>, 0));
    CHECK(max(I(1, 2), I(0, inf<T>)) == I(1, inf<T>));
    CHECK(min(I(-1, 5), I(0, 1)) == I(-1, 1));
  }

  SECTION("mid, rad, width") {
    CHECK(mid(I(1, 3)) == 2);
    CHECK(rad(I(1, 3)) >= 1);
    CHECK(rad(I(1, 3)) <= steps_up(T(1), 1));
    CHECK(width(I(1, 3)) >= 2);
    CHECK(width(I(1, 3)) <= steps_up(T(2), 1));
    CHECK(width(I(2)) == 0);
    CHECK(rad(I(2)) == 0);
    CHECK(width(I(inf<T>, inf<T>)) == 0);
    CHECK(rad(I(-inf<T>, -inf<T>)) == 0);
    CHECK(mid(I(2)) == 2);
    CHECK(mid(I::entire()) == 0);
    CHECK(mid(I(-max_v<T>, max_v<T>)) == 0);
    CHECK(mid(I(max_v<T>)) == max_v<T>);
    CHECK(mid(I(max_v<T> / 2, max_v<T>)) == Approx(max_v<T> * T(0.75)));
    CHECK(mid(I(-inf<T>, 5)) == -max_v<T>);
    CHECK(mid(I(5, inf<T>)) == max_v<T>);
    CHECK(mid(I(denorm<T>, 3 * denorm<T>)) == 2 * denorm<T>);
    CHECK(contains(I(denorm<T>, 2 * denorm<T>), mid(I(denorm<T>, 2 * denorm<T>))));
    CHECK(width(I::entire()) == inf<T>);
    CHECK(rad(I::entire()) == inf<T>);
    CHECK(width(I(-max_v<T>, max_v<T>)) == inf<T>); // overflow, rounded up
    CHECK(std::isnan(mid(I::empty())));
    CHECK(std::isnan(rad(I::empty())));
    CHECK(std::isnan(width(I::empty())));
  }

  SECTION("contains") {
    const I x(1, 2);
    CHECK(contains(x, T(1)));
    CHECK(contains(x, T(2)));
    CHECK(contains(x, T(1.5)));
    CHECK_FALSE(contains(x, T(3)));
    CHECK_FALSE(contains(x, steps_down(T(1), 1)));
    CHECK_FALSE(contains(x, nan_v<T>));
    CHECK_FALSE(contains(I::empty(), T(0)));
    CHECK(contains(I::entire(), T(0)));
    CHECK(contains(I::entire(), max_v<T>));
    CHECK(contains(I(0), T(-0.0)));
    CHECK(contains(I(T(-0.0)), T(0)));
    CHECK(contains(I(1, 3), I(1, 2)));
    CHECK_FALSE(contains(I(1, 2), I(1, 3)));
    CHECK(contains(x, I::empty()));
    CHECK(contains(I::empty(), I::empty()));
    CHECK_FALSE(contains(I::empty(), I(1)));
    CHECK(contains(I::entire(), I::empty()));
    CHECK(contains(I::entire(), I(-inf<T>, 3)));
  }

  SECTION("hull and intersect") {
    CHECK(hull(I(1, 2), I(4, 5)) == I(1, 5));
    CHECK(hull(I(4, 5), I(1, 2)) == I(1, 5));
    CHECK(hull(I::empty(), I(1, 2)) == I(1, 2));
    CHECK(hull(I(1, 2), I::empty()) == I(1, 2));
    CHECK(hull(I::empty(), I::empty()).is_empty());
    CHECK(hull(I(1, 2), I::entire()).is_entire());
    CHECK(intersect(I(1, 3), I(2, 4)) == I(2, 3));
    CHECK(intersect(I(1, 2), I(3, 4)).is_empty());
    CHECK(intersect(I(1, 2), I(2, 3)) == I(2));
    CHECK(intersect(I::entire(), I(1, 2)) == I(1, 2));
    CHECK(intersect(I::empty(), I(1, 2)).is_empty());
    CHECK(intersect(I(1, 2), I::empty()).is_empty());
    CHECK(to_interval(I(1, 2)) == I(1, 2));
  }

  SECTION("certainly and possibly, with numbers on either side") {
    const I a(1, 2), b(3, 4), c(2, 3), p(2);
    CHECK(certainly_lt(a, b));
    CHECK_FALSE(certainly_lt(a, c));
    CHECK(certainly_le(a, c));
    CHECK_FALSE(certainly_lt(c, I(3)));
    CHECK(certainly_gt(b, a));
    CHECK_FALSE(certainly_gt(c, a));
    CHECK(certainly_ge(c, a));
    CHECK(possibly_lt(a, c));
    CHECK_FALSE(possibly_lt(b, a));
    CHECK_FALSE(possibly_lt(c, a));
    CHECK(possibly_le(c, a));
    CHECK(possibly_gt(c, a));
    CHECK_FALSE(possibly_gt(a, c));
    CHECK(possibly_ge(a, c));
    CHECK_FALSE(possibly_ge(a, b));
    CHECK(certainly_eq(p, I(2)));
    CHECK_FALSE(certainly_eq(a, a));
    CHECK(possibly_eq(a, c));
    CHECK_FALSE(possibly_eq(a, b));
    CHECK(certainly_ne(a, b));
    CHECK_FALSE(certainly_ne(a, c));
    CHECK(possibly_ne(a, a));
    CHECK_FALSE(possibly_ne(p, p));
    // A plain number on the right.
    CHECK(certainly_lt(a, T(3)));
    CHECK_FALSE(certainly_lt(a, T(2)));
    CHECK(certainly_le(a, T(2)));
    CHECK(certainly_gt(b, T(2)));
    CHECK(certainly_ge(b, T(3)));
    CHECK(possibly_gt(a, T(1.5)));
    CHECK_FALSE(possibly_gt(a, T(2)));
    CHECK(possibly_ge(a, T(2)));
    CHECK(possibly_lt(a, T(1.5)));
    CHECK_FALSE(possibly_le(a, T(0.5)));
    CHECK(certainly_eq(p, T(2)));
    CHECK(possibly_eq(a, T(1.5)));
    CHECK(certainly_ne(a, T(5)));
    CHECK(possibly_ne(a, T(1.5)));
    CHECK_FALSE(possibly_ne(p, T(2)));
    // A plain number on the left.
    CHECK(certainly_lt(T(0), a));
    CHECK_FALSE(certainly_lt(T(1), a));
    CHECK(certainly_le(T(1), a));
    CHECK(certainly_gt(T(5), b));
    CHECK(certainly_ge(T(2), a));
    CHECK(possibly_lt(T(1.5), a));
    CHECK_FALSE(possibly_lt(T(2), a));
    CHECK(possibly_le(T(2), a));
    CHECK(possibly_gt(T(1.5), a));
    CHECK_FALSE(possibly_ge(T(0), a));
    CHECK(certainly_eq(T(2), p));
    CHECK(possibly_eq(T(2), c));
    CHECK(certainly_ne(T(0), a));
    // entire: anything is possible, nothing certain.
    CHECK(possibly_lt(I::entire(), T(0)));
    CHECK(possibly_gt(I::entire(), T(0)));
    CHECK_FALSE(certainly_lt(I::entire(), T(0)));
    CHECK_FALSE(certainly_ge(I::entire(), T(0)));
    CHECK(possibly_eq(I::entire(), T(0)));
    CHECK_FALSE(certainly_ne(I::entire(), T(0)));
    // Zero test: the root finder's question.
    CHECK(contains(I(-1, 1), T(0)));
    CHECK(certainly_ne(I(1, 2), T(0)));
  }
}

TEST_CASE("scalar overloads share the API", "[interval][scalar]") {
  CHECK(sqr(3.0) == 9.0);
  CHECK(sqr(-1.5f) == 2.25f);
  CHECK(pow(2.0, 10) == 1024.0);
  CHECK(pow(-2.0f, 3) == -8.0f);
  CHECK(pow(2.0, -2) == 0.25);
  CHECK(pow(0.0, 0) == 1.0);
  CHECK(pow(5.0, 1) == 5.0);
  // The extreme exponents: |INT_MIN| does not fit in an int (UBSan watches).
  CHECK(pow(2.0, INT_MIN) == 0.0);
  CHECK(pow(1.0, INT_MIN) == 1.0);
  CHECK(pow(-1.0, INT_MIN) == 1.0);
  CHECK(pow(-1.0, INT_MAX) == -1.0);
  CHECK(pow(0.5, INT_MIN) == std::numeric_limits<double>::infinity());
  CHECK(pow(interval<double>(2, 4), INT_MIN).lower() == 0.0);
  CHECK(mid(2.5) == 2.5);
  CHECK(rad(2.5) == 0.0);
  CHECK(width(2.5f) == 0.0f);
  CHECK(abs(-2.0) == 2.0);
  CHECK(min(1.0, 2.0) == 1.0);
  CHECK(max(1.0, 2.0) == 2.0);
  CHECK(sqrt(4.0) == 2.0);
  CHECK(exp(0.0) == 1.0);
  CHECK(log(1.0) == 0.0);
  CHECK(sin(0.0) == 0.0);
  CHECK(cos(0.0) == 1.0);
  // One generic lambda on double and on both interval policies.
  const auto f = [](const auto& x) { return sqr(x) - 2.0 * x + pow(x, 3); };
  CHECK(f(2.0) == 8.0);
  CHECK(contains(f(interval<double>(1, 3)), f(2.0)));
  CHECK(contains(f(fast_interval<double>(2)), f(2.0)));
}

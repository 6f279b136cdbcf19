// Tests for the empty set in every number type (interval.hpp, affine.hpp,
// reduced_affine.hpp, dual.hpp): an operation with an empty operand gives
// empty (IEEE 1788), whatever the other operand is, entire and 0 included.
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/reduced_affine.hpp>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

namespace rc = rangecast;

namespace {

template <class X>
struct kind {
  using I = typename X::interval_type;
  static X make(const I& x) { return X(x); }
  static X empty() { return X::empty(); }
};
template <class T, class R>
struct kind<rc::interval<T, R>> {
  using I = rc::interval<T, R>;
  static I make(const I& x) { return x; }
  static I empty() { return I::empty(); }
};
template <class X>
struct kind<rc::dual<X>> {
  using I = typename kind<X>::I;
  static rc::dual<X> make(const I& x) { return rc::dual<X>::variable(kind<X>::make(x)); }
  static rc::dual<X> empty() { return rc::dual<X>(kind<X>::empty()); }
};

using types =
    std::tuple<rc::interval<double>, rc::interval<float>, rc::fast_interval<double>,
               rc::affine<double>, rc::affine<double, 1>,
               rc::affine<double, 4, rc::rounding::outward, rc::approx::min_range>,
               rc::reduced_affine<double>, rc::reduced_affine<double, 3>,
               rc::reduced_affine<double, 1, rc::rounding::none>, rc::dual<rc::interval<double>>,
               rc::dual<rc::affine<double>>, rc::dual<rc::reduced_affine<double>>>;

template <class X>
bool is_empty(const X& x) {
  return to_interval(x).is_empty();
}

} // namespace

TEMPLATE_LIST_TEST_CASE("every operation with an empty operand gives empty", "[empty][edge]",
                        types) {
  using X = TestType;
  using I = typename kind<X>::I;
  using T = typename I::value_type;
  const T inf = std::numeric_limits<T>::infinity();
  const X e = kind<X>::empty();
  REQUIRE(is_empty(e));

  const std::vector<std::pair<std::string, I>> others = {
      {"entire", I::entire()}, {"0", I(0)},
      {"[1, 2]", I(1, 2)},     {"[-1, 1]", I(-1, 1)},
      {"[-2, -1]", I(-2, -1)}, {"[0, inf]", I(0, inf)},
      {"empty", I::empty()}};
  for (const auto& [name, iv] : others) {
    INFO("the other operand: " << name);
    const X y = kind<X>::make(iv);
    CHECK(is_empty(e + y));
    CHECK(is_empty(y + e));
    CHECK(is_empty(e - y));
    CHECK(is_empty(y - e));
    CHECK(is_empty(e * y));
    CHECK(is_empty(y * e));
    CHECK(is_empty(e / y));
    CHECK(is_empty(y / e));
    CHECK(is_empty(min(e, y)));
    CHECK(is_empty(min(y, e)));
    CHECK(is_empty(max(e, y)));
    CHECK(is_empty(max(y, e)));
    X z = y;
    z += e;
    CHECK(is_empty(z));
    z = y;
    z *= e;
    CHECK(is_empty(z));
  }
  for (const T c : {T(0), T(2), T(-2), T(0.5)}) {
    INFO("the scalar: " << c);
    CHECK(is_empty(e + c));
    CHECK(is_empty(c + e));
    CHECK(is_empty(e - c));
    CHECK(is_empty(c - e));
    CHECK(is_empty(e * c));
    CHECK(is_empty(c * e));
    CHECK(is_empty(e / c));
    CHECK(is_empty(c / e));
  }
  CHECK(is_empty(-e));
  CHECK(is_empty(+e));
  CHECK(is_empty(sqr(e)));
  for (int n = -4; n <= 5; ++n) {
    INFO("pow(empty, " << n << ")");
    CHECK(is_empty(pow(e, n)));
  }
  CHECK(is_empty(sqrt(e)));
  CHECK(is_empty(exp(e)));
  CHECK(is_empty(log(e)));
  CHECK(is_empty(sin(e)));
  CHECK(is_empty(cos(e)));
  CHECK(is_empty(abs(e)));
  CHECK_FALSE(contains(e, T(0)));
  CHECK(std::isnan(mid(e)));
  CHECK(std::isnan(rad(e)));
  CHECK(std::isnan(width(e)));
}

TEST_CASE("interval: the issue's empty-set results", "[empty][interval]") {
  using I = rc::interval<double>;
  const I e = I::empty();
  // Each was a non-empty or odd interval before: [1, -inf], [-inf, -inf],
  // [1.8e308, inf], [-5e-324, 5e-324].
  CHECK(min(e, I(1, 2)) == e);
  CHECK(min(e, I::entire()).is_empty());
  CHECK(max(e, I::entire()).is_empty());
  CHECK(sqr(e).is_empty());
  CHECK((I(-1, 1) / e).is_empty());
  CHECK((e + I::entire()).is_empty());
  CHECK((I::entire() - e).is_empty());
  CHECK((e / 2.0).is_empty());
  CHECK((e / 0.0).is_empty());
  // Set operations are not arithmetic: the hull with the empty set is the other.
  CHECK(hull(e, I(1, 2)) == I(1, 2));
  CHECK(intersect(e, I::entire()).is_empty());
  // Non-empty operands are untouched.
  CHECK(contains(sqr(I(2, 3)), I(4, 9)));
  CHECK(sqr(I(2, 3)).lower() > 3.9999);
  CHECK(sqr(I(2, 3)).upper() < 9.0001);
  CHECK((I(1, 2) / 2.0).lower() <= 0.5);
  CHECK((I(1, 2) / -2.0).upper() >= -0.5);
  CHECK((I::entire() + I::entire()).is_entire());
  CHECK((I(1.0 / 0.0) - I(1.0 / 0.0)).is_entire());
}

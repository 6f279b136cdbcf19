// Tests for rangecast/interval.hpp: edge cases (empty, entire, infinities,
// NaN, signed zeros, overflow) and the no-NaN-bound invariant over every mix
// of special operands.
#include "catch.hpp"

#include "interval_support.hpp"

// ---------------------------------------------------------------------------
// Edge cases
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("construction, empty, entire, NaN, infinities", "[interval][edge]", float_out,
                   float_none, double_out, double_none) {
  using I = TestType;
  using T = typename I::value_type;
  const T nan = nan_v<T>;

  CHECK(I() == I(0));
  CHECK(I(3, 1) == I(1, 3));
  CHECK(I(3, 1).lower() == 1);
  CHECK(I(nan).is_entire());
  CHECK(I(nan, 1).is_entire());
  CHECK(I(1, nan).is_entire());
  CHECK(I(nan, nan).is_entire());
  CHECK(I(-nan).is_entire());

  const I e = I::empty();
  CHECK(e.is_empty());
  CHECK(e.lower() == inf<T>);
  CHECK(e.upper() == -inf<T>);
  CHECK_FALSE(e.is_bounded());
  CHECK_FALSE(e.is_entire());
  CHECK(e == I::empty());
  CHECK_FALSE(e == I(0));

  const I all = I::entire();
  CHECK(all.is_entire());
  CHECK_FALSE(all.is_empty());
  CHECK_FALSE(all.is_bounded());
  CHECK(I(-inf<T>, inf<T>).is_entire());
  CHECK(I(inf<T>, -inf<T>).is_entire()); // bounds in either order

  CHECK(I(1, 2).is_bounded());
  CHECK(I(-max_v<T>, max_v<T>).is_bounded());
  CHECK_FALSE(I(1, inf<T>).is_bounded());
  CHECK_FALSE(I(inf<T>).is_bounded());
  CHECK(I(inf<T>).lower() == inf<T>);
  CHECK_FALSE(I(inf<T>).is_empty());

  SECTION("infinite bounds") {
    require_near(I(1, inf<T>) + I(1, inf<T>), 2, inf<T>);
    CHECK((I(1, inf<T>) - I(1, inf<T>)).is_entire());
    CHECK((I(inf<T>) - I(inf<T>)).is_entire());
    CHECK((I(inf<T>) + I(-inf<T>)).is_entire());
    CHECK((I(-inf<T>, 0) + inf<T>).is_entire());
    CHECK((I(1, inf<T>) * I(-1, 1)).is_entire());
    CHECK((I(inf<T>) / I(inf<T>)).is_entire());
    require_near(I(1, inf<T>) / I(1, inf<T>), 0, inf<T>);
    const I minus_inf = I(1, 2) - inf<T>;
    CHECK(minus_inf.lower() == -inf<T>);
    CHECK(minus_inf.upper() <= -max_v<T>);
    CHECK((I(inf<T>) * I(-inf<T>)).lower() == -inf<T>);
    CHECK((I::entire() + I::entire()).is_entire());
    CHECK((I::entire() - I::entire()).is_entire());
  }

  SECTION("signed zeros") {
    const I z(T(-0.0), T(0));
    CHECK_FALSE(z.is_empty());
    CHECK(z == I(0));
    CHECK(contains(z, T(0)));
    CHECK(I(T(0), T(-0.0)) == I(0));
    CHECK(-I(0) == I(0));
    require_near(sqr(I(T(-0.0))), 0, 0);
    CHECK(sqr(I(T(-0.0))).lower() == 0);
    require_near(pow(z, 3), 0, 0);
    require_near(pow(z, 4), 0, 0);
    require_near(I(T(-0.0)) * T(-1), 0, 0);
    require_near(I(T(-0.0)) * I(1, inf<T>), 0, 0);
    require_near(sqrt(I(T(-0.0))), 0, 0);
    CHECK(abs(I(T(-0.0))) == I(0));
    CHECK((I(1) / I(T(-0.0))).is_entire());
    CHECK(pow(I(T(-0.0)), -1).is_entire());
    CHECK(log(z).is_empty());
    CHECK(certainly_eq(I(T(-0.0)), T(0)));
  }

  SECTION("overflow to infinity") {
    // [1e200, 1e300]^2 for double, [1e20, 1e30]^2 for float: every square overflows.
    const T lo = sizeof(T) == 4 ? T(1e20) : T(1e200);
    const T hi = sizeof(T) == 4 ? T(1e30) : T(1e300);
    const I x(lo, hi);
    for (const I r : {sqr(x), x * x, pow(x, 2), pow(x, 3), pow(x, 4), x * hi}) {
      INFO("result " << str(r));
      CHECK(r.upper() == inf<T>);
      if constexpr (I::rounding_type::encloses) {
        CHECK(r.lower() <= max_v<T>); // still below the true 1e400
      } else {
        CHECK(r.lower() == inf<T>); // the rounding error the none policy accepts
      }
    }
    if constexpr (I::rounding_type::encloses) CHECK(sqr(x).lower() == max_v<T>);
    const I s = I(max_v<T> / 2, max_v<T>) + I(max_v<T> / 2, max_v<T>);
    CHECK(s.upper() == inf<T>);
    CHECK(s.lower() >= max_v<T> / 2);
    CHECK(s.lower() <= max_v<T>);
    const I d = I(max_v<T>) / I(T(0.5));
    CHECK(d.upper() == inf<T>);
    if constexpr (I::rounding_type::encloses) CHECK(d.lower() == max_v<T>);
    // ...and underflow to zero on the other side.
    const I r = pow(x, -3);
    CHECK(r.lower() == 0);
    CHECK(r.upper() < min_v<T>);
    if constexpr (I::rounding_type::encloses) CHECK(r.upper() > 0);
  }

  SECTION("0 * inf") {
    CHECK((I::entire() * I(0)).is_entire());
    CHECK((I(0) * I::entire()).is_entire());
    CHECK((I::entire() * T(0)).is_entire());
    CHECK((T(0) * I::entire()).is_entire());
    CHECK((I::entire() * I(1, 2)).is_entire());
    CHECK((I::entire() * I::entire()).is_entire());
    // An infinite bound stands for a huge real: times zero it is zero.
    for (const I r :
         {I(0) * I(1, inf<T>), I(1, inf<T>) * I(0), I(0) * T(inf<T>), I(1, inf<T>) * T(0),
          I(0) * I(inf<T>), I(-inf<T>, -1) * I(0), I(-inf<T>, 5) * I(T(-0.0))}) {
      INFO("result " << str(r));
      require_near(r, 0, 0, 1);
    }
    if constexpr (!I::rounding_type::encloses) CHECK(I(0) * I(1, inf<T>) == I(0));
    require_near(I(0, 1) * I(1, inf<T>), 0, inf<T>);
    require_near(I(-1, 0) * I(1, inf<T>), -inf<T>, 0);
    require_near(I(0, inf<T>) * I(-inf<T>, 0), -inf<T>, 0);
    require_near(I(0, inf<T>) * I(0, inf<T>), 0, inf<T>);
    CHECK((I::empty() * I(0)).is_empty());
    CHECK((I::empty() * I(1, 2)).is_empty());
  }
}

TEMPLATE_TEST_CASE("no operation on any mix of special intervals has a NaN bound",
                   "[interval][edge]", float_out, float_none, double_out, double_none) {
  using I = TestType;
  using T = typename I::value_type;
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

  std::vector<I> specials;
  for (const auto& b : special_bounds<T>())
    specials.push_back(make<I>(b));
  // Non-canonical empties (lower > upper but not [+inf, -inf]) and a NaN input.
  specials.push_back(min(I::empty(), I(1, 2)));
  specials.push_back(max(I::empty(), I(1, 2)));
  specials.push_back(min(I::empty(), I::entire()));
  specials.push_back(I(nan_v<T>));
  const std::vector<T> scalars = special_scalars<T>(true);
  const auto unary = all_unary_ops<I>();
  const auto binary = all_binary_ops<I>();
  const auto scalar = all_scalar_ops<I>();

  std::size_t evaluations = 0, bad = 0, bad_measures = 0;
  std::string first, first_measure;
  std::vector<I> results;
  bool collect = true;
  const auto check = [&](const I& r, const auto& describe) {
    ++evaluations;
    if (has_nan_bound(r)) {
      if (bad++ == 0) first = describe() + " = " + str(r);
    } else if (collect) {
      results.push_back(r);
    }
  };
  const auto check_measures = [&](const I& x) {
    if (x.is_empty()) return;
    const T m = mid(x), r = rad(x), w = width(x);
    if (!contains(x, m) || std::isnan(r) || std::isnan(w) || !(w >= 0) || !(r <= w)) {
      if (bad_measures++ == 0)
        first_measure =
            "x = " + str(x) + ": mid " + str(m) + ", rad " + str(r) + ", width " + str(w);
    }
  };
  const auto run_all = [&](const std::vector<I>& xs, const std::vector<I>& ys) {
    for (const I& x : xs) {
      check_measures(x);
      for (const auto& [name, f] : unary)
        check(f(x), [&, name = name] { return name + str(x); });
      for (const auto& [name, f] : scalar)
        for (const T c : scalars)
          check(f(x, c), [&, name = name] { return name + " x = " + str(x) + ", c = " + str(c); });
      for (const I& y : ys)
        for (const auto& [name, f] : binary) {
          check(f(x, y), [&, name = name] { return str(x) + ' ' + name + ' ' + str(y); });
          check(f(y, x), [&, name = name] { return str(y) + ' ' + name + ' ' + str(x); });
        }
    }
  };

  // Level 1: specials with specials.
  run_all(specials, specials);
  // Level 2: every distinct result fed back in, with the specials.
  std::vector<I> level1;
  level1.swap(results);
  const auto key = [](const I& x) {
    return std::pair{std::bit_cast<U>(x.lower()), std::bit_cast<U>(x.upper())};
  };
  std::sort(level1.begin(), level1.end(), [&](const I& a, const I& b) { return key(a) < key(b); });
  level1.erase(std::unique(level1.begin(), level1.end(),
                           [&](const I& a, const I& b) { return key(a) == key(b); }),
               level1.end());
  collect = false;
  run_all(level1, specials);

  INFO(first);
  INFO(first_measure);
  CHECK(level1.size() > specials.size());
  CHECK(evaluations > 100'000);
  REQUIRE(bad == 0);
  REQUIRE(bad_measures == 0);
}

TEMPLATE_TEST_CASE("a negative power of an interval holding 0: what interval.hpp's comment says",
                   "[interval][edge][pow]", float_out, double_out) {
  using I = TestType;
  using T = typename I::value_type;
  const T inf = std::numeric_limits<T>::infinity();
  // Even n: positive on both sides of 0, [1/mag^|n|, +inf], not entire.
  const I even = pow(I(-1, 2), -2);
  CHECK(even.upper() == inf);
  CHECK(even.lower() > T(0.24));
  CHECK(even.lower() <= T(0.25));
  CHECK(pow(I(0, 2), -4).lower() <= T(1) / 16);
  CHECK(pow(I(0, 2), -4).upper() == inf);
  CHECK(pow(I(0), -2).is_entire());
  // Odd n: one-sided where 0 is an end, entire where it is interior or x = [0, 0].
  CHECK(pow(I(0, 2), -3).lower() <= T(1) / 8);
  CHECK(pow(I(0, 2), -3).upper() == inf);
  CHECK(pow(I(-2, 0), -3).lower() == -inf);
  CHECK(pow(I(-2, 0), -3).upper() >= -T(1) / 8);
  CHECK(pow(I(-1, 2), -3).is_entire());
  CHECK(pow(I(0), -1).is_entire());
}

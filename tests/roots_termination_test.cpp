// Tests for rangecast/roots.hpp: every search ends: tolerance 0, the
// evaluation budget, a function that is zero everywhere, bad input.
#include "catch.hpp"

#include "roots_support.hpp"

// ---- termination: resolution, budget ----

TEMPLATE_LIST_TEST_CASE("tolerance 0 splits to floating-point resolution and ends",
                        "[roots][termination]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double ulp = double(std::numeric_limits<T>::epsilon());
  for (const root_options& o : configurations<X>(0)) {
    INFO(describe<X>(o));
    {
      const auto r = first_root<X>(sqrt2_f, 0, 3, o);
      REQUIRE(r.root);
      INFO("enclosure " << r.root->enclosure << " " << to_string(r.root->status));
      CHECK((r.root->status == root_status::verified || r.root->status == root_status::resolution));
      // A resolution piece may be a neighbour of the root's that rounding
      // keeps from excluding; a verified one holds the root.
      if (r.root->status == root_status::verified)
        CHECK(encloses<X>(r.root->enclosure, std::sqrt(2.0)));
      CHECK(std::abs(double(r.root->t) - std::sqrt(2.0)) <= 4 * ulp);
    }
    {
      const auto r = first_root<X>(double_root_f, 0, 3, o);
      REQUIRE(r.root);
      // Without rounding control f(1) is [0, 0] itself: a proof.
      if (X::rounding_type::encloses)
        CHECK(str(r.root->status) == "resolution");
      else
        CHECK((str(r.root->status) == "resolution" || str(r.root->status) == "verified"));
      CHECK(encloses<X>(r.root->enclosure, 1.0));
      CHECK(r.root->enclosure.upper() - r.root->enclosure.lower() <= T(2 * ulp));
    }
    {
      const auto r = all_roots<X>([](auto t) { return sin(t); }, 0, 10, o);
      REQUIRE(r.roots.size() == 4);
      CHECK((str(r.roots[0].status) == "resolution" || str(r.roots[0].status) == "verified"));
      CHECK(encloses<X>(r.roots[0].enclosure, 0.0));
      for (std::size_t i = 1; i < 4; ++i)
        CHECK(str(r.roots[i].status) == "verified");
    }
    {
      // f(t) = t on [0, 1]: halving toward 0 down to the subnormals, some
      // thousand pieces deep, past the inline stack.
      const auto r = first_root<X>([](auto t) { return t; }, 0, 1, o);
      REQUIRE(r.root);
      // f(0) = [0, 0] exactly, no operation rounded: a proof, the root itself.
      CHECK(str(r.root->status) == "verified");
      CHECK(r.root->enclosure.lower() == 0);
      CHECK(r.root->enclosure.upper() <= std::numeric_limits<T>::min());
      if (o.method == root_method::pure && !(affine_form<X> && o.narrowing))
        CHECK(r.stats.max_depth > 64);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("the evaluation budget ends a search with an enclosure of what is left",
                        "[roots][termination]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  const double first = rounded<T>(0.3);
  for (root_options o : configurations<X>(tol)) {
    for (const std::size_t budget : {0, 1, 2, 3, 5, 8, 13}) {
      o.max_evaluations = budget;
      INFO(describe<X>(o) << ", budget " << budget);
      const auto r = first_root<X>(cubic_f, 0, 3, o);
      REQUIRE(r.root);
      CHECK(encloses<X>(r.root->enclosure, first));
      if (budget <= 1) CHECK(str(r.root->status) == "budget");
      if (r.root->status == root_status::budget) {
        CHECK(r.root->enclosure.upper() == 3);
        CHECK(!r.root->unique);
      } else if (o.method != root_method::hybrid_newton) {
        check_root<X>(r.root, first, tol);
      } else {
        // Interval Newton's G evaluations count against the budget: it may
        // stop refining early, verified, with a wider enclosure.
        CHECK(str(r.root->status) == "verified");
      }
      CHECK(r.stats.inclusion_evaluations() <= budget + 2);
      if (budget == 0) {
        CHECK(r.root->enclosure == interval<T>(0, 3));
        CHECK(r.stats.inclusion_evaluations() == 0);
      }
    }
    // all_roots: real roots first, then one budget root holding the rest.
    const auto sine = [](auto t) { return sin(t); };
    o.max_evaluations = std::size_t(1) << 16;
    o.max_evaluations = all_roots<X>(sine, T(0.5), 10, o).stats.inclusion_evaluations() * 2 / 3;
    const auto all = all_roots<X>(sine, T(0.5), 10, o);
    INFO(describe<X>(o) << ", sin on [0.5, 10], " << all.roots.size() << " roots");
    REQUIRE(!all.roots.empty());
    CHECK(str(all.roots.back().status) == "budget");
    CHECK(all.roots.back().enclosure.upper() == 10);
    for (std::size_t i = 0; i + 1 < all.roots.size(); ++i)
      CHECK(all.roots[i].status != root_status::budget);
    constexpr double pi = std::numbers::pi;
    for (const double root : {pi, 2 * pi, 3 * pi}) {
      INFO("root " << root);
      bool held = false;
      for (const auto& x : all.roots)
        held = held || encloses<X>(x.enclosure, root);
      CHECK(held);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("a function that is 0 everywhere spends the budget", "[roots][termination]",
                        double_types) {
  using X = TestType;
  for (root_options o : configurations<X>(0)) {
    o.max_evaluations = 4000;
    INFO(describe<X>(o));
    const auto r = all_roots<X>([](auto t) { return 0 * t; }, 0, 1, o);
    REQUIRE(!r.roots.empty());
    CHECK(str(r.roots.back().status) == "budget");
    CHECK(r.roots.front().enclosure.lower() == 0);
    CHECK(r.roots.back().enclosure.upper() == 1);
    CHECK(r.stats.inclusion_evaluations() <= o.max_evaluations + 2);
  }
}

// ---- bad input ----

TEMPLATE_LIST_TEST_CASE("a bad domain or tolerance throws std::invalid_argument", "[roots]",
                        all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const auto f = [](auto t) { return t - 1; };
  root_options o;
  CHECK_THROWS_AS(first_root<X>(f, 2, 1, o), std::invalid_argument);
  CHECK_THROWS_AS(all_roots<X>(f, 2, 1, o), std::invalid_argument);
  CHECK_THROWS_AS(first_root<X>(f, nan, 1, o), std::invalid_argument);
  CHECK_THROWS_AS(first_root<X>(f, 0, nan, o), std::invalid_argument);
  CHECK_THROWS_AS(first_root<X>(f, 0, inf, o), std::invalid_argument);
  CHECK_THROWS_AS(first_root<X>(f, -inf, 0, o), std::invalid_argument);
  CHECK_THROWS_AS(all_roots<X>(f, -inf, inf, o), std::invalid_argument);
  o.tolerance = -1e-9;
  CHECK_THROWS_AS(first_root<X>(f, 0, 2, o), std::invalid_argument);
  CHECK_THROWS_AS(all_roots<X>(f, 0, 2, o), std::invalid_argument);
  o.tolerance = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(first_root<X>(f, 0, 2, o), std::invalid_argument);
  o.tolerance = 0;
  CHECK_NOTHROW(first_root<X>(f, 0, 2, o));
  o.tolerance = std::numeric_limits<double>::infinity(); // the whole domain is one piece
  const auto r = first_root<X>(f, 0, 2, o);
  REQUIRE(r.root);
  CHECK(str(r.root->status) == "verified");
  CHECK(contains(r.root->enclosure, T(1)));
  if (interval_number<X>) CHECK(r.root->enclosure == interval<T>(0, 2));
  CHECK(r.stats.f_evaluations == 1);
}

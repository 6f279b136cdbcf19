// Tests for rangecast/roots.hpp: overflow, NaN and partial domains (sqrt,
// log), Brent on tiny values and huge brackets, interval Newton where IA's
// derivative is looser than X's.
#include "catch.hpp"

#include "roots_support.hpp"

// ---- overflow, NaN and partial domains ----

TEMPLATE_LIST_TEST_CASE("overflow on part of the domain never discards the root", "[roots]",
                        all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  const auto big_power = [](auto t) { return pow(t, 200) - 1; };
  const auto big_exp = [](auto t) { return exp(t) - 2; };
  // e^t - e^t is inf - inf = NaN in plain numbers wherever e^t overflows.
  const auto nan_part = [](auto t) { return (t - 2) * (exp(t) - exp(t) + 1); };
  for (const root_options& o : configurations<X>(tol)) {
    INFO(describe<X>(o));
    {
      INFO("t^200 - 1 on [0, 1e10]");
      const auto r = first_root<X>(big_power, 0, T(1e10), o);
      check_root<X>(r.root, 1.0, tol);
      // In float, t^200 near 1 + ulp rounds at every squaring: the ends'
      // signs may be too loose to tell, so tolerance is allowed there.
      const bool loose = sizeof(T) == 4 && o.method == root_method::pure;
      if (loose)
        CHECK((str(r.root->status) == "tolerance" || str(r.root->status) == "verified"));
      else
        CHECK(str(r.root->status) == "verified");
    }
    {
      INFO("e^t - 2 on [0, 1000]");
      const auto r = first_root<X>(big_exp, 0, 1000, o);
      check_root<X>(r.root, std::log(2.0), tol);
      CHECK(str(r.root->status) == "verified");
    }
    {
      INFO("(t - 2)(e^t - e^t + 1) on [0, 1000]");
      const auto r = first_root<X>(nan_part, 0, 1000, o);
      check_root<X>(r.root, 2.0, tol);
      // AA's e^t - e^t is 0, so narrowing lands on a piece that ends on the
      // root, and f = 0 exactly at an end is no sign change.
      const bool on_end = affine_form<X> && o.narrowing && o.method == root_method::pure;
      // A sign past the end, a few ulps on, may prove it after all.
      if (on_end)
        CHECK((str(r.root->status) == "tolerance" || str(r.root->status) == "verified"));
      else
        CHECK(str(r.root->status) == "verified");
      const auto all = all_roots<X>(nan_part, 0, 1000, o);
      REQUIRE(!all.roots.empty());
      CHECK(encloses<X>(all.roots.front().enclosure, 2.0));
    }
  }
}

TEMPLATE_LIST_TEST_CASE("overflow before the root: no type loses it or spends its budget",
                        "[roots]", all_types) {
  using X = TestType;
  // e^-t overflows for t < -709 (-88 in float), on the left of the root.
  // IA's e^[500, 1000] is [e^500, +inf]: no zero. AA turns the overflow into
  // entire(), and the search then asks IA, which excludes the piece.
  const auto f = [](auto t) { return exp(-t) - 2; };
  for (root_options o : configurations<X>(tolerance_for<X>)) {
    o.max_evaluations = 2000;
    INFO(describe<X>(o));
    const auto r = first_root<X>(f, -1000, 0, o);
    check_root<X>(r.root, -std::log(2.0), tolerance_for<X>);
    CHECK(str(r.root->status) == "verified");
    CHECK(r.stats.inclusion_evaluations() < o.max_evaluations);
  }
}

TEMPLATE_LIST_TEST_CASE("Brent's method on tiny values and huge brackets", "[roots]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  const T tiny = sizeof(T) == 4 ? T(1e-25) : T(1e-200), big = std::numeric_limits<T>::max();
  for (const root_options& o : configurations<X>(tol)) {
    INFO(describe<X>(o));
    {
      // f(a) f(b) underflows to 0: the signs still differ.
      INFO("(t - 0.3) * tiny on [0, 1]");
      const auto r = first_root<X>([tiny](auto t) { return (t - T(0.3)) * tiny; }, 0, 1, o);
      check_root<X>(r.root, rounded<T>(0.3), tol);
      CHECK(str(r.root->status) == "verified");
    }
    {
      // (c - b) / 2 overflows on [-max, max].
      INFO("t - 1 on [-max, max]");
      const auto r = first_root<X>([](auto t) { return t - 1; }, -big, big, o);
      check_root<X>(r.root, 1.0, tol);
      CHECK(r.root->status != root_status::budget);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("interval Newton refines where IA's derivative is looser than X's",
                        "[roots]", affine_types) {
  using X = TestType;
  // On [0.75, 1.5] AA' proves the cubic monotone; IA's G of the product
  // still holds 0 there. Newton must bisect then, not stop at the midpoint
  // (it did: t = 1.125, verified, the whole piece as enclosure).
  root_options o;
  o.tolerance = 1e-9;
  o.method = root_method::hybrid_newton;
  o.narrowing = false;
  const auto r = first_root<X>(cubic_f, 0.75, 1.5, o);
  check_root<X>(r.root, 1.1, o.tolerance);
  CHECK(str(r.root->status) == "verified");
  CHECK(r.root->enclosure.upper() - r.root->enclosure.lower() < o.tolerance);
}

TEMPLATE_LIST_TEST_CASE("sqrt and log of a partly negative argument", "[roots]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  for (const root_options& o : configurations<X>(tol)) {
    INFO(describe<X>(o));
    {
      INFO("sqrt(t - 1) - 1/2 on [0, 3]");
      const auto r = first_root<X>([](auto t) { return sqrt(t - 1) - T(0.5); }, 0, 3, o);
      check_root<X>(r.root, 1.25, tol);
      CHECK(str(r.root->status) == "verified");
    }
    {
      INFO("log(t - 1) on [0, 3]");
      const auto f = [](auto t) { return log(t - 1); };
      const auto r = all_roots<X>(f, 0, 3, o);
      REQUIRE(!r.roots.empty());
      // AA's log is entire once its argument's range reaches 0; IA's log is
      // bounded above there, so the pole at 1 (log -> -inf) is excluded.
      REQUIRE(r.roots.size() == 1);
      check_root<X>(std::optional(r.roots.back()), 2.0, tol);
      CHECK(str(r.roots.back().status) == "verified");
    }
  }
}

TEMPLATE_LIST_TEST_CASE("where f has no value its sign is unknown, not positive", "[roots]",
                        all_types) {
  using X = TestType;
  // -sqrt(t - 1) - 1e-12 < 0 wherever it is defined, so there is no root;
  // (t - 1) - (t - 1) keeps IA and AA' from proving it on a piece around 1.
  // An end of that piece below 1 has an empty point enclosure: read as
  // "positive" it made a sign change and a bogus verified root.
  const auto f = [](auto t) {
    using T = scalar_t<decltype(t)>;
    return -sqrt(t - 1) - T(1e-12) + (t - 1) - (t - 1);
  };
  for (const root_options& o : configurations<X>(tolerance_for<X>)) {
    INFO(describe<X>(o));
    const auto r = first_root<X>(f, 0, 3, o);
    if (affine_form<X> && o.narrowing) {
      CHECK(!r.root); // AA's t - t is 0, and the parallelogram proves it
    } else {
      REQUIRE(r.root);
      CHECK(str(r.root->status) == "tolerance");
      CHECK(encloses<X>(r.root->enclosure, 1.0));
    }
  }
}

TEMPLATE_LIST_TEST_CASE("a sign change across a gap in f's domain proves no root", "[roots]",
                        all_types) {
  using X = TestType;
  using T = typename X::value_type;
  // t + 0 sqrt(t^2 - g^2) is t where |t| >= g and has no value inside
  // (-g, g), 0 included: no root (on [-1, 1.3], so that no split lands on
  // 0). Once a candidate piece holds the whole gap, its ends have opposite
  // signs and its inclusion is bounded (0 times sqrt's clipped range), yet
  // f is not continuous there: IA called it verified.
  const T gap = sizeof(T) == 4 ? T(1e-7) : T(1e-12);
  const auto f = [gap](auto t) { return t + T(0) * sqrt(sqr(t) - T(gap * gap)); };
  for (const root_options& o : configurations<X>(tolerance_for<X>)) {
    INFO(describe<X>(o));
    const auto r = first_root<X>(f, -1, T(1.3), o);
    if (r.root) CHECK(str(r.root->status) != "verified");
    for (const auto& root : all_roots<X>(f, -1, T(1.3), o).roots)
      CHECK(str(root.status) != "verified");
  }
}

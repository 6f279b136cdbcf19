// Tests for rangecast/roots.hpp: first_root on simple, multiple and close
// roots, for every number type, method and (for AA) narrowing.
#include "catch.hpp"

#include "roots_support.hpp"

TEMPLATE_LIST_TEST_CASE("first_root finds a simple first root, verified", "[roots]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  struct task {
    const char* name;
    std::function<first_root_result<T>(const root_options&)> run;
    double root;
  };
  const std::vector<task> tasks = {
      {"t^2 - 2 on [0, 3]", [](const root_options& o) { return first_root<X>(sqrt2_f, 0, 3, o); },
       std::sqrt(2.0)},
      {"(t - 0.3)(t - 1.1)(t - 2.7) on [0, 3]",
       [](const root_options& o) { return first_root<X>(cubic_f, 0, 3, o); }, rounded<T>(0.3)},
      {"the same on [0.5, 3]: the middle root",
       [](const root_options& o) { return first_root<X>(cubic_f, T(0.5), 3, o); }, rounded<T>(1.1)},
      {"sin t - 1/2 on [1, 10]",
       [](const root_options& o) { return first_root<X>(sine_f, 1, 10, o); },
       5 * std::numbers::pi / 6},
      {"e^t - 2 on [-3, 3]", [](const root_options& o) { return first_root<X>(exp_f, -3, 3, o); },
       std::log(2.0)},
  };
  for (const task& k : tasks)
    for (const root_options& o : configurations<X>(tol)) {
      INFO(k.name << ", " << describe<X>(o));
      const auto r = k.run(o);
      check_root<X>(r.root, k.root, tol);
      CHECK(str(r.root->status) == "verified");
      CHECK(r.root->unique);
      if (o.method == root_method::pure)
        CHECK(r.root->enclosure.upper() - r.root->enclosure.lower() < T(tol));
    }
}

TEMPLATE_LIST_TEST_CASE("without the uniqueness proof a root is verified with one inclusion less",
                        "[roots]", all_types) {
  using X = TestType;
  const double tol = tolerance_for<X>;
  for (root_options o : configurations<X>(tol)) {
    if (o.method != root_method::pure) continue; // hybrids prove uniqueness on the way
    INFO(describe<X>(o));
    const auto with = first_root<X>(sqrt2_f, 0, 3, o);
    o.uniqueness = false;
    const auto without = first_root<X>(sqrt2_f, 0, 3, o);
    check_root<X>(without.root, std::sqrt(2.0), tol);
    CHECK(str(without.root->status) == "verified");
    CHECK_FALSE(without.root->unique); // not proven, so not claimed
    CHECK(without.root->enclosure == with.root->enclosure);
    CHECK(without.stats.g_evaluations + 1 == with.stats.g_evaluations);
    CHECK(without.stats.f_evaluations == with.stats.f_evaluations);
    // A near miss still costs the inclusion of f' that excludes it.
    const auto miss = first_root<X>(near_miss_f, 0, 3, o);
    if (miss.root) CHECK(str(miss.root->status) != "verified");
  }
}

TEMPLATE_LIST_TEST_CASE("without verification a simple root is still found, near the tolerance",
                        "[roots]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  for (const root_options& o : configurations<X>(tol, false)) {
    INFO(describe<X>(o));
    const auto r = first_root<X>(cubic_f, 0, 3, o);
    REQUIRE(r.root);
    // Unverified pure bisection may stop at a neighbour of the root's piece
    // that the inclusion could not exclude.
    CHECK(std::abs(double(r.root->t) - rounded<T>(0.3)) <= 4 * tol);
    // Hybrid methods verify a sign change on a monotone piece regardless.
    CHECK(str(r.root->status) == (o.method == root_method::pure ? "tolerance" : "verified"));
  }
}

// ---- multiple and close roots ----

TEMPLATE_LIST_TEST_CASE("a double root is found but not verified", "[roots]", all_types) {
  using X = TestType;
  const double tol = tolerance_for<X>;
  for (const root_options& o : configurations<X>(tol)) {
    INFO(describe<X>(o));
    const auto r = first_root<X>(double_root_f, 0, 3, o);
    check_root<X>(r.root, 1.0, tol);
    CHECK(str(r.root->status) == "tolerance");
    CHECK_FALSE(r.root->unique);
  }
}

TEMPLATE_LIST_TEST_CASE("a triple root changes sign: verified", "[roots]", double_types) {
  using X = TestType;
  const double tol = tolerance_for<X>;
  for (const root_options& o : configurations<X>(tol)) {
    INFO(describe<X>(o));
    const auto r = first_root<X>([](auto t) { return pow(t - 1, 3); }, 0, 3, o);
    check_root<X>(r.root, 1.0, tol);
    CHECK(str(r.root->status) == "verified");
  }
}

TEMPLATE_LIST_TEST_CASE("of two close roots the first is found", "[roots]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  SECTION("closer than the tolerance: one piece may hold both") {
    const T gap = T(tol / 10);
    for (const root_options& o : configurations<X>(tol)) {
      INFO(describe<X>(o));
      const auto r = first_root<X>([gap](auto t) { return (t - 1) * (t - (1 + gap)); }, 0, 3, o);
      check_root<X>(r.root, 1.0, tol);
      CHECK(str(r.root->status) == "tolerance");
    }
  }
  SECTION("just farther apart: the first alone, verified") {
    const T gap = T(3 * tol);
    for (const root_options& o : configurations<X>(tol)) {
      INFO(describe<X>(o));
      const auto r = first_root<X>([gap](auto t) { return (t - 1) * (t - (1 + gap)); }, 0, 3, o);
      check_root<X>(r.root, 1.0, tol);
      CHECK(str(r.root->status) == "verified");
      CHECK_FALSE(encloses<X>(r.root->enclosure, double(T(1 + gap))));
      const auto all = all_roots<X>([gap](auto t) { return (t - 1) * (t - (1 + gap)); }, 0, 3, o);
      REQUIRE(all.roots.size() == 2);
      CHECK(encloses<X>(all.roots[0].enclosure, 1.0));
      CHECK(encloses<X>(all.roots[1].enclosure, double(T(1 + gap))));
    }
  }
}

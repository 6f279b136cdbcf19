// Tests for rangecast/roots.hpp: all_roots, and every method and type
// agreeing on the first root.
#include "catch.hpp"

#include "roots_support.hpp"

// ---- all roots ----

TEMPLATE_LIST_TEST_CASE("all_roots returns every root once, in order", "[roots][all]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  constexpr double pi = std::numbers::pi;
  struct task {
    const char* name;
    std::function<all_roots_result<T>(const root_options&)> run;
    std::vector<double> roots;
    bool interior; // every root strictly inside a piece: verified
  };
  const auto split_points = [](auto t) { return t * (t - 1) * (t - 2); };
  const auto deeper_splits = [](auto t) {
    using S = scalar_t<decltype(t)>;
    return (t - S(0.25)) * (t - S(0.5)) * (t - S(1.5));
  };
  const auto wild = [](auto t) { return sin(1 / t); };
  std::vector<double> wild_roots;
  for (int k = 31; k >= 1; --k)
    wild_roots.push_back(1 / (k * pi));
  const std::vector<task> tasks = {
      {"the cubic on [0, 3]",
       [](const root_options& o) { return all_roots<X>(cubic_f, 0, 3, o); },
       {rounded<T>(0.3), rounded<T>(1.1), rounded<T>(2.7)},
       true},
      {"sin on [0, 10]: 0 at a",
       [](const root_options& o) { return all_roots<X>([](auto t) { return sin(t); }, 0, 10, o); },
       {0, pi, 2 * pi, 3 * pi},
       false},
      {"sin on [0.5, 10]",
       [](const root_options& o) {
         return all_roots<X>([](auto t) { return sin(t); }, T(0.5), 10, o);
       },
       {pi, 2 * pi, 3 * pi},
       true},
      {"t(t - 1)(t - 2) on [0, 2]: roots at a, the first split and b",
       [&](const root_options& o) { return all_roots<X>(split_points, 0, 2, o); },
       {0, 1, 2},
       false},
      {"roots on deeper split points",
       [&](const root_options& o) { return all_roots<X>(deeper_splits, 0, 2, o); },
       {0.25, 0.5, 1.5},
       false},
      {"sin(1/t) on [0.01, 1]: 31 roots 1/(k pi)",
       [&](const root_options& o) { return all_roots<X>(wild, T(0.01), 1, o); }, wild_roots, true},
  };
  for (const task& k : tasks)
    for (const root_options& o : configurations<X>(tol)) {
      INFO(k.name << ", " << describe<X>(o));
      const auto r = k.run(o);
      REQUIRE(r.roots.size() == k.roots.size());
      for (std::size_t i = 0; i < r.roots.size(); ++i) {
        INFO("root " << i << ": t = " << double(r.roots[i].t) << ", enclosure "
                     << r.roots[i].enclosure << ", " << to_string(r.roots[i].status));
        CHECK(encloses<X>(r.roots[i].enclosure, k.roots[i]));
        CHECK(std::abs(double(r.roots[i].t) - k.roots[i]) <= tol + slack<T>(k.roots[i]));
        CHECK(r.roots[i].status != root_status::budget);
        if (k.interior) CHECK(str(r.roots[i].status) == "verified");
        if (i > 0) CHECK(r.roots[i - 1].enclosure.upper() < r.roots[i].enclosure.lower());
      }
    }
}

// ---- every method agrees ----

TEMPLATE_LIST_TEST_CASE("every method and type agrees on the first root", "[roots]", double_types) {
  using X = TestType;
  const double tol = 1e-9;
  // A torus (R = 1, r = 1/2) hit by a ray from (-3, 0.1, 0.2) along x.
  const auto torus_ray = [](auto t) {
    using T = scalar_t<decltype(t)>;
    const auto x = t - 3;
    const T y2 = 0.01, z2 = 0.04;
    return sqr(sqr(x) + (y2 + z2 + T(0.75))) - 4 * (sqr(x) + y2);
  };
  struct task {
    const char* name;
    std::function<first_root_result<double>(const root_options&)> ia, x;
    double root;
  };
  const std::vector<task> tasks = {
      {"t^2 - 2", [](const root_options& o) { return first_root<interval<>>(sqrt2_f, 0, 3, o); },
       [](const root_options& o) { return first_root<X>(sqrt2_f, 0, 3, o); }, std::sqrt(2.0)},
      {"cubic", [](const root_options& o) { return first_root<interval<>>(cubic_f, 0, 3, o); },
       [](const root_options& o) { return first_root<X>(cubic_f, 0, 3, o); }, 0.3},
      {"sine", [](const root_options& o) { return first_root<interval<>>(sine_f, 1, 10, o); },
       [](const root_options& o) { return first_root<X>(sine_f, 1, 10, o); },
       5 * std::numbers::pi / 6},
      {"torus ray",
       [&](const root_options& o) { return first_root<interval<>>(torus_ray, 0, 6, o); },
       [&](const root_options& o) { return first_root<X>(torus_ray, 0, 6, o); },
       // x^2 = u solves u^2 - 2.4 u + 0.6 = 0; the ray enters at x = -sqrt(u+).
       3 - std::sqrt(1.2 + std::sqrt(0.84))},
  };
  root_options reference_options;
  reference_options.tolerance = tol;
  for (const task& k : tasks) {
    const auto reference = k.ia(reference_options); // pure IA
    check_root<interval<>>(reference.root, k.root, tol);
    for (const root_options& o : configurations<X>(tol)) {
      INFO(k.name << ", " << describe<X>(o));
      const auto r = k.x(o);
      check_root<X>(r.root, k.root, tol);
      CHECK(std::abs(r.root->t - reference.root->t) <= 2 * tol);
      CHECK(str(r.root->status) == "verified");
    }
  }
}

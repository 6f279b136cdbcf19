// Tests for rangecast/roots.hpp: what a reported root promises (issue 14).
// An enclosure holds the root when one lies in it or next to it, `unique`
// only on a proven root, a root on a split point is verified, a refinement
// the budget cut short says so, and a piece narrowed to a candidate still
// gets its own range test.
#include "catch.hpp"

#include "roots_support.hpp"

namespace {

/// The root of t^3 - 2t - 5 (Wallis), by Newton in long double.
long double wallis_root() {
  long double t = 2;
  for (int i = 0; i < 20; ++i)
    t -= (t * t * t - 2 * t - 5) / (3 * t * t - 2);
  return t;
}

bool holds(const interval<double>& e, long double v) {
  return (long double)e.lower() <= v && v <= (long double)e.upper();
}

} // namespace

TEMPLATE_LIST_TEST_CASE("at tolerance 0 the enclosure holds the root, unique only when proven",
                        "[roots][resolution]", outward_types) {
  using X = TestType;
  struct task {
    const char* name;
    std::function<first_root_result<double>(const root_options&)> run;
    long double root;
  };
  const auto wallis = [](auto t) { return pow(t, 3) - 2.0 * t - 5.0; };
  const auto wallis_product = [](auto t) { return t * sqr(t) - 2.0 * t - 5.0; };
  const auto ln3 = [](auto t) { return exp(t) - 3.0; };
  const auto pi = [](auto t) { return sin(t); };
  const auto sqrt2 = [](auto t) { return sqr(t) - 2.0; };
  const std::vector<task> tasks = {
      {"t^3 - 2t - 5 on [0, 10]",
       [&](const root_options& o) { return first_root<X>(wallis, 0, 10, o); }, wallis_root()},
      {"t t^2 - 2t - 5 on [0, 10]",
       [&](const root_options& o) { return first_root<X>(wallis_product, 0, 10, o); },
       wallis_root()},
      {"e^t - 3 on [0, 2]", [&](const root_options& o) { return first_root<X>(ln3, 0, 2, o); },
       std::log(3.0L)},
      {"sin t on [2, 4]", [&](const root_options& o) { return first_root<X>(pi, 2, 4, o); },
       3.14159265358979323846264338327950288L},
      {"t^2 - 2 on [0, 2]", [&](const root_options& o) { return first_root<X>(sqrt2, 0, 2, o); },
       std::sqrt(2.0L)},
  };
  for (const task& k : tasks)
    for (const root_options& o : configurations<X>(0.0)) {
      INFO(k.name << ", " << describe<X>(o));
      const auto r = k.run(o);
      REQUIRE(r.root);
      INFO("enclosure " << show(r.root->enclosure) << ", status " << str(r.root->status)
                        << ", unique " << r.root->unique);
      CHECK(holds(r.root->enclosure, k.root));
      if (r.root->unique) CHECK(str(r.root->status) == "verified");
      // A simple root at tolerance 0: proven, a few ulps wide.
      CHECK(str(r.root->status) == "verified");
      CHECK(r.root->enclosure.upper() - r.root->enclosure.lower() <=
            64 * std::numeric_limits<double>::epsilon() * double(k.root));
    }
}

TEMPLATE_LIST_TEST_CASE("a simple root exactly on a split point is verified", "[roots][split]",
                        outward_types) {
  using X = TestType;
  for (const root_options& o : configurations<X>(1e-6)) {
    INFO(describe<X>(o));
    // 0.75 is the first split point of [0, 1.5].
    const auto r = first_root<X>([](auto t) { return t - 0.75; }, 0, 1.5, o);
    REQUIRE(r.root);
    INFO("enclosure " << show(r.root->enclosure) << ", status " << str(r.root->status));
    CHECK(contains(r.root->enclosure, 0.75));
    CHECK(str(r.root->status) == "verified");
  }
  // Twenty roots k/8, each exactly a double; 0.75 is the first split point
  // of [0, 1.5].
  const auto twenty = [](auto t) {
    auto p = t - 0.125;
    for (int k = 2; k <= 20; ++k)
      p = p * (t - k / 8.0);
    return p;
  };
  root_options o;
  o.tolerance = 1e-9;
  const auto all = all_roots<X>(twenty, 0, 1.5, o);
  bool seen = false;
  for (const auto& r : all.roots)
    if (contains(r.enclosure, 0.75)) {
      seen = true;
      INFO("enclosure " << show(r.enclosure));
      CHECK(str(r.status) == "verified");
    }
  CHECK(seen);
}

TEST_CASE("without rounding control, a point enclosure [0, 0] proves the root", "[roots][split]") {
  using X = interval<double, rounding::none>;
  root_options o;
  const auto r = first_root<X>([](auto t) { return t - 0.75; }, 0, 1.5, o);
  REQUIRE(r.root);
  CHECK(str(r.root->status) == "verified");
  CHECK(r.root->enclosure == interval<double>(0.75));
  CHECK(r.root->t == 0.75);
  CHECK(r.root->unique);
}

TEMPLATE_LIST_TEST_CASE("a refinement the budget cuts short is reported as budget",
                        "[roots][budget]", outward_types) {
  using X = TestType;
  root_options o;
  o.method = root_method::hybrid_newton;
  o.tolerance = 1e-9;
  for (const std::size_t budget : {10, 14, 20, 24, 30, 40}) {
    o.max_evaluations = budget;
    INFO("max_evaluations " << budget);
    const auto all = all_roots<X>([](auto t) { return sin(t); }, 0.1, 20, o);
    for (const auto& r : all.roots) {
      INFO("enclosure " << show(r.enclosure) << ", status " << str(r.status));
      if (r.status == root_status::verified)
        CHECK(r.enclosure.upper() - r.enclosure.lower() < 1e-9);
      if (r.unique) CHECK(r.status != root_status::tolerance);
    }
    const auto first = first_root<X>([](auto t) { return sin(t); }, 0.1, 20, o);
    if (first.root && first.root->status == root_status::verified)
      CHECK(first.root->enclosure.upper() - first.root->enclosure.lower() < 1e-9);
  }
  // The case: the root near 2 pi was "verified" on [6.195, 6.283].
  o.max_evaluations = 20;
  const auto all = all_roots<interval<double>>([](auto t) { return sin(t); }, 0.1, 20, o);
  for (const auto& r : all.roots)
    if (contains(r.enclosure, 6.25)) CHECK(str(r.status) == "budget");
}

TEMPLATE_LIST_TEST_CASE("a piece narrowed below the tolerance is still range tested",
                        "[roots][narrowing]", affine_types) {
  using X = TestType;
  // Under rounding::none the sliver keeps its candidate: an unrounded
  // inclusion of it could exclude a real root (seen on the Sphere).
  if constexpr (!X::rounding_type::encloses) return;
  root_options o;
  o.narrowing = true;
  o.verify = false;
  o.tolerance = 1e-6;
  for (const root_method m : methods) {
    o.method = m;
    INFO(to_string(m));
    // No root, a pole at 1: every candidate must sit at the pole (there
    // were 23, at split points and at [0, 5e-15], where f = -1).
    const auto all = all_roots<X>([](auto t) { return 1.0 / (t - 1.0); }, 0, 3, o);
    CHECK(all.roots.size() <= 3);
    for (const auto& r : all.roots) {
      INFO("enclosure " << show(r.enclosure));
      CHECK(std::abs(r.t - 1) < 1e-5);
    }
  }
}

TEST_CASE("an unproven candidate is searched again at a finer tolerance before it is reported",
          "[roots][refinement]") {
  // (t - 1)^2 + 1e-5 written so that IA overestimates by 2w on a piece of
  // width w at 1: no root, but a piece of width 1e-4 keeps 0, and f' is
  // not of one sign there. At 1/64 of the tolerance IA excludes it.
  const auto f = [](auto t) { return t * t - 2.0 * t + (1 + 1e-5); };
  root_options o;
  o.tolerance = 1e-4;
  const auto once = first_root<interval<double>>(f, 0, 3, o);
  REQUIRE(once.root);
  CHECK(str(once.root->status) == "tolerance");
  o.unproven_refinement = 1.0 / 64;
  const auto refined = first_root<interval<double>>(f, 0, 3, o);
  CHECK_FALSE(refined.root);
  CHECK(refined.stats.inclusion_evaluations() < 3 * once.stats.inclusion_evaluations());
  CHECK(all_roots<interval<double>>(f, 0, 3, o).roots.empty());
  // A real double root stays, its enclosure still holding it.
  const auto g = [](auto t) { return t * t - 2.0 * t + 1.0; };
  const auto dbl = first_root<interval<double>>(g, 0, 3, o);
  REQUIRE(dbl.root);
  CHECK(contains(dbl.root->enclosure, 1.0));
  CHECK(dbl.root->enclosure.upper() - dbl.root->enclosure.lower() < 1e-4);
  // A simple root is unaffected: verified at once.
  const auto simple = first_root<interval<double>>([](auto t) { return t - 1.5; }, 0, 3, o);
  REQUIRE(simple.root);
  CHECK(str(simple.root->status) == "verified");
  // Out of range is refused.
  o.unproven_refinement = 0;
  CHECK_THROWS_AS(first_root<interval<double>>(f, 0, 3, o), std::invalid_argument);
}

// Tests for rangecast/roots.hpp: the documented option defaults and names,
// and statistics that add up (Table 3 counts what the paper's algorithm counts).
#include "catch.hpp"

#include "roots_support.hpp"

// ---- options, names, statuses ----

TEST_CASE("root options default to the documented values, names are spelled out") {
  const root_options o;
  CHECK(o.tolerance == 1e-6);
  CHECK(o.method == root_method::pure);
  CHECK(o.narrowing);
  CHECK(o.verify);
  CHECK(o.max_evaluations == std::size_t(1) << 16);
  CHECK(str(root_status::verified) == "verified");
  CHECK(str(root_status::tolerance) == "tolerance");
  CHECK(str(root_status::resolution) == "resolution");
  CHECK(str(root_status::budget) == "budget");
  CHECK(std::string(to_string(root_method::pure)) == "pure");
  CHECK(std::string(to_string(root_method::hybrid_bisection)) == "hybrid-bisection");
  CHECK(std::string(to_string(root_method::hybrid_brent)) == "hybrid-brent");
  CHECK(std::string(to_string(root_method::hybrid_newton)) == "hybrid-newton");

  root_stats a{1, 2, 3, 4, 5}, b{10, 20, 30, 40, 2};
  a += b;
  CHECK(a.f_evaluations == 11);
  CHECK(a.g_evaluations == 22);
  CHECK(a.point_evaluations == 33);
  CHECK(a.subdivisions == 44);
  CHECK(a.max_depth == 5);
  CHECK(a.inclusion_evaluations() == 33);
}

// ---- statistics ----

TEMPLATE_LIST_TEST_CASE("statistics are consistent", "[roots][stats]", all_types) {
  using X = TestType;
  const double tol = tolerance_for<X>;
  for (const bool verify : {true, false})
    for (const root_options& o : configurations<X>(tol, verify)) {
      INFO(describe<X>(o));
      std::size_t calls = 0;
      const auto counted = [&calls](auto t) {
        ++calls;
        return sin(t) - scalar_t<decltype(t)>(0.5);
      };
      const auto check = [&](const root_stats& s, bool all) {
        INFO("f " << s.f_evaluations << " g " << s.g_evaluations << " point " << s.point_evaluations
                  << " subdivisions " << s.subdivisions << " depth " << s.max_depth);
        // Every evaluation is one call of f, and counted as exactly one kind.
        CHECK(calls == s.f_evaluations + s.g_evaluations + s.point_evaluations);
        CHECK(s.inclusion_evaluations() == s.f_evaluations + s.g_evaluations);
        CHECK(s.f_evaluations >= 1);
        // Every piece popped is evaluated; all_roots pops every piece. AA's
        // narrowing may shrink a piece to a candidate, which then gets an
        // inclusion of its own.
        if (all && affine_form<X> && o.narrowing) {
          CHECK(s.f_evaluations >= 1 + 2 * s.subdivisions);
          CHECK(s.f_evaluations <= 1 + 3 * s.subdivisions + 2);
        } else if (all) {
          CHECK(s.f_evaluations == 1 + 2 * s.subdivisions);
        } else {
          CHECK(s.f_evaluations <= 1 + 2 * s.subdivisions);
        }
        CHECK(s.max_depth <= s.subdivisions + 1);
        if (s.subdivisions > 0) CHECK(s.max_depth >= 2);
        if (!affine_form<X>) // halving only: one level per halving
          CHECK(double(s.max_depth) <= std::ceil(std::log2(9 / tol)) + 1);
        if (o.method == root_method::pure) {
          if (!verify) {
            CHECK(s.g_evaluations == 0);
            CHECK(s.point_evaluations == 0);
          } else {
            // One G and two or three signs per candidate verified; where an
            // end's sign is hidden by rounding, up to 2 x 17 signs past the
            // ends and one G more; a root that an outward-rounded form proves
            // by its own signs costs one G alone.
            CHECK(s.g_evaluations >= 1);
            if (!affine_form<X> || !X::rounding_type::encloses)
              CHECK(s.g_evaluations <= s.point_evaluations);
            CHECK(s.point_evaluations <= 37 * s.g_evaluations);
          }
        } else {
          CHECK(s.g_evaluations > 0);
          CHECK(s.point_evaluations > 0);
        }
      };
      calls = 0;
      const auto first = first_root<X>(counted, 1, 10, o);
      REQUIRE(first.root);
      check(first.stats, false);
      calls = 0;
      const auto all = all_roots<X>(counted, 1, 10, o);
      REQUIRE(all.roots.size() == 3);
      check(all.stats, true);
      CHECK(all.stats.f_evaluations >= first.stats.f_evaluations);
    }
}

TEMPLATE_LIST_TEST_CASE("verification changes no count of the search itself", "[roots][stats]",
                        all_types) {
  using X = TestType;
  const double tol = tolerance_for<X>;
  for (const root_options& on : configurations<X>(tol, true)) {
    root_options off = on;
    off.verify = false;
    INFO(describe<X>(on));
    const auto a = all_roots<X>(cubic_f, 0, 3, on);
    const auto b = all_roots<X>(cubic_f, 0, 3, off);
    // With AA's narrowing a piece narrowed to a candidate gets an inclusion
    // of its own, unless its form proves the root: verification can only
    // save evaluations there.
    const bool saves = affine_form<X> && on.narrowing;
    if (saves) {
      CHECK(a.stats.f_evaluations <= b.stats.f_evaluations);
    } else {
      CHECK(a.stats.f_evaluations == b.stats.f_evaluations);
      CHECK(a.stats.max_depth == b.stats.max_depth);
    }
    CHECK(a.stats.subdivisions == b.stats.subdivisions);
    if (on.method == root_method::pure) {
      CHECK(b.stats.g_evaluations == 0);
      CHECK(b.stats.point_evaluations == 0);
    }
    // A first root stops the unverified search no later (but for the
    // narrowed pieces' own inclusions).
    if (!saves)
      CHECK(first_root<X>(cubic_f, 0, 3, off).stats.f_evaluations <=
            first_root<X>(cubic_f, 0, 3, on).stats.f_evaluations);
  }
}

namespace {

/// The paper's interval-bisection (Section 2), recursive, as printed: the
/// reference for pure counts without verification.
template <class X, class F>
struct paper_bisection {
  using T = typename X::value_type;
  F f;
  T eps;
  bool all;
  std::size_t evaluations = 0, subdivisions = 0;
  std::vector<T> roots;
  decltype(detail::input_symbol<X>(0)) symbol = detail::input_symbol<X>(0);

  X variable(T a, T b) const {
    if constexpr (affine_form<X>) {
      const interval<T> t(a, b);
      return X(mid(t), a == b ? T(0) : rad(t), symbol);
    } else {
      return X(a, b);
    }
  }
  /// True: stop (the first root is found).
  bool run(T a, T b) {
    ++evaluations;
    if (!contains(to_interval(f(variable(a, b))), T(0))) return false;
    const T c = std::midpoint(a, b);
    if (b - a < eps) {
      roots.push_back(c);
      return !all;
    }
    ++subdivisions;
    return run(a, c) || run(c, b);
  }
};

} // namespace

TEMPLATE_LIST_TEST_CASE("pure without verification counts what the paper's algorithm counts",
                        "[roots][stats]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  root_options o;
  o.tolerance = tol;
  o.verify = false;
  o.narrowing = false; // the paper's Section 2 has no narrowing (AA')
  const auto check = [&](auto f, T a, T b) {
    for (const bool all : {false, true}) {
      INFO((all ? "all roots" : "first root") << " on [" << a << ", " << b << "]");
      paper_bisection<X, decltype(f)> paper{f, T(tol), all, 0, 0, {}};
      paper.run(a, b);
      if (all) {
        const auto r = all_roots<X>(f, a, b, o);
        CHECK(r.stats.f_evaluations == paper.evaluations);
        CHECK(r.stats.subdivisions == paper.subdivisions);
        CHECK(r.stats.g_evaluations == 0);
        CHECK(r.stats.point_evaluations == 0);
        // The paper reports a root per piece; touching pieces merge here.
        CHECK(r.roots.size() <= paper.roots.size());
      } else {
        const auto r = first_root<X>(f, a, b, o);
        CHECK(r.stats.f_evaluations == paper.evaluations);
        CHECK(r.stats.subdivisions == paper.subdivisions);
        REQUIRE(r.root.has_value() == !paper.roots.empty());
        if (r.root) CHECK(r.root->t == paper.roots.front());
      }
    }
  };
  check(cubic_f, 0, 3);
  check(sine_f, 1, 10);
  check(near_miss_f, 0, 3);
  check([](auto t) { return sqr(t) + 1; }, -3, 3);
}

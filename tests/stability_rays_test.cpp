// Where root finding gets hard: one TEST_CASE per case of
// bench/stability/cases.hpp, named by the case's id, on that case's
// problems and views; docs/stability.md, written by bench/stability from the
// same table, names each row's test by that id and file. Each case asserts,
// for every arithmetic (IA, AA, reduced AA), every method and, for AA,
// narrowing on and off, what the search must find and what it may claim.
//
// This file: tangent rays, near misses and close roots. A double root or a
// near miss is never "verified", and no first root is lost to a close second
// one.
#include "catch.hpp"

#include "stability_support.hpp"

#include <cmath>

using namespace rangecast;
using namespace stability;
using namespace rctest;

// ---- tangent rays and near misses ----

TEST_CASE(tangent_sphere::id, "[stability]") {
  CHECK(asserted_here<tangent_sphere>(__FILE__));
  const auto p = tangent_sphere::ray();
  const double t_star = *p.first_root();
  for_each_search(p, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto r = first_root<X>(p.f(), p.a, p.b, o);
    REQUIRE(r.root);
    INFO(show(*r.root));
    CHECK(r.root->status == root_status::tolerance);
    CHECK_FALSE(r.root->unique);
    CHECK(holds(r.root->enclosure, t_star));
    CHECK(width(r.root->enclosure) < o.tolerance);
    // The pieces on either side of t* touch: one root, not two.
    const auto all = all_roots<X>(p.f(), p.a, p.b, o);
    REQUIRE(all.roots.size() == 1);
    CHECK(all.roots[0].status == root_status::tolerance);
    CHECK(holds(all.roots[0].enclosure, t_star));
  });
}

TEST_CASE(near_miss::id, "[stability]") {
  CHECK(asserted_here<near_miss>(__FILE__));
  // Below IA's overestimate it cannot exclude the piece at the closest point
  // (nor is f monotone there): a tolerance root, never verified. AA excludes
  // them all.
  for (const double d : near_miss::unresolved) {
    const auto p = near_miss::ray(d);
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      if constexpr (affine_form<X>) {
        CHECK_FALSE(r.root);
      } else {
        REQUIRE(r.root);
        INFO(show(*r.root));
        CHECK(r.root->status == root_status::tolerance);
        CHECK_FALSE(r.root->unique);
        CHECK(holds(r.root->enclosure, near_miss::closest, 1e-12));
      }
    });
  }
  const auto p = near_miss::ray(near_miss::resolved);
  for_each_search(p, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    CHECK_FALSE(first_root<X>(p.f(), p.a, p.b, o).root);
  });
}

// ---- close roots ----

TEST_CASE(close_roots::id, "[stability]") {
  CHECK(asserted_here<close_roots>(__FILE__));
  for (const double gap : close_roots::gaps)
    for (const double offset : close_roots::offsets) {
      const auto p = close_roots::ray(gap, offset);
      const double first = p.zeros[0].lower(), second = p.zeros[1].lower();
      for_each_search(p, [&](auto tag, const root_options& o) {
        using X = typename decltype(tag)::type;
        const auto r = first_root<X>(p.f(), p.a, p.b, o);
        REQUIRE(r.root);
        INFO(show(*r.root));
        CHECK(holds(r.root->enclosure, first, 1e-12));
        CHECK(std::abs(r.root->t - first) <= o.tolerance);
        CHECK(r.root->status != root_status::budget);
        // A sign change proves an odd number of roots: never both.
        if (r.root->status == root_status::verified) CHECK_FALSE(holds(r.root->enclosure, second));
      });
    }
}

TEST_CASE(double_torus_edge_on::id, "[stability]") {
  CHECK(asserted_here<double_torus_edge_on>(__FILE__));
  // The factored form gets the first of the two close roots; the expanded
  // one (Double torus+) loses much to the dependency problem (terms up to
  // 32 x^6 cancel to about 1e-12), so it may stop on a piece just before
  // the surface, but never past it: every piece before is proven empty.
  const double slack = 1e-12;
  for (const double y : double_torus_edge_on::ys)
    for (const double z : double_torus_edge_on::zs) {
      const auto factored = double_torus_edge_on::ray(y, z);
      const auto expanded = double_torus_edge_on::ray(y, z, surfaces::double_torus_plus{});
      REQUIRE(factored.zeros.size() >= 2);
      const double first = factored.zeros[0].lower(), second = factored.zeros[1].lower();
      for_each_search(factored, [&](auto tag, const root_options& o) {
        using X = typename decltype(tag)::type;
        {
          const auto r = first_root<X>(factored.f(), factored.a, factored.b, o);
          REQUIRE(r.root);
          INFO("double torus: " << show(*r.root));
          CHECK(holds(r.root->enclosure, first, slack));
          CHECK(std::abs(r.root->t - first) <= o.tolerance + slack);
          if (r.root->status == root_status::verified)
            CHECK_FALSE(holds(r.root->enclosure, second));
        }
        {
          const auto r = first_root<X>(expanded.f(), expanded.a, expanded.b, o);
          REQUIRE(r.root);
          INFO("double torus+: " << show(*r.root));
          CHECK(r.root->enclosure.lower() <= first + slack);
          CHECK(r.root->t >= first - 8 * o.tolerance);
          CHECK(r.root->status != root_status::budget);
          if (r.root->status == root_status::verified)
            CHECK(holds(r.root->enclosure, first, slack));
        }
      });
    }
  // Just over the tube the factored form is excluded outright; the expanded
  // one may keep a piece, but no sign change exists to verify.
  for (const double z : double_torus_edge_on::over) {
    const auto factored = double_torus_edge_on::ray(0.0, z);
    const auto expanded = double_torus_edge_on::ray(0.0, z, surfaces::double_torus_plus{});
    REQUIRE(factored.zeros.empty());
    for_each_search(factored, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(factored.f(), factored.a, factored.b, o);
      if (z > 0.51) CHECK_FALSE(r.root);
      if (r.root) CHECK(r.root->status != root_status::verified);
      const auto e = first_root<X>(expanded.f(), expanded.a, expanded.b, o);
      if (e.root) CHECK(e.root->status != root_status::verified);
    });
  }
}

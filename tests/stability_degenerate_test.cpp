// Where root finding gets hard: one TEST_CASE per case of
// bench/stability/cases.hpp, named by the case's id, on that case's
// problems and views; docs/stability.md, written by bench/stability from the
// same table, names each row's test by that id and file. Each case asserts,
// for every arithmetic (IA, AA, reduced AA), every method and, for AA,
// narrowing on and off, what the search must find and what it may claim.
//
// This file: degenerate settings. A tolerance of 0 or below the spacing of
// doubles ends at the resolution, and a root on an end of the domain is
// found, though not "verified".
#include "catch.hpp"

#include "stability_support.hpp"

#include <cmath>

using namespace rangecast;
using namespace stability;
using namespace rctest;

// ---- degenerate settings ----

TEST_CASE(tolerance_zero::id, "[stability]") {
  CHECK(asserted_here<tolerance_zero>(__FILE__));
  const double c = tolerance_zero::c;
  for (const double tolerance : tolerance_zero::tolerances) {
    const auto linear = tolerance_zero::linear(tolerance);
    const auto squared = tolerance_zero::squared(tolerance);
    const auto irrational = tolerance_zero::irrational(tolerance);
    for_each_search(linear, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      {
        const auto r = first_root<X>(linear.f(), linear.a, linear.b, o);
        REQUIRE(r.root);
        INFO("t - c: " << show(*r.root));
        CHECK(
            (r.root->status == root_status::verified || r.root->status == root_status::resolution));
        CHECK(holds(r.root->enclosure, c));
        CHECK(std::abs(r.root->t - c) <= 2 * ulp(c));
        // Hybrid bisection and Brent may end on f(c) = 0 exactly, which no
        // point enclosure can sign: its neighbours then bound the root.
        CHECK(width(r.root->enclosure) <= 4 * ulp(c));
      }
      {
        const auto r = first_root<X>(squared.f(), squared.a, squared.b, o);
        REQUIRE(r.root);
        INFO("(t - c)^2: " << show(*r.root));
        CHECK(r.root->status == root_status::resolution);
        CHECK(holds(r.root->enclosure, c));
        CHECK(width(r.root->enclosure) <= 4 * ulp(c));
      }
      {
        const auto r = first_root<X>(irrational.f(), irrational.a, irrational.b, o);
        const double root = *irrational.first_root();
        REQUIRE(r.root);
        INFO("t^2 - 2: " << show(*r.root));
        CHECK(
            (r.root->status == root_status::verified || r.root->status == root_status::resolution));
        CHECK(std::abs(r.root->t - root) <= tolerance + 2 * ulp(root));
      }
    });
  }
  SECTION("the tangent ray at tolerance 0: the double root is known to sqrt(eps) only") {
    // Hybrids stop on the first piece that cannot be excluded at the
    // resolution (before t*); pure bisection must split all of them and
    // ends on its budget, whose enclosure holds t*.
    const auto p = tolerance_zero::tangent();
    const double t_star = *p.first_root();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status != root_status::verified);
      CHECK(r.root->enclosure.lower() <= t_star);
      if (r.root->status == root_status::budget) {
        CHECK(holds(r.root->enclosure, t_star));
      } else {
        CHECK(r.root->status == root_status::resolution);
        CHECK(width(r.root->enclosure) <= 4 * ulp(t_star));
        CHECK(t_star - r.root->t <= 1e-7);
      }
      if (o.method != root_method::pure) CHECK(r.root->status == root_status::resolution);
    });
  }
}

TEST_CASE(root_at_ends::id, "[stability]") {
  CHECK(asserted_here<root_at_ends>(__FILE__));
  const auto at_end = [](const auto& p, double end) {
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      if (r.root->status == root_status::verified) // f(end) = [0, 0] exactly
        CHECK(r.root->enclosure == interval<double>(end));
      else
        CHECK(r.root->status == root_status::tolerance);
      CHECK(holds(r.root->enclosure, end));
      CHECK(p.a <= r.root->enclosure.lower());
      CHECK(r.root->enclosure.upper() <= p.b);
      CHECK(std::abs(r.root->t - end) <= o.tolerance);
    });
  };
  at_end(root_at_ends::at_start(), 0.0);
  at_end(root_at_ends::at_end(), 1.0);
  for (const auto& p : root_at_ends::sphere_rays())
    at_end(p, *p.first_root());
}

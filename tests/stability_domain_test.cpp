// Where root finding gets hard: one TEST_CASE per case of
// bench/stability/cases.hpp, named by the case's id, on that case's
// problems and views; docs/stability.md, written by bench/stability from the
// same table, names each row's test by that id and file. Each case asserts,
// for every arithmetic (IA, AA, reduced AA), every method and, for AA,
// narrowing on and off, what the search must find and what it may claim.
//
// This file: overflow and partial domains. No first root is lost to
// overflow or to NaN, and neither a pole nor an undefined part is claimed a
// "verified" root.
#include "catch.hpp"

#include "stability_support.hpp"

#include <cmath>

using namespace rangecast;
using namespace stability;
using namespace rctest;

// ---- overflow and partial domains ----

TEST_CASE(overflow_far_plane::id, "[stability]") {
  CHECK(asserted_here<overflow_far_plane>(__FILE__));
  SECTION("(t - 1)^16 - 1e-32 on [0, 1e300]: roots 0.99 and 1.01") {
    const auto p = overflow_far_plane::high_power();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::verified);
      CHECK(holds(r.root->enclosure, p.zeros[0].lower(), 1e-15));
      CHECK(std::abs(r.root->t - p.zeros[0].lower()) <= o.tolerance);
      const auto all = all_roots<X>(p.f(), p.a, p.b, o);
      REQUIRE(all.roots.size() == 2);
      CHECK(holds(all.roots[1].enclosure, p.zeros[1].lower(), 1e-15));
    });
  }
  SECTION("out of budget on [0, 1e300]: the rest is reported, never no root") {
    const auto p = overflow_far_plane::high_power_out_of_budget();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::budget);
      CHECK(holds(r.root->enclosure, p.zeros[0].lower()));
    });
  }
  SECTION("inf - inf is NaN: (t - 2)(t^200 - t^200 + 1) keeps its root") {
    // The budget ends the search; its enclosure must still hold the root.
    const auto p = overflow_far_plane::cancelled_powers();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(holds(r.root->enclosure, p.zeros[0].lower()));
      CHECK(r.root->status != root_status::verified);
    });
  }
  SECTION("rays with far planes 1e200 and 1e300") {
    for (const double far : overflow_far_plane::far_planes) {
      const auto sphere = overflow_far_plane::sphere_ray(far);
      const auto torus = overflow_far_plane::double_torus_ray(far);
      for_each_search(sphere, [&](auto tag, const root_options& o) {
        using X = typename decltype(tag)::type;
        const auto a = first_root<X>(sphere.f(), sphere.a, sphere.b, o);
        REQUIRE(a.root);
        INFO("sphere: " << show(*a.root));
        CHECK(a.root->status == root_status::verified);
        CHECK(holds(a.root->enclosure, *sphere.first_root(), 1e-12));
        const auto b = first_root<X>(torus.f(), torus.a, torus.b, o);
        REQUIRE(b.root);
        INFO("double torus+: " << show(*b.root));
        CHECK(b.root->status == root_status::verified);
        CHECK(holds(b.root->enclosure, *torus.first_root(), 1e-12));
      });
    }
  }
}

TEST_CASE(nan_domain::id, "[stability]") {
  CHECK(asserted_here<nan_domain>(__FILE__));
  const auto defined_root = [](const auto& p) {
    const double root = *p.first_root();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::verified);
      CHECK(holds(r.root->enclosure, root, 1e-15));
      CHECK(std::abs(r.root->t - root) <= o.tolerance);
      // The undefined part holds no root, verified or not.
      CHECK(all_roots<X>(p.f(), p.a, p.b, o).roots.size() == 1);
    });
  };
  defined_root(nan_domain::sqrt_shifted());
  defined_root(nan_domain::log_minus_one());
  defined_root(nan_domain::log_plus_ten());
  defined_root(nan_domain::log_shifted());
  {
    const auto p = nan_domain::root_at_domain_end();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::tolerance);
      CHECK(holds(r.root->enclosure, *p.first_root()));
    });
  }
  {
    const auto p = nan_domain::positive();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      CHECK_FALSE(first_root<X>(p.f(), p.a, p.b, o).root);
    });
  }
  {
    const auto p = nan_domain::cancelled();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::tolerance);
      CHECK(r.root->enclosure.lower() <= 2.0);
      for (const auto& each : all_roots<X>(p.f(), p.a, p.b, o).roots)
        CHECK(each.status != root_status::verified);
    });
  }
}

TEST_CASE(pole::id, "[stability]") {
  CHECK(asserted_here<pole>(__FILE__));
  const auto p = pole::reciprocal();
  for_each_search(p, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto r = first_root<X>(p.f(), p.a, p.b, o);
    REQUIRE(r.root);
    INFO(show(*r.root));
    CHECK(r.root->status == root_status::tolerance);
    CHECK(holds(r.root->enclosure, pole::at));
    CHECK_FALSE(r.root->unique);
    for (const auto& each : all_roots<X>(p.f(), p.a, p.b, o).roots)
      CHECK(each.status != root_status::verified);
  });
}

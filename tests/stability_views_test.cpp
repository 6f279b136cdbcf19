// Where root finding gets hard: one TEST_CASE per case of
// bench/stability/cases.hpp, named by the case's id, on that case's
// problems and views; docs/stability.md, written by bench/stability from the
// same table, names each row's test by that id and file. Each case asserts,
// for every arithmetic (IA, AA, reduced AA), every method and, for AA,
// narrowing on and off, what the search must find and what it may claim.
//
// This file: the cases with whole views as well. A singular point gives a
// finite colour (and a flag) but never a NaN; a camera inside the surface
// sees the exit.
#include "catch.hpp"

#include "stability_support.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

using namespace rangecast;
using namespace stability;
using namespace rctest;

// ---- singular points and lines ----

TEST_CASE(steiner_singular::id, "[stability]") {
  CHECK(asserted_here<steiner_singular>(__FILE__));
  const surfaces::steiner h;
  SECTION("a stub of the x axis is a double root with zero gradient") {
    const auto crossing = steiner_singular::crossing();
    const auto beside = steiner_singular::beside();
    const double t_star = *crossing.first_root();
    for_each_search(crossing, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(crossing.f(), crossing.a, crossing.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::tolerance);
      CHECK(holds(r.root->enclosure, t_star, 1e-15));
      // Beside the stub h is tiny, but excluded all the same.
      CHECK_FALSE(first_root<X>(beside.f(), beside.a, beside.b, o).root);
    });
    CHECK_FALSE(surface_normal(h, crossing.at(t_star)));
    CHECK_FALSE(surface_normal(h, glm::dvec3(0.0)));
    CHECK(surface_normal(h, crossing.at(t_star) + glm::dvec3(0.0, 1e-9, 0.0)));
  }
  SECTION("a ray along the x axis is in the zero set from its near end on") {
    // Every piece holds zeros only: never excluded, never a sign change.
    const auto axis = steiner_singular::axis();
    for_each_search(axis, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(axis.f(), axis.a, axis.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::tolerance);
      CHECK(std::abs(r.root->t - axis.a) <= o.tolerance);
    });
  }
  SECTION("looking down the x axis: the centre ray runs inside the zero set") {
    const view v = steiner_singular::down_the_axis();
    const render_options base = options_for(v);
    const double tolerance = base.tolerance * v.s.bounds.diagonal();
    const image_plane plane(v.s.view, v.size, v.size);
    const int middle = v.size / 2;
    const double axis_depth = steiner_singular::axis().a;
    for_each_render(base, [&](const render_options& o) {
      const frame f = render<rounding::outward>(h, v.s, o);
      check_frame(f);
      const std::size_t centre = std::size_t(middle) * std::size_t(v.size) + std::size_t(middle);
      CHECK(f.status[centre] == pixel_status::tolerance);
      CHECK(f.singular[centre] == 1);
      CHECK(std::abs(f.depth[centre] - axis_depth) <= tolerance);
      std::size_t wrong = 0;
      for (int k = 0; k < v.size; ++k) {
        if (k == middle) continue;
        for (const auto& [i, j] : {std::pair{k, middle}, std::pair{middle, k}}) {
          const std::size_t p = std::size_t(j) * std::size_t(v.size) + std::size_t(i);
          const double t_star = v.s.view.eye.x / std::abs(plane.direction(i, j).x);
          // h >= 0 exactly in those planes: no sign change to verify.
          if (f.status[p] != pixel_status::tolerance ||
              !(std::abs(f.depth[p] - t_star) <= tolerance + 1e-6))
            ++wrong;
        }
      }
      CHECK(wrong == 0);
      CHECK(f.totals.singular_normals >= 1);
    });
  }
  SECTION("the paper's view") {
    const view v = steiner_singular::paper();
    for_each_render(options_for(v), [&](const render_options& o) {
      const frame f = render<rounding::outward>(h, v.s, o);
      check_frame(f);
      CHECK(f.totals.hits > 200);
    });
  }
}

TEST_CASE(drop_cusp::id, "[stability]") {
  CHECK(asserted_here<drop_cusp>(__FILE__));
  const surfaces::drop h;
  CHECK_FALSE(surface_normal(h, drop_cusp::cusp()));
  // The first root held, proven or at the tolerance, and a finite unit
  // normal wherever there is one.
  const auto first_root_with_normal = [&](const auto& p) {
    const double first = *p.first_root();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(holds(r.root->enclosure, first));
      CHECK((r.root->status == root_status::verified || r.root->status == root_status::tolerance));
      const auto normal = surface_normal(h, p.at(r.root->t));
      if (normal) {
        CHECK(std::isfinite(normal->z));
        CHECK(std::abs(glm::length(*normal) - 1) < 1e-12);
      }
    });
  };
  SECTION("through the tip below the cusp") { first_root_with_normal(drop_cusp::tip()); }
  SECTION("down the axis: a triple root at the cusp") {
    first_root_with_normal(drop_cusp::into_cusp());
  }
  SECTION("views of the cusp from above and the paper's") {
    const view above = drop_cusp::above(), paper = drop_cusp::paper();
    const double tolerance = render_options{}.tolerance * above.s.bounds.diagonal();
    const double cusp_depth = *drop_cusp::into_cusp().first_root();
    const std::size_t centre =
        std::size_t(above.size / 2) * std::size_t(above.size) + std::size_t(above.size / 2);
    for_each_render(options_for(above), [&](const render_options& o) {
      const frame f = render<rounding::outward>(h, above.s, o);
      check_frame(f);
      CHECK(f.status[centre] != pixel_status::miss);
      CHECK(std::abs(f.depth[centre] - cusp_depth) <= tolerance);
    });
    for_each_render(options_for(paper), [&](const render_options& o) {
      check_frame(render<rounding::outward>(h, paper.s, o));
    });
  }
}

TEST_CASE(camera_inside::id, "[stability]") {
  CHECK(asserted_here<camera_inside>(__FILE__));
  // From inside f(0) < 0: the first root is the exit, a simple root, so
  // every pixel is a verified hit at the quadratic's larger root (1 from the
  // centre), in either ray domain.
  for (const glm::dvec3& eye : camera_inside::eyes())
    for (const ray_domain domain : camera_inside::domains) {
      const view v = camera_inside::from(eye);
      const double tolerance = render_options{}.tolerance * v.s.bounds.diagonal();
      const image_plane plane(v.s.view, v.size, v.size);
      INFO("eye (" << eye.x << ", " << eye.y << ", " << eye.z << "), "
                   << (domain == ray_domain::box ? "box" : "far plane"));
      render_options at = options_for(v);
      at.domain = domain;
      for_each_render(at, [&](const render_options& o) {
        const frame f = render<rounding::outward>(surfaces::sphere{}, v.s, o);
        check_frame(f);
        CHECK(f.totals.status_counts[int(pixel_status::verified)] == f.totals.pixels);
        CHECK(f.totals.singular_normals == 0);
        std::size_t off = 0;
        for (int j = 0; j < o.height; ++j)
          for (int i = 0; i < o.width; ++i) {
            const double exit = sphere_hits(eye, plane.direction(i, j))->second;
            const double depth = f.depth[std::size_t(j) * std::size_t(o.width) + std::size_t(i)];
            if (!(std::abs(depth - exit) <= tolerance + 1e-6)) ++off;
          }
        CHECK(off == 0);
      });
    }
  // And one ray by hand.
  const auto p = camera_inside::up_from_centre();
  for_each_search(p, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto r = first_root<X>(p.f(), p.a, p.b, o);
    REQUIRE(r.root);
    INFO(show(*r.root));
    CHECK(r.root->status == root_status::verified);
    CHECK(holds(r.root->enclosure, *p.first_root()));
  });
}

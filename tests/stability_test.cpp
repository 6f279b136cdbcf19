// Where root finding gets hard: one TEST_CASE per row of docs/stability.md
// (bench/stability.cpp writes it and links each row here by the name's id).
// Each case asserts, for every arithmetic (IA, AA, reduced AA), every method
// and, for AA, narrowing on and off, what the search must find and what it
// may claim: a double root or a near miss is never "verified", no first root
// is lost to a close second one, to overflow or to a partial domain, a
// singular point gives a finite colour (and a flag) but never a NaN, and
// outward rounding is right wherever it disagrees with rounding "none".
// Reference values come from closed forms (or, once, a long double search).
#include "catch.hpp"

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using namespace rangecast;

namespace {

template <class X>
struct type_tag {
  using type = X;
};

constexpr root_method methods[] = {root_method::pure, root_method::hybrid_bisection,
                                   root_method::hybrid_brent, root_method::hybrid_newton};

/// Calls run(type_tag<X>{}, options) for IA, AA and reduced AA, every method
/// and, for the affine types, narrowing on and off (AA and AA').
template <class Run>
void for_each_search(double tolerance, Run&& run,
                     std::size_t max_evaluations = root_options{}.max_evaluations) {
  const auto with = [&](auto tag, const char* arith) {
    using X = typename decltype(tag)::type;
    for (const root_method m : methods)
      for (const bool narrowing : {true, false}) {
        if (!affine_form<X> && !narrowing) continue;
        root_options o;
        o.tolerance = tolerance;
        o.method = m;
        o.narrowing = narrowing;
        o.max_evaluations = max_evaluations;
        INFO(arith << (narrowing ? "" : "'") << ' ' << to_string(m) << ", tolerance " << tolerance);
        run(tag, o);
      }
  };
  with(type_tag<interval<double>>{}, "ia");
  with(type_tag<affine<double, 16>>{}, "aa");
  with(type_tag<reduced_affine<double>>{}, "raa");
}

/// The same for render(): every arithmetic, method and narrowing on top of base.
template <class Run>
void for_each_render(const render_options& base, Run&& run) {
  for (const arithmetic a : {arithmetic::ia, arithmetic::aa, arithmetic::raa})
    for (const root_method m : methods)
      for (const bool narrowing : {true, false}) {
        if (a == arithmetic::ia && !narrowing) continue;
        render_options o = base;
        o.arith = a;
        o.method = m;
        o.narrowing = narrowing;
        INFO(to_string(a) << (narrowing ? "" : "'") << ' ' << to_string(m));
        run(o);
      }
}

/// f(t) = h(eye + t dir), as cast_ray builds it, for all_roots.
template <class H>
auto along(const H& h, const glm::dvec3& eye, const glm::dvec3& dir) {
  return [h, eye, dir](const auto& t) {
    return h(eye.x + t * dir.x, eye.y + t * dir.y, eye.z + t * dir.z);
  };
}

bool holds(const interval<double>& e, double v, double slack = 0) {
  return e.lower() - slack <= v && v <= e.upper() + slack;
}

double ulp(double v) { return std::nextafter(std::abs(v), INFINITY) - std::abs(v); }

std::string show(const root_estimate<double>& r) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "t = %.17g, enclosure [%.17g, %.17g], %s%s", r.t,
                r.enclosure.lower(), r.enclosure.upper(), to_string(r.status),
                r.unique ? ", unique" : "");
  return buffer;
}

bool is_finite(const glm::vec3& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

/// What every frame must satisfy: colours finite and in [0, 1] (a singular
/// normal falls back, never to NaN), finite depth exactly on hits, the flag
/// only on hits, totals that add up, no pixel out of budget (unless allowed).
void check_frame(const frame& f, bool budget_allowed = false) {
  std::size_t bad_color = 0, bad_depth = 0, bad_flag = 0, flagged = 0, budget = 0;
  for (std::size_t k = 0; k < f.color.size(); ++k) {
    const glm::vec3 c = f.color[k];
    if (!is_finite(c) || glm::any(glm::lessThan(c, glm::vec3(0))) ||
        glm::any(glm::greaterThan(c, glm::vec3(1))))
      ++bad_color;
    const bool hit = f.status[k] != pixel_status::miss;
    if (hit != std::isfinite(f.depth[k])) ++bad_depth;
    if (f.singular[k] && !hit) ++bad_flag;
    flagged += f.singular[k];
    budget += f.status[k] == pixel_status::budget;
  }
  CHECK(bad_color == 0);
  CHECK(bad_depth == 0);
  CHECK(bad_flag == 0);
  if (!budget_allowed) CHECK(budget == 0);
  CHECK(f.totals.singular_normals == flagged);
}

// ---- closed forms ----

/// The roots in x, ascending, of the double torus on the line (x, y, z):
/// q = 4x^2(1 - x^2) - y^2 = +-s with s^2 = 1/4 - z^2, so
/// x^2 = (1 +- sqrt(1 - y^2 -+ s)) / 2. In long double.
std::vector<double> double_torus_roots(double y, double z) {
  std::vector<long double> xs;
  const long double s2 = 0.25L - (long double)z * z;
  if (s2 < 0) return {};
  const long double s = std::sqrt(s2);
  for (const long double c : {(long double)y * y - s, (long double)y * y + s}) {
    if (1 - c < 0) continue;
    for (const long double sign : {1.0L, -1.0L}) {
      const long double x2 = (1 + sign * std::sqrt(1 - c)) / 2;
      if (x2 < 0) continue;
      xs.push_back(std::sqrt(x2));
      xs.push_back(-std::sqrt(x2));
    }
  }
  std::sort(xs.begin(), xs.end());
  return std::vector<double>(xs.begin(), xs.end());
}

/// The unit sphere's hits along eye + t dir, |dir| = 1: t^2 + 2bt + c = 0.
std::optional<std::pair<double, double>> sphere_hits(const glm::dvec3& eye, const glm::dvec3& dir) {
  const long double b = glm::dot(eye, dir), c = glm::dot(eye, eye) - 1.0;
  const long double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return std::pair{double(-b - std::sqrt(disc)), double(-b + std::sqrt(disc))};
}

/// A unit direction tilted off every axis and a unit normal to it, so that
/// all three coordinates vary along the ray (IA's dependency problem).
const glm::dvec3 tilted = glm::normalize(glm::dvec3(1.0, 0.3, 0.2));
const glm::dvec3 across = glm::normalize(glm::cross(tilted, glm::dvec3(0.0, 0.0, 1.0)));

} // namespace

// ---- tangent rays and near misses ----

TEST_CASE("tangent-sphere: a ray touching the unit sphere is found, never verified",
          "[stability][tangent-sphere]") {
  // eye + t dir touches the sphere at (0, 0, 1) for t = 21/8: with dyadic data
  // |eye + t dir|^2 - 1 = 25 (t - 21/8)^2 exactly, so f >= 0 on the whole ray:
  // a double root and nowhere a sign change. Any "verified" would be false.
  const glm::dvec3 eye(-7.875, -10.5, 1.0), dir(3.0, 4.0, 0.0);
  const double t_star = 2.625, tolerance = 1e-6;
  const auto f = along(surfaces::sphere{}, eye, dir);
  for_each_search(tolerance, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto r = cast_ray<X>(surfaces::sphere{}, eye, dir, 0.0, 6.1, o);
    REQUIRE(r.root);
    INFO(show(*r.root));
    CHECK(r.root->status == root_status::tolerance);
    CHECK_FALSE(r.root->unique);
    CHECK(holds(r.root->enclosure, t_star));
    CHECK(width(r.root->enclosure) < tolerance);
    // The pieces on either side of t* touch: one root, not two.
    const auto all = all_roots<X>(f, 0.0, 6.1, o);
    REQUIRE(all.roots.size() == 1);
    CHECK(all.roots[0].status == root_status::tolerance);
    CHECK(holds(all.roots[0].enclosure, t_star));
  });
}

TEST_CASE("near-miss: rays closer than the tolerance that miss are never verified",
          "[stability][near-miss]") {
  // Tilted rays at distance 1 + d from the centre, closest at t = 2.7, where
  // f = (1 + d)^2 - 1 ~ 2d > 0: no root. IA's x^2 + y^2 + z^2 over a piece of
  // width w overestimates by O(w), so for 2d below that it cannot exclude the
  // piece at 2.7 (nor is f monotone there): a tolerance root, never verified.
  // AA's overestimate is O(w^2) and narrowing shrinks w: AA excludes them all.
  const double tolerance = 1e-6;
  for (const double d : {1e-7, 1e-9, 1e-12}) {
    INFO("distance 1 + " << d);
    const glm::dvec3 eye = (1 + d) * across - 2.7 * tilted;
    for_each_search(tolerance, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = cast_ray<X>(surfaces::sphere{}, eye, tilted, 0.0, 6.0, o);
      if constexpr (affine_form<X>) {
        CHECK_FALSE(r.root);
      } else {
        REQUIRE(r.root);
        INFO(show(*r.root));
        CHECK(r.root->status == root_status::tolerance);
        CHECK_FALSE(r.root->unique);
        CHECK(holds(r.root->enclosure, 2.7, 1e-12));
      }
    });
  }
  // Farther than f's overestimate: every configuration proves the miss.
  const glm::dvec3 eye = (1 + 1e-5) * across - 2.7 * tilted;
  for_each_search(tolerance, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    CHECK_FALSE(cast_ray<X>(surfaces::sphere{}, eye, tilted, 0.0, 6.0, o).root);
  });
}

// ---- close roots ----

TEST_CASE("close-roots: of two roots closer than the tolerance the nearer is reported",
          "[stability][close-roots]") {
  // A thin shell: spheres of radius 1 and 1 + gap, gap < tolerance. A ray
  // crosses the outer one first, then, gap / cos later, the inner one.
  const double tolerance = 1e-6;
  for (const double gap : {1e-7, 1e-9})
    for (const double offset : {0.0, 0.6}) {
      const double outer2 = (1 + gap) * (1 + gap);
      const auto shell = [outer2](const auto& x, const auto& y, const auto& z) {
        const auto r2 = sqr(x) + sqr(y) + sqr(z);
        return (r2 - 1.0) * (r2 - outer2);
      };
      const glm::dvec3 eye = offset * across - 2.7 * tilted;
      const double first = 2.7 - std::sqrt(outer2 - offset * offset);
      const double second = 2.7 - std::sqrt(1 - offset * offset);
      INFO("gap " << gap << ", offset " << offset << ": roots " << first << ", " << second);
      for_each_search(tolerance, [&](auto tag, const root_options& o) {
        using X = typename decltype(tag)::type;
        const auto r = cast_ray<X>(shell, eye, tilted, 0.0, 6.0, o);
        REQUIRE(r.root);
        INFO(show(*r.root));
        CHECK(holds(r.root->enclosure, first, 1e-12));
        CHECK(std::abs(r.root->t - first) <= tolerance);
        CHECK(r.root->status != root_status::budget);
        // A sign change proves an odd number of roots: never both.
        if (r.root->status == root_status::verified) CHECK_FALSE(holds(r.root->enclosure, second));
      });
    }
}

TEST_CASE("double-torus-edge-on: the first hit is the nearer surface",
          "[stability][double-torus-edge-on]") {
  // Rays along x from the box face x = -1.1 at height z, seen edge-on. Near
  // the top of the tube (z -> 1/2) the entry and exit around x = -1 close up
  // to s/4, s = sqrt(1/4 - z^2): 2.5e-7 at z = 1/2 - 1e-12, below the
  // tolerance. The factored form gets the first of the two; the expanded one
  // (Double torus+) loses much to the dependency problem (terms up to 32 x^6
  // cancel to about 1e-12), so it may stop on a piece just before the
  // surface, but never past it: every piece before is proven empty.
  const double tolerance = 1e-6, slack = 1e-12;
  for (const double y : {0.0, 0.3})
    for (const double z : {0.45, 0.4999999, 0.5 - 1e-12}) {
      const std::vector<double> xs = double_torus_roots(y, z);
      REQUIRE(xs.size() >= 2);
      const double first = xs[0] + 1.1, second = xs[1] + 1.1;
      const glm::dvec3 eye(-1.1, y, z), dir(1.0, 0.0, 0.0);
      INFO("y = " << y << ", z = " << z << ": roots at t = " << first << ", " << second);
      for_each_search(tolerance, [&](auto tag, const root_options& o) {
        using X = typename decltype(tag)::type;
        {
          const auto r = cast_ray<X>(surfaces::double_torus{}, eye, dir, 0.0, 2.2, o);
          REQUIRE(r.root);
          INFO("double torus: " << show(*r.root));
          CHECK(holds(r.root->enclosure, first, slack));
          CHECK(std::abs(r.root->t - first) <= tolerance + slack);
          if (r.root->status == root_status::verified)
            CHECK_FALSE(holds(r.root->enclosure, second));
        }
        {
          const auto r = cast_ray<X>(surfaces::double_torus_plus{}, eye, dir, 0.0, 2.2, o);
          REQUIRE(r.root);
          INFO("double torus+: " << show(*r.root));
          CHECK(r.root->enclosure.lower() <= first + slack);
          CHECK(r.root->t >= first - 8 * tolerance);
          CHECK(r.root->status != root_status::budget);
          if (r.root->status == root_status::verified)
            CHECK(holds(r.root->enclosure, first, slack));
        }
      });
    }
  // Just over the tube the factored form is excluded outright; the expanded
  // one may keep a piece, but no sign change exists to verify.
  for (const double z : {0.5 + 1e-9, 0.52}) {
    INFO("z = " << z << ": no root");
    const glm::dvec3 eye(-1.1, 0.0, z), dir(1.0, 0.0, 0.0);
    for_each_search(tolerance, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = cast_ray<X>(surfaces::double_torus{}, eye, dir, 0.0, 2.2, o);
      if (z > 0.51) CHECK_FALSE(r.root);
      if (r.root) CHECK(r.root->status != root_status::verified);
      const auto e = cast_ray<X>(surfaces::double_torus_plus{}, eye, dir, 0.0, 2.2, o);
      if (e.root) CHECK(e.root->status != root_status::verified);
    });
  }
}

// ---- singular points and lines ----

TEST_CASE("steiner-singular: axes in the zero set give flagged pixels and finite normals",
          "[stability][steiner-singular]") {
  const surfaces::steiner h;
  SECTION("a stub of the x axis is a double root with zero gradient") {
    // Across the axis at x = 0.7, outside the body (|x| <= 1/2): h = 0.49 y^2.
    const glm::dvec3 eye(0.7, -1.9, 0.0), dir(0.0, 1.0, 0.0);
    for_each_search(1e-6, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = cast_ray<X>(h, eye, dir, 0.0, 3.7, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::tolerance);
      CHECK(holds(r.root->enclosure, 1.9, 1e-15));
      // 1e-3 beside the stub h >= d^4 / 0.49 (about 1e-12): excluded all the same.
      CHECK_FALSE(cast_ray<X>(h, eye + glm::dvec3(0, 0, 1e-3), dir, 0.0, 3.7, o).root);
    });
    CHECK_FALSE(surface_normal(h, glm::dvec3(0.7, 0.0, 0.0)));
    CHECK_FALSE(surface_normal(h, glm::dvec3(0.0)));
    CHECK(surface_normal(h, glm::dvec3(0.7, 1e-9, 0.0)));
  }
  SECTION("looking down the x axis: the centre ray runs inside the zero set") {
    // Eye on the x axis, 49 x 49: the middle row's rays lie exactly in z = 0,
    // where h = x^2 y^2 >= 0, and first touch the y axis at x = 0; the middle
    // column's likewise the z axis. The centre ray runs along the x axis, in
    // the zero set from the box face x = 0.8 on: its hit has zero gradient.
    scene s = surfaces::steiner::view();
    s.view = camera{{2.5, 0.0, 0.0}, glm::dvec3(0.0), {0.0, 0.0, 1.0}, 34.0};
    render_options base;
    base.width = base.height = 49;
    base.threads = 2;
    const double tolerance = base.tolerance * s.bounds.diagonal();
    const image_plane plane(s.view, base.width, base.height);
    const int middle = 24;
    for_each_render(base, [&](const render_options& o) {
      const frame f = render(h, s, o);
      check_frame(f);
      const std::size_t centre = std::size_t(middle) * 49 + middle;
      CHECK(f.status[centre] == pixel_status::tolerance);
      CHECK(f.singular[centre] == 1);
      CHECK(std::abs(f.depth[centre] - 1.7) <= tolerance);
      std::size_t wrong = 0;
      for (int k = 0; k < 49; ++k) {
        if (k == middle) continue;
        for (const auto& [i, j] : {std::pair{k, middle}, std::pair{middle, k}}) {
          const std::size_t p = std::size_t(j) * 49 + std::size_t(i);
          const double t_star = 2.5 / std::abs(plane.direction(i, j).x);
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
    render_options base;
    base.width = base.height = 48;
    base.threads = 2;
    for_each_render(base, [&](const render_options& o) {
      const frame f = render(h, surfaces::steiner::view(), o);
      check_frame(f);
      CHECK(f.totals.hits > 200);
    });
  }
}

TEST_CASE("drop-cusp: the cusp at z = 1 has a finite normal or a flag, never NaN",
          "[stability][drop-cusp]") {
  const surfaces::drop h;
  // At the cusp (0, 0, 1) the gradient (8x, 8y, (1 - z)^2 (2 + 4z)) vanishes.
  CHECK_FALSE(surface_normal(h, glm::dvec3(0.0, 0.0, 1.0)));
  SECTION("down the axis: a triple root at the cusp") {
    // From (0, 0, 3) downwards f = -(4 - t)(t - 2)^3: a sign change at t = 2.
    const glm::dvec3 eye(0.0, 0.0, 3.0), dir(0.0, 0.0, -1.0);
    const double tolerance = 1e-4 * surfaces::drop::view().bounds.diagonal();
    for_each_search(tolerance, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = cast_ray<X>(h, eye, dir, 0.0, 5.0, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(holds(r.root->enclosure, 2.0));
      CHECK((r.root->status == root_status::verified || r.root->status == root_status::tolerance));
      const auto normal = surface_normal(h, eye + r.root->t * dir);
      if (normal) {
        CHECK(std::isfinite(normal->z));
        CHECK(std::abs(glm::length(*normal) - 1) < 1e-12);
      }
    });
  }
  SECTION("views of the cusp from above and the paper's") {
    scene above = surfaces::drop::view();
    above.view = camera{{0.0, 0.0, 3.0}, glm::dvec3(0.0), {0.0, 1.0, 0.0}, 30.0};
    render_options base;
    base.width = base.height = 49;
    base.threads = 2;
    const double tolerance = base.tolerance * above.bounds.diagonal();
    for_each_render(base, [&](const render_options& o) {
      const frame f = render(h, above, o);
      check_frame(f);
      const std::size_t centre = 24 * 49 + 24;
      CHECK(f.status[centre] != pixel_status::miss);
      CHECK(std::abs(f.depth[centre] - 2.0) <= tolerance);
      check_frame(render(h, surfaces::drop::view(), o));
    });
  }
}

// ---- cancellation ----

namespace {

/// The first root of h along eye + t dir in [t0, t1], in long double: the
/// first sign change on a fine grid, bisected. Independent of rangecast.
template <class H>
double reference_first_root(const H& h, const glm::dvec3& eye, const glm::dvec3& dir, double t0,
                            double t1) {
  const auto f = [&](long double t) {
    return h((long double)eye.x + t * dir.x, (long double)eye.y + t * dir.y,
             (long double)eye.z + t * dir.z);
  };
  constexpr int samples = 20000;
  long double a = t0, fa = f(a);
  for (int i = 1; i <= samples; ++i) {
    const long double b = t0 + (t1 - t0) * (long double)i / samples, fb = f(b);
    if ((fa > 0) != (fb > 0)) {
      long double lo = a, hi = b;
      for (int k = 0; k < 80; ++k) {
        const long double m = (lo + hi) / 2;
        ((f(m) > 0) == (fa > 0) ? lo : hi) = m;
      }
      return double(lo);
    }
    a = b, fa = fb;
  }
  return INFINITY;
}

const auto drop_ld = [](long double x, long double y, long double z) {
  return 4 * (x * x + y * y) - (1 + z) * (1 - z) * (1 - z) * (1 - z);
};
const auto double_torus_ld = [](long double x, long double y, long double z) {
  const long double q = 4 * x * x * (1 - x * x) - y * y;
  return q * q + z * z - 0.25L;
};

/// How the frames of one configuration under rounding outward and none differ.
struct rounding_difference {
  std::size_t differ = 0;          ///< status or depth not the same
  std::size_t only_none_hits = 0;  ///< none hits where outward misses
  std::size_t outward_behind = 0;  ///< outward's hit farther than none's
  std::size_t none_lost_first = 0; ///< none misses or hits past the reference first root
  std::size_t outward_wrong = 0;   ///< outward verified off the reference first root
  std::size_t signs_lost = 0;      ///< same depth, outward tolerance, none verified
};

template <class H, class Reference>
rounding_difference compare_roundings(const H& h, const Reference& reference, const scene& s,
                                      render_options o) {
  o.rounding = rounding_mode::outward;
  const frame out = render(h, s, o);
  o.rounding = rounding_mode::none;
  const frame none = render(h, s, o);
  // IA's pure search of Double torus+ at 1e-13 runs out of budget on a few pixels.
  check_frame(out, true);
  check_frame(none, true);
  const double tolerance = o.tolerance * s.bounds.diagonal();
  const image_plane plane(s.view, o.width, o.height);
  rounding_difference d;
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(o.width) + std::size_t(i);
      // Depths within the tolerance are the same hit: rounding moves the last digits.
      const bool same_depth =
          out.depth[k] == none.depth[k] || std::abs(out.depth[k] - none.depth[k]) <= tolerance;
      if (out.status[k] == none.status[k] && same_depth) continue;
      ++d.differ;
      const bool out_hit = out.status[k] != pixel_status::miss;
      const bool none_hit = none.status[k] != pixel_status::miss;
      const double slack = tolerance + 4 * ulp(out.depth[k]);
      if (none_hit && !out_hit) ++d.only_none_hits;
      if (none_hit && out_hit && out.depth[k] > none.depth[k] + slack) ++d.outward_behind;
      if (same_depth && out.status[k] == pixel_status::tolerance &&
          none.status[k] == pixel_status::verified)
        ++d.signs_lost;
      if (out.status[k] == pixel_status::verified && (!none_hit || none.depth[k] > out.depth[k])) {
        const glm::dvec3 dir = plane.direction(i, j);
        const auto span = clip(s.bounds, s.view.eye, dir);
        REQUIRE(span);
        const double truth =
            reference_first_root(reference, s.view.eye, dir, span->first, span->second);
        if (std::abs(out.depth[k] - truth) > slack) ++d.outward_wrong;
        if (!none_hit || none.depth[k] > truth + slack) ++d.none_lost_first;
      }
    }
  return d;
}

} // namespace

TEST_CASE("cancellation: Drop+ and Double torus+ under rounding none and outward",
          "[stability][cancellation]") {
  // The expanded equations sum terms far larger than their result near the
  // surface (Double torus+: 16x^4 - 32x^6 + 16x^8 ~ 0 at x ~ 1), so each
  // evaluation carries a rounding error of ~1e-15 that the factored forms
  // lack. At the default tolerance (1e-4 of the diagonal) the last pieces'
  // f values dwarf it and both roundings give the same frames. At 1e-13 the
  // last pieces are ~3e-13 wide and f changes by less than that error across
  // one: outward rounding then loses the ends' signs (tolerance where none
  // claims verified, same depth), and under none the unrounded inclusions,
  // narrowed by AA to a sliver, miss the root: none loses first hits, which
  // outward keeps. Hybrid methods stop splitting at monotone pieces, far
  // above the rounding error, and agree. Outward is never the one that errs.
  render_options base;
  base.width = base.height = 48;
  base.threads = 2;
  std::size_t lost_by_none = 0, signs_lost = 0;
  const auto run = [&](const char* name, const auto& h, const auto& reference, const scene& s) {
    for (const double relative : {1e-4, 1e-13}) {
      render_options at = base;
      at.tolerance = relative;
      for_each_render(at, [&](const render_options& o) {
        INFO(name << ", tolerance " << relative);
        const rounding_difference d = compare_roundings(h, reference, s, o);
        INFO("differ " << d.differ << ", signs lost " << d.signs_lost << ", none lost first "
                       << d.none_lost_first);
        CHECK(d.only_none_hits == 0);
        CHECK(d.outward_behind == 0);
        CHECK(d.outward_wrong == 0);
        if (relative > 1e-6 || o.method != root_method::pure) {
          CHECK(d.differ <= std::size_t(o.width * o.height / 100));
          CHECK(d.none_lost_first == 0);
        }
        if (relative < 1e-6) {
          lost_by_none += d.none_lost_first;
          signs_lost += d.signs_lost;
        }
      });
    }
  };
  run("Drop+", surfaces::drop_plus{}, drop_ld, surfaces::drop_plus::view());
  run("Double torus+", surfaces::double_torus_plus{}, double_torus_ld,
      surfaces::double_torus_plus::view());
  // The effect is there to be seen, not an artefact of a lax comparison.
  CHECK(lost_by_none > 0);
  CHECK(signs_lost > 0);
}

// ---- overflow and partial domains ----

TEST_CASE("overflow-far-plane: huge far planes overflow high powers, no root is lost",
          "[stability][overflow-far-plane]") {
  const double tolerance = 1e-9;
  SECTION("(t - 1)^16 - 1e-32 on [0, 1e300]: roots 0.99 and 1.01") {
    // (t - 1)^16 overflows for t > 1e19: those pieces are entire, not empty.
    const auto f = [](const auto& t) { return pow(t - 1.0, 16) - 1e-32; };
    for_each_search(tolerance, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(f, 0.0, 1e300, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::verified);
      CHECK(holds(r.root->enclosure, 0.99, 1e-15));
      CHECK(std::abs(r.root->t - 0.99) <= tolerance);
      const auto all = all_roots<X>(f, 0.0, 1e300, o);
      REQUIRE(all.roots.size() == 2);
      CHECK(holds(all.roots[1].enclosure, 1.01, 1e-15));
    });
  }
  SECTION("out of budget on [0, 1e300]: the rest is reported, never no root") {
    const auto f = [](const auto& t) { return pow(t - 1.0, 16) - 1e-32; };
    for_each_search(
        tolerance,
        [&](auto tag, const root_options& o) {
          using X = typename decltype(tag)::type;
          const auto r = first_root<X>(f, 0.0, 1e300, o);
          REQUIRE(r.root);
          INFO(show(*r.root));
          CHECK(r.root->status == root_status::budget);
          CHECK(holds(r.root->enclosure, 0.99));
        },
        200);
  }
  SECTION("inf - inf is NaN: (t - 2)(t^200 - t^200 + 1) keeps its root") {
    // t^200 - t^200 spans +-t^200 in IA (and AA, whose error terms do not
    // cancel): no piece near 2 is ever excluded, so the budget ends the search;
    // its enclosure must still hold the root.
    const auto f = [](const auto& t) { return (t - 2.0) * (pow(t, 200) - pow(t, 200) + 1.0); };
    for_each_search(
        tolerance,
        [&](auto tag, const root_options& o) {
          using X = typename decltype(tag)::type;
          const auto r = first_root<X>(f, 0.0, 1e10, o);
          REQUIRE(r.root);
          INFO(show(*r.root));
          CHECK(holds(r.root->enclosure, 2.0));
          CHECK(r.root->status != root_status::verified);
        },
        4000);
  }
  SECTION("rays with far planes 1e200 and 1e300") {
    const glm::dvec3 eye(-3.0, 0.2, 0.1), dir = glm::normalize(glm::dvec3(1.0, 0.05, -0.02));
    const double sphere_first = sphere_hits(eye, dir)->first;
    // Along x at (y, z) = (0.1, 0.05) the double torus's first root, from the quartic.
    const glm::dvec3 eye_x(-3.0, 0.1, 0.05), dir_x(1.0, 0.0, 0.0);
    const double torus_first = double_torus_roots(0.1, 0.05).front() + 3.0;
    for (const double far : {1e200, 1e300}) {
      INFO("far plane " << far);
      for_each_search(1e-6, [&](auto tag, const root_options& o) {
        using X = typename decltype(tag)::type;
        const auto a = cast_ray<X>(surfaces::sphere{}, eye, dir, 0.0, far, o);
        REQUIRE(a.root);
        INFO("sphere: " << show(*a.root));
        CHECK(a.root->status == root_status::verified);
        CHECK(holds(a.root->enclosure, sphere_first, 1e-12));
        const auto b = cast_ray<X>(surfaces::double_torus_plus{}, eye_x, dir_x, 0.0, far, o);
        REQUIRE(b.root);
        INFO("double torus+: " << show(*b.root));
        CHECK(b.root->status == root_status::verified);
        CHECK(holds(b.root->enclosure, torus_first, 1e-12));
      });
    }
  }
}

TEST_CASE("nan-domain: sqrt and log of negative parts keep their roots, claim no others",
          "[stability][nan-domain]") {
  // Where sqrt or log has no real value the inclusions take the real part
  // (or entire, for AA's log near 0): partly undefined pieces are kept and
  // split, and an end without a value has no sign, so no sign change is
  // claimed there.
  const double tolerance = 1e-9;
  for_each_search(tolerance, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto simple = [&](const char* name, const auto& f, double a, double b, double root) {
      INFO(name);
      const auto r = first_root<X>(f, a, b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::verified);
      CHECK(holds(r.root->enclosure, root, 1e-15));
      CHECK(std::abs(r.root->t - root) <= tolerance);
      // The undefined part holds no root, verified or not.
      const auto all = all_roots<X>(f, a, b, o);
      CHECK(all.roots.size() == 1);
    };
    simple(
        "sqrt(t - 2) - 1 on [0, 5]", [](const auto& t) { return sqrt(t - 2.0) - 1.0; }, 0.0, 5.0,
        3.0);
    simple(
        "log(t) - 1 on [-1, 5]", [](const auto& t) { return log(t) - 1.0; }, -1.0, 5.0,
        std::numbers::e);
    simple(
        "log(t) + 10 on [-1, 5]", [](const auto& t) { return log(t) + 10.0; }, -1.0, 5.0,
        std::exp(-10.0));
    simple(
        "log(t - 2) on [0, 5]", [](const auto& t) { return log(t - 2.0); }, 0.0, 5.0, 3.0);
    {
      // A root where the domain ends: f(2) = 0, no value beyond, no sign change.
      INFO("sqrt(2 - t) on [0, 5]");
      const auto r = first_root<X>([](const auto& t) { return sqrt(2.0 - t); }, 0.0, 5.0, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::tolerance);
      CHECK(holds(r.root->enclosure, 2.0));
    }
    {
      INFO("sqrt(t - 2) + 1 on [0, 5]: positive wherever defined");
      CHECK_FALSE(
          first_root<X>([](const auto& t) { return sqrt(t - 2.0) + 1.0; }, 0.0, 5.0, o).root);
    }
    {
      // -1e-9 wherever defined, but s - s with s = sqrt(t - 2) spans +-s in
      // every arithmetic: unknown pieces are kept, and none is verified.
      INFO("sqrt(t - 2) - sqrt(t - 2) - 1e-9 on [0, 5]");
      const auto f = [](const auto& t) { return sqrt(t - 2.0) - sqrt(t - 2.0) - 1e-9; };
      const auto r = first_root<X>(f, 0.0, 5.0, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->status == root_status::tolerance);
      CHECK(r.root->enclosure.lower() <= 2.0);
      for (const auto& each : all_roots<X>(f, 0.0, 5.0, o).roots)
        CHECK(each.status != root_status::verified);
    }
  });
}

TEST_CASE("pole: a sign change across a pole is not a verified root", "[stability][pole]") {
  // 1/(t - 1) has no root, but its ends' signs differ around the pole. The
  // inclusion of a piece around 1 is entire, so the piece is kept (it may
  // hold anything) and reported unproven: a sign change proves a root only
  // where a bounded inclusion rules a pole out.
  const auto f = [](const auto& t) { return 1.0 / (t - 1.0); };
  for_each_search(1e-9, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto r = first_root<X>(f, 0.0, 3.0, o);
    REQUIRE(r.root);
    INFO(show(*r.root));
    CHECK(r.root->status == root_status::tolerance);
    CHECK(holds(r.root->enclosure, 1.0));
    CHECK_FALSE(r.root->unique);
    const auto all = all_roots<X>(f, 0.0, 3.0, o);
    for (const auto& each : all.roots)
      CHECK(each.status != root_status::verified);
  });
}

// ---- degenerate settings ----

TEST_CASE("tolerance-zero: tolerance 0 or below the resolution ends at the resolution",
          "[stability][tolerance-zero]") {
  // 1e6 + 0.1 is a double c, and t - c is exact near c: the root is c itself.
  // The resolution at c is ulp(c) = 1.2e-10, above a tolerance of 1e-12.
  const double c = 1e6 + 0.1;
  for (const double tolerance : {0.0, 1e-12}) {
    for_each_search(tolerance, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      {
        const auto r = first_root<X>([c](const auto& t) { return t - c; }, 0.0, 2e6, o);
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
        const auto r = first_root<X>([c](const auto& t) { return sqr(t - c); }, 0.0, 2e6, o);
        REQUIRE(r.root);
        INFO("(t - c)^2: " << show(*r.root));
        CHECK(r.root->status == root_status::resolution);
        CHECK(holds(r.root->enclosure, c));
        CHECK(width(r.root->enclosure) <= 4 * ulp(c));
      }
      {
        const auto r = first_root<X>([](const auto& t) { return sqr(t) - 2.0; }, 0.0, 3.0, o);
        REQUIRE(r.root);
        INFO("t^2 - 2: " << show(*r.root));
        CHECK(
            (r.root->status == root_status::verified || r.root->status == root_status::resolution));
        CHECK(std::abs(r.root->t - std::numbers::sqrt2) <=
              tolerance + 2 * ulp(std::numbers::sqrt2));
      }
    });
  }
  SECTION("the tangent ray at tolerance 0: the double root is known to sqrt(eps) only") {
    // f = 25 (t - t*)^2 falls below its rounding error (~1e-15) within ~1e-8
    // of t*: pieces there cannot be excluded. Hybrids stop on the first such
    // piece at the resolution (before t*); pure bisection must split all of
    // them and ends on its budget, whose enclosure holds t*.
    const glm::dvec3 eye(-7.875, -10.5, 1.0), dir(3.0, 4.0, 0.0);
    const double t_star = 2.625;
    for_each_search(
        0.0,
        [&](auto tag, const root_options& o) {
          using X = typename decltype(tag)::type;
          const auto r = cast_ray<X>(surfaces::sphere{}, eye, dir, 0.0, 6.1, o);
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
        },
        4096);
  }
}

TEST_CASE("root-at-ends: roots exactly at t = 0 and at t = T are found",
          "[stability][root-at-ends]") {
  // f = 0 exactly at an end leaves no sign change to find, and interval
  // Newton cannot put the root strictly inside: status tolerance, not
  // verified, the enclosure touching the end.
  const double tolerance = 1e-9;
  struct end_case {
    const char* name;
    glm::dvec3 eye, dir;
    double far, root;
  };
  // Axis-aligned rays with exact data: the sphere is hit exactly at an end.
  const end_case rays[] = {
      {"from the surface, inwards: t = 0", {-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 3.0, 0.0},
      {"from the surface, outwards: t = 0", {1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 3.0, 0.0},
      {"far plane on the surface: t = T", {-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 2.0, 2.0},
  };
  for_each_search(tolerance, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto check_end = [&](const std::optional<root_estimate<double>>& r, double a, double b,
                               double end) {
      REQUIRE(r);
      INFO(show(*r));
      CHECK(r->status == root_status::tolerance);
      CHECK(holds(r->enclosure, end));
      CHECK(a <= r->enclosure.lower());
      CHECK(r->enclosure.upper() <= b);
      CHECK(std::abs(r->t - end) <= tolerance);
    };
    {
      INFO("t on [0, 1]");
      check_end(first_root<X>([](const auto& t) { return t; }, 0.0, 1.0, o).root, 0, 1, 0);
    }
    {
      INFO("t - 1 on [0, 1]");
      check_end(first_root<X>([](const auto& t) { return t - 1.0; }, 0.0, 1.0, o).root, 0, 1, 1);
    }
    for (const end_case& e : rays) {
      INFO(e.name);
      check_end(cast_ray<X>(surfaces::sphere{}, e.eye, e.dir, 0.0, e.far, o).root, 0, e.far,
                e.root);
    }
  });
}

TEST_CASE("camera-inside: from inside the sphere every pixel hits the exit",
          "[stability][camera-inside]") {
  // From inside f(0) < 0: the first root is the exit, a simple root, so
  // every pixel is a verified hit at the quadratic's larger root (1 from the
  // centre), in either ray domain.
  render_options base;
  base.width = base.height = 48;
  base.threads = 2;
  for (const glm::dvec3 eye : {glm::dvec3(0.0), glm::dvec3(0.3, -0.2, 0.1)})
    for (const ray_domain domain : {ray_domain::box, ray_domain::far_plane}) {
      scene s = surfaces::sphere::view();
      s.view = camera{eye, {1.0, 0.3, 0.2}, {0.0, 0.0, 1.0}, 60.0};
      const double tolerance = base.tolerance * s.bounds.diagonal();
      const image_plane plane(s.view, base.width, base.height);
      INFO("eye (" << eye.x << ", " << eye.y << ", " << eye.z << "), "
                   << (domain == ray_domain::box ? "box" : "far plane"));
      render_options at = base;
      at.domain = domain;
      for_each_render(at, [&](const render_options& o) {
        const frame f = render(surfaces::sphere{}, s, o);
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
  // And one ray by hand: from the centre straight up, the exit at t = 1.
  for_each_search(1e-9, [&](auto tag, const root_options& o) {
    using X = typename decltype(tag)::type;
    const auto r =
        cast_ray<X>(surfaces::sphere{}, glm::dvec3(0.0), glm::dvec3(0, 0, 1), 0.0, 2.3, o);
    REQUIRE(r.root);
    INFO(show(*r.root));
    CHECK(r.root->status == root_status::verified);
    CHECK(holds(r.root->enclosure, 1.0));
  });
}

// bench/stability/cases.hpp: the stability study's cases, defined once for
// the tests that assert them (tests/stability_*_test.cpp, one TEST_CASE per
// case, named by its id) and the report that shows them (bench/stability,
// docs/stability.md, one row per case, naming and linking that test).
//
// A case is a struct: its id, the test file whose TEST_CASE of that name
// asserts it, what it shows, and its problems, each a 1-D search f(t) on
// [a, b] with the tolerance and budget to search with and the zeros known
// from a closed form (or a long double solve); a ray problem's f is
// h(eye + t dir) through rangecast::along_ray. Some cases add whole views to
// render. headline() is the problem the report's table runs every method on;
// the test asserts every problem and view of the case.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "format.hpp"

namespace stability {

using namespace rangecast;

// ---- problems ----

/// A 1-D problem apart from its function: where and how to search, and the
/// known answer.
struct problem {
  std::string statement; ///< markdown: f and the domain, for the doc
  double a = 0, b = 0;
  /// Where f vanishes in [a, b], ascending: points, or a segment where f
  /// vanishes throughout. Empty: there is no root.
  std::vector<interval<double>> zeros;
  double tolerance = 1e-6;
  std::size_t max_evaluations = root_options{}.max_evaluations;

  std::optional<double> first_root() const {
    return zeros.empty() ? std::nullopt : std::optional<double>(zeros.front().lower());
  }

  /// The search's options: this tolerance and budget, the defaults otherwise.
  root_options options() const {
    root_options o;
    o.tolerance = tolerance;
    o.max_evaluations = max_evaluations;
    return o;
  }
};

/// A problem on a function f(t) given as such: a generic callable (double,
/// interval, affine, dual).
template <class F>
struct function_problem : problem {
  F function;

  const F& f() const { return function; }
};

/// A problem on the ray eye + t dir through the surface h = 0. It owns the
/// surface, which f() (an along_ray) refers to, so it can be copied freely.
template <class H>
struct ray_problem : problem {
  H surface;
  glm::dvec3 eye, dir;

  along_ray<H> f() const { return {surface, eye, dir}; }
  glm::dvec3 at(double t) const { return eye + t * dir; }
};

template <class F>
function_problem<F> on_function(F f, problem p) {
  return {std::move(p), std::move(f)};
}

template <class H>
ray_problem<H> on_ray(H h, glm::dvec3 eye, glm::dvec3 dir, problem p) {
  return {std::move(p), std::move(h), eye, dir};
}

/// A whole view to render: the scene and the image side.
struct view {
  scene s;
  int size;
};

// ---- closed forms ----

/// The roots in x, ascending, of the double torus on the line (x, y, z):
/// q = 4x^2(1 - x^2) - y^2 = +-s with s^2 = 1/4 - z^2, so
/// x^2 = (1 +- sqrt(1 - y^2 -+ s)) / 2. In long double.
inline std::vector<double> double_torus_roots(double y, double z) {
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
inline std::optional<std::pair<double, double>> sphere_hits(const glm::dvec3& eye,
                                                            const glm::dvec3& dir) {
  const long double b = glm::dot(eye, dir), c = glm::dot(eye, eye) - 1.0;
  const long double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return std::pair{double(-b - std::sqrt(disc)), double(-b + std::sqrt(disc))};
}

/// The points of ts in [a, b], as zeros.
inline std::vector<interval<double>> zeros_within(const std::vector<double>& ts, double a,
                                                  double b) {
  std::vector<interval<double>> zeros;
  for (const double t : ts)
    if (a <= t && t <= b) zeros.emplace_back(t);
  return zeros;
}

/// A unit direction tilted off every axis and a unit normal to it, so that
/// all three coordinates vary along the ray (IA's dependency problem).
inline const glm::dvec3 tilted = glm::normalize(glm::dvec3(1.0, 0.3, 0.2));
inline const glm::dvec3 across = glm::normalize(glm::cross(tilted, glm::dvec3(0.0, 0.0, 1.0)));

/// A thin spherical shell, radii 1 and 1 + gap: (r^2 - 1)(r^2 - (1 + gap)^2).
struct shell {
  double outer2; ///< (1 + gap)^2

  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto r2 = sqr(x) + sqr(y) + sqr(z);
    return (r2 - 1.0) * (r2 - outer2);
  }
};

// ---- tangent rays and near misses ----

struct tangent_sphere {
  static constexpr const char* id = "tangent-sphere";
  static constexpr const char* test_file = "tests/stability_rays_test.cpp";
  static constexpr const char* shows = "a ray touching the unit sphere is found, never verified";

  /// eye + t dir touches the sphere at (0, 0, 1) for t = 21/8: with dyadic
  /// data |eye + t dir|^2 - 1 = 25 (t - 21/8)^2 exactly, so f >= 0 on the
  /// whole ray, a double root and nowhere a sign change: any "verified"
  /// would be false.
  static ray_problem<surfaces::sphere> ray(double tolerance = 1e-6,
                                           std::size_t budget = root_options{}.max_evaluations) {
    return on_ray(surfaces::sphere{}, {-7.875, -10.5, 1.0}, {3.0, 4.0, 0.0},
                  {.statement =
                       "the ray (-7.875, -10.5, 1) + t (3, 4, 0) touches the unit sphere "
                       "at (0, 0, 1) for t = 2.625: f = 25 (t - 2.625)^2 exactly, a double "
                       "root with no sign change, on [0, 6.1]",
                   .a = 0,
                   .b = 6.1,
                   .zeros = {interval<double>(2.625)},
                   .tolerance = tolerance,
                   .max_evaluations = budget});
  }
  static auto headline() { return ray(); }
};

struct near_miss {
  static constexpr const char* id = "near-miss";
  static constexpr const char* test_file = "tests/stability_rays_test.cpp";
  static constexpr const char* shows =
      "rays closer than the tolerance that miss are never verified";

  /// Where the rays pass closest to the centre.
  static constexpr double closest = 2.7;
  /// Distances d outside the sphere, f = (1 + d)^2 - 1 ~ 2d > 0 at the
  /// closest point, that IA's inclusion of x^2 + y^2 + z^2 over a piece of
  /// the tolerance's width w overestimates (by O(w)), and AA's (O(w^2),
  /// narrowed) does not.
  static constexpr double unresolved[] = {1e-7, 1e-9, 1e-12};
  /// Farther than f's overestimate: every arithmetic proves the miss.
  static constexpr double resolved = 1e-5;

  /// The tilted ray passing 1 + d from the centre.
  static ray_problem<surfaces::sphere> ray(double d) {
    return on_ray(surfaces::sphere{}, (1 + d) * across - closest * tilted, tilted,
                  {.statement = strf("a ray tilted off every axis passes %g outside the unit "
                                     "sphere at t = %g (closest f = %.3g): no root on [0, 6]",
                                     d, closest, (1 + d) * (1 + d) - 1),
                   .a = 0,
                   .b = 6,
                   .zeros = {}});
  }
  /// The distance the report's table shows.
  static constexpr double shown = unresolved[1];
  static auto headline() { return ray(shown); }
};

// ---- close roots ----

struct close_roots {
  static constexpr const char* id = "close-roots";
  static constexpr const char* test_file = "tests/stability_rays_test.cpp";
  static constexpr const char* shows =
      "of two roots closer than the tolerance the nearer is reported";

  /// Shell gaps below the tolerance, and the rays' distances from the centre.
  static constexpr double gaps[] = {1e-7, 1e-9};
  static constexpr double offsets[] = {0.0, 0.6};

  /// The tilted ray at offset from the centre of the shell: it crosses the
  /// outer sphere first, then, gap / cos later, the inner one; out again
  /// through both.
  static ray_problem<shell> ray(double gap, double offset) {
    const double outer2 = (1 + gap) * (1 + gap);
    const double outer = std::sqrt(outer2 - offset * offset);
    const double inner = std::sqrt(1 - offset * offset);
    return on_ray(
        shell{outer2}, offset * across - 2.7 * tilted, tilted,
        {.statement = strf("a tilted ray %s the centre of the shell h = (r^2 - 1)(r^2 - (1 + "
                           "%g)^2): roots at t = %.9g and %.9g going in, %.9g and %.9g going out, "
                           "on [0, 6]",
                           offset == 0 ? "through" : strf("%g from", offset).c_str(), gap,
                           2.7 - outer, 2.7 - inner, 2.7 + inner, 2.7 + outer),
         .a = 0,
         .b = 6,
         .zeros = {interval<double>(2.7 - outer), interval<double>(2.7 - inner),
                   interval<double>(2.7 + inner), interval<double>(2.7 + outer)}});
  }
  static auto headline() { return ray(gaps[0], offsets[0]); }
};

struct double_torus_edge_on {
  static constexpr const char* id = "double-torus-edge-on";
  static constexpr const char* test_file = "tests/stability_rays_test.cpp";
  static constexpr const char* shows = "the first hit is the nearer surface";

  /// Rays along x from the box face x = -1.1 at height z. Near the top of
  /// the tube (z -> 1/2) the entry and exit around x = -1 close up to s/4,
  /// s = sqrt(1/4 - z^2): 2.5e-7 at z = 1/2 - 1e-12, below the tolerance.
  static constexpr double ys[] = {0.0, 0.3};
  static constexpr double zs[] = {0.45, 0.4999999, 0.5 - 1e-12};
  /// Just over the tube: no root.
  static constexpr double over[] = {0.5 + 1e-9, 0.52};

  /// The ray through h, the double torus or its expanded form Double
  /// torus+ (the same zeros; terms up to 32 x^6 cancel near x = 1).
  template <class H = surfaces::double_torus>
  static ray_problem<H> ray(double y, double z, H h = {}) {
    std::vector<double> ts = double_torus_roots(y, z);
    for (double& t : ts)
      t += 1.1;
    const std::string crossing =
        ts.size() >= 2 ? strf("enters a sliver %.3g wide at t = %.9g", ts[1] - ts[0], ts[0])
                       : std::string("passes over the tube: no root");
    return on_ray(h, {-1.1, y, z}, {1.0, 0.0, 0.0},
                  {.statement = strf("the %s seen edge-on: the ray (-1.1, %g, %.13g) + t (1, 0, 0) "
                                     "%s, on [0, 2.2]",
                                     std::string(H::title).c_str(), y, z, crossing.c_str()),
                   .a = 0,
                   .b = 2.2,
                   .zeros = zeros_within(ts, 0, 2.2)});
  }
  static auto headline() { return ray(ys[0], zs[1]); }
};

// ---- singular points and lines ----

struct steiner_singular {
  static constexpr const char* id = "steiner-singular";
  static constexpr const char* test_file = "tests/stability_views_test.cpp";
  static constexpr const char* shows =
      "axes in the zero set give flagged pixels and finite normals";

  /// Across the x axis at x = 0.7, outside the body (|x| <= 1/2): h = 0.49
  /// y^2 there, a double root with zero gradient at t = 1.9.
  static ray_problem<surfaces::steiner> crossing() {
    return on_ray(surfaces::steiner{}, {0.7, -1.9, 0.0}, {0.0, 1.0, 0.0},
                  {.statement = "the ray (0.7, -1.9, 0) + t (0, 1, 0) crosses the x axis, which "
                                "lies in Steiner's zero set, at t = 1.9: h = 0.49 y^2 there, a "
                                "double root with zero gradient, on [0, 3.7]",
                   .a = 0,
                   .b = 3.7,
                   .zeros = {interval<double>(1.9)}});
  }
  /// 1e-3 beside the stub h >= d^4 / 0.49 (about 1e-12): no root.
  static ray_problem<surfaces::steiner> beside() {
    return on_ray(surfaces::steiner{}, {0.7, -1.9, 1e-3}, {0.0, 1.0, 0.0},
                  {.statement = "the same ray 1e-3 beside the axis: no root, on [0, 3.7]",
                   .a = 0,
                   .b = 3.7,
                   .zeros = {}});
  }
  /// Down the x axis from x = 2.5: in the zero set on its whole box span,
  /// from the box face x = 0.8 on.
  static ray_problem<surfaces::steiner> axis() {
    const glm::dvec3 eye(2.5, 0.0, 0.0), dir(-1.0, 0.0, 0.0);
    const auto span = clip(surfaces::steiner::view().bounds, eye, dir);
    return on_ray(surfaces::steiner{}, eye, dir,
                  {.statement = strf("the ray (2.5, 0, 0) + t (-1, 0, 0) runs along the x axis, in "
                                     "the zero set on its whole box span [%g, %g]",
                                     span->first, span->second),
                   .a = span->first,
                   .b = span->second,
                   .zeros = {interval<double>(span->first, span->second)}});
  }
  /// Looking down the x axis from its eye, 49 x 49: the middle row's rays
  /// lie exactly in z = 0, where h = x^2 y^2 >= 0, and first touch the y
  /// axis at x = 0; the middle column's likewise the z axis; the centre ray
  /// is axis().
  static view down_the_axis() {
    scene s = surfaces::steiner::view();
    s.view = camera{axis().eye, glm::dvec3(0.0), {0.0, 0.0, 1.0}, 34.0};
    return {s, 49};
  }
  static view paper() { return {surfaces::steiner::view(), 48}; }
  static auto headline() { return crossing(); }
};

struct drop_cusp {
  static constexpr const char* id = "drop-cusp";
  static constexpr const char* test_file = "tests/stability_views_test.cpp";
  static constexpr const char* shows = "the cusp at z = 1 has a finite normal or a flag, never NaN";

  /// Where the gradient (8x, 8y, (1 - z)^2 (2 + 4z)) vanishes.
  static glm::dvec3 cusp() { return {0.0, 0.0, 1.0}; }

  /// A horizontal ray through the thin tip just below the cusp, narrower
  /// than a march step.
  static ray_problem<surfaces::drop> tip() {
    const double z0 = 0.99;
    const long double u = 1.0L - z0; // exact: Sterbenz
    // The tip's half chord on y = 0, 4x^2 = (1 + z)(1 - z)^3, and the
    // zeros x = -+half around eye.x = -1, each rounded once.
    const long double half = std::sqrt((1 + (long double)z0) * u * u * u) / 2;
    const double enter = double(1 - half), exit = double(1 + half);
    return on_ray(surfaces::drop{}, {-1.0, 0.0, z0}, {1.0, 0.0, 0.0},
                  {.statement = strf("a horizontal ray at z = %g, %g below the Drop's cusp at z = "
                                     "1, crosses its tip, %.3g wide, at t = %.9f, on [0, 1.9]",
                                     z0, double(u), exit - enter, enter),
                   .a = 0,
                   .b = 1.9,
                   .zeros = {interval<double>(enter), interval<double>(exit)}});
  }
  /// Down the axis into the cusp: f = -(4 - t)(t - 2)^3, a triple root
  /// with a sign change at t = 2, searched at the renders' tolerance.
  static ray_problem<surfaces::drop> into_cusp() {
    return on_ray(
        surfaces::drop{}, {0.0, 0.0, 3.0}, {0.0, 0.0, -1.0},
        {.statement = "the ray (0, 0, 3) + t (0, 0, -1) down the Drop's axis into its "
                      "cusp: f = -(4 - t)(t - 2)^3, a triple root at t = 2, on [0, 5]",
         .a = 0,
         .b = 5,
         .zeros = {interval<double>(2.0)},
         .tolerance = render_options{}.tolerance * surfaces::drop::view().bounds.diagonal()});
  }
  /// From above, 49 x 49: the centre ray is into_cusp().
  static view above() {
    scene s = surfaces::drop::view();
    s.view = camera{into_cusp().eye, glm::dvec3(0.0), {0.0, 1.0, 0.0}, 30.0};
    return {s, 49};
  }
  static view paper() { return {surfaces::drop::view(), 49}; }
  static auto headline() { return tip(); }
};

// ---- cancellation ----

struct cancellation {
  static constexpr const char* id = "cancellation";
  static constexpr const char* test_file = "tests/stability_cancellation_test.cpp";
  static constexpr const char* shows = "Drop+ and Double torus+ under rounding none and outward";

  /// Drop+ down past its cusp, where its terms of size 1 cancel to 4 eps^2.
  static ray_problem<surfaces::drop_plus> ray() {
    const double eps = 1e-9;
    // The factored Drop along the ray: (2 - u) u^3 = 4 eps^2 with u = t - 1,
    // one root near the cusp and one near u = 2, by Newton in long double.
    const auto solve = [eps](long double u) {
      for (int k = 0; k < 20; ++k)
        u -= ((2 - u) * u * u * u - 4.0L * eps * eps) / (6 * u * u - 4 * u * u * u);
      return u;
    };
    const long double u = solve(std::cbrt(2.0L * eps * eps));
    const double root = double(1 + u), far_root = double(1 + solve(2.0L));
    return on_ray(
        surfaces::drop_plus{}, {eps, 0.0, 2.0}, {0.0, 0.0, -1.0},
        {.statement = strf("Drop+ (the expanded Drop) along the ray (%g, 0, 2) + t (0, 0, "
                           "-1) by its cusp: first root at t = 1 + %.4g, where the terms "
                           "of size 1 cancel to %.2g, the other at t = %.9g, on [0, 4]",
                           eps, double(u), 4 * eps * eps, far_root),
         .a = 0,
         .b = 4,
         .zeros = {interval<double>(root), interval<double>(far_root)},
         .tolerance = 1e-9});
  }

  /// The renders' tolerances, relative to the box diagonal: the default,
  /// where the last pieces' values of f dwarf the rounding error of each
  /// evaluation (~1e-15), and 1e-13, where f changes by less than that
  /// error across a piece.
  static constexpr double tolerances[] = {1e-4, 1e-13};

  /// Calls f(expanded, factored) for Drop+ and Double torus+, each with its
  /// factored form: the control without cancellation, and, in long double,
  /// the reference for first hits. Their own views are rendered.
  template <class F>
  static void for_each_surface(F&& f) {
    f(surfaces::drop_plus{}, surfaces::drop{});
    f(surfaces::double_torus_plus{}, surfaces::double_torus{});
  }
  static constexpr int size = 48; ///< the test's renders

  static auto headline() { return ray(); }
};

// ---- overflow and partial domains ----

struct overflow_far_plane {
  static constexpr const char* id = "overflow-far-plane";
  static constexpr const char* test_file = "tests/stability_domain_test.cpp";
  static constexpr const char* shows = "huge far planes overflow high powers, no root is lost";

  static constexpr double far_planes[] = {1e200, 1e300};

  /// An oblique ray through the sphere: x^2 overflows past t ~ 1e154.
  static ray_problem<surfaces::sphere> sphere_ray(double far) {
    const glm::dvec3 eye(-3.0, 0.2, 0.1), dir = glm::normalize(glm::dvec3(1.0, 0.05, -0.02));
    const auto hits = sphere_hits(eye, dir);
    return on_ray(surfaces::sphere{}, eye, dir,
                  {.statement = strf("an oblique ray from (-3, 0.2, 0.1) through the unit sphere, "
                                     "first hit at t = %.9g, on [0, %g]",
                                     hits->first, far),
                   .a = 0,
                   .b = far,
                   .zeros = {interval<double>(hits->first), interval<double>(hits->second)}});
  }
  /// Along x through Double torus+ at (y, z) = (0.1, 0.05): 16x^8 - 32x^6
  /// is inf - inf = NaN in doubles for large t.
  static ray_problem<surfaces::double_torus_plus> double_torus_ray(double far) {
    std::vector<double> ts = double_torus_roots(0.1, 0.05);
    for (double& t : ts)
      t += 3.0;
    return on_ray(surfaces::double_torus_plus{}, {-3.0, 0.1, 0.05}, {1.0, 0.0, 0.0},
                  {.statement = strf("Double torus+ along the ray (-3, 0.1, 0.05) + t (1, 0, 0) "
                                     "with the far plane at T = %g: 16x^8 - 32x^6 is inf - inf = "
                                     "NaN for large t; %zu roots, the first at t = %.9g, on [0, T]",
                                     far, ts.size(), ts.front()),
                   .a = 0,
                   .b = far,
                   .zeros = zeros_within(ts, 0, far)});
  }
  /// (t - 1)^16 - 1e-32: roots 0.99 and 1.01. (t - 1)^16 overflows for
  /// t > 1e19: those pieces are entire, not empty.
  static auto high_power(std::size_t budget = root_options{}.max_evaluations) {
    return on_function([](const auto& t) { return pow(t - 1.0, 16) - 1e-32; },
                       {.statement = "(t - 1)^16 - 1e-32 on [0, 1e300]",
                        .a = 0,
                        .b = 1e300,
                        .zeros = {interval<double>(0.99), interval<double>(1.01)},
                        .tolerance = 1e-9,
                        .max_evaluations = budget});
  }
  /// Out of budget early: the rest is reported, never "no root".
  static auto high_power_out_of_budget() { return high_power(200); }
  /// t^200 - t^200 is inf - inf = NaN for t > 35 and spans +-t^200 in IA
  /// (and AA, whose error terms do not cancel): no piece near 2 is ever
  /// excluded, so the budget ends the search.
  static auto cancelled_powers() {
    return on_function([](const auto& t) { return (t - 2.0) * (pow(t, 200) - pow(t, 200) + 1.0); },
                       {.statement = "(t - 2)(t^200 - t^200 + 1) on [0, 1e10]",
                        .a = 0,
                        .b = 1e10,
                        .zeros = {interval<double>(2.0)},
                        .tolerance = 1e-9,
                        .max_evaluations = 4000});
  }
  static auto headline() { return double_torus_ray(far_planes[0]); }
};

struct nan_domain {
  static constexpr const char* id = "nan-domain";
  static constexpr const char* test_file = "tests/stability_domain_test.cpp";
  static constexpr const char* shows =
      "sqrt and log of negative parts keep their roots, claim no others";

  // Where sqrt or log has no real value the inclusions take the real part
  // (or entire, for AA's log near 0): partly undefined pieces are kept and
  // split, and an end without a value has no sign, so no sign change is
  // claimed there.
  static constexpr double tolerance = 1e-9;

  static auto sqrt_shifted() {
    return on_function([](const auto& t) { return sqrt(t - 2.0) - 1.0; },
                       {.statement = "f = sqrt(t - 2) - 1 on [0, 5]: NaN in doubles for t < 2; "
                                     "root at t = 3",
                        .a = 0,
                        .b = 5,
                        .zeros = {interval<double>(3.0)},
                        .tolerance = tolerance});
  }
  static auto log_minus_one() {
    return on_function([](const auto& t) { return log(t) - 1.0; },
                       {.statement = "log(t) - 1 on [-1, 5] (root e)",
                        .a = -1,
                        .b = 5,
                        .zeros = {interval<double>(std::numbers::e)},
                        .tolerance = tolerance});
  }
  static auto log_plus_ten() {
    return on_function([](const auto& t) { return log(t) + 10.0; },
                       {.statement = "log(t) + 10 on [-1, 5] (root e^-10)",
                        .a = -1,
                        .b = 5,
                        .zeros = {interval<double>(std::exp(-10.0))},
                        .tolerance = tolerance});
  }
  static auto log_shifted() {
    return on_function([](const auto& t) { return log(t - 2.0); },
                       {.statement = "log(t - 2) on [0, 5] (root 3)",
                        .a = 0,
                        .b = 5,
                        .zeros = {interval<double>(3.0)},
                        .tolerance = tolerance});
  }
  /// A root where the domain ends: f(2) = 0, no value beyond, no sign change.
  static auto root_at_domain_end() {
    return on_function([](const auto& t) { return sqrt(2.0 - t); },
                       {.statement = "sqrt(2 - t) on [0, 5] (root 2, where the domain ends)",
                        .a = 0,
                        .b = 5,
                        .zeros = {interval<double>(2.0)},
                        .tolerance = tolerance});
  }
  /// Positive wherever defined.
  static auto positive() {
    return on_function([](const auto& t) { return sqrt(t - 2.0) + 1.0; },
                       {.statement = "sqrt(t - 2) + 1 on [0, 5] (no root)",
                        .a = 0,
                        .b = 5,
                        .zeros = {},
                        .tolerance = tolerance});
  }
  /// -1e-9 wherever defined, but s - s with s = sqrt(t - 2) spans +-s in
  /// every arithmetic: unknown pieces are kept, and none is verified.
  static auto cancelled() {
    return on_function([](const auto& t) { return sqrt(t - 2.0) - sqrt(t - 2.0) - 1e-9; },
                       {.statement = "sqrt(t - 2) - sqrt(t - 2) - 1e-9 on [0, 5] (no root)",
                        .a = 0,
                        .b = 5,
                        .zeros = {},
                        .tolerance = tolerance});
  }
  static auto headline() { return sqrt_shifted(); }
};

struct pole {
  static constexpr const char* id = "pole";
  static constexpr const char* test_file = "tests/stability_domain_test.cpp";
  static constexpr const char* shows = "a sign change across a pole is not a verified root";

  static constexpr double at = 1.0;

  /// 1/(t - 1) has no root, but its ends' signs differ around the pole. The
  /// inclusion of a piece around 1 is entire, so the piece is kept (it may
  /// hold anything) and reported unproven: a sign change proves a root only
  /// where a bounded inclusion rules a pole out.
  static auto reciprocal() {
    return on_function([](const auto& t) { return 1.0 / (t - at); },
                       {.statement = "f = 1/(t - 1) on [0, 3]: the sign changes at the pole t = "
                                     "1, but there is no root",
                        .a = 0,
                        .b = 3,
                        .zeros = {},
                        .tolerance = 1e-9});
  }
  static auto headline() { return reciprocal(); }
};

// ---- degenerate settings ----

struct tolerance_zero {
  static constexpr const char* id = "tolerance-zero";
  static constexpr const char* test_file = "tests/stability_degenerate_test.cpp";
  static constexpr const char* shows = "tolerance 0 or below the resolution ends at the resolution";

  /// 1e6 + 0.1 is a double c, and t - c is exact near c: the root is c
  /// itself. The resolution at c is ulp(c) = 1.2e-10, above 1e-12.
  static constexpr double c = 1e6 + 0.1;
  static constexpr double tolerances[] = {0.0, 1e-12};

  static auto linear(double tolerance) {
    return on_function([](const auto& t) { return t - c; },
                       {.statement = strf("t - c on [0, 2e6], c = %.17g", c),
                        .a = 0,
                        .b = 2e6,
                        .zeros = {interval<double>(c)},
                        .tolerance = tolerance});
  }
  static auto squared(double tolerance) {
    return on_function([](const auto& t) { return sqr(t - c); },
                       {.statement = strf("(t - c)^2 on [0, 2e6], c = %.17g", c),
                        .a = 0,
                        .b = 2e6,
                        .zeros = {interval<double>(c)},
                        .tolerance = tolerance});
  }
  static auto irrational(double tolerance) {
    return on_function([](const auto& t) { return sqr(t) - 2.0; },
                       {.statement = "f = t^2 - 2 on [0, 3]: the root sqrt 2 lies between two "
                                     "neighbouring doubles",
                        .a = 0,
                        .b = 3,
                        .zeros = {interval<double>(std::numbers::sqrt2)},
                        .tolerance = tolerance});
  }
  /// The tangent ray at tolerance 0: f = 25 (t - t*)^2 falls below its
  /// rounding error (~1e-15) within ~1e-8 of t*, so pieces there cannot be
  /// excluded; a budget for pure bisection, which must split them all.
  static auto tangent() { return tangent_sphere::ray(0.0, 4096); }
  static auto headline() { return irrational(0.0); }
};

struct root_at_ends {
  static constexpr const char* id = "root-at-ends";
  static constexpr const char* test_file = "tests/stability_degenerate_test.cpp";
  static constexpr const char* shows = "roots exactly at t = 0 and at t = T are found";

  // f = 0 exactly at an end leaves no sign change to find, and interval
  // Newton cannot put the root strictly inside: status tolerance, not
  // verified, the enclosure touching the end; unless the point enclosure at
  // the end is [0, 0] itself (f = t at 0: no operation rounds), a proof.
  static constexpr double tolerance = 1e-9;

  static auto at_start() {
    return on_function([](const auto& t) { return t; }, {.statement = "t on [0, 1]",
                                                         .a = 0,
                                                         .b = 1,
                                                         .zeros = {interval<double>(0.0)},
                                                         .tolerance = tolerance});
  }
  static auto at_end() {
    return on_function([](const auto& t) { return t - 1.0; }, {.statement = "t - 1 on [0, 1]",
                                                               .a = 0,
                                                               .b = 1,
                                                               .zeros = {interval<double>(1.0)},
                                                               .tolerance = tolerance});
  }
  /// Axis-aligned rays with exact data: the sphere is hit exactly at an end.
  static std::array<ray_problem<surfaces::sphere>, 3> sphere_rays() {
    const auto along_x = [](double x0, double far, std::vector<double> roots, const char* what) {
      return on_ray(
          surfaces::sphere{}, {x0, 0.0, 0.0}, {1.0, 0.0, 0.0},
          {.statement = strf("the ray (%g, 0, 0) + t (1, 0, 0) %s, on [0, %g]", x0, what, far),
           .a = 0,
           .b = far,
           .zeros = zeros_within(roots, 0, far),
           .tolerance = tolerance});
    };
    return {along_x(-1, 3, {0, 2}, "from the sphere inwards: roots at t = 0 and 2"),
            along_x(1, 3, {0}, "from the sphere outwards: the root t = 0"),
            along_x(-3, 2, {2}, "with the far plane on the sphere: the root t = T = 2")};
  }
  static auto headline() { return sphere_rays()[0]; }
};

struct camera_inside {
  static constexpr const char* id = "camera-inside";
  static constexpr const char* test_file = "tests/stability_views_test.cpp";
  static constexpr const char* shows = "from inside the sphere every pixel hits the exit";

  /// From the centre straight up, the exit at t = 1: f(0) = -1 < 0, and
  /// f'(0) = 0.
  static ray_problem<surfaces::sphere> up_from_centre() {
    return on_ray(surfaces::sphere{}, glm::dvec3(0.0), {0.0, 0.0, 1.0},
                  {.statement = "the ray from the centre of the unit sphere straight up: f = t^2 "
                                "- 1, f(0) = -1, the first hit is the exit at t = 1, on [0, 2.3]",
                   .a = 0,
                   .b = 2.3,
                   .zeros = {interval<double>(1.0)},
                   .tolerance = 1e-9});
  }
  /// Eyes inside the sphere, each looking out past (1, 0.3, 0.2): the first
  /// root of every pixel is the exit, the quadratic's larger root.
  static std::array<glm::dvec3, 2> eyes() { return {glm::dvec3(0.0), glm::dvec3(0.3, -0.2, 0.1)}; }
  static view from(const glm::dvec3& eye) {
    scene s = surfaces::sphere::view();
    s.view = camera{eye, {1.0, 0.3, 0.2}, {0.0, 0.0, 1.0}, 60.0};
    return {s, 48};
  }
  static constexpr ray_domain domains[] = {ray_domain::box, ray_domain::far_plane};
  static auto headline() { return up_from_centre(); }
};

/// Every case, in the doc's order.
using all = std::tuple<tangent_sphere, near_miss, close_roots, double_torus_edge_on,
                       steiner_singular, drop_cusp, cancellation, overflow_far_plane, nan_domain,
                       pole, tolerance_zero, root_at_ends, camera_inside>;

/// Calls f(c) for every case c, in order.
template <class F>
void for_each_case(F&& f) {
  std::apply([&](auto... c) { (f(c), ...); }, all{});
}

} // namespace stability

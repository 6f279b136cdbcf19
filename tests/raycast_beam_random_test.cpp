// Tests for the tile pass of rangecast/raycast.hpp (beams) on random scenes
// with known answers: random quadrics and random quartics (products of two
// quadrics), seen by random cameras, for IA, AA and reduced AA. Along every
// ray the surface is a polynomial of degree 2 or 4 whose roots are those of
// quadratics, so each pixel's first hit is known in closed form: no root may
// be lost, a proven hit must lie within the tolerance of it, and a frame
// must be the same bytes for any thread count.
#include "catch.hpp"

#include "raycast_support.hpp"
#include "test_support.hpp"

#include <array>
#include <cstring>
#include <string>

namespace {

using ld = long double;

/// q(p) = sum_ij A_ij p_i p_j + sum_i b_i p_i + c, A symmetric.
struct quadric {
  std::array<std::array<double, 3>, 3> a{};
  std::array<double, 3> b{};
  double c = 0;

  template <class V>
  V operator()(const V& x, const V& y, const V& z) const {
    using rangecast::sqr;
    return a[0][0] * sqr(x) + a[1][1] * sqr(y) + a[2][2] * sqr(z) + 2 * a[0][1] * (x * y) +
           2 * a[0][2] * (x * z) + 2 * a[1][2] * (y * z) + b[0] * x + b[1] * y + b[2] * z + c;
  }

  /// q(e + t d) = alpha t^2 + beta t + gamma.
  std::array<ld, 3> along(const glm::dvec3& e, const glm::dvec3& d) const {
    ld alpha = 0, beta = 0, gamma = c;
    for (int i = 0; i < 3; ++i) {
      beta += ld(b[i]) * d[i];
      gamma += ld(b[i]) * e[i];
      for (int j = 0; j < 3; ++j) {
        alpha += ld(a[i][j]) * d[i] * d[j];
        beta += ld(a[i][j]) * (ld(e[i]) * d[j] + ld(d[i]) * e[j]);
        gamma += ld(a[i][j]) * e[i] * e[j];
      }
    }
    return {alpha, beta, gamma};
  }
};

/// A random quadric through the neighbourhood of the origin: an ellipsoid,
/// a hyperboloid or a cylinder-like surface, rotated by a random symmetric A.
quadric random_quadric(rctest::rng& g) {
  quadric q;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      q.a[i][j] = q.a[j][i] = i == j ? g.uniform(-0.5, 2.0) : g.uniform(-0.6, 0.6);
  for (double& v : q.b)
    v = g.uniform(-0.5, 0.5);
  q.c = -g.uniform(0.3, 1.0);
  return q;
}

/// Two quadrics' union: their product, a quartic.
struct quartic {
  quadric p, q;
  template <class V>
  V operator()(const V& x, const V& y, const V& z) const {
    return p(x, y, z) * q(x, y, z);
  }
};

/// The roots of alpha t^2 + beta t + gamma in [t0, t1], with how steeply
/// the polynomial crosses there (|derivative|, to skip grazing rays).
struct crossing {
  ld t, slope;
};
void roots_of(const std::array<ld, 3>& p, double t0, double t1, std::vector<crossing>& out) {
  // Not a structured binding: Clang 14's lambdas cannot capture one.
  const ld alpha = p[0], beta = p[1], gamma = p[2];
  const auto keep = [&](ld t) {
    if (t >= t0 && t <= t1) out.push_back({t, std::abs(2 * alpha * t + beta)});
  };
  if (std::abs(alpha) < 1e-300L) {
    if (beta != 0) keep(-gamma / beta);
    return;
  }
  const ld disc = beta * beta - 4 * alpha * gamma;
  if (disc < 0) return;
  const ld s = std::sqrt(disc), qq = -(beta + (beta < 0 ? -s : s)) / 2;
  keep(qq / alpha);
  if (qq != 0) keep(gamma / qq);
}

struct scene_check {
  std::size_t pixels = 0, hits_known = 0, lost = 0, late = 0, far_proven = 0, false_proven = 0;
  std::string first_failure;
};

/// Checks every pixel of f against the closed-form roots along its ray.
template <class Along>
scene_check check_against_closed_form(const frame& f, const scene& s, const render_options& o,
                                      Along roots_along) {
  scene_check c;
  const image_plane plane(s.view, o.width, o.height);
  const double tol = o.tolerance * s.bounds.diagonal();
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(o.width) + std::size_t(i);
      ++c.pixels;
      const glm::dvec3 dir = plane.direction(i, j), origin = plane.origin(i, j);
      const auto span = clip(s.bounds, origin, dir);
      if (!span) continue;
      std::vector<crossing> roots;
      roots_along(origin, dir, span->first, span->second, roots);
      const crossing* first = nullptr;
      for (const crossing& r : roots)
        if (!first || r.t < first->t) first = &r;
      const bool hit = f.status[k] != pixel_status::miss;
      const bool proven = f.status[k] == pixel_status::verified;
      const auto fail = [&](std::size_t& counter, const char* what) {
        ++counter;
        if (c.first_failure.empty())
          c.first_failure = std::string(what) + " at pixel " + std::to_string(i) + "," +
                            std::to_string(j) + ": " + to_string(f.status[k]) + " at " +
                            std::to_string(f.depth[k]) +
                            (first ? ", first root " + std::to_string(double(first->t)) : "");
      };
      // Skip what rounding may blur: roots at the domain's ends, and grazing rays.
      const bool clear = first && first->t > span->first + tol && first->t < span->second - tol &&
                         first->slope > 1e-6L;
      if (clear) {
        ++c.hits_known;
        if (!hit)
          fail(c.lost, "a first root lost");
        else if (f.depth[k] > double(first->t) + tol)
          fail(c.late, "a hit after the first root");
        else if (proven && std::abs(f.depth[k] - double(first->t)) > tol)
          fail(c.far_proven, "a proven hit away from the first root");
      } else if (roots.empty() && proven) {
        fail(c.false_proven, "a proven hit where there is no root");
      }
    }
  return c;
}

scene random_view(rctest::rng& g) {
  scene s;
  const double half = g.uniform(1.0, 2.0);
  s.bounds = {glm::dvec3(-half), glm::dvec3(half)};
  const double theta = g.uniform(0, 6.283185307179586), z = g.uniform(-0.9, 0.9);
  const double r = g.uniform(3.0, 6.0) * half;
  s.view.eye = r * glm::dvec3(std::sqrt(1 - z * z) * std::cos(theta),
                              std::sqrt(1 - z * z) * std::sin(theta), z);
  s.view.target = glm::dvec3(g.uniform(-0.3, 0.3), g.uniform(-0.3, 0.3), g.uniform(-0.3, 0.3));
  s.view.up = glm::dvec3(0, 0, 1);
  s.view.fov_degrees = g.uniform(20, 50);
  return s;
}

/// The same, orthographic: a view from 1.5 to 3 times the box's half side tall.
scene random_ortho_view(rctest::rng& g) {
  scene s = random_view(g);
  s.view.ortho_height = g.uniform(1.5, 3.0) * s.bounds.hi.x;
  return s;
}

template <class X>
void check_random_scenes(const char* arith) {
  rctest::rng g(20261216);
  std::size_t tile_proven = 0;
  for (int n = 0; n < 10; ++n) {
    // Every other scene orthographic: parallel rays through the tile pass.
    const scene s = n % 2 ? random_ortho_view(g) : random_view(g);
    render_options o;
    o.width = o.height = 40;
    o.threads = 2;
    const quadric q1 = random_quadric(g), q2 = random_quadric(g);
    const auto along = [&](const quadric& q) {
      return [q](const glm::dvec3& e, const glm::dvec3& d, double t0, double t1,
                 std::vector<crossing>& out) { roots_of(q.along(e, d), t0, t1, out); };
    };
    {
      const frame f = render<X>(q1, s, o);
      check_frame(f, s, o);
      const scene_check c = check_against_closed_form(f, s, o, along(q1));
      INFO(arith << ", quadric " << n << (n % 2 ? " (orthographic)" : "") << ": " << c.hits_known
                 << " known first roots; " << c.first_failure);
      CHECK(f.totals.beam_evaluations > 0); // the tile pass served the view
      CHECK(c.hits_known > 0);
      CHECK(c.lost == 0);
      CHECK(c.late == 0);
      CHECK(c.far_proven == 0);
      CHECK(c.false_proven == 0);
    }
    {
      const quartic h{q1, q2};
      const frame f = render<X>(h, s, o);
      check_frame(f, s, o);
      const auto both = [&](const glm::dvec3& e, const glm::dvec3& d, double t0, double t1,
                            std::vector<crossing>& out) {
        along(q1)(e, d, t0, t1, out);
        along(q2)(e, d, t0, t1, out);
      };
      const scene_check c = check_against_closed_form(f, s, o, both);
      INFO(arith << ", quartic " << n << (n % 2 ? " (orthographic)" : "") << ": " << c.hits_known
                 << " known first roots; " << c.first_failure);
      CHECK(c.lost == 0);
      CHECK(c.late == 0);
      CHECK(c.far_proven == 0);
      CHECK(c.false_proven == 0);
    }
    {
      // A coarse tolerance: the leaf tiles' forms bracket many first roots
      // to it, and those pixels take the tile's proof (no search of their
      // own). Each must still hold its ray's first root.
      render_options coarse = o;
      coarse.tolerance = 0.02;
      const frame f = render<X>(q1, s, coarse);
      check_frame(f, s, coarse);
      const scene_check c = check_against_closed_form(f, s, coarse, along(q1));
      tile_proven += f.totals.tile_proven_hits;
      INFO(arith << ", quadric " << n << " at tolerance 0.02: " << f.totals.tile_proven_hits
                 << " hits proven by tiles; " << c.first_failure);
      CHECK(c.lost == 0);
      CHECK(c.late == 0);
      CHECK(c.far_proven == 0);
      CHECK(c.false_proven == 0);
      CHECK(f.totals.tile_proven_hits <= f.totals.status_counts[int(pixel_status::verified)]);
    }
  }
  // IA's tiles have no form to bracket a root with; AA's do.
  if constexpr (std::same_as<X, interval<double>>)
    CHECK(tile_proven == 0);
  else
    CHECK(tile_proven > 100);
}

} // namespace

TEST_CASE("beams lose no root of random quadrics and quartics: IA", "[raycast][beams][random]") {
  check_random_scenes<interval<double>>("ia");
}

TEST_CASE("beams lose no root of random quadrics and quartics: AA", "[raycast][beams][random]") {
  check_random_scenes<affine<double, 16>>("aa");
}

TEST_CASE("beams lose no root of random quadrics and quartics: reduced AA",
          "[raycast][beams][random]") {
  check_random_scenes<reduced_affine<double>>("raa");
}

TEST_CASE("with beams, any thread count gives the same frame", "[raycast][beams][threads]") {
  rctest::rng g(7);
  const scene s = random_view(g);
  const quartic h{random_quadric(g), random_quadric(g)};
  render_options o;
  o.width = 67;
  o.height = 45;
  o.threads = 1;
  const frame one = render<reduced_affine<double>>(h, s, o);
  for (const unsigned threads : {2u, 3u, 8u}) {
    o.threads = threads;
    const frame f = render<reduced_affine<double>>(h, s, o);
    INFO(threads << " threads");
    check_same_frame(f, one);
  }
}

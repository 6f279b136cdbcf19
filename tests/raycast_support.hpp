// tests/raycast_support.hpp: what the ray caster tests share: the
// configurations, the checks every frame must pass, the sphere's closed form.
#pragma once

#include "catch.hpp"

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rangecast;

namespace {

/// One way of finding first hits: an arithmetic, a method and, for AA, the
/// narrowing (AA' without it).
struct config {
  arithmetic arith;
  root_method method;
  bool narrowing;
};

inline std::string name_of(const config& c) {
  std::string s = to_string(c.arith);
  if (c.arith == arithmetic::aa && !c.narrowing) s += "'";
  return s + " " + to_string(c.method);
}

/// Every arithmetic (AA with and without narrowing) times every method.
inline std::vector<config> all_configs() {
  std::vector<config> out;
  const config arithmetics[] = {{arithmetic::ia, root_method::pure, true},
                                {arithmetic::aa, root_method::pure, true},
                                {arithmetic::aa, root_method::pure, false},
                                {arithmetic::raa, root_method::pure, true}};
  for (const config& a : arithmetics)
    for (const root_method m : {root_method::pure, root_method::hybrid_bisection,
                                root_method::hybrid_brent, root_method::hybrid_newton})
      out.push_back({a.arith, m, a.narrowing});
  return out;
}

inline render_options options_for(const config& c, int size, unsigned threads = 2) {
  render_options o;
  o.width = o.height = size;
  o.arith = c.arith;
  o.method = c.method;
  o.narrowing = c.narrowing;
  o.threads = threads;
  return o;
}

inline bool is_hit(const frame& f, std::size_t k) { return f.status[k] != pixel_status::miss; }

inline bool is_finite(const glm::vec3& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

/// What every frame must satisfy: sizes, finite colours in [0, 1], depth
/// +inf exactly on misses and inside the ray's domain on hits, the background
/// on misses, totals that add up.
inline void check_frame(const frame& f, const scene& s, const render_options& o) {
  const std::size_t n = std::size_t(o.width) * std::size_t(o.height);
  REQUIRE(f.width == o.width);
  REQUIRE(f.height == o.height);
  REQUIRE(f.color.size() == n);
  REQUIRE(f.depth.size() == n);
  REQUIRE(f.cost.size() == n);
  REQUIRE(f.status.size() == n);
  REQUIRE(f.singular.size() == n);

  std::size_t bad_color = 0, bad_depth = 0, bad_miss = 0, singular = 0, hits = 0;
  std::size_t status_counts[5] = {};
  double cost = 0;
  const double slack = 1e-5 * s.bounds.diagonal();
  for (int j = 0; j < o.height; ++j) {
    for (int i = 0; i < o.width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(o.width) + std::size_t(i);
      const glm::vec3 c = f.color[k];
      if (!is_finite(c) || glm::any(glm::lessThan(c, glm::vec3(0))) ||
          glm::any(glm::greaterThan(c, glm::vec3(1))))
        ++bad_color;
      ++status_counts[int(f.status[k])];
      cost += f.cost[k];
      singular += f.singular[k];
      if (!is_hit(f, k)) {
        if (!(std::isinf(f.depth[k]) && f.depth[k] > 0)) ++bad_depth;
        if (c != glm::vec3(s.background) || f.singular[k]) ++bad_miss;
        continue;
      }
      ++hits;
      const glm::dvec3 dir = ray_direction(s.view, o.width, o.height, i, j);
      double lo = 0, hi = std::numeric_limits<double>::infinity();
      if (o.domain == ray_domain::box) {
        const auto span = clip(s.bounds, ray_origin(s.view, o.width, o.height, i, j), dir);
        if (!span) {
          ++bad_depth;
          continue;
        }
        lo = span->first;
        hi = span->second;
      }
      if (!(std::isfinite(f.depth[k]) && f.depth[k] >= lo - slack && f.depth[k] <= hi + slack))
        ++bad_depth;
    }
  }
  CHECK(bad_color == 0);
  CHECK(bad_depth == 0);
  CHECK(bad_miss == 0);

  const render_totals& t = f.totals;
  CHECK(t.pixels == n);
  CHECK(t.hits == hits);
  CHECK(t.hits + t.status_counts[int(pixel_status::miss)] == t.pixels);
  CHECK(std::accumulate(std::begin(t.status_counts), std::end(t.status_counts), std::size_t(0)) ==
        t.pixels);
  for (int st = 0; st < 5; ++st)
    CHECK(t.status_counts[st] == status_counts[st]);
  // Tile evaluations are shared out in fractions: their sum is the total up
  // to float rounding.
  CHECK(std::abs(cost - double(t.inclusion_evaluations())) <=
        1e-5 * double(t.inclusion_evaluations()) + 1e-3);
  // Instructions (a tape's; 0 for any other surface) are shared out alike.
  double instructions = 0;
  for (const float i : f.instructions)
    instructions += i;
  CHECK(f.instructions.size() == n);
  CHECK(std::abs(instructions - double(t.instructions)) <= 1e-5 * double(t.instructions) + 1e-3);
  if (!o.beams) CHECK(t.beam_evaluations == 0);
  CHECK(t.singular_normals == singular);
  CHECK(t.singular_normals <= t.hits);
  CHECK(t.seconds >= 0);
}

/// The sphere's first hit along E + t d, |d| = 1: the smaller root of
/// t^2 + 2 (E.d) t + |E|^2 - 1, and the ray's closest distance to the centre.
struct sphere_truth {
  std::optional<double> t;
  double distance;
};

inline sphere_truth sphere_hit(const glm::dvec3& e, const glm::dvec3& d) {
  const double b = glm::dot(e, d), c = glm::dot(e, e) - 1;
  const double disc = b * b - c;
  sphere_truth out{std::nullopt, std::sqrt(std::max(0.0, glm::dot(e, e) - b * b))};
  if (disc >= 0 && -b - std::sqrt(disc) >= 0) out.t = -b - std::sqrt(disc);
  return out;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

inline bool same_stats(const root_stats& a, const root_stats& b) {
  return a.f_evaluations == b.f_evaluations && a.g_evaluations == b.g_evaluations &&
         a.point_evaluations == b.point_evaluations && a.subdivisions == b.subdivisions &&
         a.max_depth == b.max_depth;
}

/// Every plane and total of a and b, byte for byte (the times aside).
inline void check_same_frame(const frame& a, const frame& b) {
  CHECK(same_bytes(a.depth, b.depth));
  CHECK(same_bytes(a.color, b.color));
  CHECK(same_bytes(a.status, b.status));
  CHECK(same_bytes(a.cost, b.cost));
  CHECK(same_bytes(a.instructions, b.instructions));
  CHECK(same_bytes(a.singular, b.singular));
  CHECK(same_bytes(a.beam_level, b.beam_level));
  CHECK(same_stats(a.totals.stats, b.totals.stats));
  CHECK(a.totals.hits == b.totals.hits);
  CHECK(a.totals.singular_normals == b.totals.singular_normals);
  CHECK(a.totals.beam_evaluations == b.totals.beam_evaluations);
  CHECK(a.totals.instructions == b.totals.instructions);
}

} // namespace

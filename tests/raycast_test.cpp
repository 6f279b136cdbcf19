// Tests for rangecast/raycast.hpp and rangecast/scene.hpp: the sphere against
// its closed form for every arithmetic, method, rounding and ray domain; every
// Table 1 surface for finiteness, agreement between the configurations and
// thread-count independence; normals, clip, the option checks and the totals.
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

std::string name_of(const config& c) {
  std::string s = to_string(c.arith);
  if (c.arith == arithmetic::aa && !c.narrowing) s += "'";
  return s + " " + to_string(c.method);
}

/// Every arithmetic (AA with and without narrowing) times every method.
std::vector<config> all_configs() {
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

render_options options_for(const config& c, int size, unsigned threads = 2) {
  render_options o;
  o.width = o.height = size;
  o.arith = c.arith;
  o.method = c.method;
  o.narrowing = c.narrowing;
  o.threads = threads;
  return o;
}

bool is_hit(const frame& f, std::size_t k) { return f.status[k] != pixel_status::miss; }

bool is_finite(const glm::vec3& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

/// What every frame must satisfy: sizes, finite colours in [0, 1], depth
/// +inf exactly on misses and inside the ray's domain on hits, the background
/// on misses, totals that add up.
void check_frame(const frame& f, const scene& s, const render_options& o) {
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
  std::uint64_t cost = 0;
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
        const auto span = clip(s.bounds, s.view.eye, dir);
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
  CHECK(cost == t.stats.inclusion_evaluations());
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

sphere_truth sphere_hit(const glm::dvec3& e, const glm::dvec3& d) {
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

bool same_stats(const root_stats& a, const root_stats& b) {
  return a.f_evaluations == b.f_evaluations && a.g_evaluations == b.g_evaluations &&
         a.point_evaluations == b.point_evaluations && a.subdivisions == b.subdivisions &&
         a.max_depth == b.max_depth;
}

} // namespace

TEST_CASE("clip: the ray's part inside a box", "[raycast][clip]") {
  const box b{glm::dvec3(-1.0), glm::dvec3(1.0)};
  const auto near = [](const std::optional<std::pair<double, double>>& span, double enter,
                       double exit) {
    REQUIRE(span);
    CHECK(span->first == Approx(enter).margin(1e-12));
    CHECK(span->second == Approx(exit).margin(1e-12));
  };

  SECTION("head on, from outside") {
    near(clip(b, {0, 0, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {-3, 0, 0}, {1, 0, 0}), 2, 4);
  }
  SECTION("from inside: the span starts at 0") {
    near(clip(b, {0, 0, 0}, {1, 0, 0}), 0, 1);
    near(clip(b, {0.5, 0.5, 0.5}, {0, -1, 0}), 0, 1.5);
  }
  SECTION("along the diagonal") {
    const double s3 = std::sqrt(3.0);
    near(clip(b, glm::dvec3(-3), glm::normalize(glm::dvec3(1))), 2 * s3, 4 * s3);
  }
  SECTION("parallel to two slabs, inside them") {
    near(clip(b, {0.5, -0.25, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {0.5, -0.25, 5}, {-0.0, 0, -1}), 4, 6);
  }
  SECTION("parallel to a slab, in its boundary plane: inside (0 * inf is NaN there)") {
    near(clip(b, {1, 0, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {-1, 0, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {-1, 1, 5}, {0, 0, -1}), 4, 6);
  }
  SECTION("parallel to a slab, outside it: a miss whatever the zero's sign") {
    CHECK_FALSE(clip(b, {2, 0, 5}, {0, 0, -1}));
    CHECK_FALSE(clip(b, {-2, 0, 5}, {0, 0, -1}));
    CHECK_FALSE(clip(b, {2, 0, 5}, {-0.0, 0, -1}));
    CHECK_FALSE(clip(b, {-2, 0, 5}, {-0.0, 0, -1}));
    CHECK_FALSE(clip(b, {0, 1.5, 5}, {0, 0, -1}));
  }
  SECTION("misses") {
    CHECK_FALSE(clip(b, {0, 0, 5}, {0, 0, 1}));                           // the box is behind
    CHECK_FALSE(clip(b, {0, 0, -5}, {0, 0, -1}));                         // behind, the other side
    CHECK_FALSE(clip(b, {3, 0, 0}, glm::normalize(glm::dvec3(0, 1, 1)))); // passes beside it
    CHECK_FALSE(clip(b, {0, 0, 3}, glm::normalize(glm::dvec3(1, 0, -0.2))));
  }
  SECTION("a box off the origin") {
    const box c{{1, 2, 3}, {2, 4, 7}};
    near(clip(c, {1.5, 3, 0}, {0, 0, 1}), 3, 7);
    near(clip(c, {1.5, 0, 5}, {0, 1, 0}), 2, 4);
    CHECK_FALSE(clip(c, {0, 0, 0}, {1, 0, 0}));
  }
}

TEST_CASE("render rejects a bad size or tolerance", "[raycast][options]") {
  const surfaces::sphere s;
  const scene view = s.view();
  const auto with = [](int w, int h, double tolerance) {
    render_options o;
    o.width = w;
    o.height = h;
    o.tolerance = tolerance;
    return o;
  };
  CHECK_THROWS_AS(render(s, view, with(0, 8, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 0, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(0, 0, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(-5, 8, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, (1 << 15) + 1, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, 0)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, -1)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, -1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, 1)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, std::numeric_limits<double>::quiet_NaN())),
                  std::invalid_argument);
  CHECK_NOTHROW(render(s, view, with(1, 1, 1e-4)));
  CHECK_NOTHROW(render(s, view, with(3, 2, 0.5)));
}

TEST_CASE("the sphere against its closed form", "[raycast][sphere]") {
  const surfaces::sphere s;
  const scene view = s.view();
  constexpr int size = 48;
  std::size_t renders = 0, tolerated_total = 0, worst = 0;
  for (const config& c : all_configs()) {
    for (const rounding_mode r : {rounding_mode::outward, rounding_mode::none}) {
      for (const ray_domain d : {ray_domain::box, ray_domain::far_plane}) {
        render_options o = options_for(c, size);
        o.rounding = r;
        o.domain = d;
        INFO(name_of(c) << (r == rounding_mode::outward ? ", outward" : ", no rounding")
                        << (d == ray_domain::box ? ", box" : ", far plane"));
        const frame f = render(s, view, o);
        check_frame(f, view, o);
        ++renders;

        const double tol = o.tolerance * view.bounds.diagonal();
        // Only rays this close to tangency may disagree with the closed form.
        const double tangent_band = 4 * tol;
        std::size_t hits = 0, tolerated = 0, lost = 0, untolerated = 0, depth_errors = 0;
        double depth_error = 0;
        for (int j = 0; j < size; ++j) {
          for (int i = 0; i < size; ++i) {
            const std::size_t k = std::size_t(j) * size + std::size_t(i);
            const sphere_truth truth =
                sphere_hit(view.view.eye, ray_direction(view.view, size, size, i, j));
            const bool near_tangent = std::abs(truth.distance - 1) < tangent_band;
            hits += truth.t.has_value();
            if (is_hit(f, k) != truth.t.has_value()) {
              // A root is never lost where rounding is outward: only a ray that
              // grazes the sphere to within rounding may be missed.
              if (truth.t && r == rounding_mode::outward && 1 - truth.distance > 1e-12) ++lost;
              if (near_tangent)
                ++tolerated;
              else
                ++untolerated;
              continue;
            }
            if (!truth.t) continue;
            const double error = std::abs(double(f.depth[k]) - *truth.t);
            // A verified hit encloses the root to the tolerance; an unproven
            // one (a tangent ray) only says no root lies before it.
            if (f.status[k] == pixel_status::verified || !near_tangent) {
              depth_error = std::max(depth_error, error);
              if (error > tol + 1e-6 * *truth.t) ++depth_errors;
            } else if (error > tol) {
              ++tolerated;
            }
          }
        }
        CAPTURE(hits, tolerated, lost, untolerated, depth_errors, depth_error, tol);
        CHECK(hits > std::size_t(size * size / 8));
        CHECK(lost == 0);
        CHECK(untolerated == 0);
        CHECK(depth_errors == 0);
        CHECK(tolerated <= 6);
        tolerated_total += tolerated;
        worst = std::max(worst, tolerated);
      }
    }
  }
  std::printf("sphere: %zu renders of %dx%d, %zu near-tangent pixels tolerated (at most %zu in "
              "one)\n",
              renders, size, size, tolerated_total, worst);
}

TEST_CASE("every Table 1 surface: finite, agreeing, thread-independent", "[raycast][catalog]") {
  constexpr int size = 64;
  const std::vector<config> configs = all_configs();
  surfaces::for_each([&](auto surface) {
    const scene view = surface.view();
    const std::string name(surface.name);
    INFO(name);
    std::vector<frame> frames;
    for (const config& c : configs) {
      const render_options o = options_for(c, size);
      INFO(name_of(c));
      frames.push_back(render(surface, view, o));
      check_frame(frames.back(), view, o);
    }

    // Which pixels hit: a hit one configuration verified (a proven root in
    // the box) no other may miss; the rest may differ only where no
    // configuration could prove its hit: tolerance-level near misses, which
    // lie on silhouettes (a neighbour some configuration misses) and are few.
    const std::size_t n = std::size_t(size) * size;
    const double tol = render_options{}.tolerance * view.bounds.diagonal();
    std::vector<std::size_t> hit_count(n, 0);
    std::size_t union_hits = 0, disputed = 0, interior = 0, lost = 0, depth_errors = 0, beyond = 0;
    double depth_spread = 0;
    for (std::size_t k = 0; k < n; ++k)
      for (const frame& f : frames)
        hit_count[k] += is_hit(f, k);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const std::size_t k = std::size_t(j) * size + std::size_t(i);
        std::size_t verified = 0;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const frame& f : frames) {
          if (f.status[k] == pixel_status::verified) {
            ++verified;
            lo = std::min(lo, f.depth[k]);
            hi = std::max(hi, f.depth[k]);
          }
        }
        union_hits += hit_count[k] > 0;
        if (hit_count[k] > 0 && hit_count[k] < frames.size()) {
          ++disputed;
          if (verified > 0) ++lost;
          bool silhouette = false;
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              const int ni = i + di, nj = j + dj;
              if (ni < 0 || nj < 0 || ni >= size || nj >= size ||
                  hit_count[std::size_t(nj) * size + std::size_t(ni)] < frames.size())
                silhouette |= di != 0 || dj != 0;
            }
          if (!silhouette) ++interior;
        }
        if (verified > 0) {
          // Verified hits all enclose the first root, so their depths agree,
          // and no configuration reports its first hit beyond that root.
          depth_spread = std::max(depth_spread, double(hi - lo));
          if (hi - lo > 2 * tol + 1e-6 * hi) ++depth_errors;
          for (const frame& f : frames)
            if (is_hit(f, k) && f.depth[k] > lo + 2 * tol + 1e-6 * lo) ++beyond;
        }
      }
    }
    CAPTURE(union_hits, disputed, interior, lost, depth_errors, beyond, depth_spread, tol);
    CHECK(union_hits > 0);
    CHECK(lost == 0);
    CHECK(interior == 0);
    CHECK(depth_errors == 0);
    CHECK(beyond == 0);
    CHECK(double(disputed) <= std::max(2.0, 0.02 * double(union_hits)));

    // Unit normals on every hit, recomputed from the stored depth.
    std::size_t normals = 0, singular = 0, bad_normals = 0;
    for (std::size_t fi = 0; fi < frames.size(); ++fi) {
      const frame& f = frames[fi];
      for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
          const std::size_t k = std::size_t(j) * size + std::size_t(i);
          if (!is_hit(f, k)) continue;
          const glm::dvec3 p =
              view.view.eye + double(f.depth[k]) * ray_direction(view.view, size, size, i, j);
          const auto normal = surface_normal(surface, p);
          if (!normal) {
            ++singular;
            continue;
          }
          ++normals;
          if (!(std::abs(glm::length(*normal) - 1) < 1e-12)) ++bad_normals;
        }
    }
    CAPTURE(normals, singular);
    CHECK(normals > 0);
    CHECK(bad_normals == 0);

    // The same bytes on one thread as on two, and as with progress reports.
    std::size_t thread_mismatches = 0;
    for (std::size_t fi = 0; fi < frames.size(); fi += 5) {
      render_options o = options_for(configs[fi], size, 1);
      const frame one = render(surface, view, o);
      o.threads = 3;
      int calls = 0;
      o.progress = [&calls](int, int) { ++calls; };
      const frame three = render(surface, view, o);
      CHECK(calls > 0);
      for (const frame* f : {&one, &three}) {
        const frame& two = frames[fi];
        const bool same = same_bytes(f->color, two.color) && same_bytes(f->depth, two.depth) &&
                          same_bytes(f->cost, two.cost) && same_bytes(f->status, two.status) &&
                          same_bytes(f->singular, two.singular) &&
                          same_stats(f->totals.stats, two.totals.stats) &&
                          f->totals.singular_normals == two.totals.singular_normals;
        if (!same) ++thread_mismatches;
      }
    }
    CHECK(thread_mismatches == 0);

    std::printf("%-18s %4zu hit pixels, %2zu disputed (%.1f%%), verified depth spread %.2g "
                "(tolerance %.2g), %zu singular normals\n",
                name.c_str(), union_hits, disputed,
                union_hits ? 100.0 * double(disputed) / double(union_hits) : 0.0, depth_spread, tol,
                frames.front().totals.singular_normals);
  });
}

TEST_CASE("any thread count gives the same frame", "[raycast][threads]") {
  const surfaces::torus t;
  const scene view = t.view();
  render_options o = options_for({arithmetic::aa, root_method::hybrid_newton, true}, 24, 1);
  o.height = 8;
  const frame one = render(t, view, o);
  REQUIRE(one.totals.hits > 0);
  // 0 is one per core; more threads than rows are not all started.
  for (const unsigned threads : {0u, 2u, 7u, 8u, 9u, 100000u}) {
    INFO(threads << " threads");
    o.threads = threads;
    const frame f = render(t, view, o);
    CHECK(same_bytes(f.color, one.color));
    CHECK(same_bytes(f.depth, one.depth));
    CHECK(same_bytes(f.cost, one.cost));
    CHECK(same_bytes(f.status, one.status));
    CHECK(same_bytes(f.singular, one.singular));
    CHECK(same_stats(f.totals.stats, one.totals.stats));
  }
}

TEST_CASE("surface normals: unit at regular points, none at singular ones", "[raycast][normal]") {
  SECTION("sphere: the normal is the position") {
    const surfaces::sphere s;
    for (const glm::dvec3 p :
         {glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(1, 2, -3))}) {
      const auto n = surface_normal(s, p);
      REQUIRE(n);
      CHECK(glm::length(*n) == Approx(1).margin(1e-14));
      CHECK(glm::length(*n - p) < 1e-14);
    }
  }
  SECTION("torus: radial on the outer equator, vertical on top of the tube") {
    const surfaces::torus t;
    const auto outer = surface_normal(t, {2.5, 0, 0});
    REQUIRE(outer);
    CHECK(glm::length(*outer - glm::dvec3(1, 0, 0)) < 1e-14);
    const auto top = surface_normal(t, {0, 1, 1.5});
    REQUIRE(top);
    CHECK(glm::length(*top - glm::dvec3(0, 0, 1)) < 1e-14);
  }
  SECTION("Steiner: singular at the origin and on the axes, regular elsewhere") {
    const surfaces::steiner s;
    CHECK_FALSE(surface_normal(s, {0, 0, 0}));
    CHECK_FALSE(surface_normal(s, {0, 0, 0.3}));
    CHECK_FALSE(surface_normal(s, {-0.7, 0, 0}));
    CHECK_FALSE(surface_normal(s, {0, 2, 0}));
    // (-1/3, -1/3, -1/3) lies on the surface (3/81 - 1/27 = 0); each partial
    // derivative there is 2x(y^2 + z^2) + yz = -4/27 + 3/27 = -1/27.
    const auto n = surface_normal(s, glm::dvec3(-1.0 / 3));
    REQUIRE(n);
    CHECK(glm::length(*n) == Approx(1).margin(1e-14));
    CHECK(glm::length(*n - glm::normalize(glm::dvec3(-1))) < 1e-12);
  }
  SECTION("a gradient that is not finite gives no normal") {
    const auto h = [](const auto& x, const auto& y, const auto& z) {
      return x * 1e308 * 1e308 + y + z;
    };
    CHECK_FALSE(surface_normal(h, {0, 0, 0}));
  }
}

TEST_CASE("Steiner's axes: singular pixels stay finite and are counted", "[raycast][steiner]") {
  const surfaces::steiner s;
  SECTION("the default view") {
    render_options o = options_for({arithmetic::aa, root_method::pure, true}, 32);
    const scene view = s.view();
    const frame f = render(s, view, o);
    check_frame(f, view, o);
    std::printf("steiner default view: %zu hits, %zu singular normals\n", f.totals.hits,
                f.totals.singular_normals);
  }
  SECTION("looking down the z axis: the centre ray runs along it") {
    // An odd size puts a pixel centre on the optical axis: its ray is
    // exactly (0, 0, -1), and h vanishes along all of it.
    scene view = s.view();
    view.view = camera{{0, 0, 3}, glm::dvec3(0), {0, 1, 0}, 30};
    for (const config& c : all_configs()) {
      INFO(name_of(c));
      const render_options o = options_for(c, 9);
      const frame f = render(s, view, o);
      check_frame(f, view, o);
      const std::size_t centre = 4 * 9 + 4;
      REQUIRE(ray_direction(view.view, 9, 9, 4, 4) == glm::dvec3(0, 0, -1));
      REQUIRE(is_hit(f, centre));
      CHECK(f.status[centre] != pixel_status::verified); // a double root: nothing to prove
      CHECK(f.depth[centre] == Approx(3 - 0.8).margin(2 * o.tolerance * view.bounds.diagonal()));
      CHECK(f.singular[centre] == 1);
      CHECK(f.totals.singular_normals >= 1);
      CHECK(is_finite(f.color[centre]));
    }
  }
}

TEST_CASE("cast_ray finds the sphere's first hit", "[raycast][cast_ray]") {
  const surfaces::sphere s;
  root_options ro;
  ro.tolerance = 1e-9;
  const auto r = cast_ray<interval<double>>(s, {0, 0, 5}, {0, 0, -1}, 0.0, 10.0, ro);
  REQUIRE(r.root);
  CHECK(r.root->t == Approx(4).margin(1e-9));
  CHECK(r.root->status == root_status::verified);
  const auto miss = cast_ray<affine<double, 16>>(s, {0, 2, 5}, {0, 0, -1}, 0.0, 10.0, ro);
  CHECK_FALSE(miss.root);
}

// Tests for rangecast/roots.hpp: rays through the unit sphere against the
// quadratic formula: no root lost, grazing rays never verified when they
// miss, and narrowing (AA) needing fewer evaluations than AA'.
#include "catch.hpp"

#include "roots_support.hpp"

// ---- rays through the unit sphere: narrowing, and no root lost ----

namespace {

struct ray {
  std::array<double, 3> e, v;
  /// f(t) = |e + t v|^2 - 1.
  auto function() const {
    return [e = e, v = v](auto t) {
      using T = scalar_t<decltype(t)>;
      return sqr(t * T(v[0]) + T(e[0])) + sqr(t * T(v[1]) + T(e[1])) + sqr(t * T(v[2]) + T(e[2])) -
             1;
    };
  }
  /// The quadratic formula for a t^2 + 2 b t + c: the first root, if any,
  /// and how far the minimum of f is from 0 (-disc / a).
  struct answer {
    std::optional<double> first;
    double margin;
  };
  answer exact() const {
    long double a = 0, b = 0, c = -1;
    for (int i = 0; i < 3; ++i) {
      a += (long double)v[i] * v[i];
      b += (long double)e[i] * v[i];
      c += (long double)e[i] * e[i];
    }
    const long double disc = b * b - a * c;
    answer out{std::nullopt, double(-disc / a)};
    if (disc >= 0) {
      // (c / (-b + sqrt(disc))) is the stable form of (-b - sqrt(disc)) / a.
      out.first = double(c / (-b + std::sqrt(disc)));
    }
    return out;
  }
};

/// Rays from a sphere of radius 3 toward random points of [-1.3, 1.3]^3:
/// about half hit.
std::vector<ray> random_rays(std::size_t n) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<ray> rays;
  while (rays.size() < n) {
    std::array<double, 3> e{unit(rng), unit(rng), unit(rng)};
    const double ne = std::hypot(e[0], e[1], e[2]);
    if (ne < 0.1) continue;
    std::array<double, 3> target{1.3 * unit(rng), 1.3 * unit(rng), 1.3 * unit(rng)}, v;
    for (int i = 0; i < 3; ++i)
      e[i] *= 3 / ne;
    for (int i = 0; i < 3; ++i)
      v[i] = target[i] - e[i];
    const double nv = std::hypot(v[0], v[1], v[2]);
    for (int i = 0; i < 3; ++i)
      v[i] /= nv;
    rays.push_back({e, v});
  }
  return rays;
}

} // namespace

TEMPLATE_LIST_TEST_CASE("rays through the unit sphere: hits and misses match the quadratic formula",
                        "[roots][sphere]", double_types) {
  using X = TestType;
  const double tol = 1e-6;
  const std::vector<ray> rays = random_rays(150);
  // Near tangency f stays within rounding-and-overestimation of 0 over a
  // whole tolerance piece: there a miss may come out as a tolerance root.
  const double tangency = 1e-4;
  std::size_t hits = 0, misses = 0;
  for (const root_options& o : configurations<X>(tol)) {
    INFO(describe<X>(o));
    hits = misses = 0;
    for (const ray& q : rays) {
      const auto exact = q.exact();
      INFO("ray e = (" << q.e[0] << ", " << q.e[1] << ", " << q.e[2] << "), v = (" << q.v[0] << ", "
                       << q.v[1] << ", " << q.v[2] << "), margin " << exact.margin);
      const auto r = first_root<X>(q.function(), 0, 6, o);
      if (exact.first) {
        ++hits;
        // A hit is never lost, however close to tangency.
        REQUIRE(r.root);
        CHECK(encloses<X>(r.root->enclosure, *exact.first));
        CHECK(std::abs(r.root->t - *exact.first) <= tol + slack<double>(*exact.first));
        if (std::abs(exact.margin) > tangency) CHECK(str(r.root->status) == "verified");
        CHECK(r.root->status != root_status::budget);
      } else {
        ++misses;
        if (exact.margin > tangency)
          CHECK(!r.root);
        else if (r.root)
          CHECK(str(r.root->status) == "tolerance");
      }
    }
  }
  CHECK(hits > 30);
  CHECK(misses > 30);
}

TEMPLATE_LIST_TEST_CASE("grazing rays: found when they hit, never verified when they miss",
                        "[roots][sphere]", double_types) {
  using X = TestType;
  const double tol = 1e-6;
  // Rays along x at height 1 + d: hits for d < 0, misses for d > 0.
  for (const double d : {-1e-3, -1e-6, -1e-9, 0.0, 1e-9, 1e-6, 1e-3, 1e-1})
    for (const root_options& o : configurations<X>(tol)) {
      INFO(describe<X>(o) << ", height 1 + " << d);
      const ray q{{-3, 1 + d, 0}, {1, 0, 0}};
      const auto exact = q.exact();
      const auto r = first_root<X>(q.function(), 0, 6, o);
      if (exact.first) {
        REQUIRE(r.root);
        CHECK(encloses<X>(r.root->enclosure, *exact.first));
      } else if (r.root) {
        CHECK(str(r.root->status) == "tolerance");
      }
      if (d >= 1e-3) CHECK(!r.root);
    }
}

TEMPLATE_LIST_TEST_CASE("narrowing (AA) needs fewer F evaluations than AA'", "[roots][sphere]",
                        affine_types) {
  using X = TestType;
  const std::vector<ray> rays = random_rays(100);
  for (const root_method m : methods) {
    INFO(to_string(m));
    std::size_t narrowed = 0, plain = 0, fewer = 0;
    for (const ray& q : rays) {
      root_options o;
      o.tolerance = 1e-6;
      o.method = m;
      const auto a = first_root<X>(q.function(), 0, 6, o);
      o.narrowing = false;
      const auto b = first_root<X>(q.function(), 0, 6, o);
      // The same answer: narrowing never loses a root.
      REQUIRE(a.root.has_value() == b.root.has_value());
      if (a.root) CHECK(std::abs(a.root->t - b.root->t) <= 2e-6);
      narrowed += a.stats.f_evaluations;
      plain += b.stats.f_evaluations;
      fewer += a.stats.f_evaluations <= b.stats.f_evaluations;
    }
    INFO("F evaluations: AA " << narrowed << ", AA' " << plain);
    CHECK(2 * narrowed < plain);
    CHECK(fewer >= rays.size() * 9 / 10);
  }
}

// Tests for rangecast/affine.hpp: the paper's x(4 - x) example, exact
// cancellation, the product and square rules against IA, reduced forms and
// capacity folding, the parallelogram read through coefficient() and
// radius_excluding(), min_range against IA, degenerate inputs, printing,
// threads, and the rounding::none variant. (Randomized containment of every
// operation for several capacities runs in shared_api_test.cpp.)
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/io.hpp>

#include "test_support.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace rangecast;
using ld = long double;
using rctest::rng;

namespace {

using iv = interval<double>;
using aa = affine<double>; // N = 16, outward, chebyshev
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

bool encloses(const iv& r, ld v) { return ld(r.lower()) <= v && v <= ld(r.upper()); }
bool has_nan(const iv& r) { return std::isnan(r.lower()) || std::isnan(r.upper()); }
double mag(const iv& r) { return std::max(std::abs(r.lower()), std::abs(r.upper())); }

/// A random box about the centre c (|c| < scale) with a radius from 1e-12
/// to scale.
iv random_box(rng& g, double scale = 4) {
  const double c = g.uniform(-scale, scale);
  const double r = scale * std::pow(10.0, g.uniform(-12, 0));
  return {c - r * g.uniform(0, 1), c + r * g.uniform(0, 1)};
}
ld point_in(rng& g, const iv& x) {
  return ld(x.lower()) + (ld(x.upper()) - ld(x.lower())) * ld(g.uniform());
}

/// A ray E + t v towards the surfaces, t in a random sub-interval of [0, 10].
struct ray {
  double e[3], v[3];
  double tlo, thi;
};
ray random_ray(rng& g) {
  ray r{};
  const double dist = g.uniform(2, 6);
  for (int k = 0; k < 3; ++k)
    r.e[k] = dist * g.uniform(-1, 1);
  for (int k = 0; k < 3; ++k)
    r.v[k] = (g.uniform(-1.5, 1.5) - r.e[k]) / dist;
  r.tlo = g.uniform(0, 8);
  r.thi = r.tlo + std::pow(10.0, g.uniform(-8, 0.3));
  return r;
}

/// h(E + t v) on a number type, t = the form (or interval) t.
template <class H, class X>
X along(const H& h, const ray& r, const X& t) {
  return h(r.e[0] + t * r.v[0], r.e[1] + t * r.v[1], r.e[2] + t * r.v[2]);
}
/// The same at the real point t, in long double.
template <class H>
ld along_at(const H& h, const ray& r, ld t) {
  return h(r.e[0] + t * r.v[0], r.e[1] + t * r.v[1], r.e[2] + t * r.v[2]);
}

} // namespace

// ---- the paper's example (Sections 3 and 4) ----

TEST_CASE("x(4 - x) near 2: AA's range has width ~2u^2, IA's 8u", "[affine][paper]") {
  for (const double u : {1.0, 0.5, 0.1, 0.01, 1e-4}) {
    CAPTURE(u);
    const iv box(2 - u, 2 + u);
    const aa x(box);
    const iv r = to_interval(x * (4.0 - x));
    const iv ia = box * (4.0 - box);

    // The paper: 4 + 0 e1 + u^2 e2, so [4 - u^2, 4 + u^2] (here up to rounding).
    const double slack = 1e-12;
    CHECK(r.lower() >= 4 - u * u - slack);
    CHECK(r.upper() <= 4 + u * u + slack);
    // Our O(n) product rule does better: sum x_i y_i e_i^2 = -u^2 e1^2 lies
    // in [-u^2, 0], so the range is [4 - u^2, 4], the exact range.
    CHECK(r.upper() <= 4 + slack);
    CHECK(width(r) <= u * u + slack);
    // It encloses the exact range on the box as stored: [min of the ends, 4].
    const ld lo = box.lower(), hi = box.upper();
    CHECK(encloses(r, std::min(lo * (4 - lo), hi * (4 - hi))));
    CHECK(encloses(r, 4.0L));
    // IA: [(2 - u)^2, (2 + u)^2], width 8u.
    CHECK(width(ia) == Approx(8 * u).epsilon(1e-9));
    CHECK(width(ia) / width(r) >= 8 / u * 0.999);
  }
}

TEST_CASE("x - x is exactly zero for a form from an interval", "[affine][correlation]") {
  rng g(1);
  for (int i = 0; i < 1000; ++i) {
    const double scale = std::pow(10.0, g.uniform(-300, 300));
    const iv box = random_box(g, scale);
    CAPTURE(box);
    const aa x(box);
    const affine<double, 1> x1(box);
    CHECK(to_interval(x - x) == iv(0.0));
    CHECK(to_interval(x + (-x)) == iv(0.0));
    CHECK(to_interval(x1 - x1) == iv(0.0));
    CHECK(certainly_eq(x, x));
    // IA cannot know: [a, b] - [a, b] = [a - b, b - a].
    CHECK(((box - box).lower() < 0 || box.lower() == box.upper()));
  }
}

TEST_CASE("(x + y)(x - y) against sqr(x) - sqr(y)", "[affine][correlation]") {
  SECTION("a worked example: x in [1, 3], y in [-1, 1]") {
    const iv X(1, 3), Y(-1, 1);
    const aa x(X), y(Y);
    const iv a1 = to_interval((x + y) * (x - y)), a2 = to_interval(sqr(x) - sqr(y));
    const iv i1 = (X + Y) * (X - Y), i2 = sqr(X) - sqr(Y);
    // The exact range of x^2 - y^2 is [0, 9].
    // AA: center 4, radius 2|x0|rx + 2|y0|ry + (rx + ry)^2 - (rx^2 + ry^2)/2 = 7.
    CHECK(a1.lower() == Approx(-3).margin(1e-12));
    CHECK(a1.upper() == Approx(11).margin(1e-12));
    // IA: [0, 4] * [0, 4] = [0, 16].
    CHECK(i1.lower() == Approx(0).margin(1e-12));
    CHECK(i1.upper() == Approx(16).margin(1e-12));
    // sqr knows both factors are equal: (4.5 + 4 e1 +- 0.5) - (0.5 +- 0.5).
    CHECK(a2.lower() == Approx(-1).margin(1e-12));
    CHECK(a2.upper() == Approx(9).margin(1e-12));
    // IA with sqr on single-use variables is exact.
    CHECK(i2.lower() == Approx(0).margin(1e-12));
    CHECK(i2.upper() == Approx(9).margin(1e-12));
  }

  SECTION("random boxes") {
    rng g(2);
    long aa_product_wins = 0;
    for (int i = 0; i < 20000; ++i) {
      // Every other case with equal radii, where AA's product provably wins.
      iv X = random_box(g), Y = random_box(g);
      const bool equal_radii = i % 2 == 0;
      if (equal_radii) {
        const double r = rad(X), y0 = g.uniform(-4, 4);
        Y = iv(y0 - r, y0 + r);
      }
      CAPTURE(X, Y);
      const aa x(X), y(Y);
      const iv a1 = to_interval((x + y) * (x - y)), a2 = to_interval(sqr(x) - sqr(y));
      const iv i1 = (X + Y) * (X - Y), i2 = sqr(X) - sqr(Y);
      // All four enclose x^2 - y^2 at points of the box, corners included.
      for (int j = 0; j < 4; ++j) {
        const ld px = j < 2 ? ld(j == 0 ? X.lower() : X.upper()) : point_in(g, X);
        const ld py = j < 2 ? ld(j == 0 ? Y.upper() : Y.lower()) : point_in(g, Y);
        const ld v = px * px - py * py;
        REQUIRE(encloses(a1, v));
        REQUIRE(encloses(a2, v));
        REQUIRE(encloses(i1, v));
        REQUIRE(encloses(i2, v));
      }
      // The square rule beats the product rule by 2 rx ry in radius (up to
      // rounding, relative to the magnitudes).
      const double slack = 1e-12 * (sqr(mag(X)) + sqr(mag(Y)));
      REQUIRE(width(a2) <= width(a1) + slack);
      // With equal radii AA's (x + y)(x - y) is never wider than IA's.
      if (equal_radii) REQUIRE(width(a1) <= width(i1) + slack);
      if (width(a1) < width(i1)) ++aa_product_wins;
    }
    // And it wins for most random boxes too.
    CHECK(aa_product_wins > 10000);
  }
}

// ---- reduced forms and capacity ----

TEST_CASE("reduced AA (N = 1) keeps the ray parameter and encloses", "[affine][capacity]") {
  rng g(3);
  for (int i = 0; i < 2000; ++i) {
    const ray r = random_ray(g);
    const noise_symbol s = noise_symbol::fresh();
    const double t0 = (r.tlo + r.thi) / 2, t1 = (r.thi - r.tlo) / 2;
    const affine<double, 1> t(t0, t1, s);
    const affine<double, 1> f = along(table1::mitchell, r, t);
    REQUIRE(f.size() <= 1);
    // The one slot holds t's symbol: no other symbol is older.
    REQUIRE((f.size() == 0 || f.coefficient(s) != 0));
    for (int j = 0; j < 4; ++j) {
      const ld e = j < 2 ? ld(2 * j - 1) : ld(g.uniform(-1, 1));
      const ld tp = t0 + t1 * e;
      REQUIRE(encloses(to_interval(f), along_at(table1::mitchell, r, tp)));
    }
  }
}

TEST_CASE("a result beyond capacity folds into error()", "[affine][capacity]") {
  const noise_symbol sx = noise_symbol::fresh(), sy = noise_symbol::fresh();
  using a4 = affine<double, 4>;
  const a4 x(1.5, 0.5, sx), y(-0.25, 0.75, sy);
  const a4 p = x * y; // x, y and the product's new symbol
  const a4 q = p * x; // one more: 4, still full AA
  const a4 w = q * y; // a fifth symbol does not fit
  const a4 v = w * q + sqr(w) - x;
  CHECK(p.size() == 3);
  CHECK(p.error() == 0);
  CHECK(q.size() == 4);
  CHECK(q.error() == 0);
  CHECK(w.size() == 4);
  CHECK(w.error() > 0);
  CHECK(v.size() <= 4);
  CHECK(v.error() > 0);
  // The oldest symbols stay tracked.
  CHECK(w.coefficient(sx) != 0);
  CHECK(w.coefficient(sy) != 0);
  CHECK(v.coefficient(sx) != 0);
  // Still enclosures, at every corner and random points.
  rng g(4);
  for (int i = 0; i < 1000; ++i) {
    const ld ex = i < 4 ? ld(i % 2 ? 1 : -1) : ld(g.uniform(-1, 1));
    const ld ey = i < 4 ? ld(i / 2 ? 1 : -1) : ld(g.uniform(-1, 1));
    const ld px = 1.5L + 0.5L * ex, py = -0.25L + 0.75L * ey;
    const ld pp = px * py, pq = pp * px, pw = pq * py;
    REQUIRE(encloses(to_interval(p), pp));
    REQUIRE(encloses(to_interval(q), pq));
    REQUIRE(encloses(to_interval(w), pw));
    REQUIRE(encloses(to_interval(v), pw * pq + pw * pw - px));
  }
  // Folding loses correlation, but not soundness: full AA is no wider.
  using a32 = affine<double, 32>;
  const a32 X(1.5, 0.5, sx), Y(-0.25, 0.75, sy);
  const a32 W = X * Y * X * Y;
  const a32 V = W * (X * Y * X) + sqr(W) - X;
  CHECK(width(V) <= width(v));

  SECTION("long chains of a random kind never exceed N") {
    rng h(5);
    for (int i = 0; i < 200; ++i) {
      a4 z(iv(1, 2));
      const a4 u(iv(-1, 1));
      for (int k = 0; k < 20; ++k) {
        switch (h.below(4)) {
        case 0:
          z = z * u + 0.5;
          break;
        case 1:
          z = sqr(z) * 0.25 - u;
          break;
        case 2:
          z = exp(z * 0.1);
          break;
        default:
          z = sin(z) + u;
          break;
        }
        REQUIRE(z.size() <= 4);
        REQUIRE(!has_nan(to_interval(z)));
      }
    }
  }
}

/// The sum of k unit forms on the given symbols, from `first` on: k terms.
template <class A>
A on_symbols(const std::vector<noise_symbol>& s, std::size_t first, std::size_t k) {
  A x(1.0);
  for (std::size_t i = first; i < first + k; ++i)
    x = x + A(0.0, double(i + 1), s[i]);
  return x;
}

/// Every term of x, as (symbol id, coefficient).
template <class A>
std::vector<std::pair<std::uint64_t, double>> terms_of(const A& x) {
  std::vector<std::pair<std::uint64_t, double>> t;
  for (std::size_t i = 0; i < x.size(); ++i)
    t.emplace_back(x.term(i).first.id(), x.term(i).second);
  return t;
}

TEMPLATE_TEST_CASE("merges at the capacity's edge, copies and x + c keep every term",
                   "[affine][capacity]", (affine<double, 4>), (affine<double, 16>),
                   (affine<double, 16, rounding::none>)) {
  using A = TestType;
  constexpr std::size_t n = A::capacity;
  std::vector<noise_symbol> s;
  for (std::size_t i = 0; i < n + 1; ++i)
    s.push_back(noise_symbol::fresh());

  SECTION("disjoint symbols filling N exactly: nothing folds") {
    for (std::size_t a = 0; a <= n; ++a) {
      const A x = on_symbols<A>(s, 0, a), y = on_symbols<A>(s, a, n - a);
      const A z = x + y;
      REQUIRE(z.size() == n);
      REQUIRE(z.error() < 1e-9); // outward: the sums' rounding only
      for (std::size_t i = 0; i < n; ++i)
        REQUIRE(z.coefficient(s[i]) == double(i + 1));
    }
  }
  SECTION("N + 1 disjoint symbols: the newest folds into error()") {
    for (std::size_t a = 1; a <= n; ++a) {
      const A z = on_symbols<A>(s, 0, a) + on_symbols<A>(s, a, n + 1 - a);
      REQUIRE(z.size() == n);
      REQUIRE(z.coefficient(s[n]) == 0);
      REQUIRE(z.error() >= double(n + 1));
      REQUIRE(z.coefficient(s[n - 1]) == double(n));
    }
  }
  SECTION("sizes adding to more than N on shared symbols: nothing is lost") {
    const A x = on_symbols<A>(s, 0, n), y = on_symbols<A>(s, 1, n - 1);
    const A z = x - y; // 2N - 1 terms in, N symbols, N - 1 of them cancel
    REQUIRE(z.size() == 1);
    REQUIRE(z.coefficient(s[0]) == 1.0);
    REQUIRE(z.error() < 1e-9); // outward: the sums' rounding only
    REQUIRE(z.center() == 0);
    const A w = x + y;
    REQUIRE(w.size() == n);
    REQUIRE(w.error() < 1e-9);
    for (std::size_t i = 1; i < n; ++i)
      REQUIRE(w.coefficient(s[i]) == 2.0 * double(i + 1));
  }
  SECTION("copies and x + c, for every size") {
    for (std::size_t k = 0; k <= n; ++k) {
      const A x = on_symbols<A>(s, 0, k);
      const A copy = x;
      A assigned(7.0);
      assigned = x;
      const A shifted = x + 0.5;
      REQUIRE(terms_of(copy) == terms_of(x));
      REQUIRE(terms_of(assigned) == terms_of(x));
      REQUIRE(terms_of(shifted) == terms_of(x));
      REQUIRE(copy.center() == x.center());
      REQUIRE(assigned.error() == x.error());
      REQUIRE(shifted.center() == 1.5);
      REQUIRE(shifted.error() >= x.error());
    }
  }
}

// ---- the parallelogram (Section 5) ----

TEST_CASE("coefficient(s) and radius_excluding(s) read the parallelogram", "[affine][symbols]") {
  const noise_symbol s = noise_symbol::fresh();
  const double t0 = 2, t1 = 0.5;
  const aa t(t0, t1, s);
  CHECK(t.center() == 2);
  CHECK(t.coefficient(s) == 0.5);
  CHECK(t.radius_excluding(s) == 0);
  CHECK(t.coefficient(noise_symbol::fresh()) == 0);
  CHECK(t.coefficient(noise_symbol{}) == 0);

  const aa f = 3 * t + 1;
  CHECK(f.coefficient(s) == 3 * t1);
  CHECK(f.center() == 3 * t0 + 1);
  // Only rounding-error bounds besides s: tiny, and what radius() adds to |f_s|.
  CHECK(f.radius_excluding(s) <= 1e-14);
  CHECK(f.radius_excluding(s) >= f.error());
  CHECK(f.radius() >= 1.5);
  CHECK(f.radius() == Approx(1.5 + f.radius_excluding(s)));

  // sqr(t) = t0^2 + t1^2/2 + 2 t0 t1 e_s +- t1^2/2 (Chebyshev).
  const aa q = sqr(t);
  CHECK(q.coefficient(s) == 2 * t0 * t1);
  CHECK(q.center() == Approx(t0 * t0 + t1 * t1 / 2));
  CHECK(q.radius_excluding(s) >= t1 * t1 / 2);
  CHECK(q.radius_excluding(s) == Approx(t1 * t1 / 2));
  CHECK(q.radius_excluding(s) <= q.radius());

  SECTION("Mitchell along rays: f(t0 + t1 e) lies in f0 + f_s e +- R") {
    rng g(6);
    for (int i = 0; i < 2000; ++i) {
      const ray r = random_ray(g);
      const double c = (r.tlo + r.thi) / 2, w = (r.thi - r.tlo) / 2;
      const noise_symbol ts = noise_symbol::fresh();
      const aa fm = along(table1::mitchell, r, aa(c, w, ts));
      const affine<double, 1> f1 = along(table1::mitchell, r, affine<double, 1>(c, w, ts));
      for (int j = 0; j < 8; ++j) {
        const ld e = j < 2 ? ld(2 * j - 1) : ld(g.uniform(-1, 1));
        const ld v = along_at(table1::mitchell, r, c + w * ld(e));
        const ld m = fm.center() + ld(fm.coefficient(ts)) * e;
        const ld m1 = f1.center() + ld(f1.coefficient(ts)) * e;
        INFO("ray " << i << ", e = " << double(e) << ", f = " << fm);
        REQUIRE(std::abs(v - m) <= fm.radius_excluding(ts));
        REQUIRE(std::abs(v - m1) <= f1.radius_excluding(ts));
      }
      // The band is thinner than the range unless f is flat in t.
      REQUIRE(fm.radius_excluding(ts) <= fm.radius());
    }
  }
}

// ---- min_range and Chebyshev ----

TEST_CASE("min_range is never wider than IA", "[affine][approximation]") {
  using mr = affine<double, 16, rounding::outward, approx::min_range>;
  rng g(7);
  long cases = 0;
  const auto no_wider = [&](const iv& a, const iv& i, const char* what, const iv& X) {
    ++cases;
    INFO(what << " on " << X << ": AA " << a << ", IA " << i);
    // Relative 1e-12 of the magnitudes that enter: the result's, and
    // alpha x0's, with alpha at most the secant slope.
    const double slope = width(X) > 0 ? width(i) / width(X) : 0;
    REQUIRE(width(a) <= width(i) + 1e-12 * (mag(i) + slope * mag(X)));
    REQUIRE(contains(a, i.lower()));
    REQUIRE(contains(a, i.upper()));
  };
  for (int k = 0; k < 20000; ++k) {
    const double scale = std::pow(10.0, g.uniform(-6, 6));
    const iv X = random_box(g, scale);
    // Positive, and clear of 0 by more than rounding: the form's range
    // [x0 - r, x0 + r] of [1e-300, 1] reaches 0, where log and 1/x are entire.
    const iv P = abs(X) + 1e-9 * mag(X);
    const iv E = X / scale * 20.0; // exp: arguments up to 40
    const mr x(X), p(P), n(-P), e(E);
    // IA on the same input: the form's range, which rounding made a little
    // wider than the box it came from.
    const iv x_ = to_interval(x), p_ = to_interval(p), n_ = to_interval(n), e_ = to_interval(e);
    no_wider(to_interval(sqr(x)), sqr(x_), "sqr", x_);
    no_wider(to_interval(sqrt(p)), sqrt(p_), "sqrt", p_);
    no_wider(to_interval(log(p)), log(p_), "log", p_);
    no_wider(to_interval(1.0 / p), 1.0 / p_, "1/x", p_);
    no_wider(to_interval(1.0 / n), 1.0 / n_, "1/x", n_);
    no_wider(to_interval(exp(e)), exp(e_), "exp", e_);
    // Against the box itself only rounding separates them.
    REQUIRE(width(to_interval(sqrt(p))) <= width(sqrt(P)) * (1 + 1e-6) + 1e-12 * mag(sqrt(P)));
  }
  CHECK(cases == 120000);
}

TEST_CASE("Chebyshev sqr of x in [1, 3] is [0, 9], min_range's [1, 9]", "[affine][approximation]") {
  const iv X(1, 3);
  const iv c = to_interval(sqr(aa(X)));
  CHECK(c.lower() == Approx(0).margin(1e-12));
  CHECK(c.upper() == Approx(9));
  const iv m = to_interval(sqr(affine<double, 16, rounding::outward, approx::min_range>(X)));
  CHECK(m.lower() == Approx(1));
  CHECK(m.upper() == Approx(9));
  // Chebyshev's extra width pays back in correlation: sqr(x) - 4x is
  // x0^2 + r^2/2 - 4 x0 +- r^2/2 = [-4, -3], the exact range; IA's is [-11, 5].
  const aa x(X);
  const iv d = to_interval(sqr(x) - 4.0 * x);
  CHECK(d.lower() == Approx(-4));
  CHECK(d.upper() == Approx(-3));
  CHECK(width(sqr(X) - 4.0 * X) == Approx(16));
}

// ---- min and max ----

TEST_CASE("min and max: the certain operand itself, else (x + y -+ |x - y|)/2",
          "[affine][minmax]") {
  SECTION("where the order is certain, the operand, symbols and all") {
    const aa x(iv(-1, 2));
    const aa m = min(x, x + 1.0), M = max(x - 3.0, x);
    REQUIRE(x.size() == 1);
    const noise_symbol s = x.term(0).first;
    CHECK(m.coefficient(s) == x.coefficient(s));
    CHECK(m.center() == x.center());
    CHECK(M.coefficient(s) == x.coefficient(s));
    // IA would not know: [-1, 2] and [0, 3] overlap.
    CHECK(to_interval(min(x, x + 1.0)) == to_interval(x));
    CHECK(to_interval(max(x, 5.0)) == iv(5.0));
  }
  SECTION("where it is not, correlation is kept: min(x, 2 - x) on [0, 2] is [0, 1]") {
    const aa x(iv(0, 2));
    const iv m = to_interval(min(x, 2.0 - x)), M = to_interval(max(x, 2.0 - x));
    CHECK(m.lower() == Approx(0).margin(1e-12));
    CHECK(m.upper() == Approx(1));
    CHECK(M.lower() == Approx(1));
    CHECK(M.upper() == Approx(2));
    // IA: min([0, 2], [0, 2]) = [0, 2].
    CHECK(width(min(iv(0, 2), 2.0 - iv(0, 2))) == Approx(2));
  }
  SECTION("random forms, reduced and full, enclose min and max at every point") {
    rng g(23);
    long points = 0;
    for (int k = 0; k < 20000; ++k) {
      const iv X = random_box(g), Y = random_box(g);
      const double c = g.uniform(-4, 4);
      const aa x(X), y(Y);
      const affine<double, 1> x1(X), y1(Y);
      // Correlated operands too: x against a function of itself.
      const aa u = x * c + 1.0;
      const iv ranges[] = {to_interval(min(x, y)),   to_interval(max(x, y)),
                           to_interval(min(x1, y1)), to_interval(max(x1, y1)),
                           to_interval(min(x, u)),   to_interval(max(u, x))};
      for (int j = 0; j < 4; ++j) {
        const ld px = point_in(g, X), py = point_in(g, Y), pu = px * c + 1;
        const ld expected[] = {std::min(px, py), std::max(px, py), std::min(px, py),
                               std::max(px, py), std::min(px, pu), std::max(pu, px)};
        for (int r = 0; r < 6; ++r) {
          ++points;
          INFO(X << ", " << Y << ", c = " << c << ": case " << r << ", " << ranges[r]);
          REQUIRE(encloses(ranges[r], expected[r]));
        }
      }
    }
    CHECK(points == 480000);
  }
}

// ---- degenerate inputs ----

TEST_CASE("degenerate inputs give entire or empty, never NaN", "[affine][degenerate]") {
  SECTION("non-finite constants and unbounded intervals are entire") {
    for (const double c : {nan_v, inf, -inf}) {
      CAPTURE(c);
      CHECK(to_interval(aa(c)).is_entire());
      CHECK(to_interval(aa(c) + 1.0).is_entire());
      CHECK(to_interval(aa(1.0) * c).is_entire());
      CHECK(to_interval(aa(iv(1, 2)) + c).is_entire());
      CHECK(to_interval(aa(c, 1, noise_symbol::fresh())).is_entire());
      CHECK(to_interval(aa(0, c, noise_symbol::fresh())).is_entire());
    }
    CHECK(to_interval(aa(iv::entire())).is_entire());
    CHECK(to_interval(aa(iv(0, inf))).is_entire());
    CHECK(to_interval(aa(iv(-inf, -1))).is_entire());
    // Finite bounds whose radius overflows: still enclosed.
    const double big = std::numeric_limits<double>::max();
    const iv wide = to_interval(aa(iv(-big, big)));
    CHECK(wide.lower() <= -big);
    CHECK(wide.upper() >= big);
    CHECK(to_interval(aa::entire()).is_entire());
    CHECK(to_interval(aa::entire() * 0.0).is_entire());
    CHECK(to_interval(aa(0.0) * aa::entire()).is_entire());
  }
  SECTION("1/x and x/y with 0 in the range are entire") {
    CHECK(to_interval(1.0 / aa(iv(-1, 2))).is_entire());
    CHECK(to_interval(1.0 / aa(iv(0, 2))).is_entire());
    CHECK(to_interval(1.0 / aa(iv(-2, 0))).is_entire());
    CHECK(to_interval(1.0 / aa(0.0)).is_entire());
    CHECK(to_interval(aa(iv(1, 2)) / aa(iv(-1, 1))).is_entire());
    CHECK(to_interval(aa(iv(1, 2)) / 0.0).is_entire());
    CHECK(to_interval(pow(aa(iv(-1, 1)), -2)).is_entire());
  }
  SECTION("sqrt and log outside their domain") {
    CHECK(to_interval(sqrt(aa(iv(-2, -1)))).is_empty());
    CHECK(to_interval(sqrt(aa(-1.0))).is_empty());
    CHECK(to_interval(log(aa(iv(-2, -1)))).is_empty());
    CHECK(to_interval(log(aa(0.0))).is_empty());
    // Reaching 0: log is unbounded below there.
    CHECK(to_interval(log(aa(iv(0, 1)))).is_entire());
    CHECK(to_interval(log(aa(iv(-1, 1)))).is_entire());
    // Partly negative: the valid part.
    const iv s = to_interval(sqrt(aa(iv(-1, 4))));
    CHECK(s.lower() <= 0);
    CHECK(s.upper() >= 2);
    CHECK(s.upper() <= 2.5 + 1e-12);
    CHECK(contains(to_interval(sqrt(aa(0.0))), 0.0));
    // Empty propagates as some interval, never NaN.
    const aa e = sqrt(aa(-1.0));
    for (const aa& r : {e + 1.0, e * 2.0, e + e, e * e, sqr(e), exp(e), sin(e), 1.0 / e, abs(e)})
      CHECK(!has_nan(to_interval(r)));
  }
  SECTION("no NaN from any operation on any degenerate pair") {
    const double big = std::numeric_limits<double>::max();
    const std::vector<aa> xs = {aa(0.0),
                                aa(nan_v),
                                aa(inf),
                                aa(iv(-big, big)),
                                aa(big),
                                aa(iv(big / 2, big)),
                                aa::entire(),
                                aa::empty(),
                                aa(5e-324),
                                aa(iv(-1, 1)),
                                aa(iv(-1e-300, 1e-300))};
    long n = 0;
    for (const aa& x : xs) {
      for (const aa& y : xs) {
        for (const aa& r : {x + y, x - y, x * y, x / y, min(x, y), max(x, y)}) {
          INFO(x << " and " << y << " give " << r);
          CHECK(!has_nan(to_interval(r)));
          ++n;
        }
      }
      for (const aa& r : {-x, sqr(x), pow(x, 3), pow(x, -3), sqrt(x), exp(x), log(x), sin(x),
                          cos(x), abs(x), x * big, x / 1e-300, 1.0 / x}) {
        INFO(x << " gives " << r);
        CHECK(!has_nan(to_interval(r)));
        ++n;
      }
    }
    CHECK(n == long(xs.size() * (xs.size() * 6 + 13)));
  }
}

// ---- threads ----

TEST_CASE("threads: the same inputs give the same ranges, symbols never collide",
          "[affine][threads]") {
  rng g(8);
  std::vector<ray> rays(48);
  for (ray& r : rays)
    r = random_ray(g);
  const auto evaluate = [&](const ray& r) {
    return to_interval(along(table1::mitchell, r, aa(iv(r.tlo, r.thi))));
  };
  std::vector<iv> expected;
  for (const ray& r : rays)
    expected.push_back(evaluate(r));

  SECTION("8 threads evaluating Mitchell at once agree with one thread") {
    constexpr int threads = 8, repeats = 60;
    std::atomic<long> mismatches{0}, evaluations{0};
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k)
      pool.emplace_back([&] {
        for (int rep = 0; rep < repeats; ++rep)
          for (std::size_t i = 0; i < rays.size(); ++i) {
            const iv r = evaluate(rays[i]);
            if (!(r.lower() == expected[i].lower() && r.upper() == expected[i].upper()))
              ++mismatches;
            ++evaluations;
          }
      });
    for (std::thread& t : pool)
      t.join();
    CHECK(mismatches.load() == 0);
    CHECK(evaluations.load() == threads * repeats * long(rays.size()));
  }

  SECTION("fresh symbols from different threads are distinct") {
    constexpr int threads = 8, per_thread = 20000;
    std::vector<std::vector<std::uint64_t>> ids(threads);
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k)
      pool.emplace_back([&ids, k] {
        for (int i = 0; i < per_thread; ++i)
          ids[k].push_back(noise_symbol::fresh().id());
      });
    for (std::thread& t : pool)
      t.join();
    std::vector<std::uint64_t> all;
    for (const auto& v : ids) {
      CHECK(std::is_sorted(v.begin(), v.end())); // each thread counts upwards
      all.insert(all.end(), v.begin(), v.end());
    }
    std::sort(all.begin(), all.end());
    CHECK(std::adjacent_find(all.begin(), all.end()) == all.end());
    CHECK(all.front() != noise_symbol{}.id());
    CHECK(all.size() == std::size_t(threads) * per_thread);
  }

  SECTION("forms made on two threads combine soundly") {
    constexpr int n = 500;
    std::vector<iv> X(n), Y(n);
    for (int i = 0; i < n; ++i)
      X[i] = random_box(g), Y[i] = random_box(g);
    // This thread's symbols are older than both workers' (sorted inserts).
    const aa here(iv(0, 1));
    std::vector<aa> xs(n), x2s(n), ys(n), y2s(n);
    std::thread a([&] {
      for (int i = 0; i < n; ++i)
        xs[i] = aa(X[i]), x2s[i] = xs[i] * xs[i] + xs[i];
    });
    std::thread b([&] {
      for (int i = 0; i < n; ++i)
        ys[i] = aa(Y[i]), y2s[i] = sqr(ys[i]) - 3.0 * ys[i];
    });
    a.join();
    b.join();
    for (int i = 0; i < n; ++i) {
      const aa &x = xs[i], &y = ys[i], &x2 = x2s[i], &y2 = y2s[i];
      const aa sum = x2 + y2;
      const aa prod = x2 * y2 + x; // a new symbol from this thread, older ids
      // Symbols matched across threads: (x2 + y2) - y2 - x2 cancels to
      // rounding level, where mismatched symbols would add the widths.
      const double level = width(x2) + width(y2) + mag(to_interval(x2)) + mag(to_interval(y2));
      CHECK(width((x2 + y2) - y2) <= width(x2) + 1e-12 * level);
      CHECK(width(((x2 + y2) - y2) - x2) <= 1e-12 * level);
      for (int j = 0; j < 4; ++j) {
        const ld px = point_in(g, X[i]), py = point_in(g, Y[i]);
        const ld vx2 = px * px + px, vy2 = py * py - 3 * py;
        REQUIRE(encloses(to_interval(x + y), px + py));
        REQUIRE(encloses(to_interval(x * y), px * py));
        REQUIRE(encloses(to_interval(sum), vx2 + vy2));
        REQUIRE(encloses(to_interval(prod), vx2 * vy2 + px));
        const ld ph = ld(g.uniform());
        REQUIRE(encloses(to_interval(prod * here - y), (vx2 * vy2 + px) * ph - py));
      }
    }
  }
}

// ---- rounding::none ----

TEST_CASE("rounding::none works and is at least as tight as outward", "[affine][rounding]") {
  using fast = affine<double, 16, rounding::none>;
  rng g(9);
  long none_misses = 0;
  for (int i = 0; i < 2000; ++i) {
    const ray r = random_ray(g);
    const auto check = [&](const auto& h) {
      const iv safe = to_interval(along(h, r, aa(iv(r.tlo, r.thi))));
      const auto quick = to_interval(along(h, r, fast(fast::interval_type(r.tlo, r.thi))));
      REQUIRE(quick.lower() >= safe.lower());
      REQUIRE(quick.upper() <= safe.upper());
      for (int j = 0; j < 4; ++j) {
        const ld t = r.tlo + (ld(r.thi) - r.tlo) * ld(g.uniform());
        const ld v = along_at(h, r, t);
        // outward encloses; none only up to rounding (a relative 1e-9 here).
        REQUIRE(encloses(safe, v));
        const double slack = 1e-9 * (1 + std::abs(quick.lower()) + std::abs(quick.upper()));
        REQUIRE(ld(quick.lower()) - slack <= v);
        REQUIRE(v <= ld(quick.upper()) + slack);
        if (!(ld(quick.lower()) <= v && v <= ld(quick.upper()))) ++none_misses;
      }
    };
    check(table1::mitchell);
    check(table1::torus);
    check(table1::double_torus_expanded);
  }
  // The example, unrounded: [4 - u^2, 4] to the last bits.
  const fast x(fast::interval_type(1.5, 2.5));
  const auto y = to_interval(x * (4.0 - x));
  CHECK(y.lower() == Approx(3.75));
  CHECK(y.upper() == Approx(4));
  INFO("points outside the rounding::none range: " << none_misses);
  CHECK(none_misses < 100);
}

// Tests for rangecast/dual.hpp: dual<double> derivatives against known
// answers for every function and the chain rule along a ray (checked against
// hand-derived gradients of the Table 1 surfaces); dual<interval> and
// dual<affine> derivative parts enclose f' over the whole input (random
// containment); kinks (abs at 0, min and max at ties); constants.
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/io.hpp>

#include "test_support.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <tuple>

using namespace rangecast;
using ld = long double;
using rctest::rng;

namespace {

using iv = interval<double>;
using aa = affine<double, 8>;
using dd = dual<double>;
using di = dual<iv>;
using da = dual<aa>;

bool encloses(const iv& r, ld v) { return ld(r.lower()) <= v && v <= ld(r.upper()); }
/// r encloses [lo, hi] and exceeds it by rounding only.
bool near(const iv& r, double lo, double hi) {
  return r.lower() <= lo && hi <= r.upper() && r.lower() >= lo - 1e-12 * (1 + std::abs(lo)) &&
         r.upper() <= hi + 1e-12 * (1 + std::abs(hi));
}

/// The derivative of f at x, by dual<double>.
template <class F>
double d_at(F f, double x) {
  return f(dd::variable(x)).derivative();
}
/// The value.
template <class F>
double v_at(F f, double x) {
  return f(dd::variable(x)).value();
}

} // namespace

// ---- dual<double>: known answers ----

TEST_CASE("dual<double>: derivatives of every function", "[dual][known]") {
  using std::cos, std::exp, std::log, std::sin, std::sqrt;
  SECTION("arithmetic") {
    CHECK(d_at([](dd x) { return x + 2.0; }, 3) == 1);
    CHECK(d_at([](dd x) { return 2.0 - x; }, 3) == -1);
    CHECK(d_at([](dd x) { return -x; }, 3) == -1);
    CHECK(d_at([](dd x) { return 5.0 * x - x * 2.0; }, 3) == 3);
    CHECK(d_at([](dd x) { return x * x * x; }, 2) == 12);
    CHECK(d_at([](dd x) { return x / 4.0; }, 3) == 0.25);
    CHECK(d_at([](dd x) { return 6.0 / x; }, 2) == -1.5);
    // (x / (x^2 + 1))' = (1 - x^2) / (x^2 + 1)^2: -3/25 at 2.
    CHECK(d_at([](dd x) { return x / (x * x + 1.0); }, 2) == Approx(-3.0 / 25));
    CHECK(v_at([](dd x) { return x / (x * x + 1.0); }, 2) == Approx(0.4));
    // Two variables: d(x y) = y dx + x dy.
    const dd x(2, 1), y(5, -3);
    CHECK((x * y).derivative() == 5 * 1 + 2 * -3);
    CHECK((x / y).derivative() == Approx((1 * 5 - 2 * -3) / 25.0));
    CHECK((x - y).derivative() == 4);
  }
  SECTION("sqr and pow") {
    CHECK(d_at([](dd x) { return sqr(x); }, 3) == 6);
    CHECK(d_at([](dd x) { return sqr(x); }, -1.5) == -3);
    for (int n = -3; n <= 6; ++n) {
      CAPTURE(n);
      const double x = 1.5;
      CHECK(d_at([n](dd v) { return pow(v, n); }, x) == Approx(n * std::pow(x, n - 1)));
      CHECK(v_at([n](dd v) { return pow(v, n); }, x) == Approx(std::pow(x, n)));
      CHECK(d_at([n](dd v) { return pow(v, n); }, -0.5) == Approx(n * std::pow(-0.5, n - 1)));
    }
    CHECK(d_at([](dd x) { return pow(x, 0); }, 0) == 0);
    CHECK(d_at([](dd x) { return pow(x, 1); }, 0) == 1);
  }
  SECTION("elementary functions") {
    CHECK(d_at([](dd x) { return sqrt(x); }, 4) == 0.25);
    CHECK(d_at([](dd x) { return exp(x); }, 1) == Approx(std::numbers::e));
    CHECK(d_at([](dd x) { return log(x); }, 2) == 0.5);
    CHECK(d_at([](dd x) { return sin(x); }, 0.5) == Approx(cos(0.5)));
    CHECK(d_at([](dd x) { return cos(x); }, 0.5) == Approx(-sin(0.5)));
    CHECK(d_at([](dd x) { return abs(x); }, -2) == -1);
    CHECK(d_at([](dd x) { return abs(x); }, 3) == 1);
    // At 0 a double can hold one slope only: 0, the subgradient's midpoint.
    CHECK(d_at([](dd x) { return abs(x); }, 0) == 0);
    // sqrt at 0: the slope is infinite.
    CHECK(std::isinf(d_at([](dd x) { return sqrt(x); }, 0)));
  }
  SECTION("min and max") {
    const auto mn = [](dd x) { return min(x, dd(2.0)); };
    const auto mx = [](dd x) { return max(3.0 * x, dd(2.0)); };
    CHECK(d_at(mn, 1) == 1);
    CHECK(d_at(mn, 3) == 0);
    CHECK(v_at(mn, 3) == 2);
    CHECK(d_at(mx, 1) == 3);
    CHECK(d_at(mx, 0.5) == 0);
    CHECK(v_at(mx, 0.5) == 2);
    // Two variables: the smaller one's derivative.
    const dd x(1, 4), y(2, -7);
    CHECK(min(x, y).derivative() == 4);
    CHECK(max(x, y).derivative() == -7);
  }
  SECTION("compositions") {
    CHECK(d_at([](dd x) { return exp(sin(x)); }, 0.3) == Approx(cos(0.3) * exp(sin(0.3))));
    CHECK(d_at([](dd x) { return sqrt(1.0 + sqr(x)); }, 2) == Approx(2 / sqrt(5.0)));
    CHECK(d_at([](dd x) { return log(sqr(x) + 1.0); }, 3) == Approx(0.6));
    CHECK(d_at([](dd x) { return sin(x) * cos(x); }, 0.7) == Approx(cos(1.4)));
    CHECK(d_at([](dd x) { return 1.0 / sqrt(x); }, 4) == Approx(-1.0 / 16));
  }
}

TEST_CASE("dual<double>: gradients and the chain rule along a ray", "[dual][known][table1]") {
  rng g(21);
  // Each surface: the partial derivatives by unit seeds, and d/dt h(E + t v)
  // along rays, against the hand-derived gradients.
  const auto check = [&](const char* name, auto h, auto grad) {
    for (int i = 0; i < 500; ++i) {
      const double p[3] = {g.uniform(-2, 2), g.uniform(-2, 2), g.uniform(-2, 2)};
      const auto gr = grad(p[0], p[1], p[2]);
      const double scale = 1 + std::abs(double(gr[0])) + std::abs(double(gr[1])) +
                           std::abs(double(gr[2])) + std::abs(h(p[0], p[1], p[2]));
      INFO(name << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      for (int k = 0; k < 3; ++k) {
        dd q[3] = {dd(p[0]), dd(p[1]), dd(p[2])};
        q[k] = dd::variable(p[k]);
        const dd f = h(q[0], q[1], q[2]);
        CHECK(f.value() == Approx(h(p[0], p[1], p[2])));
        CHECK(f.derivative() == Approx(double(gr[k])).margin(1e-12 * scale));
      }
      // Along E + t v: f'(t) = grad h . v.
      const double e[3] = {g.uniform(-5, 5), g.uniform(-5, 5), g.uniform(-5, 5)};
      const double v[3] = {g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1)};
      const double t0 = g.uniform(0, 8);
      const dd t = dd::variable(t0);
      const dd f = h(e[0] + t * v[0], e[1] + t * v[1], e[2] + t * v[2]);
      const ld x = e[0] + ld(t0) * v[0], y = e[1] + ld(t0) * v[1], z = e[2] + ld(t0) * v[2];
      const auto gp = grad(x, y, z);
      const ld expected = gp[0] * v[0] + gp[1] * v[1] + gp[2] * v[2];
      const double s = 1 + std::abs(double(gp[0])) + std::abs(double(gp[1])) +
                       std::abs(double(gp[2])) + std::abs(double(h(x, y, z)));
      CHECK(f.derivative() == Approx(double(expected)).margin(1e-11 * s));
      // And against a central difference, independent of both.
      const double step = 1e-5;
      const auto at = [&](double tt) {
        return h(e[0] + tt * v[0], e[1] + tt * v[1], e[2] + tt * v[2]);
      };
      CHECK(f.derivative() ==
            Approx((at(t0 + step) - at(t0 - step)) / (2 * step)).epsilon(1e-5).margin(1e-5 * s));
    }
  };
  check("mitchell", table1::mitchell, table1::mitchell_grad);
  check("sphere", table1::sphere, table1::sphere_grad);
  check("drop", table1::drop, table1::drop_grad);
  check("drop+", table1::drop_expanded, table1::drop_expanded_grad);
  check("torus", table1::torus, table1::torus_grad);
  check("double torus", table1::double_torus, table1::double_torus_grad);
  check("double torus+", table1::double_torus_expanded, table1::double_torus_expanded_grad);
  check("six-peak", table1::six_peak, table1::six_peak_grad);
  check("steiner", table1::steiner, table1::steiner_grad);
}

// ---- dual<interval> and dual<affine>: enclosures of f' ----

namespace {

/// Test functions of one variable with their derivatives, smooth except for
/// the kinks of abs, min and max.
const auto f1 = [](auto x) { return exp(sin(x)) * sqrt(x) + log(1.0 + sqr(x)); };
ld f1_d(ld x) {
  return std::exp(std::sin(x)) * (std::cos(x) * std::sqrt(x) + 1 / (2 * std::sqrt(x))) +
         2 * x / (1 + x * x);
}
const auto f2 = [](auto x) { return pow(x, 3) / (1.0 + sqr(x)) - cos(x) * abs(x - 1.0); };
ld f2_d(ld x) {
  const ld q = 1 + x * x;
  return (3 * x * x + x * x * x * x) / (q * q) + std::sin(x) * std::abs(x - 1) -
         std::cos(x) * (x > 1 ? 1 : -1);
}
const auto f3 = [](auto x) { return min(sqr(x), 2.0 - x) + max(x, cos(x)) * 3.0; };
ld f3_d(ld x) { return (x * x < 2 - x ? 2 * x : -1) + 3 * (x > std::cos(x) ? 1 : -std::sin(x)); }

template <class X>
X make(double lo, double hi);
template <>
iv make<iv>(double lo, double hi) {
  return {lo, hi};
}
template <>
aa make<aa>(double lo, double hi) {
  return aa(iv(lo, hi));
}

} // namespace

using inner_types = std::tuple<iv, aa>;

TEMPLATE_LIST_TEST_CASE("dual<X>: the derivative part encloses f' over the input",
                        "[dual][containment]", inner_types) {
  using X = TestType;
  using D = dual<X>;
  rng g(22);
  long points = 0;
  const auto run = [&](const char* name, auto f, auto fd) {
    for (int i = 0; i < 20000; ++i) {
      const double lo = g.uniform(0.1, 3);
      const double hi = std::min(3.0, lo + std::pow(10.0, g.uniform(-10, 0.3)));
      const D r = f(D::variable(make<X>(lo, hi)));
      const iv F = to_interval(r), G = to_interval(r.derivative());
      for (int j = 0; j < 3; ++j) {
        const ld p = lo + (ld(hi) - lo) * ld(g.uniform());
        INFO(name << " on [" << lo << ", " << hi << "] at " << double(p) << ": F = " << F
                  << ", G = " << G);
        REQUIRE(encloses(F, f(p)));
        REQUIRE(encloses(G, fd(p)));
        ++points;
      }
    }
  };
  run("f1", f1, f1_d);
  run("f2", f2, f2_d);
  run("f3", f3, f3_d);

  {
    // Mitchell along rays, and monotonicity where 0 is not in G.
    long monotone = 0;
    for (int i = 0; i < 20000; ++i) {
      double e[3], v[3];
      for (double& c : e)
        c = g.uniform(-4, 4);
      for (int k = 0; k < 3; ++k)
        v[k] = (g.uniform(-1, 1) - e[k]) / 4;
      const double lo = g.uniform(0, 8), hi = lo + std::pow(10.0, g.uniform(-8, 0));
      const D t = D::variable(make<X>(lo, hi));
      const D r = table1::mitchell(e[0] + t * v[0], e[1] + t * v[1], e[2] + t * v[2]);
      const iv F = to_interval(r), G = to_interval(r.derivative());
      const auto at = [&](ld tt) {
        return table1::mitchell(e[0] + tt * v[0], e[1] + tt * v[1], e[2] + tt * v[2]);
      };
      const auto slope = [&](ld tt) {
        const auto gr = table1::mitchell_grad(e[0] + tt * v[0], e[1] + tt * v[1], e[2] + tt * v[2]);
        return gr[0] * v[0] + gr[1] * v[1] + gr[2] * v[2];
      };
      ld previous = at(lo);
      for (int j = 0; j <= 4; ++j) {
        const ld p = lo + (ld(hi) - lo) * j / 4;
        REQUIRE(encloses(F, at(p)));
        REQUIRE(encloses(G, slope(p)));
        // G > 0: f rises across the interval (the hybrid method's test),
        // up to the long double reference's rounding.
        const ld tol = 1e-15L * (1 + std::abs(previous));
        if (j > 0 && G.lower() > 0) REQUIRE(at(p) >= previous - tol);
        if (j > 0 && G.upper() < 0) REQUIRE(at(p) <= previous + tol);
        previous = at(p);
      }
      if (G.lower() > 0 || G.upper() < 0) ++monotone;
    }
    CHECK(monotone > 5000); // the test is not vacuous
  }
  CHECK(points == 180000);
}

TEST_CASE("dual: abs at 0 gives [-1, 1] times the derivative", "[dual][kinks]") {
  SECTION("dual<interval>") {
    CHECK(near(abs(di::variable(iv(0.0))).derivative(), -1, 1));
    CHECK(near(abs(di(iv(0.0), iv(2.0))).derivative(), -2, 2));
    CHECK(near(abs(di::variable(iv(-1, 1))).derivative(), -1, 1));
    CHECK(abs(di::variable(iv(-1, 2))).value() == iv(0, 2));
    // Touching 0 from one side: the one slope there is.
    CHECK(near(abs(di::variable(iv(0, 1))).derivative(), 0, 1));
    CHECK(near(abs(di::variable(iv(-1, 0))).derivative(), -1, 0));
    // Away from 0: +-1.
    CHECK(near(abs(di::variable(iv(1, 2))).derivative(), 1, 1));
    CHECK(near(abs(di(iv(-2, -1), iv(3.0))).derivative(), -3, -3));
  }
  SECTION("dual<affine>") {
    for (const iv& x : {iv(0.0), iv(-1, 1), iv(-1e-3, 2e-3)}) {
      CAPTURE(x);
      CHECK(near(to_interval(abs(da(aa(x), aa(-2.0))).derivative()), -2, 2));
    }
  }
  SECTION("min and max at a tie enclose both slopes") {
    const di x = di::variable(iv(0, 2)), y(iv(0, 2), iv(-3.0));
    const iv dmin = to_interval(min(x, y).derivative()), dmax = to_interval(max(x, y).derivative());
    CHECK(contains(dmin, 1.0));
    CHECK(contains(dmin, -3.0));
    CHECK(contains(dmax, 1.0));
    CHECK(contains(dmax, -3.0));
  }
}

TEST_CASE("dual: constants have derivative 0", "[dual][constants]") {
  CHECK(dd(3.0).derivative() == 0);
  CHECK(dd(3.0).value() == 3);
  CHECK(sqr(exp(sin(dd(0.7)))).derivative() == 0);
  CHECK(pow(dd(2.0), 5).derivative() == 0);
  CHECK(dd::variable(3.0).derivative() == 1);

  CHECK(to_interval(di(iv(1, 2)).derivative()) == iv(0.0));
  CHECK(to_interval(di(2.5).derivative()) == iv(0.0));
  CHECK(to_interval(da(aa(iv(1, 2))).derivative()) == iv(0.0));
  CHECK(to_interval(da(2.5).derivative()) == iv(0.0));
  // Through functions the rounding of 0 * v may leave a denormal width; the
  // derivative stays 0 to the last bit that matters.
  const auto h = [](auto x) { return sqrt(x) * exp(x) + pow(x, 3) / x - min(x, 1.0 - x); };
  for (const iv& d :
       {to_interval(h(di(iv(1, 2))).derivative()), to_interval(h(da(aa(iv(1, 2)))).derivative())}) {
    CAPTURE(d);
    CHECK(contains(d, 0.0));
    CHECK(width(d) <= 1e-300);
  }
}

// Tests for rangecast/record.hpp: generic lambdas recorded into expressions.
// The recorded tape computes on double the lambda's bits at random points,
// and on intervals the lambda's own enclosures (where the operations are
// the same), which hold the point values; Table 1's call operators record to
// the tapes parse() makes of their equations; constants fold and repeated
// subexpressions are shared as in parse(); a CSG lambda renders the same
// first roots with and without shrinking its tape, and without shrinking
// the lambda's own frame. Edge cases: no variables, one variable, a
// variable as the result, pow's exponents, division by constants,
// constants that are not finite, and values used outside their record().
#include "catch.hpp"

#include "agreement.hpp"
#include "raycast_support.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/raycast.hpp>
#include <rangecast/record.hpp>
#include <rangecast/reduced_affine.hpp>
#include <rangecast/surfaces.hpp>

#include "test_support.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

using namespace rangecast;
using rctest::rng;

namespace {

using iv = interval<double>;

static_assert(tape_number<recorded>);
static_assert(std::is_trivially_copyable_v<recorded>);

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// Every operation of the API, with constants on either side, defined on
/// all of [-2, 2]^3.
const auto everything = [](const auto& x, const auto& y, const auto& z) {
  auto s = 2.0 * x - y / 3.0 + (1.0 - z) * (y + 0.5) - 4.0 / (2.5 + sin(z));
  s += sqrt(sqr(x) + sqr(y) + 1.0) * exp(-abs(z)) / (2.0 + cos(x * y));
  s -= log(1.0 + sqr(z)) * pow(x, 3) - pow(y - 3.0, -2) + pow(z, 0) + pow(x + z, 1);
  s *= 0.75;
  s /= 1.5 + max(min(x, y), z - 1.0) * 0.125;
  return min(s, max(-s, x - y) * 2.0 + 1.0) - 3.0;
};

std::array<iv, 3> random_box(rng& g) {
  std::array<iv, 3> b;
  for (iv& v : b) {
    const double lo = g.uniform(-2, 2), hi = g.uniform(lo, 2);
    v = iv(lo, hi);
  }
  return b;
}

scene balls_view() {
  scene s;
  s.bounds = {glm::dvec3(-1.25), glm::dvec3(1.25)};
  s.view = camera{{2.6, -3.4, 2.2}, {0, 0, 0}, {0, 0, 1}, 44};
  return s;
}

/// A union of balls, minus a slab, with a loop in C++: what a model written
/// in C++ looks like.
const auto balls = [](const auto& x, const auto& y, const auto& z) {
  rng g(5);
  auto d = sqrt(sqr(x) + sqr(y) + sqr(z)) - 0.6;
  for (int k = 0; k < 12; ++k) {
    const double cx = g.uniform(-0.8, 0.8), cy = g.uniform(-0.8, 0.8), cz = g.uniform(-0.8, 0.8);
    d = min(d, sqrt(sqr(x - cx) + sqr(y - cy) + sqr(z - cz)) - g.uniform(0.2, 0.45));
  }
  return max(d, -(abs(z) - 0.15));
};

} // namespace

TEST_CASE("a recorded lambda computes the lambda's bits and encloses its values", "[record]") {
  const expression h = record(everything);
  rng g(1);
  for (int k = 0; k < 2000; ++k) {
    const std::array<iv, 3> b = random_box(g);
    const iv e = h(b[0], b[1], b[2]);
    INFO("box " << k);
    CHECK(e == everything(b[0], b[1], b[2]));
    const affine<> a = h(affine<>(b[0]), affine<>(b[1]), affine<>(b[2]));
    for (int p = 0; p < 4; ++p) {
      const double x = g.uniform(b[0].lower(), b[0].upper()),
                   y = g.uniform(b[1].lower(), b[1].upper()),
                   z = g.uniform(b[2].lower(), b[2].upper());
      const double v = h(x, y, z);
      CHECK(same_bits(v, everything(x, y, z)));
      CHECK(contains(e, v));
      CHECK(contains(to_interval(a), v));
    }
  }
}

TEST_CASE("Table 1's call operators record to the tapes of their equations", "[record]") {
  surfaces::for_each([](auto surface) {
    INFO(surface.name);
    const expression from_lambda = record(surface), parsed = parse(surface.equation);
    CHECK(to_string(from_lambda) == to_string(parsed));
    // The same tree; its order (so its slot count) is the call operator's.
    CHECK(from_lambda.operations() == parsed.operations());
  });
  // And an expression, a generic callable itself, records to its own tape.
  const expression e = parse("r = x^2 + y^2; max(r + z^2 - 1, 0.25 - r) - 2/z + x/4");
  CHECK(to_string(record(e)) == to_string(e));
  CHECK(record(e).operations() == e.operations());
}

TEST_CASE("recording shares repeated subexpressions, as parse does", "[record]") {
  // A local used twice is one value; spelled out twice, still one.
  const expression local = record([](const auto& x, const auto& y, const auto&) {
    const auto r = sqr(x) + sqr(y);
    return r * r + r;
  });
  const expression spelled = record([](const auto& x, const auto& y, const auto&) {
    return (sqr(x) + sqr(y)) * (sqr(x) + sqr(y)) + (sqr(x) + sqr(y));
  });
  CHECK(local.operations() == 5);
  CHECK(spelled.operations() == 5);
  CHECK(to_string(local) == to_string(parse("(x^2 + y^2)(x^2 + y^2) + (x^2 + y^2)")));
  // As written: y*x is not x*y (their rounding may differ in AA).
  CHECK(record([](const auto& x, const auto& y, const auto&) {
          return x * y + y * x;
        }).operations() == 3);
  // The unions of balls: a ball a node each, however often the loop reads d.
  CHECK(record(balls).operations() == parse(to_string(record(balls))).operations());
}

TEST_CASE("recording folds constants as parse does, never reassociating", "[record]") {
  using X = recorded;
  // Constants met in f as recorded numbers fold in double; a constant beside
  // a value gives a mixed operation.
  const expression folded = record(
      [](const auto& x, const auto&, const auto&) { return sqrt(X(4.0)) * x + pow(X(2.0), -2); });
  CHECK(to_string(folded) == "2*x + 0.25");
  CHECK(folded.operations() == 2);
  const expression kept =
      record([](const auto& x, const auto&, const auto&) { return x - 1.0 - 0.25; });
  CHECK(to_string(kept) == "x - 1 - 0.25");
  CHECK(kept.operations() == 2);
  CHECK(to_string(record([](const auto& x, const auto& y, const auto& z) {
          return x * 4.0 + 1.0 - y + 2.0 / z - z / 2.0;
        })) == "4*x + 1 - y + 2/z - z/2");
  // min and max take their constants as nodes, as parse makes them.
  CHECK(to_string(record([](const auto& x, const auto&, const auto&) {
          return min(x, 1.0) + max(0.5, x);
        })) == to_string(parse("min(x, 1) + max(0.5, x)")));
}

TEST_CASE("recording: no variables, one, a variable as the result", "[record]") {
  const expression constant = record([](const auto&, const auto&, const auto&) { return 1.5; });
  CHECK(constant.operations() == 1);
  CHECK(constant(7.0, 8.0, 9.0) == 1.5);
  CHECK(constant(iv(-1, 1), iv(0), iv(2)) == iv(1.5));
  const expression six =
      record([](const auto&, const auto&, const auto&) { return recorded(2.0) * 3.0; });
  CHECK(to_string(six) == "6");
  const expression only_x =
      record([](const auto& x, const auto&, const auto&) { return sqr(x) - 1.0; });
  CHECK(only_x.operations() == 2);
  CHECK(only_x(0.5, 100.0, std::numeric_limits<double>::quiet_NaN()) == -0.75);
  const expression y = record([](const auto&, const auto& y, const auto&) { return y; });
  CHECK(y.operations() == 0);
  CHECK(to_string(y) == "y");
  CHECK(y(1.0, 2.0, 3.0) == 2.0);
}

TEST_CASE("recording pow's exponents and divisions by constants", "[record]") {
  for (const int n : {-3, -1, 0, 1, 2, 3, 7}) {
    INFO("n = " << n);
    const auto f = [n](const auto& x, const auto&, const auto&) { return pow(x, n); };
    const expression h = record(f);
    CHECK(to_string(h) == to_string(parse("x^" + std::to_string(n))));
    for (const double x : {-1.5, -0.0, 0.0, 0.3, 2.0})
      CHECK(same_bits(h(x, 0.0, 0.0), f(x, 0.0, 0.0)));
    CHECK(contains(h(iv(0.5, 2), iv(0), iv(0)), f(1.25, 0.0, 0.0)));
  }
  // pow of a constant folds, for negative and zero exponents too.
  CHECK(to_string(record([](const auto&, const auto&, const auto&) {
          return pow(recorded(2.0), -2) + pow(recorded(0.0), 0);
        })) == "1.25");
  const auto quotients = [](const auto& x, const auto& y, const auto& z) {
    return x / 4.0 + 3.0 / y - z / -0.5;
  };
  const expression q = record(quotients);
  CHECK(to_string(q) == "x/4 + 3/y - z/(-0.5)");
  CHECK(same_bits(q(0.7, -1.3, 2.9), quotients(0.7, -1.3, 2.9)));
  // By zero, as the lambda divides on double: infinite, not refused.
  const expression by_zero =
      record([](const auto& x, const auto&, const auto&) { return x / 0.0; });
  CHECK(by_zero(1.0, 0.0, 0.0) == std::numeric_limits<double>::infinity());
}

TEST_CASE("what cannot be recorded is refused", "[record]") {
  const auto two_arguments = [](const auto& x, const auto& y) { return x * y; };
  STATIC_REQUIRE(!recordable<decltype(two_arguments)>);
  STATIC_REQUIRE(recordable<decltype(everything)>);
  using X = recorded;
  CHECK_THROWS_AS(X(std::numeric_limits<double>::infinity()), std::domain_error);
  CHECK_THROWS_AS(record([](const auto& x, const auto&, const auto&) {
                    return x + X(1.0) / 0.0; // folded to inf
                  }),
                  std::domain_error);
  CHECK_THROWS_AS(record([](const auto& x, const auto&, const auto&) {
                    return min(x, std::numeric_limits<double>::infinity());
                  }),
                  std::domain_error);
  CHECK_THROWS_AS(record([](const auto&, const auto&, const auto&) { return log(X(0.0)); }),
                  std::domain_error);
}

TEST_CASE("a recorded value used outside its record() is refused", "[record]") {
  std::optional<recorded> kept;
  const expression h = record([&](const auto& x, const auto& y, const auto&) {
    kept = x;
    return x + y;
  });
  // After the call: the tape is gone, and the value says so.
  CHECK_THROWS_AS(*kept * 2.0, std::logic_error);
  CHECK_THROWS_AS(sqrt(*kept), std::logic_error);
  // In another call: it is not that call's value.
  CHECK_THROWS_AS(record([&](const auto& x, const auto&, const auto&) { return x + *kept; }),
                  std::logic_error);
  CHECK_THROWS_AS(record([&](const auto&, const auto&, const auto&) { return *kept; }),
                  std::logic_error);
  // On another thread during the call.
  bool refused = false;
  record([&](const auto& x, const auto&, const auto&) {
    std::thread([&] {
      try {
        (void)(x * 2.0);
      } catch (const std::logic_error&) {
        refused = true;
      }
    }).join();
    return x;
  });
  CHECK(refused);
  // Calls nest; the outer one goes on after the inner one, whose values
  // it does not take.
  const expression outer = record([&](const auto& x, const auto& y, const auto&) {
    const expression inner = record([&](const auto& u, const auto&, const auto&) {
      CHECK_THROWS_AS(u + x, std::logic_error);
      return sqr(u);
    });
    return x * y + inner(y, y, y);
  });
  CHECK(to_string(outer) == "x*y + y^2");
  // A constant is a number, and stays one after its call.
  std::optional<recorded> two;
  record([&](const auto& x, const auto&, const auto&) {
    two = recorded(1.0) + 1.0;
    return x;
  });
  CHECK(to_string(record([&](const auto& x, const auto&, const auto&) { return *two * x; })) ==
        "2*x");
  CHECK(h(1.0, 2.0, 3.0) == 3.0);
}

TEST_CASE("a recorded CSG lambda renders the same first roots with its tape shrunk",
          "[record][raycast]") {
  const scene s = balls_view();
  const expression h = record(balls);
  for (const bool beams : {true, false}) {
    render_options o;
    o.width = o.height = 32;
    o.threads = 2;
    o.beams = beams;
    o.shrink_tapes = false;
    // Without shrinking, the recorded tape is the lambda, bit for bit.
    const frame lambda = render<iv>(balls, s, o);
    const frame whole = render<iv>(h, s, o);
    INFO((beams ? "beams" : "per ray") << ": " << whole.totals.hits << " hits");
    CHECK(whole.totals.hits > 32 * 32 / 8);
    CHECK(whole.depth == lambda.depth);
    CHECK(whole.status == lambda.status);
    o.shrink_tapes = true;
    for (const frame& shrunk : {render<iv>(h, s, o), render<reduced_affine<>>(h, s, o)}) {
      check_frame(shrunk, s, o);
      const bench::agreement a =
          bench::compare_frames(whole, shrunk, o.tolerance * s.bounds.diagonal());
      CHECK(a.broken.empty());
      CHECK(a.unproven.size() <= a.compared / 100 + 2);
    }
  }
}

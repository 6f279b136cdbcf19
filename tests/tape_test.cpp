// Tests for rangecast/tape.hpp: tapes shrunk to a region. On random CSG
// models (min, max and negation of random quadrics, spheres and planes, some
// touching, some tied), recorded over random boxes in IA, AA and reduced AA:
// the shrunk tape is never longer, computes at every point of the box the
// same double as the whole tape (a decided min is its winner there, bit for
// bit), and its enclosures of sub-boxes and of the box hold those values;
// shrunk again inside a sub-box, the same. A loser that may be undefined on
// the region (sqrt of a possibly negative number) is not decided.
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/reduced_affine.hpp>

#include "csg_support.hpp"
#include "sanitizer.hpp"
#include "test_support.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

using namespace rangecast;
using rctest::rng;

namespace {

using iv = interval<double>;

/// A random box inside [-1.2, 1.2]^3, of side 2^-k for k from 0 to 6.
std::array<iv, 3> random_box(rng& g) {
  const double side = std::ldexp(1.0, -int(g.next() % 7));
  std::array<iv, 3> b;
  for (iv& v : b) {
    const double lo = g.uniform(-1.2, 1.2 - side);
    v = iv(lo, lo + side);
  }
  return b;
}

std::array<iv, 3> sub_box(rng& g, const std::array<iv, 3>& b) {
  std::array<iv, 3> s;
  for (int k = 0; k < 3; ++k) {
    double p = g.uniform(b[k].lower(), b[k].upper()), q = g.uniform(b[k].lower(), b[k].upper());
    if (p > q) std::swap(p, q);
    s[k] = iv(p, q);
  }
  return s;
}

std::array<double, 3> point_in(rng& g, const std::array<iv, 3>& b) {
  std::array<double, 3> p;
  for (int k = 0; k < 3; ++k)
    p[k] = g.coin(0.1) ? (g.coin(0.5) ? b[k].lower() : b[k].upper())
                       : g.uniform(b[k].lower(), b[k].upper());
  return p;
}

/// The box in X: intervals as they are, affine forms over a symbol each.
template <class X>
std::array<X, 3> in(const std::array<iv, 3>& b) {
  if constexpr (std::is_same_v<X, iv>)
    return b;
  else
    return {X(b[0]), X(b[1]), X(b[2])};
}

struct tally {
  std::size_t models = 0, regions = 0, decided = 0, shorter = 0, points = 0;
  std::size_t value_mismatches = 0, not_enclosed = 0, longer = 0;
  std::string first_failure;
};

/// Records tape t over box b in X, shrinks it, and checks the shrunk tape
/// against t there; then again one level down, inside a sub-box.
template <class X>
void check_region(const tape& t, const std::array<iv, 3>& b, rng& g, tally& out, int depth,
                  const std::string& text) {
  detail::tape_record record;
  detail::tape_scratch scratch;
  const auto box = in<X>(b);
  (void)t(box[0], box[1], box[2], record);
  tape shrunk;
  t.shrink(record, shrunk, scratch);
  ++out.regions;
  out.decided += record.decided > 0;
  out.shorter += shrunk.operations() < t.operations();
  const auto fail = [&](std::size_t& counter, const std::string& what) {
    ++counter;
    if (out.first_failure.empty()) out.first_failure = what + " in " + text;
  };
  if (shrunk.operations() > t.operations()) fail(out.longer, "a longer shrunk tape");
  for (int n = 0; n < 8; ++n) {
    const auto p = point_in(g, b);
    ++out.points;
    const double whole = t(p[0], p[1], p[2]), short_one = shrunk(p[0], p[1], p[2]);
    // The same double, or both NaN (outside sqrt's domain on both).
    if (!(whole == short_one || (std::isnan(whole) && std::isnan(short_one))))
      fail(out.value_mismatches,
           "whole " + std::to_string(whole) + " against shrunk " + std::to_string(short_one));
    const auto region = to_interval(shrunk(box[0], box[1], box[2]));
    if (std::isfinite(whole) && !contains(region, whole))
      fail(out.not_enclosed, "the region's enclosure misses " + std::to_string(whole));
  }
  const auto s = sub_box(g, b);
  const auto sub = in<X>(s);
  const auto sub_range = to_interval(shrunk(sub[0], sub[1], sub[2]));
  for (int n = 0; n < 4; ++n) {
    const auto p = point_in(g, s);
    const double v = t(p[0], p[1], p[2]);
    if (std::isfinite(v) && !contains(sub_range, v))
      fail(out.not_enclosed, "a sub-box's enclosure misses " + std::to_string(v));
  }
  if (depth > 0) check_region<X>(shrunk, s, g, out, depth - 1, text);
}

template <class X>
void check_random_models(const char* name) {
  rng g(20261218);
  tally out;
  const int models = int(300 / rctest::sanitizer_divisor);
  for (int m = 0; m < models; ++m) {
    const std::string text = rctest::csg(g, 1 + int(g.next() % 3));
    const expression h = parse(text);
    ++out.models;
    for (int r = 0; r < 6; ++r)
      check_region<X>(h.as_tape(), random_box(g), g, out, 1, text);
  }
  INFO(name << ": " << out.models << " models, " << out.regions << " regions, " << out.decided
            << " with a decided min or max, " << out.shorter << " shrunk shorter; " << out.points
            << " points; " << out.first_failure);
  CHECK(out.value_mismatches == 0);
  CHECK(out.not_enclosed == 0);
  CHECK(out.longer == 0);
  // The test exercises shrinking: most regions decide something.
  CHECK(out.shorter > out.regions / 2);
}

} // namespace

TEST_CASE("a shrunk tape computes the whole tape's values on its region: IA", "[tape]") {
  check_random_models<iv>("ia");
}

TEST_CASE("a shrunk tape computes the whole tape's values on its region: AA", "[tape]") {
  check_random_models<affine<double, 16>>("aa");
}

TEST_CASE("a shrunk tape computes the whole tape's values on its region: reduced AA", "[tape]") {
  check_random_models<reduced_affine<double, 3>>("raa");
}

TEST_CASE("a tape counts its min and max and its sin and cos, shrunk too", "[tape]") {
  const expression h = parse("min(sin(x) + cos(y) + 3, max(z, 2 - z)) + min(x, 5)");
  CHECK(h.as_tape().choices() == 3);
  CHECK(h.as_tape().trigonometric() == 2);
  CHECK(parse("x^2 + y^2 + z^2 - 1").as_tape().trigonometric() == 0);
  CHECK(parse("sin(x) + sin(x)").as_tape().trigonometric() == 1);  // computed once
  CHECK(parse("min(1, 2) + cos(0) + x").as_tape().choices() == 0); // folded away
  CHECK(parse("min(1, 2) + cos(0) + x").as_tape().trigonometric() == 0);
  // Where max(z, 2 - z), that is z, wins the first min, sin and cos are
  // gone with the loser; min(x, 5) is x there.
  detail::tape_record record;
  detail::tape_scratch scratch;
  tape shrunk;
  (void)h.as_tape()(iv(-0.1, 0.1), iv(-0.1, 0.1), iv(1.5, 2), record);
  CHECK(record.decided == 3);
  h.as_tape().shrink(record, shrunk, scratch);
  CHECK(shrunk.trigonometric() == 0);
  CHECK(shrunk.choices() == 0);
  CHECK(shrunk.operations() == parse("z + x").operations());
  CHECK(shrunk(0.05, 0.0, 1.75) == h(0.05, 0.0, 1.75));
}

TEST_CASE("shrinking: known answers", "[tape]") {
  detail::tape_record record;
  detail::tape_scratch scratch;
  tape shrunk;
  const auto shrink = [&](const expression& h, iv x, iv y, iv z) {
    (void)h.as_tape()(x, y, z, record);
    h.as_tape().shrink(record, shrunk, scratch);
    return shrunk.operations();
  };
  SECTION("a union of two balls near one of them keeps that one") {
    const expression h = parse("min(sqrt(x^2 + y^2 + z^2) - 1, sqrt((x - 4)^2 + y^2 + z^2) - 1)");
    CHECK(h.as_tape().choices() == 1);
    const std::size_t left = shrink(h, iv(-0.5, 0.5), iv(-0.5, 0.5), iv(-0.5, 0.5));
    CHECK(record.decided == 1);
    CHECK(record.choices[0] == detail::tape_choice::left);
    CHECK(left == parse("sqrt(x^2 + y^2 + z^2) - 1").operations());
    CHECK(shrink(h, iv(3.5, 4.5), iv(-0.5, 0.5), iv(-0.5, 0.5)) ==
          parse("sqrt((x - 4)^2 + y^2 + z^2) - 1").operations());
    CHECK(record.choices[0] == detail::tape_choice::right);
    // Between the two, neither is decided: the whole tape.
    CHECK(shrink(h, iv(1.5, 2.5), iv(-0.5, 0.5), iv(-0.5, 0.5)) == h.operations());
    CHECK(record.decided == 0);
  }
  SECTION("sides that touch are decided where rounding proves the order") {
    const expression h = parse("min(x, 1 - x)");
    // Up to the touching point 1 - x rounds outward below 0.5: not proven.
    CHECK(shrink(h, iv(0, 0.5), iv(0), iv(0)) == h.operations());
    CHECK(shrink(h, iv(0, 0.499), iv(0), iv(0)) == 0); // just x: no instruction
    CHECK(shrunk(0.499, 0.0, 0.0) == h(0.499, 0.0, 0.0));
    CHECK(shrunk(0.25, 0.0, 0.0) == 0.25);
    CHECK(shrink(h, iv(0.501, 1), iv(0), iv(0)) == 1); // just 1 - x
    CHECK(shrunk(0.75, 0.0, 0.0) == 0.25);
  }
  SECTION("a loser that may be undefined on the region is not decided") {
    // sqrt(y) is undefined for y < 0: min(x, sqrt(y)) is too, so the
    // shrunk tape must not become x there.
    const expression h = parse("min(x, sqrt(y))");
    CHECK(shrink(h, iv(-3, -2), iv(-1, 1), iv(0)) == h.operations());
    CHECK(record.decided == 0);
    // Where y >= 0 it is defined, and decided.
    CHECK(shrink(h, iv(-3, -2), iv(1, 2), iv(0)) == 0);
    // 1 / y, y possibly 0, likewise; a winner that may be undefined is kept.
    CHECK(shrink(parse("max(-5, 1/y)"), iv(0), iv(-1, 1), iv(0)) ==
          parse("max(-5, 1/y)").operations());
    CHECK(shrink(parse("min(sqrt(y) - 10, x)"), iv(0, 1), iv(-1, 1), iv(0)) ==
          parse("sqrt(y) - 10").operations());
  }
  SECTION("a loser whose sign the tape fixes is decided, whatever its enclosure says") {
    // The sum of squares near the origin, in AA: an enclosure dipping below
    // 0 (the three linearized squares' errors add up), so sqrt may leave
    // its domain by what the enclosure alone says; by construction it never
    // does, and the small ball loses to the big one everywhere here.
    const expression h =
        parse("min(sqrt(x^2 + y^2 + z^2) - 0.01, sqrt((x - 10)^2 + y^2 + z^2) - 20)");
    using A = affine<double, 3>;
    const A x(0.0, 1.0, noise_symbol::fresh()), y(0.0, 1.0, noise_symbol::fresh()),
        z(0.0, 1.0, noise_symbol::fresh());
    const A squares = sqr(x - 0.3) + sqr(y + 0.2) + sqr(z - 0.1);
    REQUIRE(to_interval(squares).lower() < 0); // what makes this a test
    const expression near = parse("min(sqrt((x - 0.3)^2 + (y + 0.2)^2 + (z - 0.1)^2) - 0.01, "
                                  "sqrt((x - 10)^2 + y^2 + z^2) - 20)");
    (void)near.as_tape()(x, y, z, record);
    CHECK(record.decided == 1);
    CHECK(record.choices[0] == detail::tape_choice::right);
    near.as_tape().shrink(record, shrunk, scratch);
    CHECK(shrunk.operations() == parse("sqrt((x - 10)^2 + y^2 + z^2) - 20").operations());
    CHECK(h.as_tape().choices() == 1);
    // What fixes no sign stays undecided: sqrt(x - y + 5) may be undefined.
    const expression open = parse("min(sqrt(x - y + 5) - 0.01, sqrt((x - 10)^2 + y^2) - 20)");
    (void)open.as_tape()(iv(-3, 3), iv(-3, 3), iv(0), record);
    CHECK(record.decided == 0);
    // exp is positive, so log(exp(x) + y^2) is defined; log(x^2) is not at 0.
    CHECK(shrink(parse("max(log(exp(x) + y^2), -100)"), iv(-1, 1), iv(-1, 1), iv(0)) ==
          parse("log(exp(x) + y^2)").operations());
    CHECK(shrink(parse("max(log(x^2), -1000)"), iv(-1, 1), iv(0), iv(0)) ==
          parse("max(log(x^2), -1000)").operations());
    // A divisor of fixed sign: 1 / (x^2 + 1) is defined everywhere.
    CHECK(shrink(parse("min(1 / (x^2 + 1), 5)"), iv(-1, 1), iv(0), iv(0)) ==
          parse("1 / (x^2 + 1)").operations());
  }
  SECTION("nested: a min inside a decided max goes with it") {
    const expression h = parse("max(min(x, y) + 10, min(y, z))");
    CHECK(h.as_tape().choices() == 3);
    CHECK(shrink(h, iv(0, 1), iv(0, 1), iv(0, 1)) == parse("min(x, y) + 10").operations());
    CHECK(shrunk.choices() == 1);
  }
  SECTION("a tape with no min or max has nothing to decide") {
    const expression h = parse("x^2 + y^2 + z^2 - 1");
    CHECK(h.as_tape().choices() == 0);
    CHECK(shrink(h, iv(0, 1), iv(0, 1), iv(0, 1)) == h.operations());
    CHECK(record.decided == 0);
    CHECK(shrunk(0.5, 0.5, 0.5) == h(0.5, 0.5, 0.5));
  }
  SECTION("the buffers are reused: shrinking again allocates nothing more") {
    const expression h = parse("min(sqrt(x^2 + y^2 + z^2) - 1, sqrt((x - 4)^2 + y^2 + z^2) - 1)");
    shrink(h, iv(1.5, 2.5), iv(-0.5, 0.5), iv(-0.5, 0.5)); // the longest: buffers at full size
    const std::size_t capacity = scratch.renamed.capacity();
    shrink(h, iv(-0.5, 0.5), iv(-0.5, 0.5), iv(-0.5, 0.5));
    shrink(h, iv(1.5, 2.5), iv(-0.5, 0.5), iv(-0.5, 0.5));
    CHECK(scratch.renamed.capacity() == capacity);
  }
}

// Tests for rangecast/packet.hpp: a packet of N lanes computes in each lane
// exactly what the lane's number type computes alone. Tapes (Table 1's
// equations, random CSG models, and random tapes of every operation built
// from SSA nodes, pow with n = 0, negative and huge n and division by zero
// among them) run on packets of double, interval, affine, reduced AA and
// dual<double, 3> for N = 1, 2, 4, 16 and 24 on random lanes with edges mixed
// in (zeros of both signs, infinities, NaN, empty and entire sets, operands
// outside sqrt's and log's domains beside good ones, ties of min and max),
// and every lane must equal the scalar tape's result bit for bit (NaN equal
// to NaN, empty to empty; affine forms by centre, error and every
// coefficient). The catalog's compiled call operators, the same. Then known
// answers, lanes that must not leak into each other, the default
// constructor, and lane access.
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/io.hpp>
#include <rangecast/packet.hpp>
#include <rangecast/reduced_affine.hpp>
#include <rangecast/surfaces.hpp>
#include <rangecast/tape.hpp>

#include "csg_support.hpp"
#include "sanitizer.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

using namespace rangecast;
using rctest::rng;

namespace {

using iv = interval<double>;
using aa = affine<double, 8>;
using ra = reduced_affine<double, 3>;
using d3 = dual<double, 3>;
using detail::tape_node;
using detail::tape_op;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// ---- bit for bit ----

/// The same bits, or both NaN (of any sign and payload).
bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}
bool same(const iv& a, const iv& b) {
  return (a.is_empty() && b.is_empty()) ||
         (same(a.lower(), b.lower()) && same(a.upper(), b.upper()));
}
bool same(const ra& a, const ra& b) {
  if (to_interval(a).is_empty() && to_interval(b).is_empty()) return true;
  if (!same(a.center(), b.center()) || !same(a.error(), b.error())) return false;
  for (std::size_t k = 0; k < ra::symbols; ++k)
    if (!same(a.coefficient(k), b.coefficient(k))) return false;
  return same(to_interval(a), to_interval(b));
}
/// Full AA: the same centre, error and terms. The symbols a lane's inputs
/// hold (ids below `fresh`) must be the same; those the evaluation made are
/// drawn in another order on packets (instruction by instruction, lane after
/// lane), so only that both are new is checked. Their order in the form is
/// the lane's own either way.
std::uint64_t fresh_from = 0;
bool same(const aa& a, const aa& b) {
  if (to_interval(a).is_empty() && to_interval(b).is_empty()) return true;
  if (!same(a.center(), b.center()) || !same(a.error(), b.error()) || a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto [sa, ca] = a.term(i);
    const auto [sb, cb] = b.term(i);
    if (!same(ca, cb)) return false;
    const bool new_a = sa.id() >= fresh_from, new_b = sb.id() >= fresh_from;
    if (new_a != new_b || (!new_a && sa != sb)) return false;
  }
  return same(to_interval(a), to_interval(b));
}
bool same(const d3& a, const d3& b) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!same(a.partial(i), b.partial(i))) return false;
  return same(a.value(), b.value());
}

std::string text(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}
std::string text(const ra& x) {
  std::ostringstream os;
  os.precision(17);
  os << x.center();
  for (std::size_t k = 0; k < ra::symbols; ++k)
    os << " + " << x.coefficient(k) << "*e" << k;
  os << " +- " << x.error() << " in " << to_interval(x);
  return os.str();
}
template <class X>
std::string text(const X& x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

// ---- random lanes, edges mixed in ----

/// A double: mostly in [-2, 2], now and then an edge.
double random_double(rng& g) {
  static constexpr double edges[] = {0.0,  -0.0,         1.0,   -1.0,    inf,
                                     -inf, not_a_number, 1e300, -1e-300, 0.5};
  if (g.coin(0.2)) return edges[g.below(10)];
  return g.uniform(-2, 2);
}

iv random_interval(rng& g) {
  switch (g.below(24)) {
  case 0:
    return iv::empty();
  case 1:
    return iv::entire();
  case 2:
    return iv(0.0);
  case 3:
    return iv(-g.uniform(0, 2), 0.0); // touches 0 from below: sqrt's and log's edge
  case 4:
    return iv(0.0, g.uniform(0, 2));
  case 5:
    return iv(-inf, g.uniform(-2, 2));
  case 6:
    return iv(1e300, 1e301);
  case 7: {
    const double x = g.uniform(-2, 2);
    return iv(x); // a point
  }
  default: {
    const double a = g.uniform(-2, 2), w = g.coin(0.5) ? g.uniform(0, 1e-6) : g.uniform(0, 1.5);
    return iv(a, a + w);
  }
  }
}

template <class X>
X random_lane(rng& g, int variable);

template <>
double random_lane<double>(rng& g, int) {
  return random_double(g);
}
template <>
iv random_lane<iv>(rng& g, int) {
  return random_interval(g);
}
template <>
aa random_lane<aa>(rng& g, int) {
  if (g.coin(0.1)) return g.coin(0.5) ? aa::empty() : aa::entire();
  if (g.coin(0.1)) return aa(random_double(g)); // a constant, no symbol
  return aa(random_interval(g));                // a fresh symbol (or entire, empty)
}
template <>
ra random_lane<ra>(rng& g, int variable) {
  switch (g.below(10)) {
  case 0:
    return ra::empty();
  case 1:
    return ra::entire();
  case 2:
    return ra(random_double(g)); // a constant
  case 3:
    return ra(random_interval(g)); // on the condensed term only
  default: {
    // The variable on its own symbol, as the ray caster sets up x, y and z
    // (sometimes on another's: correlated inputs).
    const double r = g.coin(0.1) ? 0.0 : g.uniform(0, 1);
    return ra(g.uniform(-2, 2), r, std::size_t(g.coin(0.8) ? variable : g.below(3)));
  }
  }
}
template <>
d3 random_lane<d3>(rng& g, int variable) {
  if (g.coin(0.8)) return d3::variable(random_double(g), std::size_t(variable));
  return d3(random_double(g)); // a constant
}

// ---- random tapes from SSA nodes: every operation, its edges ----

double random_constant(rng& g) {
  static constexpr double constants[] = {0.0, -0.0, 1.0, -1.0, 2.0, 0.5, 3.0, -7.25, 1e300, 1e-300};
  if (g.coin(0.03)) return g.sign() * inf;
  return g.coin(0.5) ? constants[g.below(10)] : g.uniform(-3, 3);
}

/// The exponents the parser reads: |n| <= INT_MAX (so not INT_MIN, which
/// dual's pow cannot take: its derivative's n - 1 overflows).
int random_exponent(rng& g) {
  static constexpr int exponents[] = {0,  1,  2,  3,   4,  5,       8,        17,
                                      -1, -2, -3, -31, 64, INT_MAX, -INT_MAX, 1000};
  return exponents[g.below(16)];
}

/// `count` random operations on x, y, z and the values before them; the
/// operands mostly recent ones, so that the tape is deep.
std::vector<tape_node> random_nodes(rng& g, int count) {
  std::vector<tape_node> nodes;
  for (int v = 0; v < 3; ++v)
    nodes.push_back({tape_op::variable, 0, 0, v, 0.0});
  static constexpr tape_op ops[] = {
      tape_op::constant, tape_op::add,   tape_op::sub,    tape_op::mul,   tape_op::div,
      tape_op::add_c,    tape_op::sub_c, tape_op::rsub_c, tape_op::mul_c, tape_op::div_c,
      tape_op::rdiv_c,   tape_op::neg,   tape_op::sqr,    tape_op::pow,   tape_op::sqrt,
      tape_op::exp,      tape_op::log,   tape_op::sin,    tape_op::cos,   tape_op::abs,
      tape_op::min,      tape_op::max,   tape_op::min,    tape_op::max,   tape_op::mul};
  constexpr int n_ops = int(sizeof ops / sizeof ops[0]);
  const auto operand = [&](std::uint32_t end) {
    const int back = g.below(std::min<int>(int(end), 4));
    return g.coin(0.75) ? end - 1 - std::uint32_t(back) : std::uint32_t(g.below(int(end)));
  };
  for (int k = 0; k < count; ++k) {
    const std::uint32_t end = std::uint32_t(nodes.size());
    tape_node n{ops[g.below(n_ops)]};
    if (n.op != tape_op::constant) {
      n.a = operand(end);
      if (detail::is_binary(n.op)) n.b = g.coin(0.1) ? n.a : operand(end); // a tie now and then
    }
    n.c = random_constant(g);
    if (n.op == tape_op::pow) n.n = random_exponent(g);
    nodes.push_back(n);
  }
  return nodes;
}

std::string describe(const std::vector<tape_node>& nodes) {
  std::ostringstream os;
  for (std::size_t i = 3; i < nodes.size(); ++i)
    os << " v" << i << "=op" << int(nodes[i].op) << "(v" << nodes[i].a << ", v" << nodes[i].b
       << ", n=" << nodes[i].n << ", c=" << nodes[i].c << ")";
  return os.str();
}

// ---- the comparison ----

/// Whether a result is an ordinary number: finite, or a bounded set.
bool ordinary(double x) { return std::isfinite(x); }
bool ordinary(const iv& x) { return x.is_bounded(); }
bool ordinary(const aa& x) { return to_interval(x).is_bounded(); }
bool ordinary(const ra& x) { return to_interval(x).is_bounded(); }
bool ordinary(const d3& x) { return ordinary(x.value()) && ordinary(x.partial(0)); }

// ---- where the compiler fuses a*b + c ----
// The native preset builds with -ffp-contract=fast: there a compiled
// equation's a*b + c may be one fused multiply-add on a lone number and two
// roundings on a packet (whose operations are loops of their own), so the
// compiled catalog agrees with its lanes only to rounding. The tapes run
// one operation at a time on both, and stay bit for bit.

/// Whether this build fuses a*b + c: (1 + 2^-30)(1 - 2^-30) - 1 is 0 in two
/// roundings, -2^-60 in one. Volatile: no folding.
bool fuses() {
  volatile double va = 1 + 0x1p-30, vb = 1 - 0x1p-30, vc = -1;
  const double a = va, b = vb, c = vc;
  return a * b + c != 0;
}

/// The size of a lane's input, for the tolerance of fused results (0 where
/// it is not finite: such lanes are compared as non-finite).
double size_of(double x) { return std::isfinite(x) ? std::abs(x) : 0; }
double size_of(const iv& x) {
  return x.is_bounded() ? std::max(std::abs(x.lower()), std::abs(x.upper())) : 0;
}
double size_of(const ra& x) { return size_of(to_interval(x)); }
double size_of(const aa& x) { return size_of(to_interval(x)); }
double size_of(const d3& x) { return size_of(x.value()); }

/// a and b the same up to tol, or both not finite.
bool close(double a, double b, double tol) {
  return same(a, b) || (!std::isfinite(a) && !std::isfinite(b)) || std::abs(a - b) <= tol;
}
bool close(const iv& a, const iv& b, double tol) {
  return same(a, b) || (close(a.lower(), b.lower(), tol) && close(a.upper(), b.upper(), tol));
}
bool close(const ra& a, const ra& b, double tol) {
  if (same(a, b)) return true;
  for (std::size_t k = 0; k < ra::symbols; ++k)
    if (!close(a.coefficient(k), b.coefficient(k), tol)) return false;
  return close(a.center(), b.center(), tol) && close(a.error(), b.error(), tol);
}
bool close(const d3& a, const d3& b, double tol) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!close(a.partial(i), b.partial(i), tol)) return false;
  return close(a.value(), b.value(), tol);
}
bool close(const aa& a, const aa& b, double) { return same(a, b); }

struct tally {
  /// false: lanes may differ from the lone number by rounding (fused a*b + c).
  bool exact = true;
  long evaluations = 0, lanes = 0, ordinary = 0, mismatches = 0, fused = 0;
  std::string first_failure;
};

/// h on a packet of N random lanes, against h on each lane alone.
template <class X, std::size_t N, class H>
void check_lanes(const H& h, rng& g, tally& out, const std::string& what) {
  std::array<packet<X, N>, 3> in;
  for (std::size_t k = 0; k < N; ++k)
    for (int v = 0; v < 3; ++v)
      in[std::size_t(v)][k] = random_lane<X>(g, v);
  if constexpr (std::is_same_v<X, aa>) fresh_from = noise_symbol::fresh().id();
  const packet<X, N> r = h(in[0], in[1], in[2]);
  ++out.evaluations;
  for (std::size_t k = 0; k < N; ++k) {
    const X alone = h(in[0][k], in[1][k], in[2][k]);
    ++out.lanes;
    out.ordinary += ordinary(alone);
    if (same(r[k], alone)) continue;
    // Polynomials of degree 8 in inputs of size m: rounding errors of terms
    // up to (1 + m)^8.
    const double m = std::max({size_of(in[0][k]), size_of(in[1][k]), size_of(in[2][k])});
    if (!out.exact && close(r[k], alone, 1e-12 * std::pow(1 + m, 8))) {
      ++out.fused;
      continue;
    }
    if (out.mismatches++ == 0)
      out.first_failure = "lane " + std::to_string(k) + " of " + std::to_string(N) + ": packet " +
                          text(r[k]) + ", alone " + text(alone) + "; x = " + text(in[0][k]) +
                          ", y = " + text(in[1][k]) + ", z = " + text(in[2][k]) + "; " + what;
  }
}

template <class X, class H>
void check_all_widths(const H& h, rng& g, tally& out, const std::string& what, int rounds) {
  for (int r = 0; r < rounds; ++r) {
    check_lanes<X, 1>(h, g, out, what);
    check_lanes<X, 2>(h, g, out, what);
    check_lanes<X, 4>(h, g, out, what);
    check_lanes<X, 16>(h, g, out, what);
    check_lanes<X, 24>(h, g, out, what); // a double's lanes: a block of 16, then part of one
  }
}

template <class X>
void check_tapes(const char* name, std::uint64_t seed) {
  rng g(seed);
  tally out;
  const long scale = rctest::sanitizer_divisor;
  // Table 1, as parsed.
  surfaces::for_each([&](auto s) {
    const expression e = parse(s.equation);
    check_all_widths<X>(e.as_tape(), g, out, std::string(s.name), int(16 / scale));
  });
  // Random CSG models: min, max, negation, sqrt; ties and touching parts.
  for (int m = 0; m < 200 / scale; ++m) {
    const std::string model = rctest::csg(g, 1 + g.below(3));
    const expression e = parse(model);
    check_all_widths<X>(e.as_tape(), g, out, model, 2);
  }
  // Random tapes of every operation.
  for (int m = 0; m < 2000 / scale; ++m) {
    const std::vector<tape_node> nodes = random_nodes(g, 1 + g.below(24));
    const tape t(nodes, std::uint32_t(nodes.size() - 1));
    check_all_widths<X>(t, g, out, "nodes" + describe(nodes), 2);
  }
  std::printf("packet tapes, %s: %ld packet evaluations, %ld lanes (%ld ordinary), %ld "
              "mismatches\n",
              name, out.evaluations, out.lanes, out.ordinary, out.mismatches);
  INFO(name << ": " << out.evaluations << " packet evaluations, " << out.lanes << " lanes; "
            << out.first_failure);
  CHECK(out.mismatches == 0);
  // Not only NaN and empty sets: most lanes compute numbers.
  CHECK(out.ordinary > out.lanes / 2);
}

template <class X>
void check_catalog(const char* name, std::uint64_t seed) {
  rng g(seed);
  tally out;
  out.exact = !fuses();
  surfaces::for_each([&](auto s) {
    check_all_widths<X>(s, g, out, std::string(s.name) + ", compiled",
                        int(32 / rctest::sanitizer_divisor));
  });
  std::printf(
      "packet catalog, %s: %ld lanes, %ld mismatches%s\n", name, out.lanes, out.mismatches,
      out.exact ? ""
                : (", " + std::to_string(out.fused) + " within rounding (this build fuses a*b + c)")
                      .c_str());
  INFO(name << ": " << out.lanes << " lanes; " << out.first_failure);
  CHECK(out.mismatches == 0);
}

/// r encloses [lo, hi], each bound outside by rounding only (a few ulps).
bool near(const iv& r, double lo, double hi) {
  return r.lower() <= lo && r.lower() >= lo - 1e-15 * std::abs(lo) && r.upper() >= hi &&
         r.upper() <= hi + 1e-15 * std::abs(hi);
}

template <class X, std::size_t N>
packet<X, N> lanes(const std::array<X, N>& v) {
  packet<X, N> p;
  for (std::size_t k = 0; k < N; ++k)
    p[k] = v[k];
  return p;
}

} // namespace

// ---- every lane as the number type alone ----

TEST_CASE("packet lanes: tapes on double, bit for bit", "[packet][random]") {
  check_tapes<double>("double", 1);
}
TEST_CASE("packet lanes: tapes on interval, bit for bit", "[packet][random]") {
  check_tapes<iv>("interval", 2);
}
TEST_CASE("packet lanes: tapes on affine, bit for bit", "[packet][random]") {
  check_tapes<aa>("affine<double, 8>", 3);
}
TEST_CASE("packet lanes: tapes on reduced AA, bit for bit", "[packet][random]") {
  check_tapes<ra>("reduced_affine<double, 3>", 4);
}
TEST_CASE("packet lanes: tapes on dual<double, 3>, bit for bit", "[packet][random]") {
  check_tapes<d3>("dual<double, 3>", 5);
}

TEST_CASE("packet lanes: the catalog's compiled equations, bit for bit", "[packet][random]") {
  check_catalog<double>("double", 6);
  check_catalog<d3>("dual<double, 3>", 7);
  check_catalog<iv>("interval", 8);
  check_catalog<ra>("reduced_affine<double, 3>", 9);
}

// ---- known answers ----

TEST_CASE("packet: known answers", "[packet][known]") {
  SECTION("x^2 + 1 on two points and two intervals") {
    const expression e = parse("x^2 + 1");
    const tape& t = e.as_tape();
    const packet<double, 2> x = lanes<double, 2>({3.0, -0.5}), zero;
    const packet<double, 2> r = t(x, zero, zero);
    CHECK(r[0] == 10.0);
    CHECK(r[1] == 1.25);
    const packet<iv, 2> X = lanes<iv, 2>({iv(1, 2), iv(-1, 3)}), Z;
    const packet<iv, 2> R = t(X, Z, Z);
    CHECK(near(R[0], 2, 5));
    CHECK(near(R[1], 1, 10)); // sqr knows -1 * 3 is not a square
  }
  SECTION("the sphere's gradient per lane, by dual<double, 3>") {
    const expression e = parse(surfaces::sphere::equation);
    const tape& t = e.as_tape();
    packet<d3, 2> x, y, z;
    const double p[2][3] = {{1, 2, 3}, {-0.5, 0, 0.25}};
    for (std::size_t k = 0; k < 2; ++k) {
      x[k] = d3::variable(p[k][0], 0);
      y[k] = d3::variable(p[k][1], 1);
      z[k] = d3::variable(p[k][2], 2);
    }
    const packet<d3, 2> r = t(x, y, z);
    CHECK(r[0].value() == 13);
    CHECK((r[0].partial(0) == 2 && r[0].partial(1) == 4 && r[0].partial(2) == 6));
    CHECK(r[1].value() == -0.6875);
    CHECK((r[1].partial(0) == -1 && r[1].partial(1) == 0 && r[1].partial(2) == 0.5));
  }
  SECTION("pow: n = 0, negative, large, per lane") {
    const packet<double, 4> x = lanes<double, 4>({2.0, -3.0, 0.0, inf});
    const packet<double, 4> p0 = pow(x, 0), p3 = pow(x, 3), m2 = pow(x, -2), p64 = pow(x, 64);
    for (std::size_t k = 0; k < 4; ++k)
      CHECK(p0[k] == 1); // 0^0 and inf^0 too, as std::pow
    CHECK((p3[0] == 8 && p3[1] == -27 && same(p3[2], 0.0) && p3[3] == inf));
    CHECK((m2[0] == 0.25 && m2[1] == 1.0 / 9 && m2[2] == inf && same(m2[3], 0.0)));
    CHECK((p64[0] == 0x1p64 && p64[1] == rangecast::pow(-3.0, 64) && same(p64[2], 0.0) &&
           p64[3] == inf));
    const packet<double, 4> big = pow(lanes<double, 4>({1.0, -1.0, 1.5, 0.5}), INT_MIN);
    CHECK((big[0] == 1 && big[1] == 1 && same(big[2], 0.0) && big[3] == inf));
    for (const int n : {0, 1, 2, 3, 5, 17, -1, -2, -7, 1000, INT_MAX, INT_MIN}) {
      CAPTURE(n);
      const packet<double, 4> y = lanes<double, 4>({1.0000001, -0.999, 1e-3, -2.5});
      const packet<double, 4> r = pow(y, n);
      for (std::size_t k = 0; k < 4; ++k)
        CHECK(same(r[k], rangecast::pow(y[k], n)));
    }
  }
}

TEST_CASE("packet: a lane outside the domain leaves the others alone", "[packet][edge]") {
  SECTION("double: NaN beside good lanes") {
    const packet<double, 4> x = lanes<double, 4>({-1.0, 4.0, -0.0, inf});
    const packet<double, 4> s = sqrt(x), l = log(x), q = packet<double, 4>(1.0) / x;
    CHECK(std::isnan(s[0]));
    CHECK(s[1] == 2);
    CHECK(same(s[2], -0.0));
    CHECK(s[3] == inf);
    CHECK(std::isnan(l[0]));
    CHECK(same(l[1], std::log(4.0)));
    CHECK(l[2] == -inf);
    CHECK(l[3] == inf);
    CHECK((q[0] == -1 && q[1] == 0.25 && q[2] == -inf && same(q[3], 0.0)));
    // And through a tape: the NaN lane stays in its lane.
    const expression e = parse("sqrt(x) + log(x + 2) + 1");
    const tape& t = e.as_tape();
    const packet<double, 4> r = t(x, x, x);
    for (std::size_t k = 0; k < 4; ++k)
      CHECK(same(r[k], t(x[k], x[k], x[k])));
    CHECK(std::isnan(r[0]));
    CHECK(r[1] == (2 + std::log(6.0)) + 1);
  }
  SECTION("interval: empty beside good lanes") {
    const packet<iv, 4> x = lanes<iv, 4>({iv(-2, -1), iv(4, 9), iv(-1, 4), iv::empty()});
    const packet<iv, 4> s = sqrt(x);
    CHECK(s[0].is_empty());
    // [2, 3] and [0, 2], rounded outward.
    CHECK(near(s[1], 2, 3));
    CHECK(near(s[2], 0, 2));
    CHECK(s[3].is_empty());
    const packet<iv, 4> l = log(x);
    CHECK(l[0].is_empty());
    CHECK(!l[1].is_empty());
    CHECK(l[2].lower() == -inf);
    CHECK(l[3].is_empty());
    const packet<iv, 4> sum = s + x;
    CHECK(sum[0].is_empty());
    CHECK(near(sum[1], 6, 12));
  }
}

TEST_CASE("packet: min and max take each lane's own winner", "[packet][edge]") {
  SECTION("double: ties of signed zeros, NaN, per lane") {
    const packet<double, 4> a = lanes<double, 4>({0.0, -0.0, 1.0, not_a_number}),
                            b = lanes<double, 4>({-0.0, 0.0, 2.0, 1.0});
    const packet<double, 4> lo = min(a, b), hi = max(a, b);
    for (std::size_t k = 0; k < 4; ++k) {
      CHECK(same(lo[k], min(a[k], b[k])));
      CHECK(same(hi[k], max(a[k], b[k])));
    }
    // std::min(a, b) is a at a tie: +0 in lane 0, -0 in lane 1.
    CHECK(!std::signbit(lo[0]));
    CHECK(std::signbit(lo[1]));
    CHECK((lo[2] == 1 && hi[2] == 2));
  }
  SECTION("dual<double, 3>: ties whose partials differ, per lane") {
    packet<d3, 3> a, b;
    a[0] = d3::variable(1, 0); // a tie
    b[0] = d3::variable(1, 1);
    a[1] = d3::variable(0, 2); // a wins min
    b[1] = d3::variable(2, 0);
    a[2] = d3::variable(3, 1); // b wins min
    b[2] = d3::variable(-1, 2);
    const packet<d3, 3> lo = min(a, b), hi = max(a, b);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(same(lo[k], min(a[k], b[k])));
      CHECK(same(hi[k], max(a[k], b[k])));
    }
    CHECK(lo[1].partial(2) == 1);
    CHECK(lo[2].partial(2) == 1);
    CHECK(hi[1].partial(0) == 1);
    CHECK(hi[2].partial(1) == 1);
  }
}

// ---- construction and lanes ----

TEST_CASE("packet: the default constructor zeroes every lane", "[packet][known]") {
  // Built over bytes that are not zero, as a tape's slots are.
  const auto fresh = []<class P>(P*) {
    alignas(P) unsigned char bytes[sizeof(P)];
    std::memset(bytes, 0xa5, sizeof bytes);
    P* p = ::new (static_cast<void*>(bytes)) P;
    const P copy = *p;
    p->~P();
    return copy;
  };
  const packet<double, 16> d = fresh(static_cast<packet<double, 16>*>(nullptr));
  for (std::size_t k = 0; k < 16; ++k)
    CHECK(same(d[k], 0.0));
  const packet<iv, 4> i = fresh(static_cast<packet<iv, 4>*>(nullptr));
  for (std::size_t k = 0; k < 4; ++k)
    CHECK(same(i[k], iv(0.0)));
  const packet<ra, 4> r = fresh(static_cast<packet<ra, 4>*>(nullptr));
  for (std::size_t k = 0; k < 4; ++k)
    CHECK(same(r[k], ra(0.0)));
  const packet<d3, 2> g = fresh(static_cast<packet<d3, 2>*>(nullptr));
  for (std::size_t k = 0; k < 2; ++k)
    CHECK(same(g[k], d3(0.0)));
  const packet<aa, 2> a = fresh(static_cast<packet<aa, 2>*>(nullptr));
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(same(a[k].center(), 0.0));
    CHECK(a[k].size() == 0);
    CHECK(same(a[k].error(), 0.0));
  }
}

TEST_CASE("packet: lanes are read and written by []; constants fill every lane",
          "[packet][known]") {
  packet<double, 4> p;
  p[2] = 5;
  CHECK((p[0] == 0 && p[1] == 0 && p[2] == 5 && p[3] == 0));
  p[0] = -1;
  const packet<double, 4>& c = p;
  CHECK((c[0] == -1 && c[2] == 5));
  static_assert(std::is_same_v<decltype(c[0]), const double&>);
  static_assert(std::is_same_v<decltype(p[0]), double&>);
  const packet<double, 4> filled(2.5);
  for (std::size_t k = 0; k < 4; ++k)
    CHECK(filled[k] == 2.5);
  const packet<iv, 3> ones(1.0);
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(same(ones[k], iv(1.0)));
  const packet<iv, 3> lanes_of(iv(-1, 2));
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(same(lanes_of[k], iv(-1, 2)));
  packet<double, 4> q = p;
  q += p;
  q *= packet<double, 4>(0.5);
  q -= p;
  for (std::size_t k = 0; k < 4; ++k)
    CHECK(same(q[k], 0.0));
  static_assert(packet<double, 16>::lanes == 16);
  static_assert(std::is_same_v<packet<d3, 2>::scalar_type, double>);
  static_assert(std::is_same_v<packet<iv, 2>::value_type, iv>);
  // Packets of trivially copyable numbers are trivially copyable, so that a
  // tape's slots of them need no constructor (tape.hpp); full AA's copies
  // are its own, and its slots are constructed.
  static_assert(std::is_trivially_copyable_v<packet<double, 16>> &&
                std::is_trivially_copyable_v<packet<iv, 8>> &&
                std::is_trivially_copyable_v<packet<ra, 8>> &&
                std::is_trivially_copyable_v<packet<d3, 4>>);
  static_assert(detail::tape_slots<packet<double, 16>>::unconstructed &&
                detail::tape_slots<packet<iv, 8>>::unconstructed &&
                detail::tape_slots<packet<ra, 8>>::unconstructed &&
                !detail::tape_slots<packet<aa, 2>>::unconstructed);
  static_assert(tape_number<packet<double, 4>> && tape_number<packet<iv, 8>> &&
                tape_number<packet<aa, 2>> && tape_number<packet<ra, 8>> &&
                tape_number<packet<d3, 4>>);
}

// Tests for rangecast/expression.hpp on random expressions: each random tree
// is printed by a printer of its own (random spacing, implicit
// multiplication where the grammar allows it, after a numeric fraction such
// as 0.5/2 y too, x^2 or sqr(x) or pow(x, 2),
// min(a, b, c) for nested mins, redundant parentheses), parsed, and its tape
// evaluated at random points and boxes. On double, dual<double> and interval
// the tape must give the same bits as a direct evaluation of the tree with
// the documented semantics (constants folded in double, mixed operations
// for one constant operand); the interval and affine results must contain
// the value at points of the box, computed in long double. 100,000 cases.
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>

#include "test_support.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace rangecast;
using rctest::rng;
using ld = long double;

namespace {

using iv = interval<double>;

enum class op {
  var,
  constant,
  add,
  sub,
  mul,
  div,
  neg,
  sqr,
  pow,
  sqrt,
  exp,
  log,
  sin,
  cos,
  abs,
  min,
  max
};

struct node {
  op kind;
  int a = -1, b = -1; // children
  int n = 0;          // the variable's index, or pow's exponent
  double c = 0;
};

using tree = std::vector<node>; // the root last

int grow(tree& t, rng& g, int depth) {
  if (depth == 0 || g.coin(0.25)) {
    if (g.coin(0.7)) {
      t.push_back({op::var, -1, -1, g.below(3), 0});
    } else {
      static constexpr double constants[] = {1, 2, 3, 5, 0.5, 0.25, 1.5, 2.75, 0.1, 0.3, 7, 10};
      t.push_back({op::constant, -1, -1, 0, constants[g.below(12)]});
      if (g.coin(0.5)) { // a fraction, as printed equations write coefficients
        t.push_back({op::constant, -1, -1, 0, constants[g.below(12)]});
        t.push_back({op::div, int(t.size()) - 2, int(t.size()) - 1});
      }
    }
    return int(t.size()) - 1;
  }
  static constexpr op unary[] = {op::neg, op::sqr, op::pow, op::sqrt, op::exp,
                                 op::log, op::sin, op::cos, op::abs};
  static constexpr op binary[] = {op::add, op::sub, op::mul, op::div, op::min,
                                  op::max, op::add, op::sub, op::mul};
  node n{};
  if (g.coin(0.35)) {
    n.kind = unary[g.below(9)];
    n.a = grow(t, g, depth - 1);
    static constexpr int exponents[] = {-2, -1, 0, 1, 3, 4, 5};
    if (n.kind == op::pow) n.n = exponents[g.below(7)];
  } else {
    n.kind = binary[g.below(9)];
    n.a = grow(t, g, depth - 1);
    n.b = grow(t, g, depth - 1);
  }
  t.push_back(n);
  return int(t.size()) - 1;
}

// ---- the printer: independent of to_string ----

/// How a printed constant reads: a number as written, or one behind a minus sign.
enum class spelling { other, literal, signed_literal };

/// Text and its precedence: 1 sums, 2 products, 3 unary minus, 4 powers, 5 atoms.
struct printed {
  std::string text;
  int level;
  bool ends_in_division = false; // a/b at its top: no implicit factor may follow,
  bool numeric_fraction = false; // unless a and b are literals (b unsigned), a coefficient
  spelling written = spelling::other;
};

/// The implicit factors printed after a numeric fraction (9/4 y): that the
/// trees exercise the coefficient rule.
long fraction_coefficients = 0;

std::string spaced(rng& g, const char* op) {
  return g.coin(0.5) ? std::string(" ") + op + " " : std::string(op);
}

printed paren(const printed& p, rng& g) {
  return {g.coin(0.2) ? "( " + p.text + " )" : "(" + p.text + ")", 5};
}

printed at_least(const printed& p, int level, rng& g) {
  return p.level < level || g.coin(0.03) ? paren(p, g) : p;
}

const char* name_of(op k) {
  switch (k) {
  case op::sqrt:
    return "sqrt";
  case op::exp:
    return "exp";
  case op::log:
    return "log";
  case op::sin:
    return "sin";
  case op::cos:
    return "cos";
  case op::abs:
    return "abs";
  case op::min:
    return "min";
  default:
    return "max";
  }
}

printed print(const tree& t, int i, rng& g);

/// The arguments of nested mins (or maxes) along the left: min(min(a, b), c) as a, b, c.
void arguments(const tree& t, int i, op k, rng& g, std::string& out, bool flatten) {
  const node& n = t[std::size_t(i)];
  if (flatten && t[std::size_t(n.a)].kind == k)
    arguments(t, n.a, k, g, out, g.coin(0.7));
  else
    out += print(t, n.a, g).text;
  out += g.coin(0.5) ? ", " : ",";
  out += print(t, n.b, g).text;
}

printed print(const tree& t, int i, rng& g) {
  const node& n = t[std::size_t(i)];
  switch (n.kind) {
  case op::var:
    return {std::string(1, char('x' + n.n)), 5};
  case op::constant: {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", n.c);
    return {text, 5, false, false, spelling::literal};
  }
  case op::add:
  case op::sub: {
    const printed l = at_least(print(t, n.a, g), 1, g), r = at_least(print(t, n.b, g), 2, g);
    return {l.text + spaced(g, n.kind == op::add ? "+" : "-") + r.text, 1};
  }
  case op::mul: {
    printed l = at_least(print(t, n.a, g), 2, g);
    printed r = at_least(print(t, n.b, g), 3, g);
    // Implicit when the grammar reads it back as this product: the right
    // factor a power or an atom starting with a name or '(', and no
    // division just before it.
    // A numeric fraction on the left is the factor's coefficient.
    const bool right_ok = r.level >= 4 && !r.text.empty() &&
                          (std::isalpha(static_cast<unsigned char>(r.text[0])) || r.text[0] == '(');
    if (right_ok && (!l.ends_in_division || l.numeric_fraction) && g.coin(0.5)) {
      if (l.ends_in_division) ++fraction_coefficients;
      const bool tight = g.coin(0.3) && (l.text.back() == ')' ||
                                         std::isdigit(static_cast<unsigned char>(l.text.back())));
      return {l.text + (tight ? "" : " ") + r.text, 2};
    }
    return {l.text + spaced(g, "*") + r.text, 2};
  }
  case op::div: {
    const printed l = at_least(print(t, n.a, g), 2, g), r = at_least(print(t, n.b, g), 3, g);
    const bool fraction = l.written != spelling::other && r.written == spelling::literal;
    return {l.text + spaced(g, "/") + r.text, 2, true, fraction};
  }
  case op::neg: {
    const printed a = at_least(print(t, n.a, g), 4, g);
    return {"-" + a.text, 3, false, false,
            a.written == spelling::literal ? spelling::signed_literal : spelling::other};
  }
  case op::sqr:
  case op::pow: {
    const int e = n.kind == op::sqr ? 2 : n.n;
    const std::string exponent =
        e < 0 && g.coin(0.5) ? "(" + std::to_string(e) + ")" : std::to_string(e);
    if (g.coin(0.3)) return {"pow(" + print(t, n.a, g).text + ", " + std::to_string(e) + ")", 5};
    if (e == 2 && g.coin(0.3)) return {"sqr(" + print(t, n.a, g).text + ")", 5};
    return {at_least(print(t, n.a, g), 5, g).text + "^" + exponent, 4};
  }
  case op::min:
  case op::max: {
    std::string args;
    arguments(t, i, n.kind, g, args, g.coin(0.5));
    return {std::string(name_of(n.kind)) + "(" + args + ")", 5};
  }
  default:
    return {std::string(name_of(n.kind)) + "(" + print(t, n.a, g).text + ")", 5};
  }
}

// ---- the direct evaluation ----

/// A subtree's value: a constant (folded in double, as the parser does), or X.
template <class X>
struct value {
  bool is_constant;
  double c;
  X v;
};

double fold(op k, double a, double b, int n) {
  switch (k) {
  case op::add:
    return a + b;
  case op::sub:
    return a - b;
  case op::mul:
    return a * b;
  case op::div:
    return a / b;
  case op::neg:
    return -a;
  case op::sqr:
    return a * a;
  case op::pow:
    return n == 2 ? a * a : rangecast::pow(a, n);
  case op::sqrt:
    return std::sqrt(a);
  case op::exp:
    return std::exp(a);
  case op::log:
    return std::log(a);
  case op::sin:
    return std::sin(a);
  case op::cos:
    return std::cos(a);
  case op::abs:
    return std::fabs(a);
  case op::min:
    return std::min(a, b);
  default:
    return std::max(a, b);
  }
}

template <class X>
X apply(op k, const X& a, int n) {
  switch (k) {
  case op::neg:
    return -a;
  case op::sqr:
    return sqr(a);
  case op::pow:
    return n == 2 ? sqr(a) : pow(a, n);
  case op::sqrt:
    return sqrt(a);
  case op::exp:
    return exp(a);
  case op::log:
    return log(a);
  case op::sin:
    return sin(a);
  case op::cos:
    return cos(a);
  default:
    return abs(a);
  }
}

/// The tree's value on x, y, z; nullopt if a constant subtree is not finite
/// (which parse refuses). With Strict (the long double reference) a value
/// computed from a NaN or an infinity is NaN: the point is outside the
/// function's domain (pow(log(-1), 0) has no value, though pow(NaN, 0) = 1).
template <class X, bool Strict = false>
std::optional<value<X>> direct(const tree& t, int i, const X (&v)[3]) {
  using S = detail::tape_scalar_t<X>;
  const node& n = t[std::size_t(i)];
  if (n.kind == op::var) return value<X>{false, 0, v[n.n]};
  if (n.kind == op::constant) return value<X>{true, n.c, X(S(n.c))};
  const auto a = direct<X, Strict>(t, n.a, v);
  if (!a) return std::nullopt;
  const auto undefined = [](const value<X>& w) {
    if constexpr (Strict)
      return !w.is_constant && !std::isfinite(w.v);
    else
      return false;
  };
  if (undefined(*a)) return a;
  if (n.b < 0) {
    if (a->is_constant) {
      const double c = fold(n.kind, a->c, 0, n.n);
      if (!std::isfinite(c)) return std::nullopt;
      return value<X>{true, c, X(S(c))};
    }
    return value<X>{false, 0, apply(n.kind, a->v, n.n)};
  }
  const auto b = direct<X, Strict>(t, n.b, v);
  if (!b) return std::nullopt;
  if (undefined(*b)) return b;
  if (a->is_constant && b->is_constant) {
    const double c = fold(n.kind, a->c, b->c, 0);
    if (!std::isfinite(c)) return std::nullopt;
    return value<X>{true, c, X(S(c))};
  }
  const X& p = a->v;
  const X& q = b->v;
  const S ca = S(a->c), cb = S(b->c);
  X r;
  switch (n.kind) {
  case op::add:
    r = a->is_constant ? ca + q : b->is_constant ? p + cb : p + q;
    break;
  case op::sub:
    r = a->is_constant ? ca - q : b->is_constant ? p - cb : p - q;
    break;
  case op::mul:
    r = a->is_constant ? ca * q : b->is_constant ? p * cb : p * q;
    break;
  case op::div:
    r = a->is_constant ? ca / q : b->is_constant ? p / cb : p / q;
    break;
  case op::min:
    r = min(p, q);
    break;
  default:
    r = max(p, q);
    break;
  }
  return value<X>{false, 0, r};
}

bool same(double a, double b) {
  return (a == b && std::signbit(a) == std::signbit(b)) || (std::isnan(a) && std::isnan(b));
}

struct tally {
  long cases = 0, equal_checks = 0, containment_checks = 0, failures = 0;
  std::string first;
  void fail(const std::string& what) {
    if (failures++ == 0) first = what;
  }
};

} // namespace

TEST_CASE("random expressions: the tape is the tree, and encloses it", "[expression][random]") {
  rng g(20240601);
  tally t;
  long refused = 0;
  constexpr int expressions = 2500, cases_each = 40;
  for (int k = 0; k < expressions; ++k) {
    tree tr;
    const int root = grow(tr, g, 2 + g.below(5));
    const std::string text = print(tr, root, g).text;
    const double probe[3] = {0.5, 0.5, 0.5};
    if (!direct(tr, root, probe)) {
      // A constant subtree that is not finite: parse must refuse it.
      ++refused;
      try {
        parse(text);
        t.fail("[" + text + "] has a non-finite constant but parses");
      } catch (const std::invalid_argument&) {
      }
      continue;
    }
    std::optional<expression> parsed;
    try {
      parsed = parse(text);
    } catch (const std::exception& e) {
      t.fail("[" + text + "] does not parse: " + e.what());
      continue;
    }
    const expression& h = *parsed;
    for (int c = 0; c < cases_each; ++c) {
      ++t.cases;
      // A box per variable (a point now and then) and a point in it.
      double lo[3], hi[3], p[3];
      for (int j = 0; j < 3; ++j) {
        const double centre = g.coin(0.1) ? double(g.below(5) - 2) : g.uniform(-2, 2);
        const double r = g.coin(0.2) ? 0 : std::pow(10.0, g.uniform(-8, -0.3));
        lo[j] = centre - r * g.uniform(0, 1);
        hi[j] = centre + r * g.uniform(0, 1);
        p[j] = lo[j] + (hi[j] - lo[j]) * g.uniform(0, 1);
      }
      const auto where = [&] {
        std::ostringstream os;
        os.precision(17);
        os << "[" << text << "] at (" << p[0] << ", " << p[1] << ", " << p[2] << ") in [" << lo[0]
           << ", " << hi[0] << "] x [" << lo[1] << ", " << hi[1] << "] x [" << lo[2] << ", "
           << hi[2] << "]";
        return os.str();
      };

      // Points: the same bits, value and derivative.
      const double xs[3] = {p[0], p[1], p[2]};
      const double tape = h(p[0], p[1], p[2]);
      const double tree_value = direct(tr, root, xs)->v;
      ++t.equal_checks;
      if (!same(tape, tree_value))
        t.fail(where() + ": double " + std::to_string(tape) + " vs " + std::to_string(tree_value));
      using dd = dual<double>;
      const dd ds[3] = {dd::variable(p[0]), dd(p[1]), dd(p[2])};
      const dd dt = h(ds[0], ds[1], ds[2]), dr = direct(tr, root, ds)->v;
      if (!same(dt.value(), dr.value()) || !same(dt.derivative(), dr.derivative()))
        t.fail(where() + ": dual<double> differs");

      // Boxes: the same interval, bit for bit.
      const iv is[3] = {iv(lo[0], hi[0]), iv(lo[1], hi[1]), iv(lo[2], hi[2])};
      const iv it = h(is[0], is[1], is[2]), ir = direct(tr, root, is)->v;
      ++t.equal_checks;
      if (!(it == ir)) t.fail(where() + ": interval differs from the tree's");

      // Containment of the value at p, in long double.
      const ld ls[3] = {ld(p[0]), ld(p[1]), ld(p[2])};
      const ld exact = direct<ld, true>(tr, root, ls)->v;
      if (!std::isfinite(exact)) continue;
      using a8 = affine<double, 8>;
      using a1 = affine<double, 1>;
      const a8 as8[3] = {a8(is[0]), a8(is[1]), a8(is[2])};
      const a1 as1[3] = {a1(is[0]), a1(is[1]), a1(is[2])};
      const iv ranges[3] = {it, to_interval(h(as8[0], as8[1], as8[2])),
                            to_interval(h(as1[0], as1[1], as1[2]))};
      static constexpr const char* names[3] = {"interval", "affine<8>", "affine<1>"};
      for (int j = 0; j < 3; ++j) {
        ++t.containment_checks;
        if (!(ld(ranges[j].lower()) <= exact && exact <= ld(ranges[j].upper()))) {
          std::ostringstream os;
          os.precision(21);
          os << where() << ": " << names[j] << " [" << ranges[j].lower() << ", "
             << ranges[j].upper() << "] misses " << exact;
          t.fail(os.str());
        }
      }
    }
  }
  std::printf("random expressions: %ld cases, %ld bitwise comparisons, %ld containment checks, %ld "
              "trees with a non-finite constant refused, %ld fraction coefficients\n",
              t.cases, t.equal_checks, t.containment_checks, refused, fraction_coefficients);
  INFO(t.first);
  CHECK(t.failures == 0);
  CHECK(t.cases >= 95000);
  CHECK(t.containment_checks >= 150000);
  CHECK(fraction_coefficients >= 30);
}

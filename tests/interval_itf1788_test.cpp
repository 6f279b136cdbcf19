// Tests for rangecast/interval.hpp against the IEEE 1788 test vectors of
// ITF1788 (libieeep1788's elementary functions and set operations, ITL
// files in tests/data/itf1788, read at run time): interval<double> must
// contain each vector's tightest result (the promise), and lie within a few
// ulps of it (the price of rounding without switching the FPU mode).
#include "catch.hpp"

#include <rangecast/interval.hpp>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#ifndef RANGECAST_ITF1788_DIR
#error "RANGECAST_ITF1788_DIR: the directory of the .itl files (tests/CMakeLists.txt sets it)"
#endif

using namespace rangecast;

namespace {

using I = interval<double>;
constexpr double inf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// ITL literals
// ---------------------------------------------------------------------------

/// A number literal rounded down, to nearest and up. 26 decimal literals of
/// these files (0.1, 13.1, 7451.145, ...) are not doubles. IEEE 1788 reads
/// [13.1,13.1] as the real 13.1, but the expected results were computed
/// from the nearest doubles: pown [13.1,13.1] 3 is the hull of fl(13.1)^3,
/// not of 13.1^3 (31 pown vectors tell the two readings apart, and so does
/// sin [-0.7,0.1]). So such a vector runs twice: on each literal's tightest
/// enclosure, sound under either reading (containment only), and on the
/// nearest doubles, as its authors computed it (containment and tightness).
struct number {
  double down, near, up;
  bool exact() const { return down == up; }
};

/// strtod rounds in the current rounding mode (C17 Annex F.5; glibc, hex
/// literals included). The mode is restored before any interval operation.
double strtod_rounded(const std::string& s, int mode, bool& ok) {
  const int old = std::fegetround();
  std::fesetround(mode);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  std::fesetround(old);
  ok = ok && !s.empty() && end == s.c_str() + s.size();
  return v;
}

std::optional<number> parse_number(const std::string& s) {
  bool ok = true;
  const number n{strtod_rounded(s, FE_DOWNWARD, ok), strtod_rounded(s, FE_TONEAREST, ok),
                 strtod_rounded(s, FE_UPWARD, ok)};
  // The three agree, or bracket the literal one ulp apart.
  if (!ok || !(n.down <= n.near && n.near <= n.up)) return std::nullopt;
  if (!n.exact() && next_up(n.down) != n.up) return std::nullopt;
  return n;
}

/// An ITL interval literal: [a, b], [a], [empty], [entire]; decorated ones
/// ([1,2]_com, [nai]) are recognised only to be skipped.
struct literal {
  bool empty = false, decorated = false;
  number lo{}, hi{};
  bool exact() const { return empty || (lo.exact() && hi.exact()); }
  /// The tightest enclosure of the literal's reals.
  I enclosure() const { return empty ? I::empty() : I(lo.down, hi.up); }
  /// Each bound read as the nearest double.
  I nearest() const { return empty ? I::empty() : I(lo.near, hi.near); }
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::optional<literal> parse_literal(const std::string& token) {
  const auto close = token.find(']');
  if (token.empty() || token[0] != '[' || close == std::string::npos) return std::nullopt;
  literal x;
  x.decorated = close + 1 < token.size(); // a _com, _dac, _def, _trv or _ill suffix
  const std::string body = trim(token.substr(1, close - 1));
  if (body == "nai") {
    x.decorated = true;
    return x;
  }
  if (body == "empty") {
    x.empty = true;
    return x;
  }
  if (body == "entire") {
    x.lo = {-inf, -inf, -inf};
    x.hi = {inf, inf, inf};
    return x;
  }
  const auto comma = body.find(',');
  const auto a = parse_number(trim(body.substr(0, comma)));
  const auto b = comma == std::string::npos ? a : parse_number(trim(body.substr(comma + 1)));
  if (!a || !b || !(a->near <= b->near) || a->near == inf || b->near == -inf) return std::nullopt;
  x.lo = *a;
  x.hi = *b;
  return x;
}

/// One ITL statement, `op operands = result`.
struct vector_case {
  std::string testcase, text, op;
  std::vector<literal> args;
  std::optional<long> exponent; // pown's integer operand
  literal result;
  bool decorated = false;
  bool exact() const {
    return result.exact() &&
           std::all_of(args.begin(), args.end(), [](auto& a) { return a.exact(); });
  }
};

std::string strip_comments(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "/*") == 0) {
      const auto e = s.find("*/", i + 2);
      i = e == std::string::npos ? s.size() : e + 2;
    } else if (s.compare(i, 2, "//") == 0) {
      i = s.find('\n', i);
      if (i == std::string::npos) i = s.size();
    } else {
      out += s[i++];
    }
  }
  return out;
}

/// Splits an operand list into interval literals (with their suffixes) and
/// bare words.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < s.size();) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
      continue;
    }
    std::size_t e = i;
    if (s[i] == '[') e = s.find(']', i);
    if (e == std::string::npos) e = s.size();
    while (e < s.size() && !std::isspace(static_cast<unsigned char>(s[e])))
      ++e;
    out.push_back(s.substr(i, e - i));
    i = e;
  }
  return out;
}

/// Every statement of one ITL file; REQUIREs that each one parses.
std::vector<vector_case> read_itl(const std::string& name) {
  const std::string path = std::string(RANGECAST_ITF1788_DIR) + "/" + name;
  std::ifstream in(path);
  INFO("reading " << path);
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = strip_comments(ss.str());
  std::vector<vector_case> out;
  for (std::size_t at = text.find("testcase"); at != std::string::npos;
       at = text.find("testcase", at)) {
    const auto open = text.find('{', at), close = text.find('}', at);
    REQUIRE(close != std::string::npos);
    REQUIRE(open < close);
    const std::string testcase = trim(text.substr(at + 8, open - at - 8));
    std::stringstream body(text.substr(open + 1, close - open - 1));
    for (std::string stmt; std::getline(body, stmt, ';');) {
      stmt = trim(stmt);
      if (stmt.empty()) continue;
      INFO(name << ", " << testcase << ": " << stmt);
      vector_case v;
      v.testcase = testcase;
      v.text = stmt;
      v.decorated = testcase.find("_dec") != std::string::npos;
      const auto eq = stmt.find('=');
      REQUIRE(eq != std::string::npos);
      auto lhs = tokens(stmt.substr(0, eq));
      const auto rhs = tokens(stmt.substr(eq + 1));
      REQUIRE(!lhs.empty());
      REQUIRE(rhs.size() == 1);
      v.op = lhs[0];
      for (std::size_t k = 1; k < lhs.size(); ++k) {
        if (lhs[k][0] == '[') {
          const auto x = parse_literal(lhs[k]);
          REQUIRE(x);
          v.args.push_back(*x);
          v.decorated = v.decorated || x->decorated;
        } else {
          char* end = nullptr;
          v.exponent = std::strtol(lhs[k].c_str(), &end, 10);
          REQUIRE(*end == '\0');
        }
      }
      const auto r = parse_literal(rhs[0]);
      if (!r) { // a number or boolean result: no operation here has one
        v.decorated = true;
      } else {
        v.result = *r;
        v.decorated = v.decorated || r->decorated;
      }
      out.push_back(v);
    }
    at = close;
  }
  return out;
}

// ---------------------------------------------------------------------------
// The operations rangecast has, under their ITL names
// ---------------------------------------------------------------------------

std::optional<I> run_op(const vector_case& v, const std::vector<I>& x) {
  const std::string& op = v.op;
  const std::size_t n = x.size();
  if (v.exponent) {
    if (op == "pown" && n == 1) return pow(x[0], static_cast<int>(*v.exponent));
    return std::nullopt;
  }
  if (n == 1) {
    if (op == "pos") return +x[0];
    if (op == "neg") return -x[0];
    if (op == "recip") return 1.0 / x[0];
    if (op == "sqr") return sqr(x[0]);
    if (op == "sqrt") return sqrt(x[0]);
    if (op == "exp") return exp(x[0]);
    if (op == "log") return log(x[0]);
    if (op == "sin") return sin(x[0]);
    if (op == "cos") return cos(x[0]);
    if (op == "abs") return abs(x[0]);
  }
  if (n == 2) {
    if (op == "add") return x[0] + x[1];
    if (op == "sub") return x[0] - x[1];
    if (op == "mul") return x[0] * x[1];
    if (op == "div") return x[0] / x[1];
    if (op == "min") return min(x[0], x[1]);
    if (op == "max") return max(x[0], x[1]);
    if (op == "convexHull") return hull(x[0], x[1]);
    if (op == "intersection") return intersect(x[0], x[1]);
  }
  return std::nullopt;
}

/// Where interval.hpp documents a result wider than IEEE 1788's (the rule
/// applies and the result is the one it gives):
/// - operator/: a divisor that contains 0 gives entire() (IEEE: the two
///   half-lines' hull, or empty for [0, 0]); 1/x (recip) is interval(1) / x;
/// - operator*: entire times anything non-empty, [0, 0] included, is
///   entire (IEEE: entire * [0, 0] = [0, 0]);
/// - pow(x, n), n < 0: entire() for x = [0, 0] (IEEE: empty).
bool documented_wider(const vector_case& v, const std::vector<I>& x, const I& got) {
  const auto has_zero = [](const I& y) { return !y.is_empty() && contains(y, 0.0); };
  if (!got.is_entire()) return false;
  if (v.op == "div") return !x[0].is_empty() && has_zero(x[1]);
  if (v.op == "recip") return has_zero(x[0]);
  if (v.op == "mul")
    return !x[0].is_empty() && !x[1].is_empty() && (x[0].is_entire() || x[1].is_entire());
  if (v.op == "pown") return *v.exponent < 0 && x[0] == I(0.0);
  return false;
}

/// Looser than IEEE 1788 where interval.hpp does not say so: reported in
/// the summary, not hidden. pow(x, n), n <= -2, where |x|^|n| overflows:
/// pow_down's lower bound of |x|^|n| saturates at DBL_MAX, so the bound
/// nearest 0 is next_up(1 / DBL_MAX) = 0x0.4000000000001p-1022 where IEEE
/// has denorm_min, 2^50 ulps wider (still an enclosure). Checked to be no
/// looser than that.
bool known_loose(const vector_case& v, const std::vector<I>& x, const I& got) {
  if (v.op != "pown" || *v.exponent > -2 || x[0].is_empty() || contains(x[0], 0.0)) return false;
  const double mig = std::min(std::abs(x[0].lower()), std::abs(x[0].upper()));
  const double inner = std::min(std::abs(got.lower()), std::abs(got.upper()));
  return std::pow(mig, -static_cast<double>(*v.exponent)) == inf &&
         inner <= next_up(1 / std::numeric_limits<double>::max());
}

// ---------------------------------------------------------------------------
// Distances
// ---------------------------------------------------------------------------

constexpr std::uint64_t unbounded = std::numeric_limits<std::uint64_t>::max();

/// The doubles in order as integers, -0 and +0 both 0: the ulps between two
/// doubles are the difference. 0 -> +-denorm_min (outward rounding's step
/// off an exact zero) is one, and so is DBL_MAX -> inf (nextUp(DBL_MAX)).
std::int64_t ordinal(double x) {
  const auto u = std::bit_cast<std::int64_t>(x);
  return u < 0 ? -(u & std::numeric_limits<std::int64_t>::max()) : u;
}
/// Ulps from a to b >= a (at most 2 * 0x7ff0000000000000: no wrap-around).
std::uint64_t ulps_up(double a, double b) {
  return static_cast<std::uint64_t>(ordinal(b)) - static_cast<std::uint64_t>(ordinal(a));
}
/// How far got reaches beyond expected, in ulps of its worse bound (got
/// contains expected here); unbounded for a non-empty got where expected is
/// empty.
std::uint64_t excess(const I& got, const I& expected) {
  if (expected.is_empty()) return got.is_empty() ? 0 : unbounded;
  return std::max(ulps_up(got.lower(), expected.lower()), ulps_up(expected.upper(), got.upper()));
}

/// Per-operation tightness budgets, in ulps, that hold on these vectors
/// (the summary prints each operation's worst case):
/// - neg, pos, abs, min, max, convexHull, intersection: 0 (exact);
/// - add, sub, mul, div, recip, sqr, sqrt: 1 (the nearest result stepped
///   outward once, exact results included); worst measured 1;
/// - exp, log, sin, cos: 2 (glibc's result stepped twice,
///   rounding::outward::down_libm/up_libm); worst measured 2. A libm off by
///   its full ulp could reach 3, and would show here;
/// - pown: 0 for n = 0 and 1 (exact), 1 for n = -1 (a reciprocal), and
///   for |n| >= 2, 2|n| - 1 (|n| - 1 products and, for n < 0, a
///   reciprocal, each rounded and stepped outward: pow_down/pow_up); worst
///   measured 4 at n = -3, 8 at n = 7, 11 at n = -7, 10 at n = -8 and 8,
///   all on inexact literals (read as the nearest doubles).
std::uint64_t budget(const vector_case& v) {
  static const std::map<std::string, std::uint64_t> b{
      {"neg", 0},          {"pos", 0},  {"abs", 0}, {"min", 0}, {"max", 0}, {"convexHull", 0},
      {"intersection", 0}, {"add", 1},  {"sub", 1}, {"mul", 1}, {"div", 1}, {"recip", 1},
      {"sqr", 1},          {"sqrt", 1}, {"exp", 2}, {"log", 2}, {"sin", 2}, {"cos", 2}};
  if (v.op == "pown") {
    const long n = *v.exponent;
    if (n == 0 || n == 1) return 0;
    return n == -1 ? 1 : static_cast<std::uint64_t>(2 * std::abs(n) - 1);
  }
  return b.at(v.op);
}

std::string ulps_text(std::uint64_t d) { return d == unbounded ? "unbounded" : std::to_string(d); }

std::string show(const I& x) {
  std::ostringstream os;
  if (x.is_empty()) return "[empty]";
  os << std::hexfloat << '[' << x.lower() << ", " << x.upper() << ']';
  return os.str();
}

struct op_tally {
  int run = 0, decorated = 0, unsupported = 0, documented = 0, loose = 0, inexact = 0;
  std::uint64_t worst = 0;       // the tightness checked (in budget)
  std::uint64_t worst_loose = 0; // known_loose
  std::uint64_t worst_wide = 0;  // tightest enclosures of inexact literals: reported only
  std::string worst_case;
};

/// Runs every vector of one file; prints one summary.
void check_file(const std::string& name) {
  const auto cases = read_itl(name);
  REQUIRE(!cases.empty());
  std::map<std::string, op_tally> ops;
  for (const auto& v : cases) {
    auto& t = ops[v.op];
    if (v.decorated) {
      ++t.decorated;
      continue;
    }
    std::vector<I> wide, near;
    for (const auto& a : v.args) {
      wide.push_back(a.enclosure());
      near.push_back(a.nearest());
    }
    const auto got = run_op(v, wide);
    if (!got) {
      ++t.unsupported;
      continue;
    }
    ++t.run;
    INFO(name << ", " << v.testcase << ": " << v.text);
    // The promise: from the enclosures of the operands, a superset of the
    // enclosure of the expected result.
    const I expected = v.result.enclosure();
    INFO("expected " << show(expected) << ", got " << show(*got));
    CHECK(contains(*got, expected));
    // Tightness, on the vector as its authors computed it.
    const I r = v.exact() ? *got : *run_op(v, near);
    const I e = v.exact() ? expected : v.result.nearest();
    if (!v.exact()) {
      ++t.inexact;
      INFO("nearest reading: expected " << show(e) << ", got " << show(r));
      CHECK(contains(r, e));
    }
    if (!contains(r, e)) continue;
    const std::uint64_t d = excess(r, e);
    const auto& operands = v.exact() ? wide : near;
    if (d > budget(v)) {
      if (documented_wider(v, operands, r)) {
        ++t.documented;
        continue;
      }
      if (known_loose(v, operands, r)) {
        ++t.loose;
        t.worst_loose = std::max(t.worst_loose, d);
        continue;
      }
    }
    INFO("ulps beyond the tightest result: " << ulps_text(d) << " (budget " << budget(v) << ")");
    CHECK(d <= budget(v));
    if (!v.exact()) t.worst_wide = std::max(t.worst_wide, excess(*got, expected));
    if (d > t.worst) {
      t.worst = d;
      t.worst_case = v.text;
    }
  }
  // One summary per file: what ran, what was skipped, how tight.
  std::ostringstream os, skipped_ops;
  int run = 0, documented = 0, loose = 0, skipped = 0;
  os << "itf1788 " << name << ":\n";
  for (const auto& [op, t] : ops) {
    run += t.run;
    documented += t.documented;
    loose += t.loose;
    skipped += t.decorated + t.unsupported;
    if (t.run == 0) {
      skipped_ops << ' ' << op << ' ' << t.decorated + t.unsupported;
      continue;
    }
    os << "  " << op << ": " << t.run << " run, " << t.decorated + t.unsupported
       << " skipped (decorated), " << t.documented << " documented wider, worst " << t.worst
       << " ulp";
    if (t.worst > 0) os << " at `" << t.worst_case << "`";
    if (t.loose > 0)
      os << "; " << t.loose << " looser, not documented (known_loose), worst " << t.worst_loose
         << " ulp";
    if (t.inexact > 0)
      os << "; " << t.inexact << " with inexact literals, worst " << ulps_text(t.worst_wide)
         << " ulp from their enclosures";
    os << '\n';
  }
  if (!skipped_ops.str().empty())
    os << "  skipped, not in rangecast (vectors, decorated included):" << skipped_ops.str() << '\n';
  os << "  total: " << run << " run (" << documented << " documented wider, " << loose
     << " looser, not documented), " << skipped << " skipped\n";
  std::cout << os.str() << std::flush;
}

} // namespace

TEST_CASE("ITL literals: decimal and hex, rounded both ways", "[interval][itf1788]") {
  // The parser's own footing: strtod must honour the rounding mode, or every
  // inexact literal would silently read as a point.
  const auto tenth = parse_number("0.1");
  REQUIRE(tenth);
  CHECK(tenth->near == 0.1);
  CHECK(tenth->down < tenth->up);
  CHECK(next_up(tenth->down) == tenth->up);
  const auto hex = parse_number("0X1.999999999999AP-4");
  REQUIRE(hex);
  CHECK(hex->exact());
  CHECK(hex->near == 0.1);
  CHECK(parse_number("-0x0.0000000000001p-1022")->near ==
        -std::numeric_limits<double>::denorm_min());
  CHECK(std::signbit(parse_number("-0.0")->near));
  CHECK(parse_number("-infinity")->down == -inf);
  CHECK(!parse_number("1.0x"));
  const auto x = parse_literal("[ -0.0 , infinity ]");
  REQUIRE(x);
  CHECK(x->enclosure() == I(0.0, inf));
  CHECK(parse_literal("[1.0,2.0]_com")->decorated);
  CHECK(parse_literal("[nai]")->decorated);
  CHECK(parse_literal("[empty]")->enclosure().is_empty());
  CHECK(parse_literal("[entire]")->enclosure().is_entire());
  CHECK(parse_literal("[13.1]")->enclosure() == I(13.1, next_up(13.1)));
}

TEST_CASE("IEEE 1788 vectors: libieeep1788 elementary functions", "[interval][itf1788]") {
  check_file("libieeep1788_elem.itl");
}

TEST_CASE("IEEE 1788 vectors: libieeep1788 set operations", "[interval][itf1788]") {
  check_file("libieeep1788_set.itl");
}

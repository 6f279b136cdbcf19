// Fuzzing rangecast/expression.hpp: random byte strings, random token soup,
// and random mutations of valid equations and models. Every input either
// parses or throws parse_error (a std::invalid_argument) whose line and
// column lie in the text; whatever parses evaluates on every number type
// without a NaN bound, and to_string reads back as the same tape. Run under
// the sanitizers too.
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/surfaces.hpp>

#include "test_support.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

using namespace rangecast;
using rctest::rng;

namespace {

using iv = interval<double>;

/// What went wrong first, and how often each outcome came up.
struct outcome {
  long parsed = 0, refused = 0, failures = 0;
  std::string first_failure;
  void fail(const std::string& input, const std::string& what) {
    if (failures++ == 0) first_failure = "[" + input + "]: " + what;
  }
};

bool same_double(double a, double b) {
  return (a == b && std::signbit(a) == std::signbit(b)) || (std::isnan(a) && std::isnan(b));
}

void check_parsed(const expression& e, const std::string& input, outcome& out) {
  const double px[] = {0.3, -1.7, 0.0}, py[] = {-0.6, 2.5, 0.0}, pz[] = {1.1, 0.0, -0.0};
  std::string text;
  try {
    text = to_string(e);
  } catch (const std::exception& ex) {
    return out.fail(input, std::string("to_string threw ") + ex.what());
  }
  expression back = e;
  try {
    back = parse(text);
  } catch (const std::exception& ex) {
    return out.fail(input, "to_string gave [" + text + "], which does not parse: " + ex.what());
  }
  if (to_string(back) != text) out.fail(input, "to_string is not read back: [" + text + "]");
  for (int k = 0; k < 3; ++k) {
    if (!same_double(e(px[k], py[k], pz[k]), back(px[k], py[k], pz[k])))
      out.fail(input, "read back [" + text + "] evaluates differently");
    const iv r = e(iv(px[k] - 0.25, px[k]), iv(py[k]), iv(pz[k], pz[k] + 1));
    if (std::isnan(r.lower()) || std::isnan(r.upper())) out.fail(input, "NaN interval bound");
    const iv a =
        to_interval(e(affine<double, 1>(iv(px[k] - 0.25, px[k])), affine<double, 1>(iv(py[k])),
                      affine<double, 1>(iv(pz[k], pz[k] + 1))));
    if (std::isnan(a.lower()) || std::isnan(a.upper())) out.fail(input, "NaN affine bound");
    const dual<iv> d = e(dual<iv>::variable(iv(px[k])), dual<iv>(iv(py[k])), dual<iv>(iv(pz[k])));
    if (std::isnan(d.derivative().lower()) || std::isnan(d.derivative().upper()))
      out.fail(input, "NaN derivative bound");
  }
}

void check(const std::string& input, outcome& out) {
  try {
    const expression e = parse(input);
    ++out.parsed;
    check_parsed(e, input, out);
  } catch (const parse_error& ex) {
    ++out.refused;
    const std::string message = ex.what();
    // Text of several lines is told the line too.
    const bool lines = input.find('\n') != std::string::npos;
    const std::string tail = (lines ? " at line " + std::to_string(ex.line()) + ", column "
                                    : std::string(" at column ")) +
                             std::to_string(ex.column());
    if (message.size() <= tail.size() ||
        message.compare(message.size() - tail.size(), tail.size(), tail) != 0)
      out.fail(input, "message does not end in its line and column: " + message);
    // The line is one of the text's, the column in it or just past its end.
    std::vector<std::size_t> starts{0};
    for (std::size_t p = 0; p < input.size(); ++p)
      if (input[p] == '\n') starts.push_back(p + 1);
    const std::size_t line = ex.line();
    const bool in_text = line >= 1 && line <= starts.size() && ex.column() >= 1 &&
                         ex.column() <= (line < starts.size() ? starts[line] - 1 : input.size()) -
                                            starts[line - 1] + 1;
    if (!in_text) out.fail(input, "line or column outside the text: " + message);
  } catch (const std::exception& ex) {
    out.fail(input, std::string("threw something else: ") + ex.what());
  }
}

void report(const char* what, const outcome& out) {
  std::printf("%-22s %6ld parsed, %6ld refused\n", what, out.parsed, out.refused);
  INFO(out.first_failure);
  CHECK(out.failures == 0);
}

/// Pieces of the grammar, for soup and for insertions.
const std::vector<std::string_view> pieces{
    "x",     "y",    "z",    "e",    "pi",   "1",    "2",    "0.5",  ".5",   "1e3",  "e-2",
    "3",     "+",    "-",    "*",    "/",    "^",    "^2",   "^-1",  "(",    ")",    ",",
    " ",     "sqr(", "sin(", "cos(", "exp(", "log(", "abs(", "min(", "max(", "pow(", "sqrt(",
    "1e308", "0",    "xyz",  "a",    "b",    "=",    "a = ", "b = ", ";",    "\n",   "# c\n"};

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  surfaces::for_each([&](auto s) { out.emplace_back(s.equation); });
  out.emplace_back("x^4 + y^4 + z^4 - (x^2 + y^2 + z^2) + 0.3");
  out.emplace_back("sin(x)cos(y) + sin(y)cos(z) + sin(z)cos(x)");
  out.emplace_back("min(x^2 + y^2 + z^2 - 1, max(abs(x) - 0.5, abs(y) - 2, abs(z) - 0.5))");
  out.emplace_back("sqrt(x^2 + y^2)exp(-z) - pow(x, 3)/log(2 + z^2)");
  out.emplace_back("(x^2 + 9/4 y^2 + z^2 - 1)^3 - x^2 z^3 - 9/80 y^2 z^3"); // fractions, the heart
  out.emplace_back("# a model\nr = x^2 + y^2\ns = min(r,\n  z^2) # shared\n"
                   "max(r + z^2 - 1, 0.25 - s\n  + 0.5)\n");
  return out;
}

std::string mutate(std::string s, rng& g) {
  const int edits = 1 + g.below(4);
  for (int k = 0; k < edits; ++k) {
    const std::size_t n = s.size();
    const std::size_t at = n ? std::size_t(g.below(int(n))) : 0;
    switch (g.below(7)) {
    case 0: // delete a byte
      if (n) s.erase(at, 1);
      break;
    case 1: // insert a piece
      s.insert(at, pieces[std::size_t(g.below(int(pieces.size())))]);
      break;
    case 2: // replace a byte with any byte
      if (n) s[at] = char(g.below(256));
      break;
    case 3: // duplicate a span
      if (n) s.insert(at, s.substr(at, std::size_t(g.below(8))));
      break;
    case 4: // swap neighbours
      if (at + 1 < n) std::swap(s[at], s[at + 1]);
      break;
    case 5: // cut the tail
      s.resize(at);
      break;
    default: // replace a byte with a piece of the grammar
      if (n) s.replace(at, 1, pieces[std::size_t(g.below(int(pieces.size())))]);
      break;
    }
  }
  return s;
}

} // namespace

TEST_CASE("random bytes parse or are refused with a line and column", "[expression][fuzz]") {
  rng g(1);
  outcome out;
  for (int k = 0; k < 20000; ++k) {
    std::string s(std::size_t(g.below(24)), '\0');
    static constexpr std::string_view alphabet = "xyz0123456789.e+-*/^(), ;=#\na";
    for (char& c : s)
      c = char(g.coin(0.5) ? g.below(256) : alphabet[std::size_t(g.below(int(alphabet.size())))]);
    check(s, out);
  }
  report("random bytes", out);
}

TEST_CASE("random token soup parses or is refused with a line and column", "[expression][fuzz]") {
  rng g(2);
  outcome out;
  for (int k = 0; k < 30000; ++k) {
    std::string s;
    for (int n = g.below(16); n > 0; --n)
      s += pieces[std::size_t(g.below(int(pieces.size())))];
    check(s, out);
  }
  report("token soup", out);
  CHECK(out.parsed > 1000); // not only refusals: the parsed side is checked too
}

TEST_CASE("mutated equations and models parse or are refused with a line and column",
          "[expression][fuzz]") {
  rng g(3);
  outcome out;
  const std::vector<std::string> valid = seeds();
  for (const std::string& s : valid)
    check(s, out);
  CHECK(out.refused == 0);
  for (int k = 0; k < 30000; ++k)
    check(mutate(valid[std::size_t(g.below(int(valid.size())))], g), out);
  report("mutated equations", out);
  CHECK(out.parsed > 1000);
}

// Tests for rangecast/expression.hpp's parse_vm, Fidget's .vm format: the
// two models kept in models/ against an interpreter of their lines written
// here (each line in order, over doubles), their tapes no longer than their
// files, every operation of the format, and every error with its line.
#include "catch.hpp"

#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>

#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#ifndef RANGECAST_MODELS_DIR
#error "RANGECAST_MODELS_DIR: the directory of the .vm models (tests/CMakeLists.txt sets it)"
#endif

using namespace rangecast;

namespace {

std::string read_model(const std::string& name) {
  std::ifstream in(std::string(RANGECAST_MODELS_DIR) + "/" + name, std::ios::binary);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The lines that are operations (not blank, not a comment).
std::vector<std::string> operation_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string first;
    if (words >> first && first[0] != '#') lines.push_back(line);
  }
  return lines;
}

/// A model's lines, read on their own: each computed in turn, in double, as
/// its operation on double means; the last line's value is the model's.
class reference_model {
public:
  explicit reference_model(const std::string& text) {
    std::map<std::string, std::size_t> index;
    for (const std::string& line : operation_lines(text)) {
      std::istringstream words(line);
      std::string id, a, b;
      step s;
      words >> id >> s.op >> a >> b;
      const auto operand = [&](const std::string& name) {
        const auto it = index.find(name);
        if (it == index.end()) throw std::runtime_error("no operand " + name);
        return it->second;
      };
      if (s.op == "const")
        s.c = std::stod(a);
      else if (!a.empty())
        s.a = operand(a);
      if (!b.empty()) s.b = operand(b);
      index[id] = steps_.size();
      steps_.push_back(s);
    }
  }

  double operator()(double x, double y, double z) const {
    std::vector<double> v;
    for (const step& s : steps_) {
      const double a = s.a < v.size() ? v[s.a] : 0, b = s.b < v.size() ? v[s.b] : 0;
      const std::string& op = s.op;
      if (op == "var-x")
        v.push_back(x);
      else if (op == "var-y")
        v.push_back(y);
      else if (op == "var-z")
        v.push_back(z);
      else if (op == "const")
        v.push_back(s.c);
      else if (op == "add")
        v.push_back(a + b);
      else if (op == "sub")
        v.push_back(a - b);
      else if (op == "mul")
        v.push_back(a * b);
      else if (op == "div")
        v.push_back(a / b);
      else if (op == "min")
        v.push_back(std::min(a, b));
      else if (op == "max")
        v.push_back(std::max(a, b));
      else if (op == "neg")
        v.push_back(-a);
      else if (op == "square")
        v.push_back(a * a);
      else if (op == "sqrt")
        v.push_back(std::sqrt(a));
      else if (op == "abs")
        v.push_back(std::fabs(a));
      else if (op == "exp")
        v.push_back(std::exp(a));
      else if (op == "ln")
        v.push_back(std::log(a));
      else if (op == "sin")
        v.push_back(std::sin(a));
      else if (op == "cos")
        v.push_back(std::cos(a));
      else
        throw std::runtime_error("no operation " + op);
    }
    return v.back();
  }

private:
  struct step {
    std::string op;
    std::size_t a = std::size_t(-1), b = std::size_t(-1); ///< the operands' steps
    double c = 0;
  };
  std::vector<step> steps_;
};

/// The message parse_vm() throws for text, or "" if it parses.
std::string error_of(const std::string& text) {
  try {
    parse_vm(text);
  } catch (const parse_error& e) {
    return e.what();
  }
  return "";
}

constexpr double points[][3] = {{0.0, 0.0, 0.0},    {0.1, -0.2, 0.3},    {0.55, 0.25, -0.7},
                                {-0.9, 0.8, 0.05},  {0.33, 0.66, -0.99}, {1.5, -1.25, 2.0},
                                {-0.02, 0.4, 0.61}, {0.7, -0.7, 0.0}};

/// Every operation of the format once, in a file as Fidget writes them
/// (with a blank line, a comment and stray whitespace).
const std::string every_operation = "# every operation\n"
                                    "\n"
                                    "x var-x\n"
                                    "y var-y\n"
                                    "z var-z\n"
                                    "  c  const  2.5\t\r\n"
                                    "a add x y\n"
                                    "s sub a z\n"
                                    "m mul s c\n"
                                    "d div m y\n"
                                    "lo min d x\n"
                                    "hi max lo z\n"
                                    "n neg hi\n"
                                    "q square n\n"
                                    "r sqrt q\n"
                                    "b abs r\n"
                                    "e exp b\n"
                                    "l ln e\n"
                                    "si sin l\n"
                                    "co cos si\n";

} // namespace

TEST_CASE("Fidget's models read as their lines compute", "[expression][vm]") {
  for (const char* name : {"colonnade.vm", "bear.vm"}) {
    INFO(name);
    const std::string text = read_model(name);
    const expression h = parse_vm(text);
    const reference_model reference(text);
    // Sharing and folding: no more instructions than the file has lines
    // (its consts fold into the operations, its var lines are the inputs).
    const std::size_t lines = operation_lines(text).size();
    CHECK(h.operations() < lines);
    for (const auto& [x, y, z] : points) {
      INFO("at (" << x << ", " << y << ", " << z << ")");
      const double expected = reference(x, y, z);
      REQUIRE(std::isfinite(expected));
      CHECK(h(x, y, z) == expected);
      // The same tape in IA: an enclosure of the point's value.
      const interval<double> r = h(interval<double>(x), interval<double>(y), interval<double>(z));
      CHECK(r.lower() <= expected);
      CHECK(expected <= r.upper());
    }
    // Written out as one equation (a tree as deep as the model), the same
    // tape again: the equation syntax merges what the model shares.
    const expression tree = parse(to_string(h));
    CHECK(tree.operations() == h.operations());
    CHECK(to_string(tree) == to_string(h));
    for (const auto& [x, y, z] : points)
      CHECK(tree(x, y, z) == h(x, y, z));
    // Both surfaces cross zero in [-1, 1]^3: the values compared above
    // are of a shape, not of a constant.
    bool negative = false, positive = false;
    for (double x = -1; x <= 1; x += 0.25)
      for (double y = -1; y <= 1; y += 0.25)
        for (double z = -1; z <= 1; z += 0.25) {
          const double v = reference(x, y, z);
          negative = negative || v < 0;
          positive = positive || v > 0;
        }
    CHECK(negative);
    CHECK(positive);
  }
}

TEST_CASE("every operation of the .vm format, and its tape", "[expression][vm]") {
  const std::string& text = every_operation;
  const expression h = parse_vm(text);
  const reference_model reference(text);
  for (const auto& [x, y, z] : points) {
    if (y == 0) continue;
    INFO("at (" << x << ", " << y << ", " << z << ")");
    CHECK(h(x, y, z) == reference(x, y, z));
  }
  // square is sqr, a constant operand the mixed operation: one instruction
  // each, none for the const.
  CHECK(h.operations() == 14);
  CHECK(to_string(h) == "cos(sin(log(exp(abs(sqrt((-max(min(2.5*(x + y - z)/y, x), z))^2))))))");
}

TEST_CASE("a .vm model is a DAG: repeats shared, constants folded, dead lines dropped",
          "[expression][vm]") {
  // The same operation on the same operands under two ids is computed once;
  // a line no later one reads (u, and the constant arithmetic) makes no
  // instruction; the last line is h.
  const expression h = parse_vm("x var-x\n"
                                "y var-y\n"
                                "a square x\n"
                                "b square x\n"
                                "u mul a y\n"
                                "one const 1\n"
                                "two add one one\n"
                                "s add a b\n"
                                "out sub s two\n");
  CHECK(h.operations() == 3);
  CHECK(to_string(h) == "x^2 + x^2 - 2");
  CHECK(h(3.0, 0.0, 0.0) == 16);
  // An id used again names the later line from there on, as in Fidget.
  CHECK(parse_vm("x var-x\nt const 2\nt mul x t\nout add t t\n")(1.5, 0.0, 0.0) == 6);
  // A constant model, and one that is an input.
  CHECK(parse_vm("c const -0.5")(9.0, 9.0, 9.0) == -0.5);
  CHECK(parse_vm("z var-z\n")(1.0, 2.0, 3.0) == 3);
}

TEST_CASE("every .vm error names the problem, its line and column", "[expression][vm][errors]") {
  const std::pair<const char*, const char*> cases[] = {
      {"", "a .vm model without operations at line 1, column 1"},
      {"# only a comment\n\n", "a .vm model without operations at line 3, column 1"},
      {"x var-x\n_1 tan x\n",
       "unsupported operation 'tan' (the tape has no tan) at line 2, column 4"},
      {"x var-x\n_1 atan2 x x\n",
       "unsupported operation 'atan2' (the tape has no atan2) at line 2, column 4"},
      {"x var-x\n_1 frobnicate x\n", "unknown operation 'frobnicate' at line 2, column 4"},
      {"x\n", "expected an operation after 'x' at line 1, column 1"},
      {"x var-x\n  y add x\n", "'add' takes 2 operands, not 1 at line 2, column 5"},
      {"x var-x\ny neg x x\n", "'neg' takes 1 operand, not 2 at line 2, column 3"},
      {"x var-x 1\n", "'var-x' takes 0 operands, not 1 at line 1, column 3"},
      {"c const\n", "'const' takes 1 operand, not 0 at line 1, column 3"},
      {"x var-x\ny add x w\n",
       "unknown operand 'w' (not the id of an earlier line) at line 2, column 9"},
      {"y add y y\n", "unknown operand 'y' (not the id of an earlier line) at line 1, column 7"},
      {"c const 1.5x\n", "'1.5x' is not a number at line 1, column 9"},
      {"c const +1\n", "'+1' is not a number at line 1, column 9"},
      {"c const 1e999\n", "number '1e999' is out of range at line 1, column 9"},
      {"c const inf\n", "number 'inf' is not finite at line 1, column 9"},
      {"c const nan\n", "number 'nan' is not finite at line 1, column 9"},
      {"a const 1\nb const 0\nc div a b\n", "'c div a b' is not finite at line 3, column 1"},
      {"a const -1\nb sqrt a\n", "'b sqrt a' is not a number at line 2, column 1"},
      {"x var-x\ny neg\001 x\n", "unexpected byte 0x01 at line 2, column 6"},
      {"x var-x\ny neg x\177\n", "unexpected byte 0x7f at line 2, column 8"},
      // Control bytes in comments are skipped with them; ids may be UTF-8.
      {"# a comment may hold \001\n\xc3\xa9 var-x\n_1 neg \xc3\xa9\n", ""},
  };
  for (const auto& [text, message] : cases) {
    INFO("[" << text << "]");
    CHECK(error_of(text) == message);
  }
  CHECK(error_of(std::string("c const \0002\n", 11)) == "unexpected byte 0x00 at line 1, column 9");
  try {
    parse_vm("x var-x\n\n# a comment\ny var-y\n z mul x q\n");
    FAIL("no exception");
  } catch (const parse_error& e) {
    CHECK(e.line() == 5);
    CHECK(e.column() == 10);
  }
}

TEST_CASE("a .vm model too long to hold is refused before it is read", "[expression][vm][limits]") {
  const std::string huge((std::size_t(1) << 24) + 1, '#');
  CHECK(error_of(huge) == "a .vm model longer than 16 MiB at line 1, column 1");
}

TEST_CASE("mutated .vm text parses as its lines compute, or is refused with a line and column",
          "[expression][vm][fuzz]") {
  rctest::rng g(22);
  static constexpr std::string_view pieces[] = {
      " add", " sub", " square", " const", " var-x", " tan",   " x", " c",  " q", "#",
      "\n",   " ",    "\t",      "\r\n",   "\v",     " 1e999", " 0", " -2", " ln"};
  long parsed = 0, refused = 0;
  std::string first_failure;
  const auto fail = [&](const std::string& text, const std::string& what) {
    if (first_failure.empty()) first_failure = "[" + text + "]: " + what;
  };
  for (int k = 0; k < 8000; ++k) {
    std::string text = every_operation;
    for (int edits = 1 + int(g.below(4)); edits > 0; --edits) {
      const std::size_t at = std::size_t(g.below(int(text.size())));
      switch (g.below(4)) {
      case 0:
        text.erase(at, std::size_t(g.below(6)));
        break;
      case 1:
        text.insert(at, pieces[std::size_t(g.below(int(std::size(pieces))))]);
        break;
      case 2:
        text[at] = char(g.below(256));
        break;
      default: // a line again, further down
        text.insert(std::min(text.size(), at + std::size_t(g.below(40))),
                    text.substr(at, text.find('\n', at) - at + 1));
        break;
      }
    }
    try {
      const expression h = parse_vm(text);
      ++parsed;
      const reference_model reference(text);
      for (const auto& [x, y, z] : points) {
        const double u = h(x, y, z), v = reference(x, y, z);
        if (!(u == v || (std::isnan(u) && std::isnan(v)))) fail(text, "evaluates differently");
      }
    } catch (const parse_error& e) {
      ++refused;
      std::size_t lines = 1, line_begin = 0;
      for (std::size_t p = 0; p < text.size(); ++p)
        if (text[p] == '\n') {
          if (lines++ == e.line() - 1) line_begin = p + 1;
        }
      const std::size_t line_end = std::min(text.find('\n', line_begin), text.size());
      const std::string tail =
          " at line " + std::to_string(e.line()) + ", column " + std::to_string(e.column());
      const std::string message = e.what();
      if (message.size() <= tail.size() || message.substr(message.size() - tail.size()) != tail)
        fail(text, "no line and column at the end: " + message);
      if (e.line() < 1 || e.line() > lines || e.column() < 1 || (e.line() > 1 && line_begin == 0) ||
          e.column() > line_end - line_begin + 1)
        fail(text, "line or column outside the text: " + message);
    }
  }
  INFO(first_failure);
  CHECK(first_failure.empty());
  CHECK(parsed > 200); // both sides are exercised
  CHECK(refused > 200);
}

// Tests for rangecast/expression.hpp, the parser and the tape: the grammar
// (precedence, associativity, implicit multiplication, numeric fractions as
// coefficients, numbers and their exponents, names, the README's forms),
// every error message with its column, sharing and folding as counted
// instructions, to_string read back, the limits that keep any input from
// exhausting the stack, every number type, and the tape in the root finders.
#include "catch.hpp"

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/raycast.hpp>
#include <rangecast/roots.hpp>
#include <rangecast/surfaces.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

using namespace rangecast;

namespace {

using iv = interval<double>;

double at(const std::string& equation, double x, double y, double z) {
  return parse(equation)(x, y, z);
}

/// The message parse() throws for text, or "" if it parses.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const parse_error& e) {
    return e.what();
  }
  return "";
}

/// Both tapes give the same bits on double and the same range on interval.
bool same_results(const expression& a, const expression& b, double x, double y, double z) {
  const double u = a(x, y, z), v = b(x, y, z);
  const iv i = a(iv(x - 0.5, x), iv(y, y + 0.25), iv(z)),
           j = b(iv(x - 0.5, x), iv(y, y + 0.25), iv(z));
  return (u == v || (std::isnan(u) && std::isnan(v))) && std::signbit(u) == std::signbit(v) &&
         i.lower() == j.lower() && i.upper() == j.upper();
}

/// The heart surface as printed, (x^2 + 9/4 y^2 + z^2 - 1)^3 - x^2 z^3 -
/// 9/80 y^2 z^3, as a C++ lambda with double literals.
const auto heart = [](const auto& x, const auto& y, const auto& z) {
  return pow(sqr(x) + 9.0 / 4 * sqr(y) + sqr(z) - 1.0, 3) - sqr(x) * pow(z, 3) -
         9.0 / 80 * sqr(y) * pow(z, 3);
};
constexpr const char* heart_equation = "(x^2 + 9/4 y^2 + z^2 - 1)^3 - x^2 z^3 - 9/80 y^2 z^3";

/// The equation's tape gives the bits of f, the C++ expression it stands
/// for, at a few points (x > 0 at each, for sqrt and log).
template <class F>
void check_means(const std::string& equation, F f) {
  const expression h = parse(equation);
  static constexpr double points[][3] = {{0.3, -0.6, 1.1}, {1.7, 2.5, -0.2}, {0.9, 0.1, -0.45}};
  for (const auto& [x, y, z] : points) {
    INFO(equation << " at (" << x << ", " << y << ", " << z << ")");
    CHECK(h(x, y, z) == f(x, y, z));
  }
}

} // namespace

TEST_CASE("precedence and associativity as in mathematics", "[expression][grammar]") {
  CHECK(at("-x^2", 3, 0, 0) == -9);
  CHECK(at("2^3^2", 0, 0, 0) == 512);
  CHECK(at("(2^3)^2", 0, 0, 0) == 64);
  CHECK(at("x^-1", 4, 0, 0) == 0.25);
  CHECK(at("2^-1x", 6, 0, 0) == 3);
  CHECK(at("x - y - z", 1, 2, 3) == -4);
  CHECK(at("x/y/z", 8, 2, 2) == 2);
  CHECK(at("x/y*z", 8, 2, 2) == 8);
  CHECK(at("x + y*z", 1, 2, 3) == 7);
  CHECK(at("-x*y", 2, 3, 0) == -6);
  CHECK(at("x*-y", 2, 3, 0) == -6);
  CHECK(at("x - -y", 2, 3, 0) == 5);
  CHECK(at("--x", 2, 0, 0) == 2);
  CHECK(at("+x", 2, 0, 0) == 2);
  CHECK(at("-2^2", 0, 0, 0) == -4);
  CHECK(at("(-2)^2", 0, 0, 0) == 4);
  CHECK(at("x^2^2", 2, 0, 0) == 16);
}

TEST_CASE("implicit multiplication, as Table 1 writes it", "[expression][grammar]") {
  const double x = 0.7, y = -1.3, z = 0.4;
  CHECK(at("4x^2", x, y, z) == 4 * x * x);
  CHECK(at("2(x + y)", x, y, z) == 2 * (x + y));
  CHECK(at("(x + 1)(x - 1)", x, y, z) == (x + 1) * (x - 1));
  CHECK(at("xyz", x, y, z) == x * y * z);
  CHECK(at("zyx", x, y, z) == z * y * x);
  CHECK(at("x^2y^2", x, y, z) == (x * x) * (y * y));
  CHECK(at("(3x^2 - y^2)^2 y^2", x, y, z) == sqr(3 * (x * x) - y * y) * (y * y));
  CHECK(at("2 sin(x) cos(y)", x, y, z) == 2 * std::sin(x) * std::cos(y));
  CHECK(at("sin(x)cos(y)", x, y, z) == std::sin(x) * std::cos(y));
  CHECK(at("x(y + 1)", x, y, z) == x * (y + 1));
  CHECK(at("2pi x", x, y, z) == 2 * std::numbers::pi * x);
  CHECK(at("2e", x, y, z) == 2 * std::numbers::e);
  CHECK(at("x y", x, y, z) == x * y);
  CHECK(at("2x - 3y", x, y, z) == 2 * x - 3 * y);
  CHECK(at("x -2", x, y, z) == x - 2);
}

TEST_CASE("numbers, names and functions", "[expression][grammar]") {
  CHECK(at("1.5e-3", 0, 0, 0) == 1.5e-3);
  CHECK(at(".5 + 5.", 0, 0, 0) == 5.5);
  CHECK(at("1E3 + 2e+1", 0, 0, 0) == 1020);
  CHECK(at("0.1", 0, 0, 0) == 0.1);
  CHECK(at("pi", 0, 0, 0) == std::numbers::pi);
  CHECK(at("e", 0, 0, 0) == std::numbers::e);
  CHECK(at("2e3x", 1, 0, 0) == 2000);
  CHECK(at(" \t x \n+\r y ", 1, 2, 0) == 3);
  const double x = 0.8, y = -0.3;
  CHECK(at("sqr(x)", x, y, 0) == x * x);
  CHECK(at("sqrt(x)", x, y, 0) == std::sqrt(x));
  CHECK(at("exp(y)", x, y, 0) == std::exp(y));
  CHECK(at("log(x)", x, y, 0) == std::log(x));
  CHECK(at("sin(y)", x, y, 0) == std::sin(y));
  CHECK(at("cos(y)", x, y, 0) == std::cos(y));
  CHECK(at("abs(y)", x, y, 0) == 0.3);
  CHECK(at("min(x, y)", x, y, 0) == y);
  CHECK(at("max(x, y)", x, y, 0) == x);
  CHECK(at("min(x, y, -1, z)", x, y, 0) == -1);
  CHECK(at("max(x, 2)", x, y, 0) == 2);
  CHECK(at("pow(x, 3)", x, y, 0) == rangecast::pow(x, 3));
  CHECK(at("pow(x, -2)", x, y, 0) == rangecast::pow(x, -2));
  CHECK(at("x^0", 0, 0, 0) == 1);
  CHECK(std::isnan(at("sqrt(x)", -1, 0, 0)));
  // The same tape, however the power is spelled.
  CHECK(to_string(parse("pow(x, 2) + sqr(x) + x^2")) == "x^2 + x^2 + x^2");
  CHECK(parse("pow(x, 2) + sqr(x) + x^2").operations() == 3);
  CHECK(to_string(parse("pow(x, 3)")) == "x^3");
}

TEST_CASE("a number's exponent is read as C reads it, any other e is the constant",
          "[expression][grammar][numbers]") {
  const double x = 0.7, y = -1.3, z = 0.4;
  constexpr double e = std::numbers::e;
  // e or E, then digits or a sign and digits: the exponent.
  CHECK(at("2e3", x, y, z) == 2000);
  CHECK(at("2E3", x, y, z) == 2000);
  CHECK(at("2e+3", x, y, z) == 2000);
  CHECK(at("2e-3", x, y, z) == 2e-3);
  CHECK(at("1.5e-3", x, y, z) == 1.5e-3);
  CHECK(at(".5e1", x, y, z) == 5);
  CHECK(at("2.e3", x, y, z) == 2000);
  CHECK(at("1e0010", x, y, z) == 1e10);
  CHECK(at("2e-3x", x, y, z) == 2e-3 * x);
  CHECK(at("2e-3y^2", x, y, z) == 2e-3 * (y * y));
  CHECK(at("2e3x", x, y, z) == 2e3 * x);
  // Any other e is the constant, a factor of its own.
  CHECK(at("2e", x, y, z) == 2 * e);
  CHECK(at("2e-x", x, y, z) == 2 * e - x);
  CHECK(at("2e+x", x, y, z) == 2 * e + x);
  CHECK(at("2e--3", x, y, z) == 2 * e - -3);
  CHECK(at("2e - 3", x, y, z) == 2 * e - 3);
  CHECK(at("2e -3x", x, y, z) == 2 * e - 3 * x);
  CHECK(at("2e x", x, y, z) == 2 * e * x);
  CHECK(at("2e(x)", x, y, z) == 2 * e * x);
  CHECK(at("2e^2", x, y, z) == 2 * (e * e)); // the power is e's
  CHECK(at("2e-3e", x, y, z) == 2e-3 * e);
  CHECK(at("e-3", x, y, z) == e - 3);
  CHECK(at("x e-3", x, y, z) == x * e - 3);
  // The literal is the nearest double to its text, however it is spelled.
  CHECK(parse("0.002x + 2e-3x + 20e-4x").operations() == 3); // one 0.002*x, shared
  CHECK(to_string(parse("2e-x")) == "5.43656365691809 - x");
}

TEST_CASE("a numeric fraction right before a factor is its coefficient", "[expression][grammar]") {
  const double x = 0.7, y = -1.3, z = 0.4;
  CHECK(at("9/4 y^2", x, y, z) == 9.0 / 4 * (y * y));
  CHECK(at("9/4y^2", x, y, z) == 9.0 / 4 * (y * y));
  CHECK(at("9 / 4 y^2", x, y, z) == 9.0 / 4 * (y * y));
  CHECK(at("1/2x", 4, 0, 0) == 2); // (1/2)x, not 1/(2x) = 0.125
  CHECK(at("1/3x", x, y, z) == 1.0 / 3 * x);
  CHECK(at("1.5/2 x", x, y, z) == 1.5 / 2 * x);
  CHECK(at("1e3/4 x", x, y, z) == 1e3 / 4 * x);
  CHECK(at("1/2e-1x", x, y, z) == 1 / 2e-1 * x);
  CHECK(at("1/2e", x, y, z) == 1.0 / 2 * std::numbers::e);
  CHECK(at("1/2 pi", x, y, z) == 1.0 / 2 * std::numbers::pi);
  CHECK(at("-9/4 y^2", x, y, z) == -9.0 / 4 * (y * y));
  CHECK(at("+9/4 y", x, y, z) == 9.0 / 4 * y);
  CHECK(at("--9/4 y", x, y, z) == 9.0 / 4 * y);
  CHECK(at("x - 9/4 y^2", x, y, z) == x - 9.0 / 4 * (y * y));
  CHECK(at("x^2 + -9/4 y", x, y, z) == x * x + -9.0 / 4 * y);
  CHECK(at("9/4(y + 1)", x, y, z) == 9.0 / 4 * (y + 1));
  CHECK(at("1/2(x)", x, y, z) == 1.0 / 2 * x);
  CHECK(at("1/3 sin(x)", x, y, z) == 1.0 / 3 * std::sin(x));
  CHECK(at("2/3 xyz", x, y, z) == 2.0 / 3 * x * y * z);
  CHECK(at("9/80 y^2 z^3", x, y, z) == 9.0 / 80 * (y * y) * rangecast::pow(z, 3));
  CHECK(at("(9/4 y)", x, y, z) == 9.0 / 4 * y);
  CHECK(at("sin(1/2x)", x, y, z) == std::sin(1.0 / 2 * x));
  CHECK(at("1/2 x/4", x, y, z) == 1.0 / 2 * x / 4);
  // After any other division a factor is refused, at its column: a name or a
  // power in the fraction, a signed denominator, parentheses, a second
  // division, a factor before the numerator.
  const std::vector<std::pair<std::string, int>> ambiguous{
      {"x/2 y", 5},  {"2/x y", 5},  {"pi/2x", 5},  {"1/2^3x", 6},   {"2^3/4x", 6},
      {"9/-4y", 5},  {"9/4/2y", 6}, {"2*1/2x", 6}, {"9/4 y/2x", 8}, {"(9)/4x", 6},
      {"9/(4)x", 6}, {"x^9/4y", 6}, {"x*9/4 y", 7}};
  for (const auto& [text, column] : ambiguous) {
    INFO("[" << text << "]");
    CHECK(error_of(text) ==
          "a factor right after a division is ambiguous (write a/(b*c) or a/b*c) at column " +
              std::to_string(column));
  }
  // The fraction is folded, as 9.0 / 4 is: one multiplication remains.
  CHECK(to_string(parse("9/4 y^2")) == "2.25*y^2");
  CHECK(parse("1/2x").operations() == 1);
}

TEST_CASE("the heart surface as printed", "[expression][grammar][heart]") {
  const expression h = parse(heart_equation);
  CHECK(to_string(h) == "(x^2 + 2.25*y^2 + z^2 - 1)^3 - x^2*z^3 - 0.1125*y^2*z^3");
  CHECK(h(0.0, 0.0, 0.0) == -1); // inside
  CHECK(h(0.0, 0.0, 1.0) == 0);  // on it: the top and the side
  CHECK(h(1.0, 0.0, 0.0) == 0);
  CHECK(h(0.0, 0.0, 1.5) > 0); // outside
  for (int k = 0; k < 60; ++k) {
    const double x = -1.5 + (k % 7) / 2.0, y = -1.0 + (k % 5) / 2.0, z = -1.25 + (k % 6) / 2.0;
    INFO("(" << x << ", " << y << ", " << z << ")");
    CHECK(h(x, y, z) == heart(x, y, z));
    const iv ix(x, x + 0.125), iy(y - 0.25, y), iz(z);
    CHECK(h(ix, iy, iz) == heart(ix, iy, iz));
    const auto dz = dual<double>::variable(z);
    CHECK(h(dual<double>(x), dual<double>(y), dz).derivative() ==
          heart(dual<double>(x), dual<double>(y), dz).derivative());
  }
}

TEST_CASE("the README's syntax, form by form", "[expression][readme]") {
  // "numbers (2, .5, 1.5e-3), pi, e, + - * /"
  check_means("2", [](double, double, double) { return 2.0; });
  check_means(".5", [](double, double, double) { return 0.5; });
  check_means("1.5e-3", [](double, double, double) { return 1.5e-3; });
  check_means("pi", [](double, double, double) { return std::numbers::pi; });
  check_means("e", [](double, double, double) { return std::numbers::e; });
  check_means("x + y", [](double x, double y, double) { return x + y; });
  check_means("x - y", [](double x, double y, double) { return x - y; });
  check_means("x * y", [](double x, double y, double) { return x * y; });
  check_means("x / y", [](double x, double y, double) { return x / y; });
  // "^ with a constant integer exponent (-x^2 is -(x^2), 2^3^2 is 2^9)"
  check_means("-x^2", [](double x, double, double) { return -(x * x); });
  check_means("-(x^2)", [](double x, double, double) { return -(x * x); });
  check_means("2^3^2", [](double, double, double) { return 512.0; });
  check_means("2^9", [](double, double, double) { return 512.0; });
  check_means("y^5", [](double, double y, double) { return rangecast::pow(y, 5); });
  // "sqr sqrt exp log sin cos abs min max pow(x, n)"
  check_means("sqr(y)", [](double, double y, double) { return y * y; });
  check_means("sqrt(x)", [](double x, double, double) { return std::sqrt(x); });
  check_means("exp(y)", [](double, double y, double) { return std::exp(y); });
  check_means("log(x)", [](double x, double, double) { return std::log(x); });
  check_means("sin(y)", [](double, double y, double) { return std::sin(y); });
  check_means("cos(y)", [](double, double y, double) { return std::cos(y); });
  check_means("abs(y)", [](double, double y, double) { return std::fabs(y); });
  check_means("min(x, y)", [](double x, double y, double) { return std::min(x, y); });
  check_means("max(x, y)", [](double x, double y, double) { return std::max(x, y); });
  check_means("pow(x, 3)", [](double x, double, double) { return rangecast::pow(x, 3); });
  check_means("pow(y, -2)", [](double, double y, double) { return rangecast::pow(y, -2); });
  // "a factor that starts with a name or ( multiplies (4x^2, 2(x + y), (x + 1)(x - 1), xyz)"
  check_means("4x^2", [](double x, double, double) { return 4 * (x * x); });
  check_means("2(x + y)", [](double x, double y, double) { return 2 * (x + y); });
  check_means("(x + 1)(x - 1)", [](double x, double, double) { return (x + 1) * (x - 1); });
  check_means("xyz", [](double x, double y, double z) { return x * y * z; });
  // "e or E then digits or a sign and digits (2E+3); any other e is the
  // constant (2e-3x is 0.002x, 2e-x is 2e - x)"
  check_means("2E+3", [](double, double, double) { return 2000.0; });
  for (const char* form : {"2e-3x", "0.002x"})
    check_means(form, [](double x, double, double) { return 0.002 * x; });
  for (const char* form : {"2e-x", "2e - x"})
    check_means(form, [](double x, double, double) { return 2 * std::numbers::e - x; });
  // "a numeric fraction, number over number: it is the factor's coefficient
  // (9/4 y^2 is (9/4)y^2, 1/2x is (1/2)x), so the heart ... reads as printed"
  for (const char* form : {"9/4 y^2", "(9/4)y^2"})
    check_means(form, [](double, double y, double) { return 9.0 / 4 * (y * y); });
  for (const char* form : {"1/2x", "(1/2)x"})
    check_means(form, [](double x, double, double) { return 1.0 / 2 * x; });
  check_means(heart_equation, [](double x, double y, double z) { return heart(x, y, z); });
  // "any other (x/2y) is refused as ambiguous"; "unknown function 'sine' at column 1"
  CHECK(error_of("x/2y") ==
        "a factor right after a division is ambiguous (write a/(b*c) or a/b*c) at column 4");
  CHECK(error_of("sine(x)") == "unknown function 'sine' at column 1");

  // The three equations rendered in "Your own equation".
  check_means("sin(x)cos(y) + sin(y)cos(z) + sin(z)cos(x)", [](double x, double y, double z) {
    return std::sin(x) * std::cos(y) + std::sin(y) * std::cos(z) + std::sin(z) * std::cos(x);
  });
  check_means("max(x^2 + y^2 + z^2 - 1, 0.25 - min(y^2 + z^2, z^2 + x^2, x^2 + y^2))",
              [](double x, double y, double z) {
                return std::max(
                    x * x + y * y + z * z - 1,
                    0.25 - std::min(std::min(y * y + z * z, z * z + x * x), x * x + y * y));
              });
  check_means("x^4 + y^4 + z^4 - (x^2 + y^2 + z^2) + 0.3", [](double x, double y, double z) {
    using rangecast::pow;
    return pow(x, 4) + pow(y, 4) + pow(z, 4) - (x * x + y * y + z * z) + 0.3;
  });
}

TEST_CASE("every error names the problem and its column", "[expression][errors]") {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sine(x)", "unknown function 'sine' at column 1"},
      {"x + y^2 )", "unbalanced ')' at column 9"},
      {"x + y +", "expected an expression after '+' at column 7"},
      {"", "expected an expression at column 1"},
      {"   ", "expected an expression at column 4"},
      {")", "unbalanced ')' at column 1"},
      {"(x + y", "unbalanced '(' at column 1"},
      {"x * (y + (z)", "unbalanced '(' at column 5"},
      {"sin(x", "unbalanced '(' at column 4"},
      {"x + ()", "expected an expression after '(' at column 5"},
      {"sin()", "expected an expression after '(' at column 4"},
      {"min(x,)", "expected an expression after ',' at column 6"},
      {"x * * y", "expected an expression after '*' at column 3"},
      {"x^", "expected an expression after '^' at column 2"},
      {"-", "expected an expression after '-' at column 1"},
      {"x, y", "unexpected ',' at column 2"},
      {"w + 1", "unknown name 'w' (the variables are x, y and z) at column 1"},
      {"x2", "unknown name 'x2' (the variables are x, y and z) at column 1"},
      {"2 + xw", "unknown name 'xw' (the variables are x, y and z) at column 5"},
      {"X", "unknown name 'X' (the variables are x, y and z) at column 1"},
      {"sinus (x)", "unknown function 'sinus' at column 1"},
      {"sin x", "expected '(' after 'sin' at column 1"},
      {"x^0.5", "the exponent 0.5 of '^' is not an integer at column 2"},
      {"x^y", "the exponent of '^' must be a constant integer at column 2"},
      {"e^x", "the exponent of '^' must be a constant integer (for e^x write exp(x)) at column 2"},
      {"x^1e10", "the exponent 1e+10 of '^' is out of range at column 2"},
      {"pow(x, 1.5)", "the exponent 1.5 of 'pow' is not an integer at column 1"},
      {"pow(x)", "'pow' takes 2 arguments, not 1 at column 1"},
      {"sqrt(x, y)", "'sqrt' takes 1 argument, not 2 at column 1"},
      {"max(x)", "'max' takes 2 or more arguments, not 1 at column 1"},
      {"x/2y", "a factor right after a division is ambiguous (write a/(b*c) or a/b*c) at column 4"},
      {"9/4 2", "expected an operator before '2' at column 5"},
      {"1/0x", "'1/0' is not finite at column 1"},
      {"2ex", "unknown name 'ex' (the variables are x, y and z) at column 2"},
      {"ex(x)", "unknown function 'ex' at column 1"},
      {"2E", "unknown name 'E' (the variables are x, y and z) at column 2"},
      {"2E-x", "unknown name 'E' (the variables are x, y and z) at column 2"},
      {"1e3e3", "unknown name 'e3' (the variables are x, y and z) at column 4"},
      {"2e+", "expected an expression after '+' at column 3"},
      {"2e-", "expected an expression after '-' at column 3"},
      {"2e 3", "expected an operator before '3' at column 4"},
      {"2e3.5", "expected an operator before '.5' at column 4"},
      {"2e-3.5", "expected an operator before '.5' at column 5"},
      {"1e99999999999999999999", "number '1e99999999999999999999' is out of range at column 1"},
      {"x 2", "expected an operator before '2' at column 3"},
      {"(x + 1)2", "expected an operator before '2' at column 8"},
      {"1.5.5", "expected an operator before '.5' at column 4"},
      {"1e999 + x", "number '1e999' is out of range at column 1"},
      {"1e-999", "number '1e-999' is out of range at column 1"},
      {"x $ y", "unexpected character '$' at column 3"},
      {"x \x01", "unexpected byte 0x01 at column 3"},
      {"x \xc3\xa9", "unexpected byte 0xc3 at column 3"},
      {"x + 1/0", "'1/0' is not finite at column 5"},
      {"log(0) + x", "'log(0)' is not finite at column 1"},
      {"sqrt(-1)", "'sqrt(-1)' is not a number at column 1"},
      {"2^2000", "'2^2000' is not finite at column 1"},
  };
  for (const auto& [text, message] : cases) {
    INFO("[" << text << "]");
    CHECK(error_of(text) == message);
  }
  // parse_error is a std::invalid_argument that knows its column.
  try {
    parse("x + y +");
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    const auto* p = dynamic_cast<const parse_error*>(&e);
    REQUIRE(p != nullptr);
    CHECK(p->column() == 7);
  }
}

namespace {

/// s n times (by doubling: ten million copies are quick at -O0 too).
std::string repeated(std::string_view s, int n) {
  const std::size_t size = s.size() * std::size_t(n);
  std::string out(s);
  while (out.size() < size)
    out += out;
  out.resize(size);
  return out;
}

/// Text nested `depth` levels deep in each of the ways the grammar nests:
/// its tape's length, and its value at x = at.
struct nesting_kind {
  const char* name;
  std::string (*text)(int depth);
  int (*operations)(int depth);
  double at;
  double (*value)(int depth);
};
const nesting_kind nesting_kinds[] = {
    {"parentheses", [](int d) { return repeated("(", d) + "x" + repeated(")", d); },
     [](int) { return 0; }, 3, [](int) { return 3.0; }},
    {"signs", [](int d) { return repeated("-", d) + "x"; }, [](int d) { return d; }, 3,
     [](int d) { return d % 2 ? -3.0 : 3.0; }},
    // Two levels a sign: the sign and its parentheses.
    {"signs in parentheses",
     [](int d) { return repeated("-(", d / 2) + "x" + repeated(")", d / 2); },
     [](int d) { return d / 2; }, 3, [](int d) { return d / 2 % 2 ? -3.0 : 3.0; }},
    {"calls", [](int d) { return repeated("sin(", d) + "x" + repeated(")", d); },
     [](int d) { return d; }, 0.5,
     [](int d) {
       double v = 0.5;
       for (int k = 0; k < d; ++k)
         v = std::sin(v);
       return v;
     }},
    {"sums in parentheses", [](int d) { return repeated("x + (", d) + "x" + repeated(")", d); },
     [](int d) { return d; }, 1, [](int d) { return d + 1.0; }},
    // 1^1^...^1 folds to 1: the tape is pow(x, 1).
    {"exponents", [](int d) { return "x" + repeated("^1", d); }, [](int) { return 1; }, 3,
     [](int) { return 3.0; }},
};

/// The best of three times to parse text, in seconds.
double parse_seconds(const std::string& text) {
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const expression e = parse(text);
    const std::chrono::duration<double> t = std::chrono::steady_clock::now() - start;
    best = std::min(best, t.count());
  }
  return best;
}

} // namespace

TEST_CASE("named subexpressions make a model a DAG in text", "[expression][names]") {
  // The issue's example is the tree written out, with r computed once.
  const expression h = parse("r = x^2 + y^2; max(r + z^2 - 1, 0.25 - r)");
  const expression tree = parse("max(x^2 + y^2 + z^2 - 1, 0.25 - (x^2 + y^2))");
  CHECK(to_string(h) == to_string(tree));
  CHECK(h.operations() == tree.operations());
  CHECK(same_results(h, tree, 0.3, -0.6, 1.1));
  CHECK(h(0.5, 0.5, 0.0) == 0.25 - 0.5);

  // A model file: comments, blank lines, a call over two lines; the README's
  // drilled sphere.
  const expression drilled = parse("# a sphere drilled along its axes\n"
                                   "ball = x^2 + y^2 + z^2 - 1   # radius 1\n"
                                   "\n"
                                   "drill = min(y^2 + z^2, z^2 + x^2,\n"
                                   "            x^2 + y^2)\n"
                                   "max(ball, 0.25 - drill)\n");
  const expression written_out =
      parse("max(x^2 + y^2 + z^2 - 1, 0.25 - min(y^2 + z^2, z^2 + x^2, x^2 + y^2))");
  CHECK(to_string(drilled) == to_string(written_out));
  CHECK(drilled.operations() == written_out.operations());
  CHECK(same_results(drilled, written_out, 0.2, 0.1, -0.3));

  // A line break ends a statement, but not where the line ends with an
  // operator or the next begins with one, nor inside parentheses.
  CHECK(to_string(parse("a = x\n  + y\na")) == "x + y");
  CHECK(to_string(parse("a = x -\n  y\na")) == "x - y");
  CHECK(to_string(parse("a = x\n* 2\n  ^3\na")) == "8*x");
  CHECK(to_string(parse("a = (x\n)\n(a)")) == "x");
  CHECK(to_string(parse("x^2 + y^2\n  - 1")) == "x^2 + y^2 - 1");
  // ';' ends one too; empty statements are nothing.
  CHECK(to_string(parse("; a = x;; b = a y;\n;b;")) == "x*y");

  // A name is a word, whole: letters, digits and '_', not a run of x, y and
  // z; it multiplies as a factor does, its value is a constant if its
  // definition is (k*k*x is 4*x), and an unused one costs nothing.
  CHECK(parse("x2 = x^2; _r = x2 + 1; 2x2 _r")(3.0, 0.0, 0.0) == 2 * 9 * 10);
  CHECK(parse("r = x + 1; r(r - 1)")(2.0, 0.0, 0.0) == 6);
  CHECK(to_string(parse("k = 2; k*k*x")) == "4*x");
  CHECK(parse("unused = sin(x); y").operations() == 0);
  CHECK(parse("xa = 3; xa z")(0.0, 0.0, 2.0) == 6); // xa: not a run of x, y and z
}

TEST_CASE("errors in definitions, with line and column", "[expression][names][errors]") {
  const std::pair<const char*, const char*> cases[] = {
      {"x = 1; x", "'x' cannot be defined: x, y and z are the variables at column 1"},
      {"xy = 1; xy", "'xy' cannot be defined: x, y and z are the variables at column 1"},
      {"pi = 3; pi", "'pi' cannot be defined: it is a constant at column 1"},
      {"e = 3; e", "'e' cannot be defined: it is a constant at column 1"},
      {"sin = 3; x", "'sin' cannot be defined: it is a function at column 1"},
      {"r = x\nr = y\nr", "'r' is defined already (at line 1, column 1) at line 2, column 1"},
      {"r = r + 1; r", "'r' is used in its own definition at column 5"},
      {"a = 2b\nb = 1\na", "'b' is used before its definition (at line 2, column 1) at line 1, "
                           "column 6"},
      {"a = x;", "expected the equation after the definitions at column 7"},
      {"a = x\n# no equation\n", "expected the equation after the definitions at line 3, column 1"},
      {"a = x; b", "unknown name 'b' (the variables are x, y and z) at column 8"},
      {"a = ; a", "expected an expression after '=' at column 3"},
      {"x + y = 2", "unexpected '=' (a definition is a statement of its own: r = ...) at column 7"},
      {"x\n(y)", "only the last statement is the equation: the others define names (r = ...) at "
                 "line 1, column 1"},
      {"r = x\ny\nr", "only the last statement is the equation: the others define names (r = ...) "
                      "at line 2, column 1"},
      {"r = (x +\n y", "unbalanced '(' at line 1, column 5"},
      {"a = 1\n  sqrt(-a)", "'sqrt(-a)' is not a number at line 2, column 3"},
      {"a = 1\n\n  a 2", "expected an operator before '2' at line 3, column 5"},
      {"x # a comment\n # and another\n ) ", "unbalanced ')' at line 3, column 2"},
  };
  for (const auto& [text, message] : cases) {
    INFO("[" << text << "]");
    CHECK(error_of(text) == message);
  }
  try {
    parse("r = x\n  r +");
    FAIL("no exception");
  } catch (const parse_error& e) {
    CHECK(e.line() == 2);
    CHECK(e.column() == 5);
  }
  try {
    parse("x + y +");
    FAIL("no exception");
  } catch (const parse_error& e) {
    CHECK(e.line() == 1); // text of one line
    CHECK(e.column() == 7);
  }
}

TEST_CASE("a model nests as deep as it likes: no stack is used up", "[expression][limits]") {
  // Each level of a recursive parser would take several frames of the
  // thread's stack (hundreds of bytes each in the sanitize build at -O0): at
  // 20,000 levels more than a thread's 8 MiB, at 100,000, the limit, far
  // more. The parser keeps its frames on the heap, so all of these parse,
  // to the tape they mean.
  for (const nesting_kind& kind : nesting_kinds) {
    INFO(kind.name << ", 20001 levels");
    const expression e = parse(kind.text(20001));
    CHECK(e.operations() == std::size_t(kind.operations(20001)));
    CHECK(e(kind.at, 0.0, 0.0) == kind.value(20001));
  }
  CHECK(parse(nesting_kinds[0].text(100000))(3.0, 0.0, 0.0) == 3);
}

TEST_CASE("parsing time grows linearly with the nesting", "[expression][limits]") {
  // 8 times the levels: a parser linear in them takes about 8 times as
  // long, a quadratic one 64 times. The bound is generous for noise.
  for (const nesting_kind& kind : nesting_kinds) {
    INFO(kind.name);
    const double shallow = parse_seconds(kind.text(1500));
    const double deep = parse_seconds(kind.text(12000));
    CHECK(deep < 24 * shallow);
  }
}

TEST_CASE("hostile text gets an error, never a crash", "[expression][limits]") {
  // Ten million levels: refused at the limit, before the memory they would
  // take; and for their length where they are longer than 16 MiB.
  CHECK(error_of(repeated("(", 10000000)) == "nesting deeper than 100000 levels at column 100001");
  CHECK(error_of(repeated("-", 10000000) + "x") ==
        "nesting deeper than 100000 levels at column 100001");
  CHECK(error_of(repeated("sin(", 10000000) + "x") == "an equation longer than 16 MiB at column 1");
  CHECK(error_of(std::string(100000, 'x') + "^").find("expected an expression after '^'") == 0);
  // 100 MB, and a byte over the limit, are refused before they are read.
  CHECK(error_of(std::string(100000000, '(')) == "an equation longer than 16 MiB at column 1");
  CHECK(error_of(std::string((std::size_t(1) << 24) + 1, ' ')) ==
        "an equation longer than 16 MiB at column 1");
  CHECK(parse("x #" + std::string((std::size_t(1) << 24) - 3, ' '))(2.0, 0.0, 0.0) == 2);
}

TEST_CASE("long sums and products are deep trees, and parse", "[expression][limits]") {
  // A long sum is a deep tree but no deep recursion: it parses, prints and runs.
  std::string sum = "x";
  for (int k = 0; k < 100000; ++k)
    sum += " + x";
  const expression e = parse(sum);
  CHECK(e.operations() == 100000);
  CHECK(e.slots() == 3); // x and the running sum, in the unused y's and z's slots
  CHECK(e(1.0, 0.0, 0.0) == 100001);
  CHECK(to_string(e) == sum);

  // xyz...: one multiplication per letter.
  const expression product = parse(std::string(3000, 'x'));
  CHECK(product.operations() == 2999);
  CHECK(product(1.0, 0.0, 0.0) == 1);
}

TEST_CASE("shared subexpressions are computed once, constants folded", "[expression][tape]") {
  // Torus: x^2, y^2 and x^2 + y^2 once each: sqr sqr add sqr add sub sub sqr mul sub.
  CHECK(parse(surfaces::torus::equation).operations() == 10);
  CHECK(parse("x^2 + x^2").operations() == 2);
  // As written: y*x is not x*y (their rounding may differ in AA).
  CHECK(parse("x*y + y*x").operations() == 3);
  CHECK(parse("sin(x) + sin(x) + sin(y)").operations() == 4);
  // Folding only where every operand is constant; never reassociated.
  CHECK(parse("2*3*x").operations() == 1);
  CHECK(to_string(parse("2*3*x")) == "6*x");
  CHECK(parse("x*2*3").operations() == 2);
  CHECK(parse("x - 1 - 0.25").operations() == 2);
  CHECK(to_string(parse("x - 1 - 0.25")) == "x - 1 - 0.25");
  CHECK(to_string(parse("sqrt(4)x + 2^-2")) == "2*x + 0.25");
  CHECK(to_string(parse("(1 + 2)(x + 1/4)")) == "3*(x + 0.25)");
  // An equation may be a constant, or an input.
  CHECK(parse("1 + 2").operations() == 1);
  CHECK(at("1 + 2", 5, 5, 5) == 3);
  CHECK(parse("y").operations() == 0);
  CHECK(at("y", 1, 2, 3) == 2);
  // Constants mix with numbers: c*x, x - c, c/x, not x*[c, c].
  CHECK(to_string(parse("x*4 + 1 - y + 2/z - z/2")) == "4*x + 1 - y + 2/z - z/2");
}

TEST_CASE("to_string reads back as the same tape", "[expression][to_string]") {
  const std::vector<std::string> equations{
      "x^2 + y^2 + z^2 - 1",
      "-(x*y) - -x*y",
      "x - (y - z) + (x + (y + z))",
      "x/(y*z) + x*(y/z) - x/y*z",
      "(-x)^3 + (x^2)^3 + -x^2 + (x + 1)^-2",
      "min(x, -2) + max(-y, 3, z) - 1/x",
      "4*-x + 4*(-x) + x/-4 + (-4)*x",
      "-0*x + 0*y + x - 0",
      "sqrt(abs(x)) exp(-y) log(1 + z^2) sin(x)cos(y)",
      "1e-300x + 1.7976931348623157e308 y + 5e-324",
      "0.1 + x*0.2 - 0.3",
      "-1",
      "z",
      "x - 1 - -1 - (-1)",
  };
  for (const std::string& text : equations) {
    const expression e = parse(text);
    const std::string s = to_string(e);
    INFO(text << " -> " << s);
    const expression back = parse(s);
    CHECK(to_string(back) == s);
    CHECK(back.operations() == e.operations());
    for (const double x : {-1.5, 0.25, 2.0})
      CHECK(same_results(e, back, x, 0.75 - x, x * x));
  }
  surfaces::for_each([](auto surface) {
    const expression e = parse(surface.equation);
    CHECK(to_string(parse(to_string(e))) == to_string(e));
  });
}

TEST_CASE("Table 1 parses to its catalog call operator", "[expression][table1]") {
  surfaces::for_each([](auto surface) {
    INFO(surface.name);
    const expression h = parse(surface.equation);
    const box b = surface.view().bounds;
    for (int k = 0; k < 50; ++k) {
      const double u = (k % 7) / 6.0, v = (k % 5) / 4.0, w = (k % 3) / 2.0;
      const double x = b.lo.x + u * (b.hi.x - b.lo.x), y = b.lo.y + v * (b.hi.y - b.lo.y),
                   z = b.lo.z + w * (b.hi.z - b.lo.z);
      CHECK(h(x, y, z) == surface(x, y, z));
      const iv ix(x, x + 0.01), iy(y - 0.02, y), iz(z);
      CHECK(h(ix, iy, iz) == surface(ix, iy, iz));
      const auto dx = dual<double>::variable(x);
      CHECK(h(dx, dual<double>(y), dual<double>(z)).derivative() ==
            surface(dx, dual<double>(y), dual<double>(z)).derivative());
    }
  });
}

TEST_CASE("one tape runs on every number type", "[expression][types]") {
  const expression h = parse("x^3 - 2xy + sin(z) / (1 + z^2) + min(x, y)");
  const auto f = [](const auto& x, const auto& y, const auto& z) {
    return pow(x, 3) - 2.0 * x * y + sin(z) / (1.0 + sqr(z)) + min(x, y);
  };
  const double x = 0.6, y = -0.4, z = 1.1;
  CHECK(h(x, y, z) == f(x, y, z));
  CHECK(h(float(x), float(y), float(z)) == Approx(f(x, y, z)).epsilon(1e-5));
  using fi = interval<float>;
  const fi r = h(fi(float(x)), fi(float(y)), fi(float(z)));
  const double at_floats = f(double(float(x)), double(float(y)), double(float(z)));
  CHECK(r.lower() <= at_floats);
  CHECK(at_floats <= r.upper());
  using aa = affine<double, 8>;
  const iv range = to_interval(h(aa(iv(x, x + 0.1)), aa(iv(y)), aa(iv(z - 0.1, z))));
  CHECK(contains(range, f(x + 0.05, y, z - 0.05)));
  using dd = dual<double>;
  CHECK(h(dd::variable(x), dd(y), dd(z)).derivative() ==
        f(dd::variable(x), dd(y), dd(z)).derivative());
  using di = dual<iv>;
  const di g = h(di::variable(iv(x)), di(iv(y)), di(iv(z)));
  CHECK(contains(to_interval(g.derivative()), 3 * x * x - 2 * y)); // min(x, y) is y
  using da = dual<affine<double, 4>>;
  const da ga = h(da::variable(affine<double, 4>(iv(x))), da(affine<double, 4>(iv(y))),
                  da(affine<double, 4>(iv(z))));
  CHECK(contains(to_interval(ga.derivative()), 3 * x * x - 2 * y));

  STATIC_REQUIRE(tape_number<double>);
  STATIC_REQUIRE(tape_number<float>);
  STATIC_REQUIRE(tape_number<fi>);
  STATIC_REQUIRE(tape_number<affine<double, 1, rounding::none, approx::min_range>>);
  STATIC_REQUIRE(tape_number<dual<dual<double>>>);
  STATIC_REQUIRE_FALSE(tape_number<int>);
  STATIC_REQUIRE_FALSE(std::invocable<const expression&, int, int, int>);
}

TEST_CASE("a tape is a surface and, on a ray, a root function", "[expression][concepts]") {
  STATIC_REQUIRE(implicit_surface<expression, interval<double>>);
  STATIC_REQUIRE(implicit_surface<expression, interval<double, rounding::none>>);
  STATIC_REQUIRE(implicit_surface<expression, affine<double, 16>>);
  STATIC_REQUIRE(implicit_surface<expression, affine<double, 1>>);
  STATIC_REQUIRE(root_function<along_ray<expression>, interval<double>>);
  STATIC_REQUIRE(root_function<along_ray<expression>, affine<double, 1>>);
  STATIC_REQUIRE(root_function<along_ray<expression>, affine<double, 16, rounding::none>>);

  // The sphere along the x axis from x = -3: roots at t = 2 and t = 4.
  const expression h = parse("x^2 + y^2 + z^2 - 1");
  const along_ray<expression> f{h, {-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  for (const root_method m :
       {root_method::pure, root_method::hybrid_brent, root_method::hybrid_newton}) {
    INFO(to_string(m));
    const root_options o{.tolerance = 1e-10, .method = m};
    const auto first = first_root<interval<double>>(f, 0.0, 10.0, o);
    REQUIRE(first.root);
    CHECK(first.root->t == Approx(2).margin(1e-9));
    const auto all = all_roots(f, 0.0, 10.0, o);
    REQUIRE(all.roots.size() == 2);
    CHECK(all.roots[1].t == Approx(4).margin(1e-9));
    CHECK(all.roots[1].status == root_status::verified);
  }
}

TEST_CASE("evaluation keeps its slots on the stack, beyond them on the heap",
          "[expression][slots]") {
  // Table 1 fits every number type's inline slots: no allocation per call.
  surfaces::for_each([](auto surface) {
    const std::size_t n = parse(surface.equation).slots();
    INFO(surface.name << ": " << n << " slots");
    CHECK(n <= detail::tape_slots<double>::inline_capacity);
    CHECK(n <= detail::tape_slots<iv>::inline_capacity);
    CHECK(n <= detail::tape_slots<affine<double, 16>>::inline_capacity);
    CHECK(n <= detail::tape_slots<dual<affine<double, 16>>>::inline_capacity);
  });
  // 600 powers alive at once, all multiplied at the end: the heap path.
  std::string sum = "x", product = "x";
  for (int k = 2; k <= 600; ++k) {
    sum += " + x^" + std::to_string(k);
    product += " x^" + std::to_string(k);
  }
  const expression h = parse(sum + " + " + product);
  CHECK(h.slots() > detail::tape_slots<iv>::inline_capacity);
  const double x = 0.999;
  double expected = 0, prod = 1;
  for (int k = 1; k <= 600; ++k) {
    expected += rangecast::pow(x, k);
    prod *= rangecast::pow(x, k);
  }
  CHECK(h(x, 0.0, 0.0) == Approx(expected + prod).epsilon(1e-12));
  CHECK(contains(h(iv(x), iv(0.0), iv(0.0)), h(x, 0.0, 0.0)));
}

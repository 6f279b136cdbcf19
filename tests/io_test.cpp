// Tests for rangecast/io.hpp: how each number type prints.
#include "catch.hpp"

#include <rangecast/io.hpp>

#include <iomanip>
#include <sstream>
#include <string>

using namespace rangecast;

TEST_CASE("interval prints [lower, upper] at the stream's precision", "[io]") {
  using I = interval<double>;
  std::ostringstream os;
  os << I(1, 2) << ' ' << I(-0.5, 0.25) << ' ' << I::empty() << ' ' << I::entire() << ' ' << I(3);
  CHECK(os.str() == "[1, 2] [-0.5, 0.25] [empty] [-inf, inf] [3, 3]");
  std::ostringstream p3;
  p3 << std::setprecision(3) << interval<float>(1.0f / 3, 2.0f / 3);
  CHECK(p3.str() == "[0.333, 0.667]");
}

TEST_CASE("affine prints its terms, symbols as e<block>.<index>, and its range", "[io]") {
  using aa = affine<double>;
  const noise_symbol s = noise_symbol::fresh();
  const std::string symbol =
      "e" + std::to_string(s.id() >> 32) + "." + std::to_string(s.id() & 0xffffffffu);
  std::ostringstream os;
  os << aa(2, -1, s);
  CHECK(os.str() == "2 - 1*" + symbol + " +- 0 in [1, 3]");
  std::ostringstream sym;
  sym << s;
  CHECK(sym.str() == symbol);
  // Symbols of one thread share the block and count up.
  const noise_symbol next = noise_symbol::fresh();
  CHECK(next.id() >> 32 == s.id() >> 32);
  CHECK((next.id() & 0xffffffffu) == (s.id() & 0xffffffffu) + 1);
  std::ostringstream e;
  e << aa::entire();
  CHECK(e.str() == "0 +- inf in [-inf, inf]");
  std::ostringstream c;
  c << aa(0.5);
  CHECK(c.str() == "0.5 +- 0 in [0.5, 0.5]");
}

TEST_CASE("dual prints the value and the derivative", "[io]") {
  std::ostringstream os;
  os << dual<double>::variable(2.0) * 3.0;
  CHECK(os.str() == "6 (d: 3)");
  std::ostringstream is;
  is << dual<interval<double>>::variable(interval<double>(1, 2));
  CHECK(is.str() == "[1, 2] (d: [1, 1])");
}

// tests/interval_support.hpp: what the interval tests share: the four
// interval types under test, special values, exact-bound checks, and the
// intervals at every edge of the representable range.
#pragma once

#include "catch.hpp"

#include <rangecast/interval.hpp>
#include <rangecast/io.hpp>

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace rangecast;

namespace {

using float_out = interval<float, rounding::outward>;
using float_none = interval<float, rounding::none>;
using double_out = interval<double, rounding::outward>;
using double_none = interval<double, rounding::none>;

template <class T>
constexpr T inf = std::numeric_limits<T>::infinity();
template <class T>
constexpr T max_v = std::numeric_limits<T>::max();
template <class T>
constexpr T min_v = std::numeric_limits<T>::min();
template <class T>
constexpr T denorm = std::numeric_limits<T>::denorm_min();
template <class T>
constexpr T eps = std::numeric_limits<T>::epsilon();
template <class T>
constexpr T nan_v = std::numeric_limits<T>::quiet_NaN();

template <class T>
const char* type_name() {
  return sizeof(T) == 4 ? "float" : "double";
}

template <class T>
std::string str(T x) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<T>::max_digits10) << x;
  return os.str();
}
template <class T, class R>
std::string str(const interval<T, R>& x) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<T>::max_digits10) << x;
  return os.str();
}

template <class T>
T steps_up(T x, int n) {
  for (; n > 0; --n)
    x = std::nextafter(x, inf<T>);
  return x;
}
template <class T>
T steps_down(T x, int n) {
  for (; n > 0; --n)
    x = std::nextafter(x, -inf<T>);
  return x;
}

template <class I>
bool has_nan_bound(const I& x) {
  return std::isnan(x.lower()) || std::isnan(x.upper());
}

/// r is the interval [lo, hi]: exactly with rounding::none (for inputs where
/// every operation is exact), and with rounding::outward an enclosure whose
/// bounds are at most `ulps` steps outside.
template <class I>
void require_near(const I& r, typename I::value_type lo, typename I::value_type hi, int ulps = 4) {
  INFO("result " << str(r) << ", expected [" << str(lo) << ", " << str(hi) << "]");
  REQUIRE_FALSE(r.is_empty());
  if constexpr (!I::rounding_type::encloses) {
    CHECK(r.lower() == lo);
    CHECK(r.upper() == hi);
  } else {
    CHECK(r.lower() <= lo);
    CHECK(r.upper() >= hi);
    CHECK(r.lower() >= steps_down(lo, ulps));
    CHECK(r.upper() <= steps_up(hi, ulps));
  }
}

} // namespace

namespace {

/// Intervals at every edge of the representable range, as (lo, hi) pairs
/// plus the empty set; the constructor orders each pair.
template <class T>
struct bounds {
  T lo = 0, hi = 0;
  bool empty = false;
};

template <class T>
std::vector<bounds<T>> special_bounds() {
  const T i = inf<T>, m = max_v<T>, d = denorm<T>, n = min_v<T>, big = std::sqrt(max_v<T>) * 4;
  const T pi = std::numbers::pi_v<T>;
  return {{0, 0},
          {T(-0.0), T(-0.0)},
          {T(-0.0), T(0)},
          {0, i},
          {-i, 0},
          {1, i},
          {-i, -1},
          {-i, i},
          {i, i},
          {-i, -i},
          {-m, m},
          {m, m},
          {-m, -m},
          {d, d},
          {-d, d},
          {0, d},
          {n, 2 * n},
          {-n, T(-0.0)},
          {1, 2},
          {-2, -1},
          {-1, 2},
          {-3, T(-0.0)},
          {0, 3},
          {big, m},
          {-m, -big},
          {-1, i},
          {-i, 1},
          {eps<T>, 1},
          {-pi, pi},
          {pi / 2, pi / 2},
          {T(1e-3), T(1e-3) + eps<T>},
          {0, 0, true}};
}

template <class T>
std::vector<T> special_scalars(bool with_non_finite) {
  std::vector<T> v = {0,         T(-0.0),   1,          -1,       2, T(0.5),  max_v<T>,
                      -max_v<T>, denorm<T>, -denorm<T>, min_v<T>, 3, T(1e-3), std::sqrt(max_v<T>)};
  if (with_non_finite) {
    v.push_back(inf<T>);
    v.push_back(-inf<T>);
    v.push_back(nan_v<T>);
  }
  return v;
}

template <class I>
I make(const bounds<typename I::value_type>& b) {
  return b.empty ? I::empty() : I(b.lo, b.hi);
}

template <class I>
using unary_fn = std::function<I(const I&)>;
template <class I>
using binary_fn = std::function<I(const I&, const I&)>;
template <class I>
using scalar_fn = std::function<I(const I&, typename I::value_type)>;

template <class I>
std::vector<std::pair<std::string, unary_fn<I>>> all_unary_ops() {
  std::vector<std::pair<std::string, unary_fn<I>>> ops = {
      {"+x", [](const I& x) { return +x; }},
      {"-x", [](const I& x) { return -x; }},
      {"sqr", [](const I& x) { return sqr(x); }},
      {"sqrt", [](const I& x) { return sqrt(x); }},
      {"exp", [](const I& x) { return exp(x); }},
      {"log", [](const I& x) { return log(x); }},
      {"sin", [](const I& x) { return sin(x); }},
      {"cos", [](const I& x) { return cos(x); }},
      {"abs", [](const I& x) { return abs(x); }},
      {"to_interval", [](const I& x) { return to_interval(x); }},
  };
  for (const int n : {-100, -9, -8, -7, -6, -5, -4, -3, -2,  -1,      0,      1,
                      2,    3,  4,  5,  6,  7,  8,  9,  100, INT_MAX, INT_MIN})
    ops.emplace_back("pow " + std::to_string(n), [n](const I& x) { return pow(x, n); });
  return ops;
}

template <class I>
std::vector<std::pair<std::string, binary_fn<I>>> all_binary_ops() {
  return {
      {"+", [](const I& x, const I& y) { return x + y; }},
      {"-", [](const I& x, const I& y) { return x - y; }},
      {"*", [](const I& x, const I& y) { return x * y; }},
      {"/", [](const I& x, const I& y) { return x / y; }},
      {"+=", [](I x, const I& y) { return x += y; }},
      {"-=", [](I x, const I& y) { return x -= y; }},
      {"*=", [](I x, const I& y) { return x *= y; }},
      {"/=", [](I x, const I& y) { return x /= y; }},
      {"min", [](const I& x, const I& y) { return min(x, y); }},
      {"max", [](const I& x, const I& y) { return max(x, y); }},
      {"hull", [](const I& x, const I& y) { return hull(x, y); }},
      {"intersect", [](const I& x, const I& y) { return intersect(x, y); }},
  };
}

template <class I>
std::vector<std::pair<std::string, scalar_fn<I>>> all_scalar_ops() {
  using T = typename I::value_type;
  return {
      {"x+c", [](const I& x, T c) { return x + c; }},
      {"c+x", [](const I& x, T c) { return c + x; }},
      {"x-c", [](const I& x, T c) { return x - c; }},
      {"c-x", [](const I& x, T c) { return c - x; }},
      {"x*c", [](const I& x, T c) { return x * c; }},
      {"c*x", [](const I& x, T c) { return c * x; }},
      {"x/c", [](const I& x, T c) { return x / c; }},
      {"c/x", [](const I& x, T c) { return c / x; }},
  };
}

} // namespace

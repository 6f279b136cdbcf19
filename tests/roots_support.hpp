// tests/roots_support.hpp: what the roots tests share: the number types and
// configurations they run on, functions with known roots, and checks.
#pragma once

#include "catch.hpp"

#include <rangecast/io.hpp>
#include <rangecast/roots.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

using namespace rangecast;

namespace {

// ---- the scalar type of whatever f is called with (X, dual<X>, point, T) ----

template <class V>
struct scalar_of {
  using type = typename V::value_type;
};
template <std::floating_point V>
struct scalar_of<V> {
  using type = V;
};
template <class X>
struct scalar_of<dual<X>> {
  using type = typename dual<X>::scalar_type;
};
template <class V>
using scalar_t = typename scalar_of<V>::type;

// ---- the number types and the configurations they run in ----

using double_types =
    std::tuple<interval<double>, interval<double, rounding::none>, reduced_affine<double>,
               affine<double, 16>, affine<double, 16, rounding::none>>;
using all_types =
    std::tuple<interval<double>, interval<double, rounding::none>, reduced_affine<double>,
               affine<double, 16>, affine<double, 16, rounding::none>, interval<float>>;
using affine_types =
    std::tuple<reduced_affine<double>, affine<double, 16>, affine<double, 16, rounding::none>>;
/// The types whose enclosures hold against the exact result.
using outward_types = std::tuple<interval<double>, reduced_affine<double>, affine<double, 16>>;

constexpr std::array<root_method, 4> methods = {root_method::pure, root_method::hybrid_bisection,
                                                root_method::hybrid_brent,
                                                root_method::hybrid_newton};

/// A tolerance well above the type's resolution near 1.
template <class X>
constexpr double tolerance_for = sizeof(typename X::value_type) == 4 ? 1e-5 : 1e-9;

/// Every method; for AA also without narrowing (AA').
template <class X>
std::vector<root_options> configurations(double tolerance, bool verify = true) {
  std::vector<root_options> out;
  for (const root_method m : methods)
    for (const bool narrowing : {true, false}) {
      if (!affine_form<X> && !narrowing) continue;
      root_options o;
      o.tolerance = tolerance;
      o.method = m;
      o.narrowing = narrowing;
      o.verify = verify;
      out.push_back(o);
    }
  return out;
}

template <class X>
std::string describe(const root_options& o) {
  std::string s = to_string(o.method);
  s += affine_form<X> ? (o.narrowing ? " AA" : " AA'") : " IA";
  s += " tolerance " + std::to_string(o.tolerance);
  if (!o.verify) s += " no-verify";
  return s;
}

inline std::string str(root_status s) { return to_string(s); }

/// Slack for estimates that are not midpoints of a tolerance piece (Brent's
/// bracket may exceed the tolerance by 4 eps |t|).
template <class T>
double slack(double t) {
  return 8 * double(std::numeric_limits<T>::epsilon()) * std::max(1.0, std::abs(t));
}

inline std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}
template <class T>
std::string show(const interval<T>& x) {
  return '[' + num(double(x.lower())) + ", " + num(double(x.upper())) + ']';
}

/// v lies in e; under rounding::none (no enclosure guarantee) up to a few ulps.
template <class X, class T>
bool encloses(const interval<T>& e, double v) {
  const double s = X::rounding_type::encloses ? 0.0 : slack<T>(v);
  return double(e.lower()) - s <= v && v <= double(e.upper()) + s;
}

/// The reported root holds `expected`, its estimate is within the tolerance.
template <class X, class T>
void check_root(const std::optional<root_estimate<T>>& r, double expected, double tolerance) {
  REQUIRE(r.has_value());
  INFO("t = " << num(double(r->t)) << ", enclosure " << show(r->enclosure) << ", status "
              << to_string(r->status) << ", expected " << num(expected));
  CHECK(encloses<X>(r->enclosure, expected));
  CHECK(std::abs(double(r->t) - expected) <= tolerance + slack<T>(expected));
}

// ---- functions with known roots: generic lambdas, called on every type ----

const auto sqrt2_f = [](auto t) { return sqr(t) - 2; };
const auto cubic_f = [](auto t) {
  using T = scalar_t<decltype(t)>;
  return (t - T(0.3)) * (t - T(1.1)) * (t - T(2.7));
};
const auto sine_f = [](auto t) {
  using T = scalar_t<decltype(t)>;
  return sin(t) - T(0.5);
};
const auto exp_f = [](auto t) { return exp(t) - 2; };
const auto double_root_f = [](auto t) { return sqr(t - 1); };
const auto near_miss_f = [](auto t) {
  using T = scalar_t<decltype(t)>;
  return sqr(t - 1) + T(1e-12);
};

/// The roots of a cubic with rounded constants are the rounded constants.
template <class T>
double rounded(double v) {
  return double(T(v));
}

} // namespace

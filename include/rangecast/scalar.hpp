// rangecast/scalar.hpp: the shared maths API on plain floating-point numbers.
//
// interval, affine and dual find their functions by ADL. A plain double has
// no associated namespace, so these overloads let one generic lambda, written
// inside namespace rangecast or after `using namespace rangecast;` (or with
// `using rangecast::sqr;` and friends), run on double as well.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>

#include "detail/config.hpp"

namespace rangecast {

/// x^2. For the interval types sqr beats x*x: it knows both factors are equal.
template <std::floating_point T>
constexpr T sqr(T x) noexcept {
  return x * x;
}

/// x^n by repeated squaring: exact for small n where std::pow may not be,
/// and no libm call. pow(x, 0) = 1 for every x, as std::pow.
template <std::floating_point T>
constexpr T pow(T x, int n) noexcept {
  // |n| as unsigned: -INT_MIN does not fit in an int.
  unsigned m = n < 0 ? 0u - unsigned(n) : unsigned(n);
  T result = 1;
  for (T base = x; m != 0; m >>= 1, base *= base)
    if (m & 1) result *= base;
  return n < 0 ? T(1) / result : result;
}

template <std::floating_point T>
T sqrt(T x) noexcept {
  return std::sqrt(x);
}
template <std::floating_point T>
T exp(T x) noexcept {
  return std::exp(x);
}
template <std::floating_point T>
T log(T x) noexcept {
  return std::log(x);
}
template <std::floating_point T>
T sin(T x) noexcept {
  return std::sin(x);
}
template <std::floating_point T>
T cos(T x) noexcept {
  return std::cos(x);
}
template <std::floating_point T>
T abs(T x) noexcept {
  return std::fabs(x);
}
template <std::floating_point T>
constexpr T min(T x, T y) noexcept {
  return std::min(x, y);
}
template <std::floating_point T>
constexpr T max(T x, T y) noexcept {
  return std::max(x, y);
}

/// The midpoint of a point is the point; its radius and width are zero.
template <std::floating_point T>
constexpr T mid(T x) noexcept {
  return x;
}
template <std::floating_point T>
constexpr T rad(T) noexcept {
  return T(0);
}
template <std::floating_point T>
constexpr T width(T) noexcept {
  return T(0);
}

/// On points every comparison is certain: "certainly" and "possibly" agree.
template <std::floating_point T>
constexpr bool certainly_lt(T x, T y) noexcept {
  return x < y;
}
template <std::floating_point T>
constexpr bool certainly_le(T x, T y) noexcept {
  return x <= y;
}
template <std::floating_point T>
constexpr bool certainly_gt(T x, T y) noexcept {
  return x > y;
}
template <std::floating_point T>
constexpr bool certainly_ge(T x, T y) noexcept {
  return x >= y;
}
template <std::floating_point T>
constexpr bool possibly_lt(T x, T y) noexcept {
  return x < y;
}
template <std::floating_point T>
constexpr bool possibly_le(T x, T y) noexcept {
  return x <= y;
}
template <std::floating_point T>
constexpr bool possibly_gt(T x, T y) noexcept {
  return x > y;
}
template <std::floating_point T>
constexpr bool possibly_ge(T x, T y) noexcept {
  return x >= y;
}

} // namespace rangecast

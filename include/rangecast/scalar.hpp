// rangecast/scalar.hpp: the shared maths API on plain floating-point
// numbers, and its qualified spelling for every number type.
//
// interval, affine and dual define their functions as hidden friends, found
// by ADL: `sqrt(x)`. A plain double has no associated namespace, so the
// overloads below let one generic lambda, written inside namespace rangecast
// or after `using namespace rangecast;` (or with `using rangecast::sqr;` and
// friends), run on double as well. The qualified spelling
// `rangecast::sqrt(x)` works for every type too: one forwarding template
// per function, viable only where the hidden friend is (and so never in the
// way of the friend's own conversions, such as min(x, 1.0) on intervals).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>

#include "detail/config.hpp"

namespace rangecast {

namespace detail {
/// The scalar of a number type: its innermost value_type (dual<interval<float>>
/// has float), or the type itself for double and float: the constants a
/// tape or a packet of X is made from.
template <class X>
struct innermost_scalar {
  using type = X;
};
template <class X>
requires requires { typename X::value_type; }
struct innermost_scalar<X> {
  using type = typename innermost_scalar<typename X::value_type>::type;
};
template <class X>
using innermost_scalar_t = typename innermost_scalar<X>::type;
} // namespace detail

namespace detail::adl {
// Each check and call sees only what ADL finds: the hidden friends. A
// deleted function of the same name stops ordinary lookup here, so the
// forwarding templates of namespace api (below, found by ordinary lookup
// only) never see themselves.
#define RANGECAST_ADL_CALL(name)                                                                   \
  void name() = delete;                                                                            \
  template <class... A>                                                                            \
  concept has_##name = requires(const A&... a) {                                                   \
    name(a...);                                                                                    \
  };                                                                                               \
  template <class... A>                                                                            \
  constexpr decltype(auto) call_##name(const A&... a) noexcept(noexcept(name(a...))) {             \
    return name(a...);                                                                             \
  }
#define RANGECAST_SHARED_API(X)                                                                    \
  X(sqr)                                                                                           \
  X(pow)                                                                                           \
  X(sqrt)                                                                                          \
  X(exp)                                                                                           \
  X(log)                                                                                           \
  X(sin)                                                                                           \
  X(cos)                                                                                           \
  X(abs)                                                                                           \
  X(min)                                                                                           \
  X(max)                                                                                           \
  X(mid)                                                                                           \
  X(rad)                                                                                           \
  X(width)                                                                                         \
  X(contains)                                                                                      \
  X(hull)                                                                                          \
  X(intersect)                                                                                     \
  X(to_interval)                                                                                   \
  X(certainly_lt)                                                                                  \
  X(certainly_le)                                                                                  \
  X(certainly_gt)                                                                                  \
  X(certainly_ge)                                                                                  \
  X(certainly_eq)                                                                                  \
  X(certainly_ne)                                                                                  \
  X(possibly_lt)                                                                                   \
  X(possibly_le)                                                                                   \
  X(possibly_gt)                                                                                   \
  X(possibly_ge)                                                                                   \
  X(possibly_eq)                                                                                   \
  X(possibly_ne)
RANGECAST_SHARED_API(RANGECAST_ADL_CALL)
} // namespace detail::adl

/// The shared API at namespace scope: rangecast::sqrt(x), rangecast::contains(x, 0.0),
/// rangecast::to_interval(a). Namespace rangecast holds no declaration of
/// these names itself, only the using-directive for this namespace, so
/// qualified calls find them here while ADL (which ignores using-directives)
/// finds the hidden friends alone.
namespace api {

/// name(args...) for the number types: the hidden friend, whenever one is
/// viable. Beside a friend that matches as well, the friend wins (a
/// non-template beats a template), so unqualified calls are unchanged.
#define RANGECAST_QUALIFIED(name)                                                                  \
  template <class... A>                                                                            \
  requires detail::adl::has_##name<A...> constexpr decltype(auto) name(const A&... a) noexcept(    \
      noexcept(detail::adl::call_##name(a...))) {                                                  \
    return detail::adl::call_##name(a...);                                                         \
  }
RANGECAST_SHARED_API(RANGECAST_QUALIFIED)
#undef RANGECAST_QUALIFIED
#undef RANGECAST_SHARED_API
#undef RANGECAST_ADL_CALL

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

// One overload per function of the shared API, each <cmath>'s: alike on
// purpose (a macro would hide their signatures from readers and Doxygen).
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

} // namespace api

using namespace api;

} // namespace rangecast

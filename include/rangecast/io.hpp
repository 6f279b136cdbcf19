// rangecast/io.hpp: printing the number types, kept out of the number
// headers so that using them does not pull in <ostream>.
//
//   interval  [lower, upper] at the stream's precision; "[empty]"
//   affine    x0 + c1*e1.0 - c2*e1.1 +- d in [lo, hi]: each noise symbol as
//             e<block>.<index>, the block a thread drew its symbols from
//   dual      value (d: derivative), or (d: partial 0, partial 1, ...)
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ostream>

#include "affine.hpp"
#include "dual.hpp"
#include "interval.hpp"

namespace rangecast {

/// `[lower, upper]` at the stream's precision; `[empty]` for the empty set.
template <class T, class R>
std::ostream& operator<<(std::ostream& os, const interval<T, R>& x) {
  if (x.is_empty()) return os << "[empty]";
  return os << '[' << x.lower() << ", " << x.upper() << ']';
}

/// `e<block>.<index>`: symbols are drawn in blocks of 2^32, one block per thread.
inline std::ostream& operator<<(std::ostream& os, noise_symbol s) {
  return os << 'e' << (s.id() >> 32) << '.' << (s.id() & 0xffffffffu);
}

/// `x0 + c1*e1.0 - c2*e1.1 +- d in [lo, hi]`: the centre, each term with its
/// symbol, the error bound, and to_interval(x).
template <class T, std::size_t N, class R, class A>
std::ostream& operator<<(std::ostream& os, const affine<T, N, R, A>& x) {
  os << x.center();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto [symbol, c] = x.term(i);
    os << (c < 0 ? " - " : " + ") << std::abs(c) << '*' << symbol;
  }
  return os << " +- " << x.error() << " in " << to_interval(x);
}

/// `value (d: derivative)`, or with N partials `value (d: partial 0, partial 1, ...)`.
template <class X, std::size_t N>
std::ostream& operator<<(std::ostream& os, const dual<X, N>& x) {
  os << x.value() << " (d: " << x.partial(0);
  for (std::size_t i = 1; i < N; ++i)
    os << ", " << x.partial(i);
  return os << ')';
}

} // namespace rangecast

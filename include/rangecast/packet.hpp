// rangecast/packet.hpp: N values of one number type, one operation for all.
//
// packet<X, N> runs every operation of the shared API lane by lane, each
// lane exactly as X runs it alone (the same operations in the same order,
// so the same bits: a packet of intervals rounds each lane outward as one
// interval does, without rounding-mode state). What it buys is one call for
// N points: a tape interprets each instruction once for all lanes
// (tape.hpp), and for X = double the lane loops compile to SIMD (SSE2's
// two doubles at the default x86-64 flags, four with AVX2).
//
// A packet is not itself an inclusion: it has no order and no to_interval,
// since each lane is its own point or region; read the lanes with [].
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <type_traits>

#include "scalar.hpp"

namespace rangecast {

/// N values of the number type X, every operation of the shared API on all
/// of them, each lane computing exactly what X alone computes.
template <class X, std::size_t N>
class packet {
  static_assert(N >= 1, "a packet has at least one lane");

public:
  using value_type = X; ///< the type of one lane
  /// The constants' type: X's innermost value type (double for interval<double>).
  using scalar_type = detail::innermost_scalar_t<X>;
  static constexpr std::size_t lanes = N; ///< the number of lanes

  /// Every lane X() (0 for double).
  constexpr packet() : v_{} {}
  /// Every lane x.
  constexpr packet(const X& x) { v_.fill(x); }
  /// Every lane the constant c, as X(c).
  constexpr packet(scalar_type c) requires(!std::same_as<X, scalar_type>) { v_.fill(X(c)); }

  /// Lane i.
  constexpr X& operator[](std::size_t i) noexcept { return v_[i]; }
  /// Lane i.
  constexpr const X& operator[](std::size_t i) const noexcept { return v_[i]; }

  // Each operation, lane by lane: `map` for one operand, `zip` for two.
  /// @name Arithmetic, lane by lane (with a constant: X's own mixed operation)
  ///@{

  /// The operation on each lane.
  friend constexpr packet operator+(const packet& a) { return a; }
  friend constexpr packet operator-(const packet& a) {
    return map(a, [](const X& x) { return -x; });
  }
  friend constexpr packet operator+(const packet& a, const packet& b) {
    return zip(a, b, [](const X& x, const X& y) { return x + y; });
  }
  friend constexpr packet operator-(const packet& a, const packet& b) {
    return zip(a, b, [](const X& x, const X& y) { return x - y; });
  }
  friend constexpr packet operator*(const packet& a, const packet& b) {
    return zip(a, b, [](const X& x, const X& y) { return x * y; });
  }
  friend constexpr packet operator/(const packet& a, const packet& b) {
    return zip(a, b, [](const X& x, const X& y) { return x / y; });
  }
  // With a scalar constant: X's own mixed operation, as a lane alone would
  // run it (not the constant made an X first).
  friend constexpr packet operator+(const packet& a, scalar_type c) {
    return map(a, [c](const X& x) { return x + c; });
  }
  friend constexpr packet operator+(scalar_type c, const packet& a) {
    return map(a, [c](const X& x) { return c + x; });
  }
  friend constexpr packet operator-(const packet& a, scalar_type c) {
    return map(a, [c](const X& x) { return x - c; });
  }
  friend constexpr packet operator-(scalar_type c, const packet& a) {
    return map(a, [c](const X& x) { return c - x; });
  }
  friend constexpr packet operator*(const packet& a, scalar_type c) {
    return map(a, [c](const X& x) { return x * c; });
  }
  friend constexpr packet operator*(scalar_type c, const packet& a) {
    return map(a, [c](const X& x) { return c * x; });
  }
  friend constexpr packet operator/(const packet& a, scalar_type c) {
    return map(a, [c](const X& x) { return x / c; });
  }
  friend constexpr packet operator/(scalar_type c, const packet& a) {
    return map(a, [c](const X& x) { return c / x; });
  }
  ///@}

  /// @name Compound assignment
  ///@{

  /// *this = *this op b.
  packet& operator+=(const packet& b) { return *this = *this + b; }
  packet& operator-=(const packet& b) { return *this = *this - b; }
  packet& operator*=(const packet& b) { return *this = *this * b; }
  packet& operator/=(const packet& b) { return *this = *this / b; }

  ///@}

  /// @name Functions, lane by lane
  ///@{

  /// The function of each lane.
  friend constexpr packet sqr(const packet& a) {
    return map(a, [](const X& x) { return sqr(x); });
  }
  friend constexpr packet pow(const packet& a, int n) {
    if constexpr (std::floating_point<X>) {
      // The scalar pow's own squarings (scalar.hpp), on all lanes at once.
      unsigned m = n < 0 ? 0u - unsigned(n) : unsigned(n);
      packet result(X(1));
      for (packet base = a; m != 0; m >>= 1, base = base * base)
        if (m & 1) result = result * base;
      return n < 0 ? X(1) / result : result;
    } else {
      return map(a, [n](const X& x) { return pow(x, n); });
    }
  }
  // The functions lane by lane, one hidden friend per name of the shared
  // API: alike on purpose, as each number type's are.
  friend packet sqrt(const packet& a) {
    return map(a, [](const X& x) { return sqrt(x); });
  }
  friend packet exp(const packet& a) {
    return map(a, [](const X& x) { return exp(x); });
  }
  friend packet log(const packet& a) {
    return map(a, [](const X& x) { return log(x); });
  }
  friend packet sin(const packet& a) {
    return map(a, [](const X& x) { return sin(x); });
  }
  friend packet cos(const packet& a) {
    return map(a, [](const X& x) { return cos(x); });
  }
  friend packet abs(const packet& a) {
    return map(a, [](const X& x) { return abs(x); });
  }
  /// Each lane's own min: lanes may take different sides.
  friend packet min(const packet& a, const packet& b) {
    return zip(a, b, [](const X& x, const X& y) { return min(x, y); });
  }
  friend packet max(const packet& a, const packet& b) {
    return zip(a, b, [](const X& x, const X& y) { return max(x, y); });
  }
  ///@}

private:
  struct unset_tag {};
  // Lanes left unset (no zeroing) for a result that writes every lane.
  explicit constexpr packet(unset_tag) {}

  template <class F>
  static constexpr packet map(const packet& a, F f) {
    packet r{unset_tag{}};
    for (std::size_t i = 0; i < N; ++i)
      r.v_[i] = f(a.v_[i]);
    return r;
  }
  template <class F>
  static constexpr packet zip(const packet& a, const packet& b, F f) {
    packet r{unset_tag{}};
    for (std::size_t i = 0; i < N; ++i)
      r.v_[i] = f(a.v_[i], b.v_[i]);
    return r;
  }

  std::array<X, N> v_;
};

} // namespace rangecast

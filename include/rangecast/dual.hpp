// rangecast/dual.hpp: forward-mode derivatives over any number type.
//
// dual<X> carries a value and a derivative, both of type X (double,
// interval, affine); dual<X, N> a value and N partials (dual<double, 3>: the
// gradient of h(x, y, z) in one evaluation). Evaluating f on dual<interval>
// with derivative seed 1 gives F, an inclusion of f, and G, an inclusion of
// f', in one pass: the derivative test of the paper's hybrid method
// (Section 6) and interval Newton need nothing written by hand (the paper
// used Maple for this). Limits: first derivatives only; where f is not
// differentiable (abs at 0, sqrt at 0) the derivative encloses the
// one-sided slopes, or is entire.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "scalar.hpp"

namespace rangecast {

namespace detail {

template <class X>
struct scalar_of {
  using type = typename X::value_type;
};
template <std::floating_point X>
struct scalar_of<X> {
  using type = X;
};

/// An X that encloses the sign of x: exactly +-1 where the sign is certain.
template <class X>
X sign_enclosure(const X& x) {
  if constexpr (std::floating_point<X>) {
    return x > 0 ? X(1) : (x < 0 ? X(-1) : X(0));
  } else {
    const auto range = to_interval(x);
    using I = std::remove_cvref_t<decltype(range)>;
    if (range.lower() > 0) return X(1);
    if (range.upper() < 0) return X(-1);
    // [0, b] gives [0, 1] and [a, 0] gives [-1, 0]; the point 0 gives [-1, 1]:
    // it must enclose both one-sided slopes.
    const I sign(range.lower() >= 0 && range.upper() > 0 ? 0 : -1,
                 range.upper() <= 0 && range.lower() < 0 ? 0 : 1);
    if constexpr (std::same_as<X, I>)
      return sign;
    else
      return X(sign);
  }
}

/// Whether x is the empty set (never, for a plain number).
template <class X>
constexpr bool is_empty_value(const X& x) {
  if constexpr (std::floating_point<X>)
    return false;
  else
    return to_interval(x).is_empty();
}

} // namespace detail

/// A value and its derivatives: f(x) and the N partials of f together
/// (N = 1: f'(x) dx, the derivative along one direction; N = 3: the
/// gradient of h(x, y, z) in one pass, where N = 1 needs three).
template <class X, std::size_t N = 1>
class dual {
  static_assert(N >= 1 && N <= 8, "dual carries 1 to 8 partials");

public:
  using value_type = X;                                    ///< the value's and each partial's
  using scalar_type = typename detail::scalar_of<X>::type; ///< X's floating-point type
  static constexpr std::size_t partials = N;               ///< how many partials

  constexpr dual() = default;
  /// A constant: every partial 0.
  constexpr dual(X value) : v_(value) { d_.fill(X(scalar_type(0))); }
  /// A constant scalar, for an X that is not one (dual<interval>(2.0)): in
  /// one conversion, where scalar to X to dual would take two.
  constexpr dual(scalar_type value) requires(!std::same_as<X, scalar_type>) : v_(value) {
    d_.fill(X(scalar_type(0)));
  }
  /// A value and its derivative (one partial).
  constexpr dual(X value, X derivative) requires(N == 1) : v_(value), d_{derivative} {}
  /// The variable partial i differentiates by: that partial 1, the others 0.
  static constexpr dual variable(X value, std::size_t i = 0) {
    dual x(value);
    x.d_[i] = X(scalar_type(1));
    return x;
  }

  constexpr const X& value() const noexcept { return v_; } ///< f(x)
  /// The derivative (partial 0).
  constexpr const X& derivative() const noexcept { return d_[0]; }
  /// Partial i.
  constexpr const X& partial(std::size_t i) const noexcept { return d_[i]; }

  /// @name Arithmetic: the rules of differentiation
  ///@{

  /// The value as X computes it; each partial by the sum, product or
  /// quotient rule.
  friend constexpr dual operator+(const dual& x) { return x; }
  friend constexpr dual operator-(const dual& x) {
    return x.map(-x.v_, [](const X& d) { return -d; });
  }
  friend constexpr dual operator+(const dual& x, const dual& y) {
    return x.zip(y, x.v_ + y.v_, [](const X& a, const X& b) { return a + b; });
  }
  friend constexpr dual operator-(const dual& x, const dual& y) {
    return x.zip(y, x.v_ - y.v_, [](const X& a, const X& b) { return a - b; });
  }
  friend constexpr dual operator*(const dual& x, const dual& y) {
    return x.zip(y, x.v_ * y.v_, [&](const X& a, const X& b) { return a * y.v_ + x.v_ * b; });
  }
  /// (x/y)' = (x' - (x/y) y') / y.
  friend constexpr dual operator/(const dual& x, const dual& y) {
    const X q = x.v_ / y.v_;
    return x.zip(y, q, [&](const X& a, const X& b) { return (a - q * b) / y.v_; });
  }

  friend constexpr dual operator+(const dual& x, scalar_type c) {
    return x.map(x.v_ + c, [](const X& d) { return d; });
  }
  friend constexpr dual operator+(scalar_type c, const dual& x) {
    return x.map(c + x.v_, [](const X& d) { return d; });
  }
  friend constexpr dual operator-(const dual& x, scalar_type c) {
    return x.map(x.v_ - c, [](const X& d) { return d; });
  }
  friend constexpr dual operator-(scalar_type c, const dual& x) {
    return x.map(c - x.v_, [](const X& d) { return -d; });
  }
  friend constexpr dual operator*(const dual& x, scalar_type c) {
    return x.map(x.v_ * c, [c](const X& d) { return d * c; });
  }
  friend constexpr dual operator*(scalar_type c, const dual& x) {
    return x.map(c * x.v_, [c](const X& d) { return c * d; });
  }
  friend constexpr dual operator/(const dual& x, scalar_type c) {
    return x.map(x.v_ / c, [c](const X& d) { return d / c; });
  }
  friend constexpr dual operator/(scalar_type c, const dual& x) { return dual(c) / x; }
  ///@}

  ///@{

  /// *this = *this op y.
  dual& operator+=(const dual& y) { return *this = *this + y; }
  dual& operator-=(const dual& y) { return *this = *this - y; }
  dual& operator*=(const dual& y) { return *this = *this * y; }
  dual& operator/=(const dual& y) { return *this = *this / y; }
  ///@}

  /// @name Functions: the chain rule
  ///@{

  /// f(v), and each partial times f'(v).
  friend constexpr dual sqr(const dual& x) {
    const X slope = scalar_type(2) * x.v_;
    return x.map(sqr(x.v_), [&](const X& d) { return slope * d; });
  }
  friend constexpr dual pow(const dual& x, int n) {
    if (n == 0) return dual(pow(x.v_, 0)); // 1, or empty for an empty value
    const X slope = scalar_type(n) * pow(x.v_, n - 1);
    return x.map(pow(x.v_, n), [&](const X& d) { return slope * d; });
  }
  friend dual sqrt(const dual& x) {
    const X s = sqrt(x.v_);
    const X twice = scalar_type(2) * s;
    return x.map(s, [&](const X& d) { return d / twice; });
  }
  friend dual exp(const dual& x) {
    const X e = exp(x.v_);
    return x.map(e, [&](const X& d) { return e * d; });
  }
  friend dual log(const dual& x) {
    return x.map(log(x.v_), [&](const X& d) { return d / x.v_; });
  }
  friend dual sin(const dual& x) {
    const X c = cos(x.v_);
    return x.map(sin(x.v_), [&](const X& d) { return c * d; });
  }
  friend dual cos(const dual& x) {
    const X s = -sin(x.v_);
    return x.map(cos(x.v_), [&](const X& d) { return s * d; });
  }
  /// |x|' = sign(x) x': across 0 the slope encloses [-1, 1].
  friend dual abs(const dual& x) {
    const X sign = detail::sign_enclosure(x.v_);
    return x.map(abs(x.v_), [&](const X& d) { return sign * d; });
  }
  /// Where the order is uncertain the value is min of the values, and the
  /// derivative that of (x + y - |x - y|) / 2, which encloses both slopes.
  friend dual min(const dual& x, const dual& y) {
    if (detail::is_empty_value(x.v_) || detail::is_empty_value(y.v_)) return dual(min(x.v_, y.v_));
    if (certainly_le(x.v_, y.v_)) return x;
    if (certainly_le(y.v_, x.v_)) return y;
    dual z = (x + y - abs(x - y)) * scalar_type(0.5);
    z.v_ = min(x.v_, y.v_);
    return z;
  }
  /// As min, with the derivative of (x + y + |x - y|) / 2.
  friend dual max(const dual& x, const dual& y) {
    if (detail::is_empty_value(x.v_) || detail::is_empty_value(y.v_)) return dual(max(x.v_, y.v_));
    if (certainly_ge(x.v_, y.v_)) return x;
    if (certainly_ge(y.v_, x.v_)) return y;
    dual z = (x + y + abs(x - y)) * scalar_type(0.5);
    z.v_ = max(x.v_, y.v_);
    return z;
  }
  ///@}

  /// @name Measures and comparisons: of the value
  ///@{

  // Each the value's own, one line a function: alike on purpose (one
  // function per name of the shared API, as interval has).
  /// The value's: the partials take no part.
  friend constexpr auto to_interval(const dual& x) requires(!std::floating_point<X>) {
    return to_interval(x.v_);
  }
  friend constexpr scalar_type mid(const dual& x) { return mid(x.v_); }
  friend constexpr scalar_type rad(const dual& x) { return rad(x.v_); }
  friend constexpr scalar_type width(const dual& x) { return width(x.v_); }
  friend constexpr bool contains(const dual& x, scalar_type v) requires(!std::floating_point<X>) {
    return contains(x.v_, v);
  }
  friend constexpr bool certainly_lt(const dual& x, const dual& y) {
    return certainly_lt(x.v_, y.v_);
  }
  friend constexpr bool certainly_le(const dual& x, const dual& y) {
    return certainly_le(x.v_, y.v_);
  }
  friend constexpr bool certainly_gt(const dual& x, const dual& y) {
    return certainly_gt(x.v_, y.v_);
  }
  friend constexpr bool certainly_ge(const dual& x, const dual& y) {
    return certainly_ge(x.v_, y.v_);
  }
  friend constexpr bool possibly_lt(const dual& x, const dual& y) {
    return possibly_lt(x.v_, y.v_);
  }
  friend constexpr bool possibly_le(const dual& x, const dual& y) {
    return possibly_le(x.v_, y.v_);
  }
  friend constexpr bool possibly_gt(const dual& x, const dual& y) {
    return possibly_gt(x.v_, y.v_);
  }
  friend constexpr bool possibly_ge(const dual& x, const dual& y) {
    return possibly_ge(x.v_, y.v_);
  }
  ///@}

private:
  struct raw_tag {};
  constexpr dual(raw_tag, const X& v, std::array<X, N> d) : v_(v), d_(std::move(d)) {}

  /// A dual with value v and partials f(d_i), built in place.
  template <class F>
  constexpr dual map(const X& v, F f) const {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return dual(raw_tag{}, v, std::array<X, N>{f(d_[I])...});
    }
    (std::make_index_sequence<N>{});
  }
  /// A dual with value v and partials f(d_i, y.d_i).
  template <class F>
  constexpr dual zip(const dual& y, const X& v, F f) const {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return dual(raw_tag{}, v, std::array<X, N>{f(d_[I], y.d_[I])...});
    }
    (std::make_index_sequence<N>{});
  }

  X v_{};
  std::array<X, N> d_{};
};

} // namespace rangecast

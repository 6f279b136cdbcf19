// rangecast/dual.hpp: forward-mode derivatives over any number type.
//
// dual<X> carries a value and a derivative, both of type X (double,
// interval, affine). Evaluating f on dual<interval> with derivative seed 1
// gives F, an inclusion of f, and G, an inclusion of f', in one pass: the
// derivative test of the paper's hybrid method (Section 6) and interval
// Newton need nothing written by hand (the paper used Maple for this).
// Limits: first derivatives only, one direction per evaluation; where f is
// not differentiable (abs at 0, sqrt at 0) the derivative encloses the
// one-sided slopes, or is entire.
#pragma once

#include <concepts>
#include <type_traits>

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

} // namespace detail

/// A value and its derivative: the number f(x) and f'(x) * dx together.
template <class X>
class dual {
public:
  using value_type = X;
  using scalar_type = typename detail::scalar_of<X>::type;

  constexpr dual() = default;
  /// A constant: derivative 0.
  constexpr dual(X value) : v_(value), d_(scalar_type(0)) {}
  constexpr dual(scalar_type value) requires(!std::same_as<X, scalar_type>)
      : v_(value), d_(scalar_type(0)) {}
  constexpr dual(X value, X derivative) : v_(value), d_(derivative) {}
  /// The variable we differentiate by: derivative 1.
  static constexpr dual variable(X value) { return dual(value, X(scalar_type(1))); }

  constexpr const X& value() const noexcept { return v_; }
  constexpr const X& derivative() const noexcept { return d_; }

  // ---- arithmetic: the rules of differentiation ----

  friend constexpr dual operator+(const dual& x) { return x; }
  friend constexpr dual operator-(const dual& x) { return {-x.v_, -x.d_}; }
  friend constexpr dual operator+(const dual& x, const dual& y) {
    return {x.v_ + y.v_, x.d_ + y.d_};
  }
  friend constexpr dual operator-(const dual& x, const dual& y) {
    return {x.v_ - y.v_, x.d_ - y.d_};
  }
  friend constexpr dual operator*(const dual& x, const dual& y) {
    return {x.v_ * y.v_, x.d_ * y.v_ + x.v_ * y.d_};
  }
  /// (x/y)' = (x' - (x/y) y') / y.
  friend constexpr dual operator/(const dual& x, const dual& y) {
    const X q = x.v_ / y.v_;
    return {q, (x.d_ - q * y.d_) / y.v_};
  }

  friend constexpr dual operator+(const dual& x, scalar_type c) { return {x.v_ + c, x.d_}; }
  friend constexpr dual operator+(scalar_type c, const dual& x) { return {c + x.v_, x.d_}; }
  friend constexpr dual operator-(const dual& x, scalar_type c) { return {x.v_ - c, x.d_}; }
  friend constexpr dual operator-(scalar_type c, const dual& x) { return {c - x.v_, -x.d_}; }
  friend constexpr dual operator*(const dual& x, scalar_type c) { return {x.v_ * c, x.d_ * c}; }
  friend constexpr dual operator*(scalar_type c, const dual& x) { return {c * x.v_, c * x.d_}; }
  friend constexpr dual operator/(const dual& x, scalar_type c) { return {x.v_ / c, x.d_ / c}; }
  friend constexpr dual operator/(scalar_type c, const dual& x) { return dual(c) / x; }

  dual& operator+=(const dual& y) { return *this = *this + y; }
  dual& operator-=(const dual& y) { return *this = *this - y; }
  dual& operator*=(const dual& y) { return *this = *this * y; }
  dual& operator/=(const dual& y) { return *this = *this / y; }

  // ---- functions: f(v) and f'(v) * d ----

  friend constexpr dual sqr(const dual& x) { return {sqr(x.v_), scalar_type(2) * x.v_ * x.d_}; }
  friend constexpr dual pow(const dual& x, int n) {
    if (n == 0) return dual(scalar_type(1));
    return {pow(x.v_, n), scalar_type(n) * pow(x.v_, n - 1) * x.d_};
  }
  friend dual sqrt(const dual& x) {
    const X s = sqrt(x.v_);
    return {s, x.d_ / (scalar_type(2) * s)};
  }
  friend dual exp(const dual& x) {
    const X e = exp(x.v_);
    return {e, e * x.d_};
  }
  friend dual log(const dual& x) { return {log(x.v_), x.d_ / x.v_}; }
  friend dual sin(const dual& x) { return {sin(x.v_), cos(x.v_) * x.d_}; }
  friend dual cos(const dual& x) { return {cos(x.v_), -sin(x.v_) * x.d_}; }
  /// |x|' = sign(x) x': across 0 the slope encloses [-1, 1].
  friend dual abs(const dual& x) { return {abs(x.v_), detail::sign_enclosure(x.v_) * x.d_}; }
  /// Where the order is uncertain the value is min of the values, and the
  /// derivative that of (x + y - |x - y|) / 2, which encloses both slopes.
  friend dual min(const dual& x, const dual& y) {
    if (certainly_le(x.v_, y.v_)) return x;
    if (certainly_le(y.v_, x.v_)) return y;
    return {min(x.v_, y.v_), ((x + y - abs(x - y)) * scalar_type(0.5)).d_};
  }
  friend dual max(const dual& x, const dual& y) {
    if (certainly_ge(x.v_, y.v_)) return x;
    if (certainly_ge(y.v_, x.v_)) return y;
    return {max(x.v_, y.v_), ((x + y + abs(x - y)) * scalar_type(0.5)).d_};
  }

  // ---- measures and comparisons: of the value ----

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

private:
  X v_{};
  X d_{};
};

} // namespace rangecast

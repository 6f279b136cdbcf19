// rangecast/record.hpp: the tape of a generic callable of your own, made by
// calling it once on a number type that records.
//
//     const auto ball = [](const auto& x, const auto& y, const auto& z, double r) {
//       return sqrt(sqr(x) + sqr(y) + sqr(z)) - r;
//     };
//     const expression h = record([&](const auto& x, const auto& y, const auto& z) {
//       return min(ball(x - 0.5, y, z, 0.6), ball(x + 0.5, y, z, 0.4));
//     });
//     frame f = render<reduced_affine<>>(h, scene);  // its tape shrinks per region
//
// record(f) calls f(x, y, z) once, on three variables of type `recorded`:
// each operation on one appends a node to a tape, built by the parser's own
// builder (expression.hpp), so with its rules: constants folded in double,
// as f on double computes them; a repeated operation on the same operands
// made once (the DAG f computes stays a DAG, even where f spells a
// subexpression out twice); x * 4.0 the mixed operation; pow(x, 2) as
// sqr(x). What comes back is an expression, as parse() gives, that runs the
// operations f ran in the order f ran them: on double it computes f's bits,
// in IA f's enclosures (sqr's where f had pow(x, 2)); and a render shrinks
// its tape per region, as it never shrinks a lambda.
//
// f runs once, so C++ control flow in it (loops over a model's parts,
// choices among constants) is unrolled into the tape. What would need a
// value of x, y or z is refused when f is compiled: a comparison (`if (x <
// 0)` branches on a number that exists only when the tape runs: write the
// branch as min, max or abs), a conversion to double, a function the tape
// has not. A recorded constant that is not finite throws std::domain_error,
// as parse() refuses 1/0. A recorded value belongs to its record() call, on
// its thread: used after the call returned, on another thread, or with
// another call's values, it throws std::logic_error (a value is known by
// its call's serial number, never followed to a tape that is gone). Calls
// on many threads at once are independent.
#pragma once

#include <atomic>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "expression.hpp"

namespace rangecast {

class recorded;

namespace detail {

/// The tape one record() call is making: a tape_builder without text, the
/// active one of its thread while f runs (record() calls nest).
class recording : tape_builder {
public:
  recording() : tape_builder({}, false), serial_(++serials_), outer_(active_) { active_ = this; }
  ~recording() { active_ = outer_; }
  recording(const recording&) = delete;
  recording& operator=(const recording&) = delete;

  /// x, y or z (v = 0, 1, 2).
  recorded variable(std::uint32_t v) const;
  /// The expression whose value is h.
  expression finish(const recorded& h);

  /// op of a (pow's exponent n), or of a and b: folded if every operand is
  /// a constant, else a node of the active recording.
  static recorded unary_op(tape_op op, const recorded& a, int n = 0);
  static recorded binary_op(tape_op op, const recorded& a, const recorded& b);

private:
  /// v as the builder's value; refused if it is another recording's.
  value operand(const recorded& v) const;
  /// The active recording, if v's is it.
  static recording& of(const recorded& v);
  static std::logic_error foreign();

  // Serials are unique across threads (0 is a constant's), so that a value
  // taken to another thread never matches the recording active there.
  static inline std::atomic<std::uint64_t> serials_{0};
  static inline thread_local recording* active_ = nullptr;
  std::uint64_t serial_;
  recording* outer_; ///< active before this one, active again after it
};

} // namespace detail

/// A number that records: a constant, or a value on the tape of the
/// record() call under way (see the top of this file), held as its node's
/// index and its call's serial, so copies are free. It has the shared
/// API's arithmetic and the functions a tape runs (tape_number), so that one
/// generic callable runs on double, interval, affine and recorded alike.
class recorded {
public:
  /// The scalar of its constants.
  using value_type = double;

  /// 0, as interval<>() is [0, 0].
  constexpr recorded() noexcept = default;
  /// The constant c, as a double literal in f is. Throws std::domain_error
  /// if c is not finite (no number type holds such a constant on a tape).
  recorded(double c) : c_(c) {
    if (!std::isfinite(c))
      throw std::domain_error(detail::concat("rangecast::recorded: the constant ",
                                             detail::shortest(c),
                                             " is not finite (a tape's constants are)"));
  }

  /// @name Arithmetic: nodes of the tape
  ///@{

  /// A node of the tape being recorded, or a constant where every operand is
  /// one. Operands of one constant and one value give the tape's mixed
  /// operations (x + c, c - x, ...): double converts to recorded, and the
  /// builder mixes.
  friend recorded operator+(const recorded& a) { return a; }
  friend recorded operator-(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::neg, a);
  }
  friend recorded operator+(const recorded& a, const recorded& b) {
    return detail::recording::binary_op(detail::tape_op::add, a, b);
  }
  friend recorded operator-(const recorded& a, const recorded& b) {
    return detail::recording::binary_op(detail::tape_op::sub, a, b);
  }
  friend recorded operator*(const recorded& a, const recorded& b) {
    return detail::recording::binary_op(detail::tape_op::mul, a, b);
  }
  friend recorded operator/(const recorded& a, const recorded& b) {
    return detail::recording::binary_op(detail::tape_op::div, a, b);
  }
  ///@}

  ///@{

  /// *this = *this op b.
  recorded& operator+=(const recorded& b) { return *this = *this + b; }
  recorded& operator-=(const recorded& b) { return *this = *this - b; }
  recorded& operator*=(const recorded& b) { return *this = *this * b; }
  recorded& operator/=(const recorded& b) { return *this = *this / b; }
  ///@}

  /// @name Functions: nodes of the tape
  ///@{

  // One hidden friend per function of the shared API, each recording its
  // own tape_op: alike on purpose, as each number type's are.
  /// The function's node on the tape being recorded, or a constant for a
  /// constant operand.
  friend recorded sqr(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::sqr, a);
  }
  /// a^n; pow(a, 2) is sqr(a), as x^2 is in parse().
  friend recorded pow(const recorded& a, int n) {
    return n == 2 ? sqr(a) : detail::recording::unary_op(detail::tape_op::pow, a, n);
  }
  friend recorded sqrt(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::sqrt, a);
  }
  friend recorded exp(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::exp, a);
  }
  friend recorded log(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::log, a);
  }
  friend recorded sin(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::sin, a);
  }
  friend recorded cos(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::cos, a);
  }
  friend recorded abs(const recorded& a) {
    return detail::recording::unary_op(detail::tape_op::abs, a);
  }
  friend recorded min(const recorded& a, const recorded& b) {
    return detail::recording::binary_op(detail::tape_op::min, a, b);
  }
  friend recorded max(const recorded& a, const recorded& b) {
    return detail::recording::binary_op(detail::tape_op::max, a, b);
  }
  ///@}

  /// @name No comparisons
  ///@{

  /// No value to compare while f records: a branch taken now would be fixed
  /// into the tape for every x. Deleted rather than left out, so that
  /// `if (x < 0)` fails at this line, not in a list of candidates. Write the
  /// branch as min, max or abs.
  friend bool operator==(const recorded&, const recorded&) = delete;
  friend bool operator<(const recorded&, const recorded&) = delete;
  friend bool operator<=(const recorded&, const recorded&) = delete;
  friend bool operator>(const recorded&, const recorded&) = delete;
  friend bool operator>=(const recorded&, const recorded&) = delete;
  ///@}

private:
  friend class detail::recording;
  recorded(std::uint64_t serial, std::uint32_t node) noexcept : node_(node), serial_(serial) {}

  double c_ = 0;             ///< a constant's value
  std::uint32_t node_ = 0;   ///< a value's node in its recording
  std::uint64_t serial_ = 0; ///< its recording's, or 0 for a constant
};

/// A callable that record() takes: f(x, y, z) on three recorded variables,
/// giving a recorded value or a constant.
template <class F>
concept recordable = std::invocable<F&, const recorded&, const recorded&, const recorded&> &&
    std::convertible_to<std::invoke_result_t<F&, const recorded&, const recorded&, const recorded&>,
                        recorded>;

/// The expression f computes: f(x, y, z) called once, on recorded variables
/// (see the top of this file). f must be a generic callable written with the
/// shared API (sqr, pow, sqrt, min, max, ... and + - * / with doubles); one
/// readable error says so otherwise, and a comparison in f is refused where
/// it is. Throws what f throws, and std::domain_error for a constant that is
/// not finite.
template <class F>
expression record(F&& f) {
  static_assert(recordable<F>,
                "rangecast::record: f must be callable as f(x, y, z) with three arguments, on "
                "rangecast::recorded as on double (a generic lambda [](auto x, auto y, auto z) "
                "{ ... }), returning a number");
  detail::recording r;
  if constexpr (recordable<F>)
    return r.finish(f(r.variable(0), r.variable(1), r.variable(2)));
  else
    return r.finish(0.0); // refused above: spares the errors of the call
}

// ---- implementation ----

namespace detail {

inline recorded recording::variable(std::uint32_t v) const { return {serial_, v}; }

inline expression recording::finish(const recorded& h) { return tape_builder::finish(operand(h)); }

inline recorded recording::unary_op(tape_op op, const recorded& a, int n) {
  if (a.serial_ == 0) return recorded(fold(op, a.c_, 0.0, n));
  recording& r = of(a);
  return {r.serial_, r.apply(op, r.operand(a), n, 0, 0).node};
}

inline recorded recording::binary_op(tape_op op, const recorded& a, const recorded& b) {
  if (a.serial_ == 0 && b.serial_ == 0) return recorded(fold(op, a.c_, b.c_, 0));
  recording& r = of(a.serial_ != 0 ? a : b);
  return {r.serial_, r.binary(op, r.operand(a), r.operand(b)).node};
}

inline tape_builder::value recording::operand(const recorded& v) const {
  if (v.serial_ != 0 && v.serial_ != serial_) throw foreign();
  return {v.serial_ == 0, v.c_, v.node_, 0, 0};
}

inline recording& recording::of(const recorded& v) {
  if (active_ == nullptr || active_->serial_ != v.serial_) throw foreign();
  return *active_;
}

inline std::logic_error recording::foreign() {
  return std::logic_error("rangecast::recorded: a value used outside the record() call that "
                          "made it (kept after the call, taken to another thread, or mixed "
                          "with another call's values)");
}

} // namespace detail

} // namespace rangecast

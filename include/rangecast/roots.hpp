// rangecast/roots.hpp: reliable root finding on an interval, generic over the
// number type (the paper's Sections 2, 5 and 6).
//
// first_root(f, a, b) finds the smallest zero of f in [a, b]; all_roots finds
// them all, in order. f must be a generic callable: the search evaluates it
// on X (the inclusion function F), on dual<X> (F and G = f'), on point
// intervals (signs that can be trusted) and on plain numbers (Brent).
// Guarantees: a piece is discarded only when an inclusion proves it has no
// root, so no root is lost (under rounding::outward; under rounding::none up
// to rounding error, as in the paper); NaN or infinite inclusions count as
// "may contain a root"; every search ends, and says why.
//
//     auto f = [](auto t) { return sqr(t) - 2.0; };
//     auto r = first_root(f, 0.0, 3.0);   // reduced AA, pure, verified
//     if (r.root) use(r.root->t, r.root->enclosure, r.root->status);
#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "affine.hpp"
#include "dual.hpp"
#include "interval.hpp"
#include "reduced_affine.hpp"

namespace rangecast {

/// How pieces that may hold a root are processed.
enum class root_method {
  pure,             ///< interval bisection (Section 2): discard if 0 is not in F, else split
  hybrid_bisection, ///< Section 6: where 0 is not in G, f is monotone; a sign change there
                    ///< is refined by classical bisection, no sign change discards the piece
  hybrid_brent,     ///< the same, refined by Brent's method
  hybrid_newton,    ///< the same, refined by interval Newton (beyond the paper): every
                    ///< step stays an enclosure, and the root is proven unique
};

/// What is known of a reported root.
enum class root_status {
  verified,   ///< a root provably lies in the enclosure: a sign change of f at its ends
              ///< where f is continuous (a bounded inclusion, no operand clipped to f's
              ///< domain), told by point enclosures or, under outward rounding, by the
              ///< affine form's own signs at the piece's ends; an interval Newton
              ///< inclusion; or a point enclosure [0, 0]
  tolerance,  ///< not excluded: the enclosure is narrower than the tolerance, but no
              ///< root was proven (a double root, a near miss, a tangent ray, a pole);
              ///< it may hold no root at all
  resolution, ///< not excluded, and the enclosure cannot be split in floating point;
              ///< it may hold no root at all
  budget,     ///< the evaluation budget ran out: roots may lie anywhere in the enclosure
              ///< (also when it cut a refinement short: t is then that bracket's midpoint)
};

// The enumerations' names: a switch each (raycast.hpp's too), so that
// -Wswitch flags an enumerator without a name; alike on purpose.
/// The status's name, for output.
inline const char* to_string(root_status s) noexcept {
  switch (s) {
  case root_status::verified:
    return "verified";
  case root_status::tolerance:
    return "tolerance";
  case root_status::resolution:
    return "resolution";
  case root_status::budget:
    return "budget";
  }
  return "?";
}

/// The method's name, as the command lines spell it.
inline const char* to_string(root_method m) noexcept {
  switch (m) {
  case root_method::pure:
    return "pure";
  case root_method::hybrid_bisection:
    return "hybrid-bisection";
  case root_method::hybrid_brent:
    return "hybrid-brent";
  case root_method::hybrid_newton:
    return "hybrid-newton";
  }
  return "?";
}

/// How first_root and all_roots search.
struct root_options {
  /// Stop splitting a piece narrower than this (absolute, in the parameter).
  /// 0 is allowed: pieces are then split down to floating-point resolution.
  double tolerance = 1e-6;
  root_method method = root_method::pure; ///< how pieces that may hold a root are processed
  /// AA only: shrink each piece to the paper's parallelogram (Section 5; the
  /// "AA" columns of Table 2; false gives "AA'"). Ignored for interval.
  bool narrowing = true;
  /// Try to prove each root found at tolerance: the signs of f at its ends,
  /// and monotonicity (which also excludes a near miss). Costs about three
  /// evaluations per root; false reproduces the paper's evaluation counts.
  bool verify = true;
  /// With verify, also prove a verified root the only one in its enclosure
  /// (root_estimate::unique), by one inclusion of f' where the end signs
  /// already prove the root; false skips that inclusion there (the renderer
  /// does: a pixel needs its first root, not that it is alone).
  bool uniqueness = true;
  /// With verify: a candidate at the tolerance that verification could
  /// neither prove nor exclude (a near miss that IA's overestimation keeps, a
  /// tangent, a double root) is searched again at the tolerance times this
  /// factor (in (0, 1]) before it is reported, and the search goes on past
  /// it if that excludes it. 1 (the default) reports it at once, as the
  /// paper does; the renderer asks for 1/64 (render_options).
  double unproven_refinement = 1;
  /// Give up after this many inclusion evaluations (F and G), reporting the
  /// unexplored rest as a root with status budget.
  std::size_t max_evaluations = std::size_t(1) << 16;
};

/// A root of f, as far as the search could tell.
///
/// What the enclosure holds, by status (under rounding::outward; under
/// rounding::none up to rounding error):
/// - verified: a root (the first root of f for first_root, none lying in
///   an excluded piece before it);
/// - budget: every root of the domain not yet excluded, from its lower end
///   up to the domain's end (first_root: the first root, if any, lies in it);
/// - tolerance, resolution: a piece no inclusion could exclude; it may hold
///   no root (a near miss, a pole). With verify on, where f is continuous
///   and monotone on the piece but an end's sign is hidden by rounding, the
///   piece is widened past that end (to the tolerance or 64 ulps, inside the domain)
///   to the first point with a sign, and a sign change there proves the
///   root (verified, in the widened enclosure). Nothing more is promised:
///   with verify off a root may lie just past the piece, within the
///   tolerance, or nowhere near it. With verify, an unproven tolerance
///   piece is first searched again at the tolerance times
///   unproven_refinement: what is reported then is the rest of the piece
///   that search did not exclude, t the midpoint of its first finer piece.
template <std::floating_point T>
struct root_estimate {
  T t;                   ///< the estimate, inside the enclosure
  interval<T> enclosure; ///< see above: what it holds depends on the status
  root_status status;    ///< what is known of the root: what the enclosure holds
  bool unique = false;   ///< a verified root, proven the only one in the enclosure (f
                         ///< monotone there); never set on an unproven piece
};

/// Work done by one search; Table 3 counts inclusion_evaluations().
struct root_stats {
  std::size_t f_evaluations = 0;     ///< inclusions of f (F)
  std::size_t g_evaluations = 0;     ///< inclusions of f' (G, from dual numbers)
  std::size_t point_evaluations = 0; ///< f at single points (sign tests, Brent)
  std::size_t subdivisions = 0;      ///< pieces split in two
  std::size_t max_depth = 0;         ///< the deepest stack of pending pieces
  /// F and G together, the paper's cost measure (Table 3).
  constexpr std::size_t inclusion_evaluations() const noexcept {
    return f_evaluations + g_evaluations;
  }
  /// Adds another search's work (max_depth: the deeper of the two).
  constexpr root_stats& operator+=(const root_stats& o) noexcept {
    f_evaluations += o.f_evaluations;
    g_evaluations += o.g_evaluations;
    point_evaluations += o.point_evaluations;
    subdivisions += o.subdivisions;
    max_depth = std::max(max_depth, o.max_depth);
    return *this;
  }
};

/// What first_root returns.
template <std::floating_point T>
struct first_root_result {
  std::optional<root_estimate<T>> root; ///< nullopt: every piece of the domain was excluded
  root_stats stats;                     ///< the work the search did
};

/// What all_roots returns.
template <std::floating_point T>
struct all_roots_result {
  std::vector<root_estimate<T>> roots; ///< in increasing order; roots that touch are merged
  root_stats stats;                    ///< the work the search did
};

/// An affine form of either kind: tracked symbols of any identity
/// (affine), or at fixed positions (reduced_affine).
template <class X>
concept affine_form = affine_number<X> || reduced_affine_number<X>;

/// A number type the root finders run on: an interval or an affine form.
template <class X>
concept inclusion_number = interval_number<X> || affine_form<X>;

/// The number type first_root and all_roots use when none is named:
/// reduced affine arithmetic, which needs at most 14% more evaluations
/// than full AA on the Table 1 surfaces, each at a fraction of the cost
/// (bench/tables, Table 3, and bench/arith).
template <std::floating_point T = double>
using default_number = reduced_affine<T>;

namespace detail {
// One level of value_type, not innermost_scalar's (scalar.hpp): X is a
// number type here, and any other X must fall back to double.
template <class X>
struct value_type_or {
  using type = double;
};
template <class X>
requires requires { typename X::value_type; }
struct value_type_or<X> {
  using type = typename X::value_type;
};
/// X's scalar type, or double where X has none (so that a wrong X reaches
/// first_root's readable static_assert rather than a substitution failure).
template <class X>
using value_type_or_double = typename value_type_or<X>::type;

/// Point enclosures of f (sign tests, Newton) in X's rounding.
template <class X>
using point_interval = interval<typename X::value_type, typename X::rounding_type>;
} // namespace detail

/// A function of one variable that first_root<X> can search: callable on X
/// (the inclusion F), on dual<X> (F and G = f', the hybrid methods' test),
/// on point intervals and their duals (verification, Newton) and on plain
/// numbers (Brent, classical bisection), giving back an X on X.
template <class F, class X>
concept root_function =
    inclusion_number<X> && std::invocable<F&, const X&> &&
    std::convertible_to<std::invoke_result_t<F&, const X&>, X> && std::invocable < F&,
        const dual<X>
& > &&std::invocable<F&, const detail::point_interval<X>&>&& std::invocable<
        F&, const dual<detail::point_interval<X>>&>&& std::invocable<F&, typename X::value_type>;

} // namespace rangecast

#include "detail/root_search.hpp"

// The sentences first_root and all_roots refuse a wrong X or f with.
#define RANGECAST_ROOT_NUMBER "X must be an interval<T, R> or an affine<T, N, R, A>"
#define RANGECAST_ROOT_FUNCTION_SHAPE                                                              \
  "f must be callable as f(t) with one argument, on X, dual<X>, interval<T> and T alike (a "       \
  "generic lambda [](auto t) { ... }), returning an X for an X"

namespace rangecast {

/// The smallest root of f in [a, b], searched with inclusions of type X:
///
///     auto r = first_root<interval<>>([](auto t) { return sqr(t) - 2.0; }, 0.0, 3.0);
///     if (r.root) use(r.root->t, r.root->enclosure, r.root->status);
///
/// f must be a root_function for X (a generic callable; one readable error
/// says so otherwise). Throws std::invalid_argument for a domain that is not
/// finite with a <= b, or a negative tolerance.
template <class X, class F>
first_root_result<detail::value_type_or_double<X>>
first_root(F&& f, detail::value_type_or_double<X> a, detail::value_type_or_double<X> b,
           const root_options& options = {}) {
  static_assert(inclusion_number<X>, "rangecast::first_root<X>: " RANGECAST_ROOT_NUMBER);
  static_assert(!inclusion_number<X> || root_function<F, X>,
                "rangecast::first_root<X>: " RANGECAST_ROOT_FUNCTION_SHAPE);
  if constexpr (root_function<F, X>) {
    detail::root_search<X, std::remove_reference_t<F>> search(f, a, b, options);
    // Built in place from next()'s result, in the caller's (see root_search::next).
    return first_root_result<detail::value_type_or_double<X>>{search.next(), search.stats()};
  } else {
    return first_root_result<detail::value_type_or_double<X>>{};
  }
}

/// first_root with the library's default number type for T (reduced AA).
template <class F, std::floating_point T>
first_root_result<T> first_root(F&& f, T a, T b, const root_options& options = {}) {
  return first_root<default_number<T>>(std::forward<F>(f), a, b, options);
}

/// Every root of f in [a, b], in increasing order. Roots closer than the
/// tolerance may come out as one; a budget root, if any, is the last.
template <class X, class F>
all_roots_result<detail::value_type_or_double<X>>
all_roots(F&& f, detail::value_type_or_double<X> a, detail::value_type_or_double<X> b,
          const root_options& options = {}) {
  static_assert(inclusion_number<X>, "rangecast::all_roots<X>: " RANGECAST_ROOT_NUMBER);
  static_assert(!inclusion_number<X> || root_function<F, X>,
                "rangecast::all_roots<X>: " RANGECAST_ROOT_FUNCTION_SHAPE);
  all_roots_result<detail::value_type_or_double<X>> result;
  if constexpr (root_function<F, X>) {
    detail::root_search<X, std::remove_reference_t<F>> search(f, a, b, options);
    auto& roots = result.roots;
    while (const auto r = search.next()) {
      // A root on a split point shows up in both halves: merge what touches.
      if (!roots.empty() && r->enclosure.lower() <= roots.back().enclosure.upper()) {
        auto& last = roots.back();
        // Still alone if the hull is an enclosure already proven to hold one root.
        const bool unique = (last.unique && contains(last.enclosure, r->enclosure)) ||
                            (r->unique && contains(r->enclosure, last.enclosure));
        last.enclosure = hull(last.enclosure, r->enclosure);
        last.t = mid(last.enclosure);
        if (r->status == root_status::verified || r->status == root_status::budget)
          last.status = r->status;
        last.unique = unique;
      } else {
        roots.push_back(*r);
      }
    }
    result.stats = search.stats();
  }
  return result;
}

/// all_roots with the library's default number type for T (reduced AA).
template <class F, std::floating_point T>
all_roots_result<T> all_roots(F&& f, T a, T b, const root_options& options = {}) {
  return all_roots<default_number<T>>(std::forward<F>(f), a, b, options);
}

} // namespace rangecast

#undef RANGECAST_ROOT_NUMBER
#undef RANGECAST_ROOT_FUNCTION_SHAPE

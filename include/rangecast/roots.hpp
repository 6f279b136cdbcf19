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
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "affine.hpp"
#include "dual.hpp"
#include "interval.hpp"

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
              ///< with a bounded inclusion between them (no pole), or an interval Newton
              ///< inclusion
  tolerance,  ///< not excluded: the enclosure is narrower than the tolerance, but no
              ///< root was proven (a double root, a near miss, a tangent ray, a pole)
  resolution, ///< not excluded, and the enclosure cannot be split in floating point
  budget,     ///< the evaluation budget ran out: roots may lie anywhere in the enclosure
};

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

inline const char* to_string(root_method m) noexcept {
  switch (m) {
  case root_method::pure:
    return "pure";
  case root_method::hybrid_bisection:
    return "bisection";
  case root_method::hybrid_brent:
    return "brent";
  case root_method::hybrid_newton:
    return "newton";
  }
  return "?";
}

struct root_options {
  /// Stop splitting a piece narrower than this (absolute, in the parameter).
  /// 0 is allowed: pieces are then split down to floating-point resolution.
  double tolerance = 1e-6;
  root_method method = root_method::pure;
  /// AA only: shrink each piece to the paper's parallelogram (Section 5; the
  /// "AA" columns of Table 2; false gives "AA'"). Ignored for interval.
  bool narrowing = true;
  /// Try to prove each root found at tolerance: the signs of f at its ends,
  /// and monotonicity (which also excludes a near miss). Costs about three
  /// evaluations per root; false reproduces the paper's evaluation counts.
  bool verify = true;
  /// Give up after this many inclusion evaluations (F and G), reporting the
  /// unexplored rest as a root with status budget.
  std::size_t max_evaluations = std::size_t(1) << 16;
};

/// A root of f, as far as the search could tell.
template <std::floating_point T>
struct root {
  T t;                   ///< the estimate
  interval<T> enclosure; ///< holds the root (verified), or every root not yet excluded
  root_status status;
  bool unique = false; ///< proven the only root in the enclosure (f monotone there)
};

/// Work done by one search; Table 3 counts inclusion_evaluations().
struct root_stats {
  std::size_t f_evaluations = 0;     ///< inclusions of f (F)
  std::size_t g_evaluations = 0;     ///< inclusions of f' (G, from dual numbers)
  std::size_t point_evaluations = 0; ///< f at single points (sign tests, Brent)
  std::size_t subdivisions = 0;      ///< pieces split in two
  std::size_t max_depth = 0;         ///< the deepest stack of pending pieces
  constexpr std::size_t inclusion_evaluations() const noexcept {
    return f_evaluations + g_evaluations;
  }
  constexpr root_stats& operator+=(const root_stats& o) noexcept {
    f_evaluations += o.f_evaluations;
    g_evaluations += o.g_evaluations;
    point_evaluations += o.point_evaluations;
    subdivisions += o.subdivisions;
    max_depth = std::max(max_depth, o.max_depth);
    return *this;
  }
};

template <std::floating_point T>
struct first_root_result {
  std::optional<rangecast::root<T>> root; ///< nullopt: every piece of the domain was excluded
  root_stats stats;
};

template <std::floating_point T>
struct all_roots_result {
  std::vector<rangecast::root<T>> roots; ///< in increasing order; roots that touch are merged
  root_stats stats;
};

namespace detail {

/// A number type the search can run on: an inclusion with the shared API.
template <class X>
concept search_number = interval_type<X> || affine_type<X>;

/// Pending pieces, left half on top: inline for the usual depth, spilling to
/// the heap only when a tolerance near 0 asks for very deep splitting.
template <class T>
class piece_stack {
public:
  struct piece {
    T lo, hi;
  };
  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }
  void push(T lo, T hi) {
    if (size_ < inline_.size())
      inline_[size_] = {lo, hi};
    else
      spill_.push_back({lo, hi});
    ++size_;
  }
  piece pop() noexcept {
    --size_;
    if (size_ < inline_.size()) return inline_[size_];
    const piece p = spill_.back();
    spill_.pop_back();
    return p;
  }

private:
  std::array<piece, 64> inline_;
  std::vector<piece> spill_;
  std::size_t size_ = 0;
};

/// The iterative search shared by first_root and all_roots.
template <search_number X, class F>
class root_search {
  using T = typename X::value_type;
  using point = interval<T, typename X::rounding_type>; // point enclosures of f
  using safe = interval<T, rounding::outward>;          // where a root must never be lost

public:
  root_search(F& f, T a, T b, const root_options& options) : f_(f), a_(a), b_(b), opt_(options) {
    if (!(std::abs(a) < inf && std::abs(b) < inf && a <= b))
      throw std::invalid_argument("root search: the domain [" + std::to_string(a) + ", " +
                                  std::to_string(b) + "] must be finite with a <= b");
    if (!(options.tolerance >= 0))
      throw std::invalid_argument("root search: the tolerance must be >= 0, got " +
                                  std::to_string(options.tolerance));
    tolerance_ = T(options.tolerance);
  }

  const root_stats& stats() const noexcept { return stats_; }

  /// Runs the search, handing each root to emit(root) in increasing order
  /// until emit returns false or the domain is exhausted.
  template <class Emit>
  void run(Emit emit) {
    piece_stack<T> stack;
    stack.push(a_, b_);
    // One symbol for t serves every piece: forms of different pieces never meet.
    const noise_symbol t_symbol = noise_symbol::fresh();
    while (!stack.empty()) {
      auto [lo, hi] = stack.pop();
      if (stats_.inclusion_evaluations() >= opt_.max_evaluations) {
        emit(rangecast::root<T>{std::midpoint(lo, hi), interval<T>(lo, b_), root_status::budget});
        return;
      }

      // 1. The range test: no zero in F means no root in the piece.
      const X fx = f_(variable(lo, hi, t_symbol));
      ++stats_.f_evaluations;
      if (!contains(to_interval(fx), T(0))) continue;
      // A bounded inclusion means no pole in the piece: only then can a sign
      // change prove a root (1/(t - 1) changes sign at t = 1 with no root).
      bool bounded = to_interval(fx).is_bounded();
      if constexpr (affine_type<X>) {
        // AA turns an overflow anywhere into "entire"; IA keeps the bounded
        // side, so where AA sees nothing it gets a second opinion.
        if (!bounded) {
          ++stats_.f_evaluations;
          const point second = to_interval(f_(point(lo, hi)));
          if (!contains(second, T(0))) continue;
          bounded = second.is_bounded();
        }
      }
      if constexpr (affine_type<X>)
        if (opt_.narrowing && !narrow(fx, t_symbol, lo, hi)) continue;

      // 2. Small enough, or not splittable: a candidate.
      const T m = std::midpoint(lo, hi);
      const bool small = hi - lo < tolerance_;
      if (small || !(lo < m && m < hi)) {
        if (!candidate(lo, hi, small ? root_status::tolerance : root_status::resolution, bounded,
                       emit))
          return;
        continue;
      }

      // 3. Hybrid: on a monotone piece without a pole the ends' signs decide.
      if (opt_.method != root_method::pure && bounded) {
        const dual<X> fg = f_(dual<X>::variable(variable(lo, hi, t_symbol)));
        ++stats_.g_evaluations;
        if (excludes_zero(to_interval(fg.derivative()))) {
          const int s_lo = sign_at(lo), s_hi = sign_at(hi);
          if (s_lo * s_hi > 0) continue; // monotone, no sign change: no root
          if (s_lo * s_hi < 0) {
            if (!emit(refine(lo, hi, s_lo))) return;
            continue;
          }
          // A sign too close to 0 to tell: keep splitting.
        }
      }

      // 4. Split, left half on top so that roots come out in order.
      stack.push(m, hi);
      stack.push(lo, m);
      ++stats_.subdivisions;
      stats_.max_depth = std::max(stats_.max_depth, stack.size());
    }
  }

private:
  static constexpr T inf = std::numeric_limits<T>::infinity();

  /// t on [lo, hi] in X; for affine t0 + t1 e on the held symbol.
  X variable(T lo, T hi, noise_symbol s) const {
    if constexpr (affine_type<X>) {
      const safe t(lo, hi);
      return X(mid(t), lo == hi ? T(0) : rad(t), s);
    } else {
      return X(lo, hi);
    }
  }

  static bool excludes_zero(const point& g) noexcept { return !g.is_empty() && !contains(g, T(0)); }

  /// The sign of f at t from a point enclosure: 0 when it cannot be told,
  /// or when f has no value at t (an empty enclosure, e.g. sqrt below its
  /// domain: its lower bound +inf must not pass for a positive sign).
  int sign_at(T t) {
    ++stats_.point_evaluations;
    const point v = to_interval(f_(point(t)));
    if (v.is_empty()) return 0;
    return v.lower() > 0 ? 1 : (v.upper() < 0 ? -1 : 0);
  }

  /// The paper's Section 5: with t = t0 + t1 e and f = f0 + f1 e + (rest of
  /// radius R), a zero needs |f0 + f1 e| <= R, so e lies in
  /// [(-R - f0)/f1, (R - f0)/f1]. Computed in outward rounding whatever X
  /// rounds with, so narrowing never loses a root. False: no root.
  bool narrow(const X& fx, noise_symbol s, T& lo, T& hi) const {
    const T f0 = fx.center(), f1 = fx.coefficient(s), r = fx.radius_excluding(s);
    if (!(std::abs(f0) < inf && std::abs(f1) < inf && r < inf) || f1 == 0) return true;
    const safe e = intersect((safe(-r, r) - f0) / f1, safe(T(-1), T(1)));
    if (e.is_empty()) return false;
    const safe t(lo, hi);
    const safe narrowed = intersect(mid(t) + (lo == hi ? T(0) : rad(t)) * e, t);
    if (narrowed.is_empty()) return false;
    lo = narrowed.lower();
    hi = narrowed.upper();
    return true;
  }

  /// A piece that could not be excluded: verify it if asked, then emit. On
  /// a monotone piece, equal end signs prove there is no root after all.
  /// Signs prove nothing where f may have a pole (an unbounded inclusion).
  template <class Emit>
  bool candidate(T lo, T hi, root_status status, bool bounded, Emit& emit) {
    rangecast::root<T> r{std::midpoint(lo, hi), interval<T>(lo, hi), status};
    if (opt_.verify && bounded) {
      const int s_lo = sign_at(lo), s_hi = sign_at(hi);
      const point g = to_interval(f_(dual<point>::variable(point(lo, hi))).derivative());
      ++stats_.g_evaluations;
      r.unique = excludes_zero(g);
      if (s_lo * s_hi < 0) {
        r.status = root_status::verified;
      } else if (r.unique && s_lo * s_hi > 0) {
        return true; // monotone without a sign change: a near miss, not a root
      } else if (r.unique) {
        // An end too close to 0 to sign: one interval Newton step decides.
        switch (newton_step(lo, hi, g)) {
        case newton::excluded:
          return true;
        case newton::proven:
          r.status = root_status::verified;
          break;
        case newton::unknown:
          break;
        }
        r.enclosure = interval<T>(lo, hi);
        r.t = std::midpoint(lo, hi);
      }
    }
    return emit(r);
  }

  enum class newton { excluded, proven, unknown };

  /// N = m - F(m) / G: empty inside [lo, hi] means no root, inside the open
  /// piece proves exactly one (G excludes 0).
  newton newton_step(T& lo, T& hi, const point& g) {
    const T m = std::midpoint(lo, hi);
    ++stats_.point_evaluations;
    const point n = point(m) - to_interval(f_(point(m))) / g;
    const point kept = intersect(n, point(lo, hi));
    if (kept.is_empty()) return newton::excluded;
    const bool inside = lo < n.lower() && n.upper() < hi;
    lo = kept.lower();
    hi = kept.upper();
    return inside ? newton::proven : newton::unknown;
  }

  /// Refines the one root of a monotone piece whose end signs differ.
  rangecast::root<T> refine(T lo, T hi, int s_lo) {
    rangecast::root<T> r{std::midpoint(lo, hi), interval<T>(lo, hi), root_status::verified, true};
    if (opt_.method == root_method::hybrid_newton) {
      newton_refine(lo, hi, r);
      return r;
    }
    T a = lo, b = hi, estimate;
    if (opt_.method == root_method::hybrid_brent) {
      estimate = brent(a, b);
    } else {
      classical_bisection(a, b, s_lo);
      estimate = std::midpoint(a, b);
    }
    r.t = estimate;
    // The bracket's ends were signed in plain floating point. On the
    // monotone piece the root lies after any point whose sign is s_lo's and
    // before any point of the other sign, so each end a point enclosure
    // confirms tightens its side of the proven piece (without verify the
    // enclosure stays the proven piece).
    if (a == lo && b == hi) return r;
    if (opt_.verify) {
      T enclosure_lo = lo, enclosure_hi = hi;
      const auto tighten = [&](T x, int s) {
        if (s == s_lo) enclosure_lo = std::max(enclosure_lo, x);
        if (s == -s_lo) enclosure_hi = std::min(enclosure_hi, x);
      };
      for (const T end : {a, b}) {
        const int s = sign_at(end);
        tighten(end, s);
        if (s == 0) { // f within rounding of 0 there (or exactly 0): try its neighbours
          const T below = next_down(end), above = next_up(end);
          if (lo <= below) tighten(below, sign_at(below));
          if (above <= hi) tighten(above, sign_at(above));
        }
      }
      r.enclosure = interval<T>(enclosure_lo, enclosure_hi);
    }
    return r;
  }

  /// Classical bisection on plain numbers: the bracket [a, b] keeps the sign
  /// change (s_lo is the sign at a).
  void classical_bisection(T& a, T& b, int s_lo) {
    while (!(b - a < tolerance_)) {
      const T m = std::midpoint(a, b);
      if (!(a < m && m < b)) break;
      ++stats_.point_evaluations;
      const T fm = f_(m);
      if (fm == 0) {
        a = b = m;
        break;
      }
      if ((fm > 0) == (s_lo > 0))
        a = m;
      else
        b = m;
    }
  }

  /// Brent's method (1973): inverse quadratic interpolation or the secant
  /// step while they stay well inside the bracket, bisection otherwise; the
  /// bracket [a, b] shrinks to the tolerance. Returns the best estimate.
  T brent(T& a, T& b) {
    T fa = f_(a), fb = f_(b);
    stats_.point_evaluations += 2;
    // Signs, not fa * fb < 0: the product underflows to 0 for tiny values.
    if (!((fa < 0 && fb > 0) || (fa > 0 && fb < 0)))
      return std::abs(fa) <= std::abs(fb) ? a : b; // rounding blurs the signs
    T c = a, fc = fa; // c: the previous iterate, b: the best, bracket [b, c]
    T step = b - a, last_step = step;
    for (int iteration = 0; iteration < 200; ++iteration) {
      if ((fb > 0) == (fc > 0)) { // keep the root between b and c
        c = a;
        fc = fa;
        step = last_step = b - a;
      }
      if (std::abs(fc) < std::abs(fb)) { // b is the best estimate
        a = b, b = c, c = a;
        fa = fb, fb = fc, fc = fa;
      }
      const T slack = 2 * std::numeric_limits<T>::epsilon() * std::abs(b) + tolerance_ / 2;
      const T half = c / 2 - b / 2; // (c - b) / 2 overflows on a huge bracket
      if (std::abs(half) <= slack || fb == 0) break;
      if (std::abs(last_step) >= slack && std::abs(fa) > std::abs(fb)) {
        // Interpolate: secant through a and b, or inverse quadratic through a, b, c.
        T p, q;
        const T s = fb / fa;
        if (a == c) {
          p = 2 * half * s;
          q = 1 - s;
        } else {
          const T qa = fa / fc, rb = fb / fc;
          p = s * (2 * half * qa * (qa - rb) - (b - a) * (rb - 1));
          q = (qa - 1) * (rb - 1) * (s - 1);
        }
        if (p > 0) q = -q;
        p = std::abs(p);
        // Accept only a step well inside the bracket that shrinks fast enough.
        if (2 * p < std::min(3 * half * q - std::abs(slack * q), std::abs(last_step * q))) {
          last_step = step;
          step = p / q;
        } else {
          step = last_step = half;
        }
      } else {
        step = last_step = half;
      }
      a = b;
      fa = fb;
      b += std::abs(step) > slack ? step : (half > 0 ? slack : -slack);
      fb = f_(b);
      ++stats_.point_evaluations;
    }
    const T estimate = b;
    if (c < b)
      a = c;
    else
      a = b, b = c;
    return estimate;
  }

  /// Interval Newton on a monotone piece with a sign change: each step keeps
  /// the root; stop at the tolerance or when a step no longer helps.
  void newton_refine(T lo, T hi, rangecast::root<T>& r) {
    while (!(hi - lo < tolerance_) && stats_.inclusion_evaluations() < opt_.max_evaluations) {
      const point g = to_interval(f_(dual<point>::variable(point(lo, hi))).derivative());
      ++stats_.g_evaluations;
      const T before = hi - lo;
      // This G (on intervals) may be looser than X's, which proved the piece
      // monotone: then no Newton step, and bisection below makes progress.
      if (excludes_zero(g) && newton_step(lo, hi, g) == newton::excluded)
        break;                       // only rounding can say so
      if (!(hi - lo < before / 2)) { // slow or no step: bisect by sign instead
        const T m = std::midpoint(lo, hi);
        if (!(lo < m && m < hi)) break;
        const int s = sign_at(m), s_lo = sign_at(lo);
        if (s == 0 || s_lo == 0) break;
        if (s == s_lo)
          lo = m;
        else
          hi = m;
      }
    }
    r.t = std::midpoint(lo, hi);
    r.enclosure = interval<T>(lo, hi);
  }

  F& f_;
  T a_, b_;
  T tolerance_;
  const root_options& opt_;
  root_stats stats_;
};

} // namespace detail

/// The smallest root of f in [a, b], searched with inclusions of type X:
///
///     auto r = first_root<interval<>>([](auto t) { return sqr(t) - 2.0; }, 0.0, 3.0);
///     if (r.root) use(r.root->t, r.root->enclosure, r.root->status);
///
/// Throws std::invalid_argument for a domain that is not finite with a <= b,
/// or a negative tolerance.
template <detail::search_number X, class F>
first_root_result<typename X::value_type> first_root(F&& f, typename X::value_type a,
                                                     typename X::value_type b,
                                                     const root_options& options = {}) {
  detail::root_search<X, std::remove_reference_t<F>> search(f, a, b, options);
  first_root_result<typename X::value_type> result;
  search.run([&](const auto& r) {
    result.root = r;
    return false;
  });
  result.stats = search.stats();
  return result;
}

/// Every root of f in [a, b], in increasing order. Roots closer than the
/// tolerance may come out as one; a budget root, if any, is the last.
template <detail::search_number X, class F>
all_roots_result<typename X::value_type> all_roots(F&& f, typename X::value_type a,
                                                   typename X::value_type b,
                                                   const root_options& options = {}) {
  detail::root_search<X, std::remove_reference_t<F>> search(f, a, b, options);
  all_roots_result<typename X::value_type> result;
  search.run([&](const auto& r) {
    auto& roots = result.roots;
    // A root on a split point shows up in both halves: merge what touches.
    if (!roots.empty() && r.enclosure.lower() <= roots.back().enclosure.upper()) {
      auto& last = roots.back();
      last.enclosure = hull(last.enclosure, r.enclosure);
      last.t = mid(last.enclosure);
      if (r.status == root_status::verified || r.status == root_status::budget)
        last.status = r.status;
      last.unique = false;
    } else {
      roots.push_back(r);
    }
    return true;
  });
  result.stats = search.stats();
  return result;
}

} // namespace rangecast

// rangecast/detail/root_search.hpp: the search behind first_root and
// all_roots (include rangecast/roots.hpp, not this): a stack of pieces, the
// range test, the paper's narrowing, the hybrid derivative test, candidates,
// verification and refinement.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

// Included by roots.hpp after the types this needs.

namespace rangecast {

namespace detail {

/// Pending pieces, left half on top: inline for the usual depth, spilling to
/// the heap only when a tolerance near 0 asks for very deep splitting. The
/// inline pieces are kept field by field, in three arrays: a piece popped
/// right after its push (the first piece, the left half of a split) is then
/// read with loads as wide as the stores that wrote it, which the CPU
/// forwards; a whole-struct copy read 16 bytes across two 8-byte stores and
/// waited for them to reach the cache (a sixth of root_search::next's time
/// in a Sphere frame, by perf).
template <class T>
class piece_stack {
public:
  struct piece {
    T lo, hi;
    std::uint32_t level; ///< for a piecewise_function: the version of f it runs
  };
  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }
  void clear() noexcept {
    size_ = 0;
    spill_.clear();
  }
  void push(T lo, T hi, std::uint32_t level = 0) {
    if (size_ < inline_size) {
      lo_[size_] = lo;
      hi_[size_] = hi;
      level_[size_] = level;
    } else {
      spill_.push_back({lo, hi, level});
    }
    ++size_;
  }
  piece pop() noexcept {
    --size_;
    if (size_ < inline_size) return {lo_[size_], hi_[size_], level_[size_]};
    const piece p = spill_.back();
    spill_.pop_back();
    return p;
  }

private:
  static constexpr std::size_t inline_size = 64;
  std::array<T, inline_size> lo_, hi_;
  std::array<std::uint32_t, inline_size> level_;
  std::vector<piece> spill_;
  std::size_t size_ = 0;
};

/// f on the point type P, seen through three plain function pointers: the
/// point stage below is then compiled once per P, not once per function
/// searched. (An indirect call costs a nanosecond; these are the cold
/// paths, once or a few times per root.)
template <class P>
struct point_function {
  using T = typename P::value_type;
  void* f;
  P (*range)(void* f, T lo, T hi); ///< F on [lo, hi] as a point interval (lo = hi: one point)
  P (*slope)(void* f, T lo, T hi); ///< G = f' on [lo, hi], from dual<P>
  T (*value)(void* f, T t);        ///< f(t) in plain floating point (Brent, bisection)

  template <class F>
  static point_function of(F& f) {
    return {const_cast<void*>(static_cast<const void*>(&f)),
            [](void* g, T lo, T hi) -> P { return to_interval((*static_cast<F*>(g))(P(lo, hi))); },
            [](void* g, T lo, T hi) -> P {
              return to_interval((*static_cast<F*>(g))(dual<P>::variable(P(lo, hi))).derivative());
            },
            [](void* g, T t) -> T { return (*static_cast<F*>(g))(t); }};
  }
  P range_on(T lo, T hi) const { return range(f, lo, hi); }
  P slope_on(T lo, T hi) const { return slope(f, lo, hi); }
  T at(T t) const { return value(f, t); }
};

/// G on X's piece, from dual<X> (the hybrid methods' monotonicity test).
template <class X, class F>
RANGECAST_NOINLINE auto slope_range(F& f, const X& x) {
  return to_interval(f(dual<X>::variable(x)).derivative());
}

/// What a search does at points: sign tests, the verification of
/// candidates, the refinement of bracketed roots. It depends on the point
/// type P only, so every search of one rounding shares one copy of it.
template <class P>
class point_stage {
  using T = typename P::value_type;
  using point = P;

public:
  point_stage(point_function<P> f, T tolerance, const root_options& options, T domain_lo,
              T domain_hi)
      : f_(f), tolerance_(tolerance), opt_(options), domain_lo_(domain_lo), domain_hi_(domain_hi) {}

  root_stats& stats() noexcept { return stats_; }
  const root_stats& stats() const noexcept { return stats_; }

  static bool excludes_zero(const point& g) noexcept { return !g.is_empty() && !contains(g, T(0)); }

  /// F on [lo, hi] as a point interval.
  point evaluate(T lo, T hi) const { return f_.range_on(lo, hi); }

  /// The sign of f at t from a point enclosure: 0 when it cannot be told,
  /// or when f has no value at t (an empty enclosure, e.g. sqrt below its
  /// domain: its lower bound +inf must not pass for a positive sign).
  int sign_at(T t) { return sign_of(value_at(t)); }
  point value_at(T t) {
    ++stats_.point_evaluations;
    return f_.range_on(t, t);
  }
  static int sign_of(const point& v) noexcept {
    if (v.is_empty()) return 0;
    return v.lower() > 0 ? 1 : (v.upper() < 0 ? -1 : 0);
  }
  /// A point enclosure [0, 0]: f is defined at the point and exactly 0 there.
  static bool exactly_zero(const point& v) noexcept { return v.lower() == 0 && v.upper() == 0; }

  /// A root proven in [lo, hi] by other means (an affine form's signs),
  /// into `found`: made unique, if asked, by one inclusion of f' that
  /// excludes 0. (Written in place: see root_search::next.)
  RANGECAST_INLINE void proven(T lo, T hi, std::optional<root_estimate<T>>& found) {
    const bool unique = opt_.uniqueness && proven_unique(lo, hi);
    found =
        root_estimate<T>{std::midpoint(lo, hi), interval<T>(lo, hi), root_status::verified, unique};
  }

  /// A piece that could not be excluded, verified if asked; nullopt when
  /// verification excludes it after all (on a monotone piece, equal end
  /// signs prove there is no root). Signs prove nothing where f may not be
  /// continuous (a pole, an edge of its domain); a point enclosure [0, 0]
  /// proves a root anywhere. `unique` is set on verified roots only.
  RANGECAST_NOINLINE std::optional<root_estimate<T>> candidate(T lo, T hi, root_status status,
                                                               bool continuous) {
    root_estimate<T> r{std::midpoint(lo, hi), interval<T>(lo, hi), status};
    if (!opt_.verify) return r;
    // f exactly 0 at an end (a root on a split point): the root itself. At
    // lo it is the first root of the piece; at hi, f monotone on the piece
    // makes it the only one.
    const point v_lo = value_at(lo);
    if (exactly_zero(v_lo))
      return root_estimate<T>{lo, interval<T>(lo), root_status::verified, true};
    const point v_hi = lo < hi ? value_at(hi) : v_lo;
    if (exactly_zero(v_hi)) {
      r = {hi, interval<T>(lo, hi), root_status::verified};
      if (continuous) {
        ++stats_.g_evaluations;
        if (excludes_zero(f_.slope_on(lo, hi)))
          r = {hi, interval<T>(hi), root_status::verified, true};
      }
      return r;
    }
    if (!continuous) return r;
    const int s_lo = sign_of(v_lo), s_hi = sign_of(v_hi);
    if (s_lo * s_hi < 0 && !opt_.uniqueness) {
      r.status = root_status::verified;
      return r;
    }
    const point g = f_.slope_on(lo, hi);
    ++stats_.g_evaluations;
    const bool monotone = excludes_zero(g);
    if (s_lo * s_hi < 0) {
      r.status = root_status::verified;
      r.unique = monotone;
    } else if (monotone && s_lo * s_hi > 0) {
      return std::nullopt; // monotone without a sign change: a near miss, not a root
    } else if (monotone) {
      // An end too close to 0 to sign: one interval Newton step decides.
      switch (newton_step(lo, hi, g)) {
      case newton::excluded:
        return std::nullopt;
      case newton::proven:
        r.status = root_status::verified;
        r.unique = true;
        break;
      case newton::unknown:
        break;
      }
      r.enclosure = interval<T>(lo, hi);
      r.t = std::midpoint(lo, hi);
      // Still unknown: the root may lie just past an end whose sign rounding
      // hides (at tolerance 0, the neighbouring piece). Look for a sign
      // beyond it.
      if (r.status != root_status::verified) bracket_beyond(r, s_lo, s_hi);
    }
    return r;
  }

private:
  enum class newton { excluded, proven, unknown };

  RANGECAST_NOINLINE bool proven_unique(T lo, T hi) {
    ++stats_.g_evaluations;
    return excludes_zero(f_.slope_on(lo, hi));
  }

  /// N = m - F(m) / G: empty inside [lo, hi] means no root, inside the open
  /// piece proves exactly one (G excludes 0).
  newton newton_step(T& lo, T& hi, const point& g) {
    const T m = std::midpoint(lo, hi);
    ++stats_.point_evaluations;
    const point n = point(m) - f_.range_on(m, m) / g;
    const point kept = intersect(n, point(lo, hi));
    if (kept.is_empty()) return newton::excluded;
    const bool inside = lo < n.lower() && n.upper() < hi;
    lo = kept.lower();
    hi = kept.upper();
    return inside ? newton::proven : newton::unknown;
  }

  /// r's enclosure [lo, hi] is monotone and not excluded, but an end's sign
  /// (0: within rounding of 0) leaves the root undecided. Steps each such
  /// end outward by 1, 2, 4, ... ulps, inside the domain, to the first point
  /// with a sign; opposite signs at the new ends, with an inclusion of f'
  /// between them that is bounded on f's domain (so f is continuous there),
  /// prove a root in the wider enclosure. It may grow to the tolerance or 64
  /// ulps, whichever is more, so that its midpoint stays as good an estimate.
  void bracket_beyond(root_estimate<T>& r, int s_lo, int s_hi) {
    T lo = r.enclosure.lower(), hi = r.enclosure.upper();
    const T scale = std::max(std::abs(lo), std::abs(hi));
    const T limit = std::max(tolerance_, 64 * (next_up(scale) - scale));
    const auto step_out = [&](T& end, int& sign, bool up) {
      const T ulp = up ? next_up(end) - end : end - next_down(end);
      for (int k = 0; sign == 0 && k <= 16; ++k) {
        const T t = up ? end + std::ldexp(ulp, k) : end - std::ldexp(ulp, k);
        if (!(domain_lo_ <= t && t <= domain_hi_) || !(std::abs(t - end) <= limit)) break;
        sign = sign_at(t);
        if (sign != 0) end = t;
      }
    };
    if (s_lo == 0) step_out(lo, s_lo, false);
    if (s_hi == 0) step_out(hi, s_hi, true);
    if (!(s_lo * s_hi < 0) || !(hi - lo <= limit)) return;
    const unsigned clips = domain_clips;
    const point g = f_.slope_on(lo, hi);
    ++stats_.g_evaluations;
    if (!g.is_bounded() || domain_clips != clips) return;
    r.status = root_status::verified;
    r.enclosure = interval<T>(lo, hi);
    r.t = std::midpoint(lo, hi);
    r.unique = excludes_zero(g);
  }

public:
  /// Refines the one root of a monotone piece whose end signs differ.
  RANGECAST_NOINLINE root_estimate<T> refine(T lo, T hi, int s_lo) {
    root_estimate<T> r{std::midpoint(lo, hi), interval<T>(lo, hi), root_status::verified, true};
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
        if (s == 0) { // f within rounding of 0 there (or exactly 0): the first signs around
          const T ulp_below = end - next_down(end), ulp_above = next_up(end) - end;
          int s_below = 0, s_above = 0;
          for (int k = 0; k <= 16 && (s_below == 0 || s_above == 0); ++k) {
            const T below = end - std::ldexp(ulp_below, k), above = end + std::ldexp(ulp_above, k);
            if (s_below == 0 && lo <= below) tighten(below, s_below = sign_at(below));
            if (s_above == 0 && above <= hi) tighten(above, s_above = sign_at(above));
            if (!(lo <= below) && !(above <= hi)) break;
          }
        }
      }
      r.enclosure = interval<T>(enclosure_lo, enclosure_hi);
    }
    return r;
  }

private:
  /// Classical bisection on plain numbers: the bracket [a, b] keeps the sign
  /// change (s_lo is the sign at a).
  void classical_bisection(T& a, T& b, int s_lo) {
    while (!(b - a < tolerance_)) {
      const T m = std::midpoint(a, b);
      if (!(a < m && m < b)) break;
      ++stats_.point_evaluations;
      const T fm = f_.at(m);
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
    T fa = f_.at(a), fb = f_.at(b);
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
      fb = f_.at(b);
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
  void newton_refine(T lo, T hi, root_estimate<T>& r) {
    while (!(hi - lo < tolerance_) && stats_.inclusion_evaluations() < opt_.max_evaluations) {
      const point g = f_.slope_on(lo, hi);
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
    // The budget cut the refinement short: the root is proven in the
    // enclosure, but not to the tolerance. Say so (the search reports it
    // as its budget root).
    if (!(hi - lo < tolerance_) && stats_.inclusion_evaluations() >= opt_.max_evaluations)
      r.status = root_status::budget;
  }

  point_function<P> f_;
  T tolerance_;
  const root_options& opt_;
  T domain_lo_, domain_hi_; // the search's domain: brackets stay inside it
  root_stats stats_;
};

/// Input k of a computation in X: a fresh symbol for affine, position k
/// for reduced_affine (nothing for intervals).
template <class X>
auto input_symbol(std::size_t k) {
  if constexpr (affine_number<X>) {
    (void)k;
    return noise_symbol::fresh();
  } else {
    return k;
  }
}

/// The centre and radius of [lo, hi] (finite, lo <= hi) as an affine form's
/// t0 + t1 e needs them: t0 the midpoint, t1 rounded up so that the form
/// covers [lo, hi].
template <std::floating_point T>
RANGECAST_INLINE std::pair<T, T> center_radius(T lo, T hi) noexcept {
  const T m = std::midpoint(lo, hi);
  return {m, lo == hi ? T(0) : rounding::outward::up(std::max(hi - m, m - lo))};
}

/// The paper's Section 5: with t = t0 + t1 e on [lo, hi] (t0, t1 from
/// center_radius) and f = f0 + f1 e + (rest of radius R), a zero needs
/// |f0 + f1 e| <= R, so e lies in [(-R - f0)/f1, (R - f0)/f1]. Narrows
/// [lo, hi] to that parallelogram; false: no root in it. Whatever X rounds
/// with, the ends are widened outward, so narrowing never loses a root.
///
/// The ends are computed in round-to-nearest and widened once, by bounds
/// of the error of the few operations between the form and them (the
/// comments give them, u = eps / 2): this runs once per inclusion of every
/// pixel's search, and a rounding per operation cost twice as much.
template <affine_form X>
bool narrow(const X& fx, typename X::symbol_type s, typename X::value_type& lo,
            typename X::value_type& hi) {
  using T = typename X::value_type;
  constexpr T inf = std::numeric_limits<T>::infinity(), eps = std::numeric_limits<T>::epsilon();
  constexpr T floor = std::numeric_limits<T>::min(); // above any underflow error
  const T f0 = fx.center(), f1 = fx.coefficient(s), r = fx.radius_excluding(s);
  if (!(std::abs(f0) < inf && std::abs(f1) < inf && r < inf) || f1 == 0) return true;
  // A sum and a quotient: each end errs by at most 2u|e| + an underflow.
  T e_lo = (-r - f0) / f1, e_hi = (r - f0) / f1;
  if (f1 < 0) std::swap(e_lo, e_hi);
  e_lo -= 2 * eps * std::abs(e_lo) + floor;
  e_hi += 2 * eps * std::abs(e_hi) + floor;
  // Clamped so that a NaN (an end that overflowed) narrows nothing.
  e_lo = e_lo > -1 ? e_lo : T(-1);
  e_hi = e_hi < 1 ? e_hi : T(1);
  if (!(e_lo <= e_hi)) return false;
  // m + radius e: a product and a sum, at most u(|m| + 2 radius) + an
  // underflow off, and the widening's own rounding: twice that covers all.
  const auto [m, radius] = center_radius(lo, hi);
  // (Scaled term by term: the sum of the magnitudes could overflow.)
  const T slack = 2 * eps * std::abs(m) + 4 * eps * radius + floor;
  const T n_lo = std::max(lo, m + radius * e_lo - slack);
  const T n_hi = std::min(hi, m + radius * e_hi + slack);
  if (!(n_lo <= n_hi)) return false;
  lo = n_lo;
  hi = n_hi;
  return true;
}

/// Whether f = f0 + f1 e + (rest of radius R), an inclusion of f(t) for t
/// = m + radius e on [lo, hi] (m, radius from center_radius), proves that f
/// has opposite signs at lo and at hi. The ends are taken exactly, as
/// e = (lo - m) / radius and (hi - m) / radius enclosed: e = +-1 would be
/// points just outside the piece, where radius was rounded up. On a piece
/// where f is continuous (no pole, no domain edge) that proves a root in
/// [lo, hi], with no evaluation beyond the form's own. Computed in
/// round-to-nearest and widened once, as narrow is.
template <affine_form X>
bool proves_sign_change(const X& fx, typename X::symbol_type s, typename X::value_type m,
                        typename X::value_type radius, typename X::value_type lo,
                        typename X::value_type hi) {
  using T = typename X::value_type;
  constexpr T inf = std::numeric_limits<T>::infinity(), eps = std::numeric_limits<T>::epsilon();
  constexpr T floor = std::numeric_limits<T>::min();
  const T f0 = fx.center(), f1 = fx.coefficient(s), r = fx.radius_excluding(s);
  if (!(radius > 0 && std::abs(f0) < inf && std::abs(f1) < inf && r < inf)) return false;
  // radius >= m - lo and hi - m, so e(lo) lies in [-1, a] and e(hi) in
  // [b, 1]. A difference and a quotient: at most 2u|e| + an underflow off,
  // |e| <= 1; 2 eps covers that and the widening's rounding.
  const T a = std::max(T(-1), (lo - m) / radius + (2 * eps + floor));
  const T b = std::min(T(1), (hi - m) / radius - (2 * eps + floor));
  // f's range at each end, f0 + f1 [e_min, e_max] +- r: a product and two
  // sums per bound, each within u of a value below |f0| + |f1| + r.
  const T lo_min = f1 >= 0 ? -f1 : f1 * a, lo_max = f1 >= 0 ? f1 * a : -f1;
  const T hi_min = f1 >= 0 ? f1 * b : f1, hi_max = f1 >= 0 ? f1 : f1 * b;
  const T slack = 4 * eps * std::abs(f0) + 4 * eps * std::abs(f1) + 4 * eps * r + floor;
  const T at_lo_min = f0 + lo_min - r - slack, at_lo_max = f0 + lo_max + r + slack;
  const T at_hi_min = f0 + hi_min - r - slack, at_hi_max = f0 + hi_max + r + slack;
  return (at_lo_max < 0 && at_hi_min > 0) || (at_lo_min > 0 && at_hi_max < 0);
}

/// AA turns an overflow anywhere into "entire", where IA keeps the bounded
/// side: where an affine form's range is unbounded, IA gets a second say.
/// enclose() gives the same function's enclosure over the same domain in
/// IA: whether it excludes 0, and with `bounded`, whether it is bounded
/// (the root search's test of continuity). The root search and the tile
/// pass (beam.hpp) both ask it.
template <class Enclose>
bool second_say_excludes(const Enclose& enclose, bool* bounded = nullptr) {
  const auto range = enclose();
  if (bounded) *bounded = range.is_bounded();
  return !contains(range, typename std::remove_cvref_t<decltype(range)>::value_type(0));
}

/// A function some of whose versions are shorter on part of the domain
/// (along_ray over a tape: the tape shrunk to a piece). The search selects
/// the version a piece runs by its level, evaluates it recording what it
/// can decide there, and asks for the level of the version shrunk to that
/// piece, which the pieces split off it run. Level 0 is f itself.
template <class F, class X>
concept piecewise_function = requires(F& f, const X& t, std::uint32_t level) {
  f.select(level);
  { f.recording(t) } -> std::convertible_to<X>;
  { f.shrunk_level() } -> std::convertible_to<std::uint32_t>;
};

/// The iterative search shared by first_root and all_roots.
template <inclusion_number X, class F>
class root_search {
  using T = typename X::value_type;
  using point = point_interval<X>; // point enclosures of f

public:
  root_search(F& f, T a, T b, const root_options& options)
      : f_(f), a_(a), b_(b), opt_(options),
        points_(point_function<point>::of(f), T(options.tolerance), options, a, b) {
    if (!(std::abs(a) < inf && std::abs(b) < inf && a <= b))
      throw std::invalid_argument("root search: the domain [" + std::to_string(a) + ", " +
                                  std::to_string(b) + "] must be finite with a <= b");
    if (!(options.tolerance >= 0))
      throw std::invalid_argument("root search: the tolerance must be >= 0, got " +
                                  std::to_string(options.tolerance));
    if (!(options.unproven_refinement > 0 && options.unproven_refinement <= 1))
      throw std::invalid_argument("root search: unproven_refinement must be in (0, 1], got " +
                                  std::to_string(options.unproven_refinement));
    stack_.push(a, b);
  }

  const root_stats& stats() const noexcept { return points_.stats(); }

  /// The next root in increasing order; nullopt once the domain is
  /// exhausted. A budget root is the last one.
  std::optional<root_estimate<T>> next() {
    // One result, which every step writes in place and which is returned
    // without a copy (first_root's result holds it): a root copied out of
    // a local was read back in wider loads than its fields were stored
    // with, which the CPU cannot forward, a stall in every pixel's search.
    std::optional<root_estimate<T>> found;
    while (!found && !stack_.empty())
      step(found);
    return found;
  }

private:
  /// The next piece off the stack: excluded, split, pushed back, or its
  /// root written to `found`.
  void step(std::optional<root_estimate<T>>& found) {
    const auto popped = stack_.pop();
    piece p{popped.lo, popped.hi, popped.lo, popped.hi, popped.level, popped.level};
    if (stats_.inclusion_evaluations() >= opt_.max_evaluations) {
      stack_.clear();
      found =
          root_estimate<T>{std::midpoint(p.lo, p.hi), interval<T>(p.lo, b_), root_status::budget};
      return;
    }
    // Inside a piece under refinement (an unproven candidate being
    // searched again), the tighter tolerance.
    if (!(p.hi <= refine_hi_)) refine_hi_ = -inf;
    p.tolerance = p.hi <= refine_hi_ ? refined_tolerance_ : T(opt_.tolerance);

    // 1. The range test: no zero in F means no root in the piece.
    const unsigned clips = domain_clips;
    const X fx = [&] {
      if constexpr (piecewise) {
        f_.select(p.level);
        return X(f_.recording(variable(p.lo, p.hi, t_symbol_)));
      } else {
        return f_(variable(p.lo, p.hi, t_symbol_));
      }
    }();
    ++stats_.f_evaluations;
    const auto range = to_interval(fx);
    if (!contains(range, T(0))) return;
    // Only where f is continuous can a sign change prove a root: a bounded
    // inclusion means no pole (1/(t - 1) changes sign at t = 1 with no
    // root), and no clipped operand means no edge of f's domain.
    bool bounded = range.is_bounded();
    if constexpr (affine_form<X>) {
      if (!bounded) {
        ++stats_.f_evaluations;
        if (second_say_excludes([&] { return points_.evaluate(p.lo, p.hi); }, &bounded)) return;
      }
    }
    p.continuous = bounded && domain_clips == clips;
    if constexpr (affine_form<X>)
      if (opt_.narrowing && !narrow(fx, t_symbol_, p.lo, p.hi)) return;

    // 2. Small enough, or not splittable: a candidate.
    const T m = std::midpoint(p.lo, p.hi);
    const bool small = p.hi - p.lo < p.tolerance;
    if (small || !(p.lo < m && m < p.hi)) {
      candidate_of(p, fx, m, small, found);
      return;
    }
    // 3. Hybrid: on a monotone piece without a pole the ends' signs decide.
    if (opt_.method != root_method::pure && p.continuous && decided_by_signs(p, found)) return;
    // 4. Split, left half on top so that roots come out in order.
    split(p, m);
    stats_.max_depth = std::max(stats_.max_depth, stack_.size());
  }

  static constexpr T inf = std::numeric_limits<T>::infinity();
  static constexpr bool piecewise = piecewise_function<F, X>;

  /// The piece being searched: [lo, hi], narrowed from [piece_lo,
  /// piece_hi] as it came off the stack; the level of f's version it runs
  /// (piecewise_function) and `child`, its split halves' (f shrunk to it,
  /// made on the first use: child_level).
  struct piece {
    T lo, hi, piece_lo, piece_hi;
    std::uint32_t level, child;
    bool shrunk = false;
    T tolerance = 0;
    bool continuous = false; ///< f has no pole and no domain edge on it
  };

  /// The level of the version of f that p's halves run.
  std::uint32_t child_level(piece& p) {
    if constexpr (piecewise)
      if (!p.shrunk) {
        p.shrunk = true;
        p.child = f_.shrunk_level();
      }
    return p.child;
  }

  /// Step 2: p is below the tolerance (`small`) or cannot be split at its
  /// midpoint m. Its root, if it is one, written to `found`; nothing where
  /// it holds none or was pushed back to be searched again.
  void candidate_of(piece& p, const X& fx, T m, bool small,
                    std::optional<root_estimate<T>>& found) {
    const T lo = p.lo, hi = p.hi;
    // The form itself may prove a root in the piece it was evaluated on,
    // which narrowing showed to hold no root outside [lo, hi]: no sign
    // test needed. Only a form rounded outward proves anything.
    if constexpr (affine_form<X> && X::rounding_type::encloses) {
      if (opt_.verify && p.continuous) {
        const auto [m0, r0] = center_radius(p.piece_lo, p.piece_hi);
        if (proves_sign_change(fx, t_symbol_, m0, r0, p.piece_lo, p.piece_hi)) {
          points_.proven(lo, hi, found);
          return;
        }
      }
    } else {
      (void)fx;
    }
    // Else, narrowed down to a candidate from a piece that was none: the
    // narrowed piece gets an inclusion of its own, which may exclude it
    // (the parallelogram of 1/(t - 1) far from the pole reaches 0 at a
    // piece's end, where f is nowhere near it).
    // (Under outward rounding only: an unrounded inclusion of the
    // sliver could exclude its root by rounding.)
    if (X::rounding_type::encloses && (lo != p.piece_lo || hi != p.piece_hi)) {
      const T piece_m = std::midpoint(p.piece_lo, p.piece_hi);
      if (!(p.piece_hi - p.piece_lo < p.tolerance) && p.piece_lo < piece_m &&
          piece_m < p.piece_hi) {
        stack_.push(lo, hi, child_level(p));
        return;
      }
    }
    const auto r = points_.candidate(
        lo, hi, small ? root_status::tolerance : root_status::resolution, p.continuous);
    // Neither proven nor excluded: search the piece again at the tighter
    // tolerance first (once: not inside a piece already refined).
    if (r && r->status == root_status::tolerance && opt_.verify && opt_.unproven_refinement < 1 &&
        refine_hi_ == -inf && lo < m && m < hi) {
      refine_hi_ = hi;
      refined_tolerance_ = T(opt_.tolerance * opt_.unproven_refinement);
      split(p, m);
      return;
    }
    // Unproven inside a refined piece: the rest of that piece, whose
    // roots the refinement did not exclude, with the finer estimate.
    if (r && r->status != root_status::verified && refine_hi_ != -inf)
      found = root_estimate<T>{r->t, interval<T>(r->enclosure.lower(), refine_hi_),
                               root_status::tolerance};
    else
      found = r;
  }

  /// Step 3 (the hybrid methods): on a piece where G excludes 0, the ends'
  /// signs decide: true if they did, with `root` the root refined between
  /// them (or nullopt: the same sign, no root). False: keep splitting.
  bool decided_by_signs(piece& p, std::optional<root_estimate<T>>& root) {
    const T lo = p.lo, hi = p.hi;
    ++stats_.g_evaluations;
    if (!points_.excludes_zero(slope_range(f_, variable(lo, hi, t_symbol_)))) return false;
    const int s_lo = points_.sign_at(lo), s_hi = points_.sign_at(hi);
    if (s_lo * s_hi > 0) return true;     // monotone, no sign change: no root
    if (!(s_lo * s_hi < 0)) return false; // a sign too close to 0 to tell
    root = points_.refine(lo, hi, s_lo);
    // The budget cut the refinement short: a budget root, the last,
    // holding what is left of the domain.
    if (root->status == root_status::budget) {
      stack_.clear();
      root->enclosure = interval<T>(lo, b_);
      root->unique = false;
    }
    return true;
  }

  /// Pushes p's halves at m, left on top.
  void split(piece& p, T m) {
    stack_.push(m, p.hi, child_level(p));
    stack_.push(p.lo, m, p.child);
    ++stats_.subdivisions;
  }

  /// t on [lo, hi] in X; for affine t0 + t1 e on the held symbol.
  template <class Symbol>
  X variable(T lo, T hi, Symbol s) const {
    if constexpr (affine_form<X>) {
      const auto [m, r] = center_radius(lo, hi);
      return X(m, r, s);
    } else {
      return X(lo, hi);
    }
  }

  F& f_;
  T a_, b_;
  const root_options& opt_;
  point_stage<point> points_;
  root_stats& stats_ = points_.stats();
  piece_stack<T> stack_;
  T refine_hi_ = -inf;      // the end of the piece under refinement (-inf: none)
  T refined_tolerance_ = 0; // the tolerance inside it
  // One symbol for t serves every piece: forms of different pieces never meet.
  decltype(input_symbol<X>(0)) t_symbol_ = input_symbol<X>(0);
};

} // namespace detail

} // namespace rangecast

// rangecast/affine.hpp: affine arithmetic (AA; Comba and Stolfi 1993, the
// paper's Section 4), from full AA down to one tracked symbol, with the
// interval API.
//
// An affine form  x0 + sum_i x_i e_i + d e_rest  tracks how a quantity
// depends linearly on noise symbols e_i in [-1, 1]. Symbols shared between
// forms carry correlation, so x - x is 0 and x(4 - x) near 2 is nearly flat,
// where interval arithmetic (IA) loses both. The condensed term d e_rest
// collects what is no longer tracked; it is independent per form.
//
// Capacity N bounds the tracked terms (inline, sorted by symbol, no heap):
//   N >= number of symbols a function creates: full AA, one fresh symbol per
//        non-affine operation, as in the paper;
//   N = 1: the one slot holds the input symbol (the ray parameter), every
//        other error goes to d: reduced AA's ranges (Messine's AF1, Knoll et
//        al.'s RAA) with symbol ids and merges. Reduced AA itself, the
//        renderer's `raa`, is reduced_affine<T, 1> (reduced_affine.hpp):
//        the same ranges up to rounding without either;
//   in between: the oldest symbols stay tracked (inputs are created first),
//        newer ones fold into d when a result would exceed N.
// Cost: an operation is a linear merge of at most 2N terms; a form is
// 16N + 32 bytes (double: 48 for N = 1, 288 for N = 16). Measured
// (bench/arith, Mitchell on a ray): N = 1 costs about 1.4 outward intervals,
// N = 16 about 2.3, for a range 5.7x and 7.5x narrower (reduced_affine<T, 1>:
// N = 1's range for about 0.9); with the root finder's narrowing, reduced AA
// needs at most 14% more evaluations than N = 16 on the Table 1 surfaces
// (bench/tables, Table 3's RAA and AA columns).
// Limits: d has no identity, so x - x is exactly 0 only for the tracked
// part; forms from different dynamically loaded copies of this header must
// not be mixed (their symbol counters are separate).
#pragma once

#include <array>
#include <atomic>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

#include "detail/forms.hpp"
#include "detail/linearize.hpp"
#include "interval.hpp"

namespace rangecast {

template <std::floating_point T, std::size_t N, rounding_policy R, approximation_policy A>
class affine;

// ---- noise symbols ----

/// The identity of a noise symbol. Fresh symbols are unique across all
/// threads and never reused, so forms made on different threads may be mixed.
class noise_symbol {
public:
  /// The null symbol: never issued, the coefficient of every form on it is 0.
  constexpr noise_symbol() noexcept = default;

  /// A symbol no form has used yet. Each thread takes a block of 2^32 ids from
  /// one shared atomic, once per 4 billion symbols, and counts inside it
  /// without synchronisation: no reset to remember, no contention, and 2^64
  /// ids last forever. (kv's global counter bumped by every operation is the
  /// design this avoids.)
  static noise_symbol fresh() noexcept {
    thread_local std::uint64_t next = 0, block_end = 0;
    if (next == block_end) [[unlikely]] {
      next = (blocks().fetch_add(1, std::memory_order_relaxed) + 1) << 32;
      block_end = next + (std::uint64_t(1) << 32);
    }
    return noise_symbol(next++);
  }

  /// The symbol's number: unique within the process, and increasing in the
  /// order one thread creates symbols.
  constexpr std::uint64_t id() const noexcept { return id_; }
  /// By id: the order in which a form keeps its terms.
  friend constexpr auto operator<=>(noise_symbol, noise_symbol) noexcept = default;

private:
  template <std::floating_point T, std::size_t N, rounding_policy R, approximation_policy A>
  friend class affine;
  constexpr explicit noise_symbol(std::uint64_t id) noexcept : id_(id) {}
  static std::atomic<std::uint64_t>& blocks() noexcept {
    static std::atomic<std::uint64_t> counter{0};
    return counter;
  }
  std::uint64_t id_ = 0;
};

/// An affine form with at most N tracked noise terms and a condensed error.
///
/// States: ordinary (finite center and radius); entire() (d = +inf, or any
/// NaN or infinity met on the way: to_interval gives [-inf, +inf]); empty()
/// (d = -inf, e.g. sqrt of a wholly negative form). Every operation with an
/// empty operand gives empty() (IEEE 1788; scalar operands finite): d = -inf
/// propagates through sums and products by itself, and where it meets an
/// infinity or a zero (a NaN d) one test of the result's d, on the slow
/// path only, looks at the operands. Every non-finite value
/// maps to entire in to_interval, so degenerate input never looks narrow.
/// With rounding::outward every coefficient's rounding error goes into the
/// new error of the operation (or d), so the form encloses the exact result.
///
/// The functions of the shared API built from the affine operations below
/// (c + x, c - x, c / x, x / y, the compound assignments, pow, sqrt, exp,
/// log, sin, cos, abs, min, max, to_interval and the certainly_ and
/// possibly_ comparisons) are written once for affine and reduced_affine
/// (detail/forms.hpp) and found by argument-dependent lookup like these;
/// each encloses what interval's function of the same name gives on the
/// form's range, narrower where the form's terms keep correlation.
template <std::floating_point T = double, std::size_t N = 16,
          rounding_policy Rounding = rounding::outward,
          approximation_policy Approx = approx::chebyshev>
class affine : public detail::forms::common<affine<T, N, Rounding, Approx>, T, Rounding, Approx> {
  // The base, shared with reduced_affine (so that this head and the type names
  // below read alike), holds every function and comparison built from the
  // operations below (c + x, c / x, x / y, pow, sqrt, ..., min, max,
  // to_interval, certainly_lt, ...) and the rounding helpers.
  using common = detail::forms::common<affine, T, Rounding, Approx>;
  friend common;
  using common::eps, common::floor_error, common::inf, common::unary, common::with_error;

  static_assert(N >= 1 && N <= 4096, "capacity N must be in [1, 4096]");

public:
  using value_type = T;                        ///< the coefficients' type
  using rounding_type = Rounding;              ///< how each computed coefficient is rounded
  using approximation = Approx;                ///< how non-affine functions are linearized
  using interval_type = interval<T, Rounding>; ///< what to_interval returns
  using symbol_type = noise_symbol;            ///< what names a term
  static constexpr std::size_t capacity = N;   ///< the most terms a form tracks

  /// The constant 0.
  constexpr affine() noexcept {
    if constexpr (N <= 4) t_ = {}; // small forms copy whole: no indeterminate bytes
  }

  /// @name Copies
  /// Copies move only the terms in use: a form of capacity 32 is 544 bytes,
  /// and most hold a handful of terms. Small capacities copy whole.
  ///@{

  /// A copy of the form: the same center, terms and error.
  constexpr affine(const affine&) noexcept requires(N <= 4) = default;
  constexpr affine& operator=(const affine&) noexcept requires(N <= 4) = default;
  affine(const affine& o) noexcept requires(N > 4)
      : common(o), x0_(o.x0_), d_(o.d_), abs_(o.abs_), n_(o.n_) {
    copy_terms(o);
  }
  affine& operator=(const affine& o) noexcept requires(N > 4) {
    x0_ = o.x0_, d_ = o.d_, abs_ = o.abs_, n_ = o.n_;
    copy_terms(o);
    return *this;
  }
  ///@}

  /// The constant c (no noise); a NaN or infinite c gives entire().
  constexpr affine(T c) noexcept : affine() {
    if (std::abs(c) < inf)
      x0_ = c;
    else
      d_ = inf; // entire()
  }

  /// center + radius * s: a form on a symbol you hold, so that you can read
  /// its coefficient in results (the root finder's parallelogram does).
  affine(T center, T radius, noise_symbol s) noexcept : affine() { set(center, radius, s); }

  /// The interval as a form on one fresh symbol: mid + rad * e_new. Explicit,
  /// because each conversion is a new, uncorrelated quantity.
  explicit affine(const interval_type& x) noexcept : affine() {
    if (x.is_empty())
      d_ = -inf;
    else if (!x.is_bounded())
      d_ = inf;
    else
      set(mid(x), x.lower() == x.upper() ? T(0) : rad(x), noise_symbol::fresh());
  }

  /// All reals: d = +inf, so that to_interval gives [-inf, +inf].
  static constexpr affine entire() noexcept { return with_error(inf); }
  /// The empty set: d = -inf, which every operation propagates.
  static constexpr affine empty() noexcept { return with_error(-inf); }

  /// x0.
  constexpr T center() const noexcept { return x0_; }
  /// d, the condensed term (0 while nothing was folded or lost).
  constexpr T error() const noexcept { return d_; }
  /// The number of tracked terms.
  constexpr std::size_t size() const noexcept { return n_; }
  /// The i-th tracked term (i < size()) as (symbol, coefficient), in
  /// symbol order.
  constexpr std::pair<noise_symbol, T> term(std::size_t i) const noexcept {
    return {noise_symbol(t_[i].id), t_[i].c};
  }
  /// The coefficient on symbol s (0 if not tracked).
  constexpr T coefficient(noise_symbol s) const noexcept {
    for (std::uint32_t i = 0; i < n_; ++i)
      if (t_[i].id == s.id()) return t_[i].c;
    return T(0);
  }
  /// An upper bound of sum |x_i| + d (rounded up under outward).
  constexpr T radius() const noexcept { return bound<N + 4>(abs_ + d_); }
  /// The same without symbol s: the half-height of the paper's parallelogram.
  constexpr T radius_excluding(noise_symbol s) const noexcept {
    T r = d_;
    for (std::uint32_t i = 0; i < n_; ++i)
      if (t_[i].id != s.id()) r += std::abs(t_[i].c);
    return bound<N + 4>(r);
  }

  /// @name Affine operations: exact up to rounding, no new symbol
  /// Under rounding::outward each coefficient's rounding error goes into d;
  /// x / 0 gives entire() (empty() for an empty x).
  ///@{

  /// The operation term by term.
  friend constexpr affine operator-(const affine& x) noexcept {
    affine z = x.with_terms([](T c) { return -c; });
    z.x0_ = -x.x0_;
    z.abs_ = x.abs_;
    z.d_ = x.d_;
    return z;
  }

  friend affine operator+(const affine& x, const affine& y) noexcept { return sum<false>(x, y); }
  friend affine operator-(const affine& x, const affine& y) noexcept { return sum<true>(x, y); }

  friend affine operator+(const affine& x, T c) noexcept {
    affine z; // not a copy of x: z's scalars are each written once, from x's
    z.x0_ = x.x0_ + c;
    z.d_ = Rounding::encloses ? bound<5>(x.d_ + eps * std::abs(z.x0_)) : x.d_;
    z.abs_ = x.abs_;
    z.n_ = x.n_;
    z.copy_terms(x);
    return z;
  }

  friend affine operator*(const affine& x, T c) noexcept { return scale<false>(x, c); }
  friend affine operator*(T c, const affine& x) noexcept { return scale<false>(x, c); }
  friend affine operator/(const affine& x, T c) noexcept {
    if (!(c > 0 || c < 0)) return x.is_empty_form() ? empty() : entire();
    return scale<true>(x, c);
  }
  ///@}

  // ---- multiplication (x / y is common's, x * (1 / y)) ----

  /// x*y with the tighter O(n) rule: for shared symbols e_i^2 lies in [0, 1],
  /// so sum x_i y_i e_i^2 = sum x_i y_i / 2 +- sum |x_i y_i| / 2, and the
  /// other cross terms are bounded by rx*ry - sum |x_i y_i|.
  friend affine operator*(const affine& x, const affine& y) noexcept {
    affine z;
    const T x0 = x.x0_, y0 = y.x0_;
    T shared = 0, shared_abs = 0, rounded = 0;
    std::uint32_t shared_count = 0;
    merge(
        z, x, y, [&](T a) { return y0 * a; }, [&](T b) { return x0 * b; },
        [&](T a, T b) {
          ++shared_count;
          const T p = a * b;
          shared += p;
          shared_abs += std::abs(p);
          const T ya = y0 * a, xb = x0 * b;
          if constexpr (Rounding::encloses) rounded += std::abs(ya) + std::abs(xb);
          return ya + xb;
        });
    const T x0y0 = x0 * y0;
    z.x0_ = x0y0 + shared / 2;
    // The nonlinear part, plus the condensed terms times the other center.
    T e = x.radius() * y.radius() - shared_abs / 2 + std::abs(x0) * y.d_ + std::abs(y0) * x.d_;
    if constexpr (Rounding::encloses) {
      // Each product and sum errs by u|result|; the shared sums by n u sum|x_i y_i|.
      e += eps * (rounded + z.abs_ + std::abs(x0y0) + std::abs(z.x0_) +
                  T(shared_count + 2) * shared_abs) +
           T(2 * N + 2) * floor_error;
    }
    if (!(e >= 0)) [[unlikely]] // an empty operand (-inf or NaN), or an infinity met
      if (x.is_empty_form() || y.is_empty_form()) {
        z = empty();
        return z;
      }
    z.add_new_error(bound<16>(e));
    return z;
  }

  // ---- the square (common's pow squares with it) ----

  /// x^2. Chebyshev (the default): the quadratic part (sum x_i e_i)^2 lies in
  /// [0, r^2], so x0^2 + r^2/2 + 2 x0 sum x_i e_i +- r^2/2. Never x*x, whose
  /// cross-term bound spans [-r^2, r^2]. min_range: IA's range, one slope.
  friend affine sqr(const affine& x) noexcept {
    if constexpr (std::same_as<Approx, approx::min_range>)
      return unary(
          x, [](const interval_type& iv) { return sqr(iv); },
          [](T a, T b) { return detail::sqr_line<interval_type>(a, b); });
    else
      return square(x);
  }

private:
  // The operations build one named result z and return it on every path,
  // their rare empty paths included (z = empty(); return z;): with a second
  // returned object GCC builds z on the stack and copies every result out
  // (Mitchell, N = 16: about a fifth of an evaluation).

  /// center + radius * s into a form that is still 0 (built in place: no copy).
  void set(T center, T radius, noise_symbol s) noexcept {
    if (!(std::abs(center) < inf && std::abs(radius) < inf)) {
      d_ = inf;
      return;
    }
    x0_ = center;
    if (radius != 0 && s != noise_symbol{}) {
      t_[0].c = radius;
      t_[0].id = s.id();
      abs_ = std::abs(radius);
      n_ = 1;
    }
  }

  /// Copies the n_ terms in use one word at a time. They were most often
  /// written just before, word by word; a vector copy (memcpy) loads them in
  /// 16- or 32-byte pieces, which the CPU cannot forward from those stores,
  /// so the copy waits for them to reach the cache (bench/arith, Mitchell,
  /// N = 16: a fifth of an evaluation). The empty asm on the destination
  /// keeps GCC and Clang from turning the loop back into memcpy.
  void copy_terms(const affine& o) noexcept {
    stored_term* to = t_.data();
    for (const stored_term *from = o.t_.data(), *const end = from + n_; from != end; ++from, ++to) {
#if defined(__GNUC__)
      asm("" : "+r"(to));
#endif
      to->c = from->c;
      to->id = from->id;
    }
  }

  /// A form with this one's symbols and coefficients f(c_i) (abs_ summed;
  /// center and condensed term left 0), written without copying the rest.
  template <class Map>
  affine with_terms(Map f) const noexcept {
    affine z;
    T abs_sum = 0;
    for (std::uint32_t i = 0; i < n_; ++i) {
      z.t_[i].c = f(t_[i].c);
      z.t_[i].id = t_[i].id;
      abs_sum += std::abs(z.t_[i].c);
    }
    z.n_ = n_;
    z.abs_ = abs_sum;
    return z;
  }

  /// sqr's Chebyshev rule. Its own function so that z is the function's
  /// one result object: GCC 12 builds a z declared inside sqr's if constexpr
  /// on the stack and copies it out.
  static affine square(const affine& x) noexcept {
    const T two_x0 = 2 * x.x0_;
    affine z = x.with_terms([two_x0](T c) { return two_x0 * c; });
    const T abs_sum = z.abs_;
    const T r = x.radius();
    const T half_r2 = r * r / 2;
    const T x0sq = x.x0_ * x.x0_;
    z.x0_ = x0sq + half_r2;
    z.d_ = 0;
    T e = half_r2 + std::abs(two_x0) * x.d_;
    if constexpr (Rounding::encloses) e += eps * (abs_sum + x0sq + z.x0_) + T(N + 3) * floor_error;
    if (!(e >= 0)) [[unlikely]]
      if (x.is_empty_form()) {
        z = empty();
        return z;
      }
    z.add_new_error(bound<12>(e));
    return z;
  }

  /// Error terms are summed in round-to-nearest from non-negative parts, with
  /// fewer than K - 1 roundings, so they fall short of the exact sum by less
  /// than a relative (K - 1) u. One multiplication by 1 + K eps, itself
  /// rounded to nearest, lifts them above it: a bound, where a next_up per
  /// step would cost five times as much. 0 stays exactly 0. Each form has
  /// its own, the same as reduced_affine's: shared (one function for both
  /// forms, or common's through a forwarder) GCC inlines it differently, and
  /// the evaluations and the ray casters compile to other code.
  template <std::size_t K>
  static constexpr T bound(T v) noexcept {
    if constexpr (Rounding::encloses)
      return v * (T(1) + T(K) * eps);
    else
      return v;
  }

  /// Appends e (a bound) to the form: a fresh symbol while there is room
  /// (full AA), else into the condensed term.
  void add_new_error(T e) noexcept {
    if (e == 0) return;
    if (n_ < N) {
      const std::uint64_t id = noise_symbol::fresh().id();
      // Fresh ids grow within a thread; a form holding another thread's newer
      // ids needs the sorted insert.
      std::size_t i = n_;
      if constexpr (N > 1)
        for (; i > 0 && t_[i - 1].id > id; --i)
          t_[i] = t_[i - 1];
      t_[i].id = id;
      t_[i].c = e;
      abs_ += e;
      ++n_;
    } else {
      d_ = bound<3>(d_ + e);
    }
  }

  /// z_i = left(x_i), right(y_i) or both(x_i, y_i), merged by symbol. Terms
  /// that cancel exactly are dropped; terms beyond N (the newest symbols) fold
  /// into the condensed term. Sets z's terms, abs_ and d_ (the folded part).
  template <class Left, class Right, class Both>
  static void merge(affine& z, const affine& x, const affine& y, Left left, Right right,
                    Both both) noexcept {
    if constexpr (N == 1) {
      // N = 1: at most one term each, nearly always the ray parameter's.
      if (x.n_ == y.n_ && (x.n_ == 0 || x.t_[0].id == y.t_[0].id)) [[likely]] {
        if (x.n_ == 0) {
          z.n_ = 0;
          z.abs_ = 0;
          z.d_ = 0;
          return;
        }
        const T c = both(x.t_[0].c, y.t_[0].c);
        z.t_[0] = {c, x.t_[0].id};
        z.n_ = c != 0;
        z.abs_ = std::abs(c);
        z.d_ = 0;
        return;
      }
    }
    if (x.n_ + y.n_ <= N)
      merge_terms<false>(z, x, y, left, right, both);
    else
      merge_terms<true>(z, x, y, left, right, both);
  }

  /// merge's loop, on pointers (the indices cost a shift and an add per
  /// access); `Fold`: the result may exceed N terms.
  template <bool Fold, class Left, class Right, class Both>
  static void merge_terms(affine& z, const affine& x, const affine& y, Left left, Right right,
                          Both both) noexcept {
    const stored_term *a = x.t_.data(), *b = y.t_.data();
    const stored_term *const a_end = a + x.n_, *const b_end = b + y.n_;
    stored_term* out = z.t_.data();
    T abs_sum = 0, overflow = 0;
    const auto emit = [&](T c, std::uint64_t id) {
      if (c == 0) return;
      if constexpr (Fold)
        if (out == z.t_.data() + N) {
          overflow += std::abs(c);
          return;
        }
      out->c = c;
      out->id = id;
      ++out;
      abs_sum += std::abs(c);
    };
    // Forms on the same symbols (most along a ray): no merge.
    if (x.n_ == y.n_)
      for (; a != a_end && a->id == b->id; ++a, ++b)
        emit(both(a->c, b->c), a->id);
    while (a != a_end && b != b_end) {
      if (a->id == b->id) {
        emit(both(a->c, b->c), a->id);
        ++a, ++b;
      } else if (a->id < b->id) {
        emit(left(a->c), a->id);
        ++a;
      } else {
        emit(right(b->c), b->id);
        ++b;
      }
    }
    for (; a != a_end; ++a)
      emit(left(a->c), a->id);
    for (; b != b_end; ++b)
      emit(right(b->c), b->id);
    z.n_ = std::uint32_t(out - z.t_.data());
    z.abs_ = abs_sum;
    // The factor covers the sum's roundings and each folded term's own (one;
    // a product's others are in the caller's rounded magnitudes).
    z.d_ = bound<2 * N + 4>(overflow);
  }

  /// x + y or x - y: only the sums round (by u|z_i| each), and sums never
  /// underflow inexactly.
  template <bool Subtract>
  static affine sum(const affine& x, const affine& y) noexcept {
    affine z;
    merge(
        z, x, y, [](T a) { return a; }, [](T b) { return Subtract ? -b : b; },
        [](T a, T b) { return Subtract ? a - b : a + b; });
    z.x0_ = Subtract ? x.x0_ - y.x0_ : x.x0_ + y.x0_;
    T d = z.d_ + x.d_ + y.d_;
    if constexpr (Rounding::encloses) d += eps * (z.abs_ + std::abs(z.x0_));
    z.d_ = bound<8>(d);
    if (!(z.d_ >= 0)) [[unlikely]] // -inf: an empty operand; NaN: maybe empty + entire
      if (x.is_empty_form() || y.is_empty_form()) z = empty();
    return z;
  }

  /// x * c, or x / c (dividing each coefficient rounds once, where
  /// multiplying by a rounded 1/c would round twice). The center and d are
  /// reduced_affine's rule to the letter; the terms and the empty path (one
  /// named result, above) are each form's own, so the rule is in both.
  template <bool Divide>
  static affine scale(const affine& x, T c) noexcept {
    affine z;
    if (!(std::abs(c) < inf)) {
      z = x.is_empty_form() ? empty() : entire();
      return z;
    }
    T abs_sum = 0;
    std::uint32_t k = 0;
    for (std::uint32_t i = 0; i < x.n_; ++i) {
      const T v = Divide ? x.t_[i].c / c : x.t_[i].c * c;
      if (v != 0) {
        z.t_[k].c = v;
        z.t_[k++].id = x.t_[i].id;
        abs_sum += std::abs(v);
      }
    }
    z.n_ = k;
    z.abs_ = abs_sum;
    z.x0_ = Divide ? x.x0_ / c : x.x0_ * c;
    T d = Divide ? x.d_ / std::abs(c) : x.d_ * std::abs(c);
    if constexpr (Rounding::encloses)
      d += eps * (abs_sum + std::abs(z.x0_) + d) + T(N + 1) * floor_error;
    z.d_ = bound<10>(d);
    if (!(z.d_ >= 0)) [[unlikely]] // empty * 0 is NaN
      if (x.is_empty_form()) z = empty();
    return z;
  }

  /// alpha x + residual, the residual's radius on a fresh symbol.
  static affine linear_plus(const affine& x, T alpha, const interval_type& residual) noexcept {
    if (alpha == 0) return from_range(residual);
    affine z = x.with_terms([alpha](T c) { return alpha * c; });
    const T abs_sum = z.abs_;
    const T ax0 = alpha * x.x0_;
    z.x0_ = ax0 + mid(residual);
    z.d_ = 0;
    T e = rad(residual) + std::abs(alpha) * x.d_;
    if constexpr (Rounding::encloses)
      e += eps * (abs_sum + std::abs(ax0) + std::abs(z.x0_)) + T(N + 2) * floor_error;
    z.add_new_error(bound<10>(e));
    return z;
  }

  /// An interval result as a form: mid + rad * e_new.
  static affine from_range(const interval_type& r) noexcept {
    if (r.is_empty()) return empty();
    if (!r.is_bounded()) return entire();
    affine z(mid(r));
    z.add_new_error(r.lower() == r.upper() ? T(0) : rad(r));
    return z;
  }

  T x0_ = 0;
  T d_ = 0;   // the condensed term, a bound
  T abs_ = 0; // sum |c_i| in round-to-nearest, so radius() is O(1)
  std::uint32_t n_ = 0;
  struct stored_term {
    T c;              // coefficient
    std::uint64_t id; // noise symbol
  };
  std::array<stored_term, N> t_; // sorted by id; only the first n_ are set
};

/// Satisfied by every affine<T, N, R, A> (reduced_affine_number: the same
/// test on reduced_affine, whose parameters are named differently).
template <class X>
concept affine_number = requires {
  typename X::value_type;
  typename X::rounding_type;
  typename X::approximation;
  X::capacity;
}
&&std::same_as<X, affine<typename X::value_type, X::capacity, typename X::rounding_type,
                         typename X::approximation>>;

} // namespace rangecast

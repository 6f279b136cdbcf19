// Tests for the root search's two soundness-critical steps
// (rangecast/detail/root_search.hpp): narrow, the paper's parallelogram,
// and proves_sign_change, a form's own proof of a root. Both compute in
// round-to-nearest and widen once by an error bound, so their promises are
// checked here exactly: long double where it can decide with a margin,
// exact rationals (Boost.Multiprecision) where it cannot, on forms built to
// hit the edges (roots on a piece's end, e-ranges touching +-1, R = 0,
// tiny and huge pieces, near-overflow values). Then first_root at tolerance
// 0 on roots at extreme magnitudes, the public path through both.
#include "catch.hpp"

#include "roots_support.hpp"
#include "sanitizer.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <bit>
#include <cstdint>

namespace {

using Q = boost::multiprecision::cpp_rational; // from a double: exact
using L = long double;                         // x87: 64-bit mantissa, 15-bit exponent
using rangecast::detail::center_radius;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double dmax = std::numeric_limits<double>::max();
constexpr double dmin = std::numeric_limits<double>::min();
constexpr double denorm = std::numeric_limits<double>::denorm_min();
// Half an ulp of long double. Its exponent reaches 1e-4932, so no product
// or quotient of two or three doubles under- or overflows: every operation
// below errs by at most uL relative.
constexpr L uL = std::numeric_limits<L>::epsilon() / 2;

std::string hex(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", x);
  return b;
}

/// The doubles in order as integers (-0 and +0 both 0): ulp distances.
std::int64_t ordinal(double x) {
  const auto u = std::bit_cast<std::uint64_t>(x);
  const auto magnitude = std::int64_t(u & ~(std::uint64_t(1) << 63));
  return u >> 63 ? -magnitude : magnitude;
}

/// Whether a + b is a double exactly (TwoSum's error is 0).
bool exact_sum(double a, double b) {
  const double s = a + b;
  if (!(std::abs(s) < inf)) return false;
  const double bb = s - a, err = (a - (s - bb)) + (b - bb);
  return err == 0;
}

/// Whether x * 2^k is exact (scaling back gives x).
bool exact_scale(double x, int k) {
  const double y = std::ldexp(x, k);
  return std::abs(y) < inf && std::ldexp(y, -k) == x;
}

// ---- the forms narrow and proves_sign_change read ----

/// f = f0 + f1 e + (rest of radius r), as the two functions read a form.
struct line {
  double f0, f1, r;
};
template <class X>
line read(const X& f, typename X::symbol_type s) {
  return {f.center(), f.coefficient(s), f.radius_excluding(s)};
}

using raa = reduced_affine<double>; // the search's own type, outward
/// The cleanest way to exact f0, f1, r: rounding::none adds nothing, and a
/// second symbol holds r as a coefficient (K = 1 has only d, which the
/// interval conversion rounds up).
using exact_raa = reduced_affine<double, 2, rounding::none>;
using aa = affine<double, 16>;
using exact_aa = affine<double, 16, rounding::none>;

/// Outward reduced AA: the interval conversion and the sum round r up (and
/// add eps |f0|, eps |f1|), so the truth is what reads back.
raa raa_form(const line& l) {
  if (l.r == 0) return raa(l.f0, l.f1, 0);
  return raa(l.f0, l.f1, 0) + raa(interval<double>(-l.r, l.r));
}
exact_raa exact_raa_form(const line& l) { return exact_raa(l.f0, l.f1, 0) + exact_raa(0, l.r, 1); }
/// Full AA on a held symbol, r spread over `extra` fresh symbols.
template <class A>
A aa_form(const line& l, noise_symbol s, int extra) {
  A f(l.f0, l.f1, s);
  double left = l.r;
  for (int k = 0; k < extra && left > 0; ++k) {
    const double part = k + 1 == extra ? left : left / 2;
    f = f + A(0.0, part, noise_symbol::fresh());
    left -= part;
  }
  return f;
}

// ---- random doubles: fixed seeds, every magnitude ----

struct gen {
  std::mt19937_64 rng;
  explicit gen(std::uint64_t seed) : rng(seed) {}
  int below(int n) { return int(rng() % std::uint64_t(n)); }
  bool chance(int percent) { return below(100) < percent; }
  double unit() { return double(rng() >> 11) * 0x1p-53; }
  /// |x| in [2^e0, 2^(e1 + 1)), a random mantissa (ldexp rounds below 2^-1022).
  double mag(int e0, int e1) {
    const int e = e0 + below(e1 - e0 + 1);
    return std::ldexp(1 + double(rng() >> 12) * 0x1p-52, e);
  }
  double sign(double x) { return chance(50) ? x : -x; }
  /// Magnitudes 1e-300 .. 1e300 mostly, the subnormals and near-overflow too.
  double any_mag() {
    switch (below(10)) {
    case 0:
      return mag(-1074, -990);
    case 1:
      return mag(990, 1023);
    case 2:
      return mag(-8, 8);
    case 3:
      return special();
    default:
      return mag(-997, 996);
    }
  }
  double special() {
    static constexpr double values[] = {
        denorm, 3 * denorm, dmin, dmin / 2,    1, 0x1p-1000, 1e-300,     1e300,  0x1p1000,
        dmax,   dmax / 2,   0.5,  1 + 0x1p-52, 3, 0x1p-52,   0x1.8p1023, 1e-308, 0};
    return values[below(int(std::size(values)))];
  }
  double any() { return sign(any_mag()); }
};

/// A piece [lo, hi], finite, lo <= hi, whose center_radius radius is finite.
std::pair<double, double> random_piece(gen& g) {
  for (;;) {
    double lo = 0, hi = 0;
    switch (g.below(11)) {
    case 0: // one point
      lo = hi = g.any();
      break;
    case 1: // one ulp
      lo = g.any();
      hi = next_up(lo);
      break;
    case 2: { // a few ulps
      lo = g.any();
      hi = lo;
      for (int k = 2 + g.below(60); k > 0; --k)
        hi = next_up(hi);
      break;
    }
    case 3: { // relative width 2^-52 .. 2^20
      lo = g.any();
      hi = lo + std::abs(lo) * std::ldexp(1.0, -52 + g.below(73));
      break;
    }
    case 4: // across 0
      lo = -g.any_mag();
      hi = g.any_mag();
      break;
    case 5: // huge
      lo = -g.mag(900, 1021);
      hi = g.chance(50) ? -lo : g.mag(900, 1021);
      break;
    case 6: // subnormal and tiny
      lo = g.sign(g.mag(-1074, -1000));
      hi = g.chance(30) ? next_up(lo) : lo + g.mag(-1074, -1000);
      break;
    case 7: { // near overflow
      static constexpr std::pair<double, double> edges[] = {{dmax / 2, dmax},
                                                            {-dmax, -dmax / 2},
                                                            {-dmax / 2, dmax / 2},
                                                            {next_down(dmax), dmax},
                                                            {0x1.8p1023, dmax},
                                                            {-dmax, next_up(-dmax)},
                                                            {1, dmax},
                                                            {-dmax, -1},
                                                            {-0x1p1022, 0x1.fp1022},
                                                            {-0x1.fffp1022, 0x1p1020}};
      std::tie(lo, hi) = edges[g.below(int(std::size(edges)))];
      break;
    }
    case 8: // 0 at an end
      if (g.chance(50)) {
        lo = 0;
        hi = g.chance(20) ? denorm : g.any_mag();
      } else {
        lo = -g.any_mag();
        hi = 0;
      }
      break;
    default: // two independent values
      lo = g.any();
      hi = g.any();
      break;
    }
    if (!(std::abs(lo) < inf && std::abs(hi) < inf)) continue;
    if (hi < lo) std::swap(lo, hi);
    if (!(center_radius(lo, hi).second < inf)) continue;
    return {lo, hi};
  }
}

/// The line of a form over the piece (m, radius): the kinds of form that
/// break an error bound.
struct case_line {
  line l;
  bool engineered = false; // an end of the exact set lies exactly where aimed
};
case_line random_line(gen& g, double lo, double hi, double m, double radius) {
  const int kind = g.below(10);
  const auto r_for = [&](double f1) {
    // R = 0, or R against |f1|: tiny, about equal, huge.
    if (g.chance(20)) return 0.0;
    if (g.chance(10)) return g.any_mag();
    const double r = std::abs(f1) * std::ldexp(1 + g.unit(), -60 + g.below(90));
    return r < inf ? r : dmax;
  };
  switch (kind) {
  case 0: { // independent, wild
    const double f1 = g.any();
    return {{g.chance(10) ? 0.0 : g.any(), f1, g.chance(15) ? 0.0 : g.any_mag()}};
  }
  case 1: { // related magnitudes: f1 tiny or huge against f0 and R
    const int b = -1000 + g.below(2000);
    const auto near = [&](int spread) {
      return g.mag(std::clamp(b - spread, -1074, 1023), std::clamp(b + spread, -1074, 1023));
    };
    const double f1 = g.sign(near(g.chance(50) ? 8 : 120));
    return {{g.chance(10) ? 0.0 : g.sign(near(60)), f1, g.chance(20) ? 0.0 : near(60)}};
  }
  case 2:
  case 3: { // a root t0 = m - f0 / (f1 / radius) in the piece, or near it
    double t0 = m + radius * (2 * g.unit() - 1);
    if (kind == 3) {
      const double ulp = std::max(next_up(std::abs(hi)) - std::abs(hi), denorm);
      t0 = g.chance(50) ? lo - ulp * g.below(4) : hi + ulp * g.below(4);
    }
    if (g.chance(10)) t0 = g.chance(50) ? lo : hi;
    const double c = g.sign(g.any_mag());
    const double f1 = c * radius;
    return {{c * (m - t0), f1, r_for(f1)}};
  }
  case 4:
  case 5: { // an end of the exact set exactly on lo or hi (or rho inside)
    // With f1 = s radius 2^k, |f0 + f1 e| <= r is |t - t0| <= rho, rho =
    // r 2^-k, t0 = m - s f0 2^-k: t0 = target -+ rho puts an end on target.
    const double target = g.chance(50) ? lo : hi;
    const double ulp = std::max(next_up(std::abs(target)) - std::abs(target), denorm);
    const double rho = g.chance(30) ? 0.0 : ulp * (1 + g.below(8));
    const double t0 = g.chance(50) ? target + rho : target - rho;
    const int k = -30 + g.below(61);
    const double s = g.chance(50) ? 1.0 : -1.0;
    const double f1 = s * std::ldexp(radius, k), r = std::ldexp(rho, k);
    const double f0 = s * std::ldexp(m - t0, k);
    const bool exact = radius > 0 && exact_scale(radius, k) && exact_scale(rho, k) &&
                       exact_sum(target, t0 == target + rho ? rho : -rho) && exact_sum(m, -t0) &&
                       exact_scale(m - t0, k);
    return {{f0, f1, r}, exact};
  }
  case 6: { // the e-range touching +-1: (r - f0) / f1 = s or (-r - f0) / f1 = s exactly
    const double f1 = g.any(), f0 = g.chance(30) ? 0.0 : g.any();
    const double s = g.chance(50) ? 1.0 : -1.0;
    // r = |f0 + s f1|: one of the two ends is s.
    const double r = std::abs(f0 + s * f1);
    if (!(r < inf)) return {{f0, f1, dmax}};
    return {{f0, f1, r}, exact_sum(f0, s * f1)};
  }
  case 7: { // zeros and extremes
    const double choices[] = {0.0, denorm, -denorm, dmin, dmax, -dmax, 1.0, -1.0};
    const auto pick = [&] { return g.chance(50) ? choices[g.below(8)] : g.any(); };
    return {{pick(), pick(), std::abs(pick())}};
  }
  case 8: { // near overflow: -r - f0 and r - f0 may overflow, and the quotient
    const auto big = [&] { return g.mag(1000, 1023); };
    return {{g.sign(big()), g.chance(50) ? g.sign(big()) : g.any(), g.chance(70) ? big() : 0.0}};
  }
  default: { // f1 far smaller than f0 and R: e far outside [-1, 1]
    const double f1 = g.sign(g.mag(-1074, -900));
    return {
        {g.chance(20) ? 0.0 : g.sign(g.mag(-100, 100)), f1, g.chance(20) ? 0.0 : g.mag(-100, 100)}};
  }
  }
}

// ---- narrow: the exact set it must keep ----

/// t in [lo, hi], t = m + radius e exactly, e in [-1, 1], |f0 + f1 e| <= r.
struct exact_set {
  bool empty;
  Q lo, hi;
};
exact_set exact_feasible(double lo, double hi, double m, double radius, const line& l) {
  Q el = -1, eh = 1;
  if (l.f1 != 0) {
    Q a = (-Q(l.r) - Q(l.f0)) / Q(l.f1), b = (Q(l.r) - Q(l.f0)) / Q(l.f1);
    if (a > b) std::swap(a, b);
    el = std::max(el, a);
    eh = std::min(eh, b);
  } else if (!(std::abs(l.f0) <= l.r)) {
    return {true, 0, 0};
  }
  if (el > eh) return {true, 0, 0};
  const Q tl = std::max(Q(lo), Q(m) + Q(radius) * el), th = std::min(Q(hi), Q(m) + Q(radius) * eh);
  return {tl > th, tl, th};
}

/// The same in long double: the set's bounds with error bounds (when the
/// set is not empty), and empty = 1 (surely), 0 (surely not) or -1 (cannot
/// tell: the e-range may just touch -1 or 1, or the set an end).
struct fast_set {
  bool bounds = false;
  int empty = 0;
  L tl = 0, th = 0, err_l = 0, err_h = 0;
};
fast_set fast_feasible(double lo, double hi, double m, double radius, const line& l) {
  fast_set f;
  L el = -1, eh = 1, de_l = 0, de_h = 0;
  if (l.f1 != 0) {
    // A sum and a quotient: within 2uL |e| (1 + uL); 4uL covers it.
    el = (-L(l.r) - L(l.f0)) / L(l.f1);
    eh = (L(l.r) - L(l.f0)) / L(l.f1);
    if (l.f1 < 0) std::swap(el, eh);
    de_l = 4 * uL * std::abs(el);
    de_h = 4 * uL * std::abs(eh);
    if (el - de_l > 1 || eh + de_h < -1) {
      f.empty = 1;
      return f;
    }
    if (!(el + de_l <= 1 && eh - de_h >= -1)) f.empty = -1;
  } else if (!(std::abs(l.f0) <= l.r)) {
    f.empty = 1;
    return f;
  }
  // Clamping is 1-Lipschitz, so the error carries, and vanishes where both
  // the computed and the exact e clamp. Then a product and a sum.
  const auto image = [&](L e, L de, L& t, L& err) {
    const L clamped = std::clamp(e, L(-1), L(1));
    const L dc = (e - de >= 1 || e + de <= -1) ? 0 : de;
    t = L(m) + L(radius) * clamped;
    err = 2 * L(radius) * dc + 4 * uL * (std::abs(L(m)) + L(radius));
  };
  image(el, de_l, f.tl, f.err_l);
  image(eh, de_h, f.th, f.err_h);
  f.bounds = true;
  if (f.tl - f.err_l > hi || f.th + f.err_h < lo)
    f.empty = 1;
  else if (!(f.tl + f.err_l <= hi && f.th - f.err_h >= lo))
    f.empty = -1;
  return f;
}

/// Whether radius >= hi - m and m - lo exactly: what center_radius
/// promises, and proves_sign_change's precondition.
bool covers(double m, double radius, double lo, double hi) {
  const L a = L(hi) - L(m), b = L(m) - L(lo); // within uL of the exact
  if (L(radius) > a + 2 * uL * std::abs(a) && L(radius) > b + 2 * uL * std::abs(b)) return true;
  return Q(radius) >= Q(hi) - Q(m) && Q(radius) >= Q(m) - Q(lo);
}

/// What narrow keeps beyond the exact set, per end of a narrowed piece, in
/// ulps of the piece's scale max(|lo|, |hi|); apart: pieces below 2^-960,
/// where narrow's absolute underflow term (the smallest normal number)
/// outweighs the relative ones, and pieces where its slack's |m| + 2 radius
/// overflows (the slack is then infinite: nothing is narrowed). For the
/// rest also in ulps at the exact end itself, on pieces within a binade or
/// two (lo, hi of one sign, hi - lo <= min(|lo|, |hi|)): on wider ones an
/// end may lie far below the scale, and its own ulps say nothing.
struct widening {
  std::vector<double> scale_ulps, end_ulps, tiny, overflow;
  void add(double computed, L exact, double lo, double hi) {
    const double scale = std::max(std::abs(lo), std::abs(hi));
    const double ulp = std::max(next_up(scale) - scale, denorm);
    const double in_scale = double(std::abs(exact - L(computed)) / L(ulp));
    const auto [m, radius] = center_radius(lo, hi);
    if (!(std::abs(m) + 2 * radius < inf)) {
      overflow.push_back(in_scale);
    } else if (scale < 0x1p-960) {
      tiny.push_back(in_scale);
    } else {
      scale_ulps.push_back(in_scale);
      if ((lo > 0 || hi < 0) && hi - lo <= std::min(std::abs(lo), std::abs(hi)))
        end_ulps.push_back(double(std::abs(ordinal(double(exact)) - ordinal(computed))));
    }
  }
  static std::string summary(std::vector<double> v) {
    if (v.empty()) return "none";
    std::sort(v.begin(), v.end());
    char b[160];
    std::snprintf(b, sizeof b, "median %.3g, 90%% %.3g, 99%% %.3g, max %.3g (%zu ends)",
                  v[v.size() / 2], v[v.size() * 9 / 10], v[v.size() * 99 / 100], v.back(),
                  v.size());
    return b;
  }
  std::string report() const {
    return "in ulps of max(|lo|, |hi|): " + summary(scale_ulps) +
           "; at the exact end (narrow pieces): " + summary(end_ulps) +
           "; pieces below 2^-960: " + summary(tiny) +
           "; pieces whose |m| + 2 radius overflows: " + summary(overflow);
  }
};

struct narrow_tally {
  std::size_t cases = 0, kept = 0, excluded = 0, exact_empty = 0, rational = 0, engineered = 0;
  std::size_t audited = 0, violations = 0;
  widening wide;
};

/// narrow on form f of the piece [lo, hi]: the promise, decided exactly.
/// Failures only are reported (a message per case would cost more than the
/// check), with the case in hex.
template <class X>
void check_narrow(const X& form, typename X::symbol_type s, double lo, double hi,
                  narrow_tally& tally, const char* label) {
  const line l = read(form, s);
  double n_lo = lo, n_hi = hi;
  const bool kept = rangecast::detail::narrow(form, s, n_lo, n_hi);
  ++tally.cases;
  ++(kept ? tally.kept : tally.excluded);
  const auto [m, radius] = center_radius(lo, hi);
  // Copied in by name: Clang 14's lambdas cannot capture structured bindings.
  const auto fail = [&, m = m, radius = radius](const char* what, const std::string& note = {}) {
    ++tally.violations;
    FAIL_CHECK(label << ": " << what << ": lo " << hex(lo) << ", hi " << hex(hi) << ", f0 "
                     << hex(l.f0) << ", f1 " << hex(l.f1) << ", R " << hex(l.r) << " -> "
                     << (kept ? "kept " : "excluded ") << hex(n_lo) << ", " << hex(n_hi) << " (m "
                     << hex(m) << ", radius " << hex(radius) << ") " << note);
  };
  // A narrowed piece is a sub-piece.
  if (kept && !(lo <= n_lo && n_lo <= n_hi && n_hi <= hi)) fail("not a sub-piece");
  if (!(std::abs(l.f0) < inf && std::abs(l.f1) < inf && l.r < inf)) {
    // Nothing to narrow by (an infinite R keeps every t).
    if (l.r == inf && !(kept && n_lo == lo && n_hi == hi)) fail("narrowed by an infinite R");
    return;
  }
  // radius >= hi - m and m - lo exactly, so that [lo, hi] lies in m +- radius.
  if (!covers(m, radius, lo, hi)) fail("center_radius does not cover the piece");
  const fast_set f = fast_feasible(lo, hi, m, radius, l);
  bool holds = false, decided = false;
  if (f.empty == 1) {
    holds = decided = true;
    ++tally.exact_empty;
  } else if (kept && f.bounds) {
    const bool low = n_lo <= lo || L(n_lo) <= f.tl - f.err_l;
    const bool high = n_hi >= hi || L(n_hi) >= f.th + f.err_h;
    if (low && high) {
      holds = decided = true;
      if (f.empty == 0 && f.tl - f.err_l > lo) tally.wide.add(n_lo, f.tl, lo, hi);
      if (f.empty == 0 && f.th + f.err_h < hi) tally.wide.add(n_hi, f.th, lo, hi);
    }
  }
  // Audit the long double filter's error bounds against the exact set, one
  // case in 128: what it called sure must be so.
  if (tally.cases % 128 == 0) {
    ++tally.audited;
    const exact_set e = exact_feasible(lo, hi, m, radius, l);
    if ((f.empty == 1 && !e.empty) || (f.empty == 0 && e.empty)) fail("filter: emptiness");
    if (f.bounds && !e.empty) {
      // Rounding t -+ err to double moves it by half an ulp: one ulp more
      // outward (at most to the largest double: every end lies within it).
      const auto low = [](L v) { return std::max(next_down(double(v)), -dmax); };
      const auto high = [](L v) { return std::min(next_up(double(v)), dmax); };
      if (!(Q(low(f.tl - f.err_l)) <= e.lo && e.lo <= std::max(Q(lo), Q(high(f.tl + f.err_l))) &&
            std::min(Q(hi), Q(low(f.th - f.err_h))) <= e.hi && e.hi <= Q(high(f.th + f.err_h))))
        fail("filter: error bounds");
    }
  }
  if (!decided) { // too close to call in long double, or a violation to confirm
    ++tally.rational;
    const exact_set e = exact_feasible(lo, hi, m, radius, l);
    if (e.empty) ++tally.exact_empty;
    holds = e.empty || (kept && Q(n_lo) <= e.lo && e.hi <= Q(n_hi));
    if (!holds)
      fail("the promise", e.empty ? std::string("exact set empty")
                                  : "exact set [" + hex(e.lo.convert_to<double>()) + ", " +
                                        hex(e.hi.convert_to<double>()) + "] (rounded)");
  }
}

// ---- proves_sign_change: the exact sign condition ----

struct sign_tally {
  std::size_t cases = 0, proven = 0, true_condition = 0, rational = 0, audited = 0, violations = 0;
};

/// The promise: true only if f0 + f1 e_lo +- R < 0 and f0 + f1 e_hi +- R > 0
/// (or the reverse), e = (end - m) / radius exactly. Times radius > 0:
/// G(end) = f0 radius + f1 (end - m), W = R radius.
int exact_condition(double m, double radius, double lo, double hi, const line& l) {
  const Q w = Q(l.r) * Q(radius);
  const Q g_lo = Q(l.f0) * Q(radius) + Q(l.f1) * (Q(lo) - Q(m));
  const Q g_hi = Q(l.f0) * Q(radius) + Q(l.f1) * (Q(hi) - Q(m));
  return (g_lo + w < 0 && g_hi - w > 0) || (g_lo - w > 0 && g_hi + w < 0);
}
/// The same in long double: 1 or 0, or -1 where it cannot tell.
int fast_condition(double m, double radius, double lo, double hi, const line& l) {
  const L w = L(l.r) * L(radius), c = L(l.f0) * L(radius);
  const L d_lo = L(lo) - L(m), d_hi = L(hi) - L(m);
  const L g_lo = c + L(l.f1) * d_lo, g_hi = c + L(l.f1) * d_hi;
  // Each: a difference, two products, two sums: within 6uL of the sum of
  // the magnitudes.
  const L e_lo = 8 * uL * (std::abs(c) + std::abs(L(l.f1) * d_lo) + w);
  const L e_hi = 8 * uL * (std::abs(c) + std::abs(L(l.f1) * d_hi) + w);
  const auto sign = [](L v, L err) { return v > err ? 1 : (v < -err ? -1 : 0); };
  const int lo_plus = sign(g_lo + w, e_lo), lo_minus = sign(g_lo - w, e_lo);
  const int hi_plus = sign(g_hi + w, e_hi), hi_minus = sign(g_hi - w, e_hi);
  if (lo_plus && lo_minus && hi_plus && hi_minus)
    return (lo_plus < 0 && hi_minus > 0) || (lo_minus > 0 && hi_plus < 0);
  // One undecided sign may not matter: a pair surely failing each way.
  const bool no_up = lo_plus > 0 || hi_minus < 0, no_down = lo_minus < 0 || hi_plus > 0;
  return no_up && no_down ? 0 : -1;
}

template <class X>
void check_sign(const X& form, typename X::symbol_type s, double m, double radius, double lo,
                double hi, sign_tally& tally, const char* label) {
  const line l = read(form, s);
  const bool proven = rangecast::detail::proves_sign_change(form, s, m, radius, lo, hi);
  ++tally.cases;
  const auto fail = [&](const char* what) {
    ++tally.violations;
    FAIL_CHECK(label << ": " << what << ": m " << hex(m) << ", radius " << hex(radius) << ", lo "
                     << hex(lo) << ", hi " << hex(hi) << ", f0 " << hex(l.f0) << ", f1 "
                     << hex(l.f1) << ", R " << hex(l.r) << (proven ? ": proven" : ""));
  };
  if (!(std::abs(l.f0) < inf && std::abs(l.f1) < inf && l.r < inf && radius > 0)) {
    if (proven) fail("proven with nothing finite to prove with");
    return;
  }
  int truth = fast_condition(m, radius, lo, hi, l);
  if (truth < 0 && (proven || tally.rational < 2000)) { // exact where it matters
    ++tally.rational;
    truth = exact_condition(m, radius, lo, hi, l);
  }
  if (tally.cases % 128 == 0) { // audit the filter: what it decided must be exact
    ++tally.audited;
    if (truth >= 0 && truth != exact_condition(m, radius, lo, hi, l)) fail("filter");
  }
  if (truth > 0) ++tally.true_condition;
  if (!proven) return;
  ++tally.proven;
  if (truth != 1) fail("the promise");
}

/// m and radius other than center_radius's that still cover the piece, for
/// proves_sign_change: an off-centre m, a radius rounded up further, or
/// lo = m - radius and hi = m + radius exactly (e = -1 and 1 exactly).
std::pair<double, double> other_center(gen& g, double lo, double hi) {
  const auto [m0, r0] = center_radius(lo, hi);
  double m = m0, radius = r0;
  switch (g.below(4)) {
  case 0:
    m = g.chance(50) ? lo : hi;
    radius = rounding::outward::up(hi - lo);
    break;
  case 1:
    m = std::clamp(lo + (hi - lo) * g.unit(), lo, hi);
    radius = rounding::outward::up(std::max(hi - m, m - lo));
    break;
  case 2:
    for (int k = g.below(5); k >= 0; --k)
      radius = next_up(radius);
    break;
  default:
    // Exact: hi - m = m - lo when both are exact.
    if (exact_sum(hi, -m0) && exact_sum(m0, -lo) && hi - m0 == m0 - lo) radius = hi - m0;
    break;
  }
  return {m, radius};
}

/// Lines for proves_sign_change's edges: f0 + f1 e_end +- R exactly 0 at an
/// end (when e_end's products are exact), or a root just inside.
line sign_edge_line(gen& g, double lo, double hi, double m, double radius) {
  // f1 = radius 2^k s: f1 e_end = (end - m) 2^k s, exact when end - m is.
  const int k = -20 + g.below(41);
  const double s = g.chance(50) ? 1.0 : -1.0;
  const double end = g.chance(50) ? lo : hi;
  const double f1 = s * std::ldexp(radius, k);
  const double at_end = s * std::ldexp(end - m, k); // f1 e_end
  const double r = g.chance(30) ? 0.0 : std::abs(f1) * std::ldexp(1.0, -g.below(60));
  // f0 + at_end + r = 0 or f0 + at_end - r = 0.
  double f0 = g.chance(50) ? -at_end - r : -at_end + r;
  if (g.chance(30)) f0 = g.chance(50) ? next_up(f0) : next_down(f0);
  return {f0, f1, r};
}

/// Lines within a few ulps of one of the four bounds proves_sign_change
/// tests, f0 + f1 e_end +- R = 0, with |f0| and R up to |f1| (no proof is
/// possible beyond): the operations round as they may, and only the
/// widening stands between a 0 and a false proof.
line sign_boundary_line(gen& g, double lo, double hi, double m, double radius) {
  const double f1 = g.sign(g.any_mag());
  const double r = g.chance(20) ? 0.0 : std::abs(f1) * 0.9 * g.unit();
  const double end = g.chance(50) ? lo : hi;
  const L e = (L(end) - L(m)) / L(radius);
  double f0 = double((g.chance(50) ? L(r) : -L(r)) - L(f1) * e);
  if (!(std::abs(f0) < inf)) return {0, f1, r};
  for (int j = g.below(9) - 4; j != 0; j += j > 0 ? -1 : 1)
    f0 = j > 0 ? next_up(f0) : next_down(f0);
  return {f0, f1, r};
}

} // namespace

// ---- narrow ----

TEST_CASE("narrow keeps every t of the exact parallelogram, on random forms", "[roots][narrow]") {
  narrow_tally tally;
  sign_tally signs;
  gen g(20240611);
  const noise_symbol s = noise_symbol::fresh();
  const int n = 250000 / int(rctest::sanitizer_divisor);
  for (int i = 0; i < n; ++i) {
    const auto [lo, hi] = random_piece(g);
    const auto [m, radius] = center_radius(lo, hi);
    const case_line c = random_line(g, lo, hi, m, radius);
    tally.engineered += c.engineered;
    // Exact f0, f1, R as chosen; and the search's own type, whose rounding
    // moves R (read back: narrow sees what reads back).
    const exact_raa exact = exact_raa_form(c.l);
    const line back = read(exact, 0);
    if (std::abs(c.l.f0) < inf && std::abs(c.l.f1) < inf && c.l.r < inf)
      REQUIRE((back.f0 == c.l.f0 && back.f1 == c.l.f1 && back.r == c.l.r));
    check_narrow(exact, 0, lo, hi, tally, "exact reduced AA");
    check_sign(exact, 0, m, radius, lo, hi, signs, "exact reduced AA");
    switch (i % 3) {
    case 0: {
      const raa f = raa_form(c.l);
      check_narrow(f, 0, lo, hi, tally, "reduced AA");
      check_sign(f, 0, m, radius, lo, hi, signs, "reduced AA");
      break;
    }
    case 1: {
      const aa f = aa_form<aa>(c.l, s, 1 + g.below(3));
      check_narrow(f, s, lo, hi, tally, "affine<double, 16>");
      check_sign(f, s, m, radius, lo, hi, signs, "affine<double, 16>");
      break;
    }
    default: {
      const exact_aa f = aa_form<exact_aa>(c.l, s, 1);
      check_narrow(f, s, lo, hi, tally, "affine<double, 16, none>");
      break;
    }
    }
    if (tally.violations > 20) break; // enough to reduce
  }
  WARN("narrow: " << tally.cases << " cases (" << tally.engineered
                  << " with an end placed exactly), " << tally.kept << " kept, " << tally.excluded
                  << " excluded, " << tally.exact_empty << " exactly empty, " << tally.rational
                  << " decided in rationals (" << tally.audited
                  << " more audited in them); violations " << tally.violations);
  WARN("narrow's widening past the exact set, " << tally.wide.report());
  WARN("proves_sign_change on the same forms: "
       << signs.cases << " cases, " << signs.proven << " proven of " << signs.true_condition
       << " where the exact condition holds (" << signs.audited
       << " audited in rationals); violations " << signs.violations);
  CHECK(tally.violations == 0);
  CHECK(signs.violations == 0);
  // The random forms must exercise both answers.
  CHECK(tally.excluded > 1000);
  CHECK(signs.proven > 1000);
}

TEST_CASE("narrow on the forms a search makes keeps the function's true root", "[roots][narrow]") {
  // Forms of f on t = X(m, radius, s), the search's own inclusions: the
  // promise on their lines, and f's exact root (a double: t0 in the piece)
  // kept, since the form encloses f on the piece.
  narrow_tally tally;
  sign_tally signs;
  gen g(77);
  std::size_t roots_kept = 0, roots = 0;
  const auto run = [&](auto tag, auto symbol, int n) {
    using X = decltype(tag);
    for (int i = 0; i < n; ++i) {
      auto [lo, hi] = random_piece(g);
      if (lo == hi || !(hi - lo < inf)) continue;
      const auto [m, radius] = center_radius(lo, hi);
      const X t(m, radius, symbol);
      double t0 = std::clamp(m + radius * (2 * g.unit() - 1), lo, hi);
      if (g.chance(20)) t0 = g.chance(50) ? lo : hi;
      const double c = std::ldexp(1.0, -40 + g.below(81)) * (g.chance(50) ? 1 : -1);
      X f;
      switch (g.below(5)) {
      case 0:
        f = t - t0;
        break;
      case 1:
        f = (t - t0) * c;
        break;
      case 2:
        f = c * (t0 - t);
        break;
      case 3:
        f = (t - t0) * (t - (hi + std::abs(hi) + 1));
        break;
      default:
        f = sqr(t - t0) - X(interval<double>(0, dmin));
        break;
      }
      check_narrow(f, symbol, lo, hi, tally, "a search's form");
      check_sign(f, symbol, m, radius, lo, hi, signs, "a search's form");
      // f(t0) = 0: the form encloses it (it is finite there), so t0 stays.
      if (!to_interval(f).is_bounded()) continue;
      double n_lo = lo, n_hi = hi;
      const bool kept = rangecast::detail::narrow(f, symbol, n_lo, n_hi);
      ++roots;
      if (kept && n_lo <= t0 && t0 <= n_hi)
        ++roots_kept;
      else
        FAIL_CHECK("root lost: lo " << hex(lo) << ", hi " << hex(hi) << ", t0 " << hex(t0) << " -> "
                                    << kept << " [" << hex(n_lo) << ", " << hex(n_hi) << "]");
    }
  };
  run(raa(), std::size_t(0), 25000);
  run(aa(), noise_symbol::fresh(), 15000);
  WARN("a search's forms: " << tally.cases << " cases, " << tally.excluded << " excluded, "
                            << tally.rational << " decided in rationals; " << roots_kept << " of "
                            << roots << " roots kept; proves_sign_change proved " << signs.proven
                            << " of " << signs.true_condition);
  WARN("their widening, " << tally.wide.report());
  CHECK(roots_kept == roots);
  CHECK(tally.violations == 0);
  CHECK(signs.violations == 0);
}

TEST_CASE("narrow at exact edges: a single feasible point, e = +-1, R = 0", "[roots][narrow]") {
  // Hand-picked: exact forms whose feasible set is one end of the piece, or
  // whose e-range ends exactly at -1 or 1.
  narrow_tally tally;
  const auto check = [&](double lo, double hi, line l) {
    check_narrow(exact_raa_form(l), 0, lo, hi, tally, "edge");
    check_narrow(raa_form(l), 0, lo, hi, tally, "edge, outward");
  };
  for (const double lo : {1.0, 1e-300, -1e300, 0x1p-1070, 0.0, -3.0, 0x1.fffffffffffffp1022}) {
    for (const double hi : {lo, next_up(lo), lo + std::abs(lo) + 1, 2 * lo + 1e-300}) {
      if (!(lo <= hi && hi < inf)) continue;
      const auto [m, radius] = center_radius(lo, hi);
      for (const double end : {lo, hi}) {
        // f = t - end: f0 = m - end (when exact), f1 = radius; at R = 0 the
        // feasible set is the single point t = end.
        if (!exact_sum(m, -end) || radius == 0) continue;
        check(lo, hi, {m - end, radius, 0});
        check(lo, hi, {-(m - end), -radius, 0});
        check(lo, hi, {std::ldexp(m - end, 3), std::ldexp(radius, 3), 0});
      }
      for (const double f1 : {1.0, -1.0, 1e-300, -1e300, denorm, dmax}) {
        check(lo, hi, {0, f1, std::abs(f1)});      // e in [-1, 1] exactly
        check(lo, hi, {f1, f1, 0});                // e = -1 exactly
        check(lo, hi, {-f1, f1, 0});               // e = 1 exactly
        check(lo, hi, {0, f1, 0});                 // e = 0 exactly: t = m
        check(lo, hi, {2 * f1, f1, std::abs(f1)}); // e in [-3, -1]: touches -1
        check(lo, hi, {f1, f1, dmax});             // -R - f0, R - f0 near overflow
        check(lo, hi, {dmax, f1, dmax});           // R - f0 = 0, -R - f0 overflows
        check(lo, hi, {-dmax, f1, dmax});
      }
    }
  }
  // The whole double line: radius rounds up to inf; nothing to narrow by.
  {
    double lo = -dmax, hi = dmax;
    CHECK(rangecast::detail::narrow(exact_raa_form({1, 1, 0}), std::size_t(0), lo, hi));
    CHECK(lo == -dmax);
    CHECK(hi == dmax);
  }
  // Non-finite forms narrow nothing and prove nothing.
  for (const raa f : {raa::entire(), raa(0.0, dmax, 0) * 4.0, raa(dmax, 1.0, 0) * 4.0}) {
    double lo = 1, hi = 2;
    CHECK(rangecast::detail::narrow(f, std::size_t(0), lo, hi));
    CHECK(lo == 1);
    CHECK(hi == 2);
    CHECK_FALSE(rangecast::detail::proves_sign_change(f, std::size_t(0), 1.5, 0.5, 1.0, 2.0));
  }
  CHECK(tally.violations == 0);
}

// ---- proves_sign_change ----

TEST_CASE("proves_sign_change proves only exact sign changes, at the edges too",
          "[roots][narrow]") {
  sign_tally tally;
  gen g(31337);
  const noise_symbol s = noise_symbol::fresh();
  const int n = 120000 / int(rctest::sanitizer_divisor);
  std::size_t skipped = 0;
  for (int i = 0; i < n; ++i) {
    // One-point pieces too: with a radius > 0 given (other_center), both
    // ends are one e, and no sign can be opposite to itself.
    const auto [lo, hi] = random_piece(g);
    auto [m, radius] = center_radius(lo, hi);
    if (g.chance(40)) {
      std::tie(m, radius) = other_center(g, lo, hi);
      if (!(radius < inf) || !covers(m, radius, lo, hi)) {
        ++skipped;
        continue;
      }
    }
    const int kind = g.below(10);
    const line l = kind < 4   ? sign_edge_line(g, lo, hi, m, radius)
                   : kind < 7 ? sign_boundary_line(g, lo, hi, m, radius)
                              : random_line(g, lo, hi, m, radius).l;
    check_sign(exact_raa_form(l), 0, m, radius, lo, hi, tally, "exact reduced AA");
    if (i % 2)
      check_sign(raa_form(l), 0, m, radius, lo, hi, tally, "reduced AA");
    else
      check_sign(aa_form<aa>(l, s, 2), s, m, radius, lo, hi, tally, "affine<double, 16>");
    if (tally.violations > 20) break;
  }
  // lo = m - radius, hi = m + radius exactly: e = -1 and 1, and f0 - f1 + R
  // = 0 or f0 + f1 - R = 0 exactly: a sign that is 0, not opposite.
  for (const auto& [m, radius] :
       {std::pair{1.0, 1.0}, std::pair{0.0, 0x1p-1070}, std::pair{1e300, 0x1p990},
        std::pair{-3.0, 0.5}, std::pair{0x1p-1000, 0x1p-1001}}) {
    const double lo = m - radius, hi = m + radius;
    REQUIRE((exact_sum(m, -radius) && exact_sum(m, radius)));
    for (const double f1 : {1.0, -1.0, 0x1p-1000, 0x1p1000})
      for (const double r : {0.0, std::abs(f1) / 4}) {
        for (const double f0 :
             {f1 - r, -f1 + r, f1 + r, -f1 - r, next_up(f1 - r), next_down(f1 - r)}) {
          check_sign(exact_raa_form({f0, f1, r}), 0, m, radius, lo, hi, tally, "e = +-1");
        }
      }
  }
  WARN("proves_sign_change: " << tally.cases << " cases (" << skipped
                              << " centres skipped: not covering), " << tally.proven
                              << " proven of " << tally.true_condition
                              << " where the exact condition holds, " << tally.rational
                              << " decided in rationals; violations " << tally.violations);
  CHECK(tally.violations == 0);
  CHECK(tally.proven > 1000);
}

// ---- the public path: first_root at tolerance 0 ----

TEMPLATE_LIST_TEST_CASE("first_root at tolerance 0 holds roots at extreme magnitudes",
                        "[roots][narrow]", outward_types) {
  // Every root below is a double, so "the enclosure holds it" is exact.
  using X = TestType;
  struct task {
    const char* name;
    std::function<first_root_result<double>(const root_options&)> run;
    double root;
    // f below about 1e-290 near the root: AA's inclusions carry an absolute
    // underflow term (the smallest normal number per operation), so pure AA
    // cannot exclude pieces near the root far wider than an ulp, and at
    // tolerance 0 ends with a budget root (still holding the root).
    bool tiny_values = false;
  };
  const double tiny = 0x1p-1000, huge = 0x1p1000, sub = 5 * denorm;
  const auto line_at = [](double c) { return [c](auto t) { return t - c; }; };
  const std::vector<task> tasks = {
      {"t - 2^-1000 on [0, 1]",
       [&](const root_options& o) { return first_root<X>(line_at(tiny), 0, 1, o); }, tiny},
      {"t - 5 denorm_min on [0, 1]",
       [&](const root_options& o) { return first_root<X>(line_at(sub), 0, 1, o); }, sub},
      {"t - 1e-300 on [-1e300, 1e300]",
       [&](const root_options& o) { return first_root<X>(line_at(1e-300), -1e300, 1e300, o); },
       1e-300},
      {"t - 1e300 on [1e299, 1e301]",
       [&](const root_options& o) { return first_root<X>(line_at(1e300), 1e299, 1e301, o); },
       1e300},
      {"-1e-300 - t on [-1, 0]",
       [&](const root_options& o) {
         return first_root<X>([](auto t) { return -1e-300 - t; }, -1, 0, o);
       },
       -1e-300},
      {"(t - 3) 1e300 on [0, 4]",
       [&](const root_options& o) {
         return first_root<X>([](auto t) { return (t - 3) * 1e300; }, 0, 4, o);
       },
       3},
      {"(t - 3) 1e-300 on [0, 4]",
       [&](const root_options& o) {
         return first_root<X>([](auto t) { return (t - 3) * 1e-300; }, 0, 4, o);
       },
       3, true},
      {"t^2 - 2^-1000 on [0, 1]",
       [&](const root_options& o) {
         return first_root<X>([](auto t) { return sqr(t) - 0x1p-1000; }, 0, 1, o);
       },
       0x1p-500, true},
      {"t^2 - 2^1000 on [0, 2^501]",
       [&](const root_options& o) {
         return first_root<X>([](auto t) { return sqr(t) - 0x1p1000; }, 0, 0x1p501, o);
       },
       0x1p500},
      {"t - 1e-300 on [1e-300, 2e-300] (root at a)",
       [&](const root_options& o) { return first_root<X>(line_at(1e-300), 1e-300, 2e-300, o); },
       1e-300},
      {"t - 2^1000 on [2^999, 2^1000] (root at b)",
       [&](const root_options& o) { return first_root<X>(line_at(huge), huge / 2, huge, o); },
       huge},
      {"t - next_up(1e300) on [1e300, next_up(1e300)] (one ulp)",
       [&](const root_options& o) {
         return first_root<X>(line_at(next_up(1e300)), 1e300, next_up(1e300), o);
       },
       next_up(1e300)},
      {"t - max on [max / 2, max]",
       [&](const root_options& o) { return first_root<X>(line_at(dmax), dmax / 2, dmax, o); },
       dmax},
  };
  for (const task& k : tasks)
    for (const root_options& o : configurations<X>(0.0)) {
      INFO(k.name << ", " << describe<X>(o));
      const auto r = k.run(o);
      REQUIRE(r.root);
      INFO("enclosure [" << hex(r.root->enclosure.lower()) << ", " << hex(r.root->enclosure.upper())
                         << "], t " << hex(r.root->t) << ", status " << str(r.root->status));
      CHECK(r.root->enclosure.lower() <= k.root);
      CHECK(k.root <= r.root->enclosure.upper());
      if (!(affine_form<X> && o.method == root_method::pure && k.tiny_values))
        CHECK(r.root->status != root_status::budget);
    }
}

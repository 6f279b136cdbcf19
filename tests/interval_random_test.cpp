// Tests for rangecast/interval.hpp: randomized containment of every
// operation against a wider floating-point type, at the ends and inside.
#include "catch.hpp"

#include "interval_support.hpp"
#include "sanitizer.hpp"

// ---------------------------------------------------------------------------
// Randomized containment against a wider type
// ---------------------------------------------------------------------------

namespace {

template <class T>
struct wide;
template <>
struct wide<float> {
  using type = double;
};
template <>
struct wide<double> {
  using type = long double;
};

/// A fixed-seed source of numbers spread over the whole range of T: random
/// sign, exponent uniform over [e0, e1] (below the normal range a value
/// rounds to a subnormal), random mantissa; zero now and then.
template <class T>
class sampler {
public:
  static constexpr int digits = std::numeric_limits<T>::digits;
  /// 2^e_min is denorm_min, 2^(e_max + 1) overflows.
  static constexpr int e_min = std::numeric_limits<T>::min_exponent - digits;
  static constexpr int e_max = std::numeric_limits<T>::max_exponent - 1;

  explicit sampler(std::uint64_t seed) : rng_(seed) {}

  std::uint64_t bits() { return rng_(); }
  bool coin() { return rng_() & 1; }
  int uniform_int(int a, int b) {
    return a + static_cast<int>(rng_() % static_cast<std::uint64_t>(b - a + 1));
  }
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1p-53; }

  T value(int e0, int e1) {
    if (rng_() % 64 == 0) return coin() ? T(0) : T(-0.0);
    const auto mant = static_cast<T>(rng_() >> (64 - (digits - 1)));
    const T m = T(1) + mant * std::ldexp(T(1), 1 - digits);
    const T v = std::ldexp(m, uniform_int(e0, e1));
    return coin() ? -v : v;
  }

  /// A random interval with magnitudes over [e0, e1]: points, a few ulps
  /// wide, relatively narrow, arbitrary, and straddling zero.
  bounds<T> interval(int e0, int e1) {
    const T a = value(e0, e1);
    T b = a;
    switch (rng_() % 8) {
    case 0:
      break;
    case 1:
      for (int k = uniform_int(1, 16); k > 0; --k)
        b = std::nextafter(b, inf<T>);
      break;
    case 2:
    case 3:
      b = a + std::abs(a) * std::ldexp(T(1), -uniform_int(0, digits + 8));
      break;
    case 7:
      b = std::copysign(value(e0, e1), -a);
      break;
    default:
      b = value(e0, e1);
    }
    if (!std::isfinite(b)) b = max_v<T>;
    return {std::min(a, b), std::max(a, b)};
  }
  bounds<T> interval() { return interval(e_min, e_max); }

private:
  std::mt19937_64 rng_;
};

struct tally {
  explicit tally(std::string name) : op(std::move(name)) {}
  std::string op;
  std::size_t cases = 0, outward = 0, none = 0, nan = 0;
  std::string examples;
  void note(const std::string& s) {
    if (outward + nan < 3) examples += s + '\n';
  }
};

std::uint64_t seed_for(const std::string& name, std::size_t salt) {
  std::uint64_t h = 0xcbf29ce484222325ULL ^ salt;
  for (const char c : name)
    h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

/// Runs one operation over the special intervals and over `cases` random
/// ones, on both policies, and compares each with the operation on points
/// inside the arguments, computed in the wider type W.
template <class T>
class containment {
public:
  using W = typename wide<T>::type;
  using IO = interval<T, rounding::outward>;
  using IN = interval<T, rounding::none>;
  using B = bounds<T>;

  static constexpr std::size_t cases = 100'000 / rctest::sanitizer_divisor;
  /// Only a wider reference can see the none policy's rounding errors.
  static constexpr bool reference_is_wider =
      std::numeric_limits<W>::digits > std::numeric_limits<T>::digits;

  template <class Gen, class Op, class Ref, class Dom, class Extra>
  tally unary(const std::string& name, Gen gen, Op op, Ref ref, Dom dom, Extra extra) {
    sampler<T> s(seed_for(name, sizeof(T)));
    tally special(name), t(name);
    for (const B& b : special_bounds<T>()) {
      points(s, b, 2, true, px_);
      extra(b, px_);
      unary_case(special, b, op, ref, dom);
    }
    for (std::size_t i = 0; i < cases; ++i) {
      const B b = gen(s);
      points(s, b, 2, true, px_);
      extra(b, px_);
      unary_case(t, b, op, ref, dom);
    }
    finish(special, t);
    return t;
  }

  template <class Gen, class Op, class Ref>
  tally unary(const std::string& name, Gen gen, Op op, Ref ref) {
    return unary(
        name, gen, op, ref, [](T) { return true; }, [](const B&, std::vector<T>&) {});
  }

  template <class Gen, class Op, class Ref, class Dom>
  tally binary(const std::string& name, Gen gen, Op op, Ref ref, Dom dom) {
    sampler<T> s(seed_for(name, sizeof(T)));
    tally special(name), t(name);
    const auto specials = special_bounds<T>();
    for (const B& bx : specials)
      for (const B& by : specials) {
        points(s, bx, 1, false, px_);
        points(s, by, 1, false, py_);
        binary_case(special, bx, by, op, ref, dom);
      }
    for (std::size_t i = 0; i < cases; ++i) {
      const B bx = gen(s), by = gen(s);
      points(s, bx, 1, false, px_);
      points(s, by, 1, false, py_);
      binary_case(t, bx, by, op, ref, dom);
    }
    finish(special, t);
    return t;
  }

  /// op(interval, number): x + c, c + x and the like.
  template <class Gen, class Op, class Ref, class Dom>
  tally scalar(const std::string& name, Gen gen, Op op, Ref ref, Dom dom) {
    sampler<T> s(seed_for(name, sizeof(T)));
    tally special(name), t(name);
    for (const B& b : special_bounds<T>())
      for (const T c : special_scalars<T>(false)) {
        points(s, b, 2, true, px_);
        scalar_case(special, b, c, op, ref, dom);
      }
    for (std::size_t i = 0; i < cases; ++i) {
      const B b = gen(s);
      const T c = s.value(sampler<T>::e_min, sampler<T>::e_max);
      points(s, b, 2, true, px_);
      scalar_case(t, b, c, op, ref, dom);
    }
    finish(special, t);
    return t;
  }

private:
  std::vector<T> px_, py_;

  static bool inside(const IO& r, W v) { return W(r.lower()) <= v && v <= W(r.upper()); }
  static bool inside(const IN& r, W v) { return W(r.lower()) <= v && v <= W(r.upper()); }
  static std::string show(const B& b) {
    return b.empty ? std::string("[empty]") : "[" + str(b.lo) + ", " + str(b.hi) + "]";
  }

  /// Finite points of b: the ends (infinite ends replaced by +-max), their
  /// neighbours, uniform and near-end interior points, and zero.
  static void points(sampler<T>& s, const B& b, int interior, bool neighbours,
                     std::vector<T>& out) {
    out.clear();
    if (b.empty) return;
    const T lo = std::max(b.lo, -max_v<T>), hi = std::min(b.hi, max_v<T>);
    if (!(lo <= hi)) return;
    out.push_back(lo);
    if (hi != lo) out.push_back(hi);
    if (lo < hi && neighbours) {
      out.push_back(std::nextafter(lo, hi));
      out.push_back(std::nextafter(hi, lo));
    }
    const W span = W(hi) - W(lo);
    for (int i = 0; i < interior && lo < hi; ++i) {
      out.push_back(std::clamp(static_cast<T>(W(lo) + span * W(s.unit())), lo, hi));
      const W d = span * std::ldexp(W(1), -s.uniform_int(1, 2 * sampler<T>::digits));
      out.push_back(std::clamp(static_cast<T>(s.coin() ? W(lo) + d : W(hi) - d), lo, hi));
    }
    if (lo <= 0 && 0 <= hi) out.push_back(T(0));
  }

  /// describe() names the arguments; called only on failure, so the hot
  /// loop builds no strings.
  template <class R, class Describe>
  void check_nan(tally& t, const R& r, Describe describe, const char* policy) {
    if (has_nan_bound(r)) {
      t.note("NaN bound: " + describe() + " = " + str(r) + policy);
      ++t.nan;
    }
  }

  template <class Op, class Ref, class Dom>
  void unary_case(tally& t, const B& b, Op op, Ref ref, Dom dom) {
    const IO ro = op(make<IO>(b));
    const IN rn = op(make<IN>(b));
    const auto describe = [&] { return t.op + show(b); };
    check_nan(t, ro, describe, "");
    check_nan(t, rn, describe, " (none)");
    bool bad_out = false, bad_none = false;
    for (const T x : px_) {
      if (!dom(x)) continue;
      const W v = ref(W(x));
      if (!inside(ro, v)) {
        if (!bad_out)
          t.note(describe() + " = " + str(ro) + " misses f(" + str(x) + ") = " + str(v));
        bad_out = true;
      }
      bad_none = bad_none || !inside(rn, v);
    }
    ++t.cases;
    t.outward += bad_out;
    t.none += bad_none;
  }

  template <class Op, class Ref, class Dom>
  void binary_case(tally& t, const B& bx, const B& by, Op op, Ref ref, Dom dom) {
    const IO ro = op(make<IO>(bx), make<IO>(by));
    const IN rn = op(make<IN>(bx), make<IN>(by));
    const auto describe = [&] { return show(bx) + ' ' + t.op + ' ' + show(by); };
    check_nan(t, ro, describe, "");
    check_nan(t, rn, describe, " (none)");
    bool bad_out = false, bad_none = false;
    for (const T x : px_)
      for (const T y : py_) {
        if (!dom(x, y)) continue;
        const W v = ref(W(x), W(y));
        if (!inside(ro, v)) {
          if (!bad_out)
            t.note(describe() + " = " + str(ro) + " misses " + str(x) + ' ' + t.op + ' ' + str(y) +
                   " = " + str(v));
          bad_out = true;
        }
        bad_none = bad_none || !inside(rn, v);
      }
    ++t.cases;
    t.outward += bad_out;
    t.none += bad_none;
  }

  template <class Op, class Ref, class Dom>
  void scalar_case(tally& t, const B& b, T c, Op op, Ref ref, Dom dom) {
    const IO ro = op(make<IO>(b), c);
    const IN rn = op(make<IN>(b), c);
    const auto describe = [&] { return t.op + " x = " + show(b) + ", c = " + str(c); };
    check_nan(t, ro, describe, "");
    check_nan(t, rn, describe, " (none)");
    bool bad_out = false, bad_none = false;
    for (const T x : px_) {
      if (!dom(x, c)) continue;
      const W v = ref(W(x), W(c));
      if (!inside(ro, v)) {
        if (!bad_out)
          t.note(describe() + ": " + str(ro) + " misses " + str(v) + " at x = " + str(x));
        bad_out = true;
      }
      bad_none = bad_none || !inside(rn, v);
    }
    ++t.cases;
    t.outward += bad_out;
    t.none += bad_none;
  }

  static void finish(const tally& special, const tally& t) {
    std::cout << "none-policy violations: " << type_name<T>() << ' ' << t.op << ' ' << t.none
              << " / " << t.cases << '\n';
    INFO(type_name<T>() << ' ' << t.op << ", special intervals:\n" << special.examples);
    REQUIRE(special.nan == 0);
    REQUIRE(special.outward == 0);
    INFO(type_name<T>() << ' ' << t.op << ", random intervals:\n" << t.examples);
    REQUIRE(t.nan == 0);
    REQUIRE(t.outward == 0);
  }
};

/// x^n in the wider type by repeated squaring.
template <class W>
W ipow(W x, int n) {
  unsigned m = n < 0 ? 0u - unsigned(n) : unsigned(n);
  W r = 1;
  for (W b = x; m != 0; m >>= 1, b *= b)
    if (m & 1) r *= b;
  return n < 0 ? W(1) / r : r;
}

template <class T>
using wide_t = typename wide<T>::type;

} // namespace

TEMPLATE_TEST_CASE("the random intervals span every magnitude class", "[interval][random]", float,
                   double) {
  using T = TestType;
  sampler<T> s(seed_for("classes", sizeof(T)));
  constexpr int n = 100'000;
  int subnormal = 0, huge = 0, tiny = 0, straddle = 0, point = 0, narrow = 0, finite = 0;
  for (int i = 0; i < n; ++i) {
    const bounds<T> b = s.interval();
    const auto is_sub = [](T v) { return std::fpclassify(v) == FP_SUBNORMAL; };
    subnormal += is_sub(b.lo) || is_sub(b.hi);
    huge += std::max(std::abs(b.lo), std::abs(b.hi)) > std::ldexp(T(1), sampler<T>::e_max - 64);
    tiny +=
        b.lo != 0 && std::abs(b.lo) < std::ldexp(T(1), std::numeric_limits<T>::min_exponent + 64);
    straddle += b.lo < 0 && 0 < b.hi;
    point += b.lo == b.hi;
    narrow += b.lo < b.hi && b.hi - b.lo <= std::abs(b.lo) * T(0x1p-10);
    finite += std::isfinite(b.lo) && std::isfinite(b.hi) && b.lo <= b.hi;
  }
  CHECK(finite == n);
  CHECK(subnormal > n / 100);
  CHECK(huge > n / 100);
  CHECK(tiny > n / 100);
  CHECK(straddle > n / 5);
  CHECK(point > n / 20);
  CHECK(narrow > n / 10);
}

TEMPLATE_TEST_CASE("random containment: + - * / of two intervals", "[interval][random]", float,
                   double) {
  using T = TestType;
  using W = wide_t<T>;
  containment<T> h;
  const auto gen = [](sampler<T>& s) { return s.interval(); };
  const auto any = [](T, T) { return true; };
  const bool wider = containment<T>::reference_is_wider;

  const tally add = h.binary(
      "add", gen, [](const auto& x, const auto& y) { return x + y; },
      [](W x, W y) { return x + y; }, any);
  const tally sub = h.binary(
      "sub", gen, [](const auto& x, const auto& y) { return x - y; },
      [](W x, W y) { return x - y; }, any);
  const tally mul = h.binary(
      "mul", gen, [](const auto& x, const auto& y) { return x * y; },
      [](W x, W y) { return x * y; }, any);
  const tally div = h.binary(
      "div", gen, [](const auto& x, const auto& y) { return x / y; },
      [](W x, W y) { return x / y; }, [](T, T y) { return y != 0; });
  // Without outward rounding the enclosures really do miss exact results.
  if (wider) {
    CHECK(add.none > 0);
    CHECK(sub.none > 0);
    CHECK(mul.none > 0);
    CHECK(div.none > 0);
  }
}

TEMPLATE_TEST_CASE("random containment: + - * / with a number on either side", "[interval][random]",
                   float, double) {
  using T = TestType;
  using W = wide_t<T>;
  containment<T> h;
  const auto gen = [](sampler<T>& s) { return s.interval(); };
  const auto any = [](T, T) { return true; };
  const bool wider = containment<T>::reference_is_wider;
  std::vector<tally> ts;

  ts.push_back(h.scalar(
      "add x+c", gen, [](const auto& x, T c) { return x + c; }, [](W x, W c) { return x + c; },
      any));
  ts.push_back(h.scalar(
      "add c+x", gen, [](const auto& x, T c) { return c + x; }, [](W x, W c) { return c + x; },
      any));
  ts.push_back(h.scalar(
      "sub x-c", gen, [](const auto& x, T c) { return x - c; }, [](W x, W c) { return x - c; },
      any));
  ts.push_back(h.scalar(
      "sub c-x", gen, [](const auto& x, T c) { return c - x; }, [](W x, W c) { return c - x; },
      any));
  ts.push_back(h.scalar(
      "mul x*c", gen, [](const auto& x, T c) { return x * c; }, [](W x, W c) { return x * c; },
      any));
  ts.push_back(h.scalar(
      "mul c*x", gen, [](const auto& x, T c) { return c * x; }, [](W x, W c) { return c * x; },
      any));
  ts.push_back(h.scalar(
      "div x/c", gen, [](const auto& x, T c) { return x / c; }, [](W x, W c) { return x / c; },
      [](T, T c) { return c != 0; }));
  ts.push_back(h.scalar(
      "div c/x", gen, [](const auto& x, T c) { return c / x; }, [](W x, W c) { return c / x; },
      [](T x, T) { return x != 0; }));
  if (wider)
    for (const tally& t : ts) {
      INFO(t.op);
      CHECK(t.none > 0);
    }
}

TEMPLATE_TEST_CASE("random containment: -x, sqr, pow", "[interval][random]", float, double) {
  using T = TestType;
  using W = wide_t<T>;
  containment<T> h;
  const bool wider = containment<T>::reference_is_wider;
  const auto gen = [](sampler<T>& s) { return s.interval(); };

  const tally neg = h.unary(
      "neg", gen, [](const auto& x) { return -x; }, [](W x) { return -x; });
  CHECK(neg.none == 0); // exact: no rounding to get wrong

  const tally sq = h.unary(
      "sqr", gen, [](const auto& x) { return sqr(x); }, [](W x) { return x * x; });
  if (wider) CHECK(sq.none > 0);

  for (int n = -5; n <= 8; ++n) {
    const int m = n < 0 ? -n : n;
    // Half the arguments over the whole range, half where x^n neither
    // overflows nor underflows by far.
    const auto pgen = [m](sampler<T>& s) {
      if (m < 2 || s.coin()) return s.interval();
      return s.interval(sampler<T>::e_min / m - 2, sampler<T>::e_max / m + 2);
    };
    const tally t = h.unary(
        "pow " + std::to_string(n), pgen, [n](const auto& x) { return pow(x, n); },
        [n](W x) { return ipow(x, n); }, [n](T x) { return n >= 0 || x != 0; },
        [](const bounds<T>&, std::vector<T>&) {});
    if (n == 0 || n == 1) {
      CHECK(t.none == 0);
    } else if (wider) {
      INFO("pow " << n);
      CHECK(t.none > 0);
    }
  }
}

TEMPLATE_TEST_CASE("random containment: sqrt, exp, log, sin, cos", "[interval][random]", float,
                   double) {
  using T = TestType;
  using W = wide_t<T>;
  containment<T> h;
  const bool wider = containment<T>::reference_is_wider;
  const auto no_extra = [](const bounds<T>&, std::vector<T>&) {};

  // Three quarters of the arguments inside the domain, the rest partly or
  // wholly negative, to exercise the clipping.
  const auto nonnegative = [](sampler<T>& s) {
    bounds<T> b = s.interval();
    if (s.bits() % 4 != 0) {
      const T lo = std::abs(b.lo), hi = std::abs(b.hi);
      b = {std::min(lo, hi), std::max(lo, hi)};
    }
    return b;
  };
  const tally sq = h.unary(
      "sqrt", nonnegative, [](const auto& x) { return sqrt(x); }, [](W x) { return std::sqrt(x); },
      [](T x) { return x >= 0; }, no_extra);
  const tally lg = h.unary(
      "log", nonnegative, [](const auto& x) { return log(x); }, [](W x) { return std::log(x); },
      [](T x) { return x > 0; }, no_extra);

  // exp: half over the whole range, half where it neither overflows nor
  // underflows (|x| < 2^10 for double, 2^7 for float).
  const auto egen = [](sampler<T>& s) {
    return s.coin() ? s.interval() : s.interval(-24, sizeof(T) == 4 ? 7 : 10);
  };
  const tally ex = h.unary(
      "exp", egen, [](const auto& x) { return exp(x); }, [](W x) { return std::exp(x); });

  // sin, cos: mostly moderate arguments (the code gives [-1, 1] beyond 1e9),
  // and the points nearest every multiple of pi/2 inside the argument.
  const auto tgen = [](sampler<T>& s) {
    return s.bits() % 4 == 0 ? s.interval() : s.interval(-24, 32);
  };
  const auto extrema = [](const bounds<T>& b, std::vector<T>& pts) {
    if (b.empty || !(b.hi - b.lo < 16) || !(std::abs(b.lo) < 0x1p40) || !(std::abs(b.hi) < 0x1p40))
      return;
    const W half_pi = std::numbers::pi_v<W> / 2;
    for (W k = std::ceil(W(b.lo) / half_pi) - 1; k <= std::floor(W(b.hi) / half_pi) + 1; ++k) {
      const T v = static_cast<T>(k * half_pi);
      for (const T p : {v, std::nextafter(v, -inf<T>), std::nextafter(v, inf<T>)})
        if (b.lo <= p && p <= b.hi) pts.push_back(p);
    }
  };
  const auto any = [](T) { return true; };
  const tally sn = h.unary(
      "sin", tgen, [](const auto& x) { return sin(x); }, [](W x) { return std::sin(x); }, any,
      extrema);
  const tally cs = h.unary(
      "cos", tgen, [](const auto& x) { return cos(x); }, [](W x) { return std::cos(x); }, any,
      extrema);
  if (wider) {
    CHECK(sq.none > 0);
    CHECK(lg.none > 0);
    CHECK(ex.none > 0);
    CHECK(sn.none > 0);
    CHECK(cs.none > 0);
  }
}

TEMPLATE_TEST_CASE("random containment: abs, min, max", "[interval][random]", float, double) {
  using T = TestType;
  using W = wide_t<T>;
  containment<T> h;
  const auto gen = [](sampler<T>& s) { return s.interval(); };
  const auto any = [](T, T) { return true; };
  const tally a = h.unary(
      "abs", gen, [](const auto& x) { return abs(x); }, [](W x) { return std::abs(x); });
  const tally mn = h.binary(
      "min", gen, [](const auto& x, const auto& y) { return min(x, y); },
      [](W x, W y) { return std::min(x, y); }, any);
  const tally mx = h.binary(
      "max", gen, [](const auto& x, const auto& y) { return max(x, y); },
      [](W x, W y) { return std::max(x, y); }, any);
  // Exact operations: the none policy is just as good here.
  CHECK(a.none == 0);
  CHECK(mn.none == 0);
  CHECK(mx.none == 0);
}

TEMPLATE_TEST_CASE("random measures, set operations and comparisons", "[interval][random]", float,
                   double) {
  using T = TestType;
  using W = wide_t<T>;
  using I = interval<T>;
  sampler<T> s(seed_for("measures", sizeof(T)));
  constexpr int n = 100'000;
  int failures = 0;
  std::string first;
  I x, y;
  const auto fail = [&](const char* what) {
    if (failures++ == 0) first = std::string(what) + ' ' + str(x) + ", " + str(y);
  };
  for (int i = 0; i < n; ++i) {
    const bounds<T> bx = s.interval();
    x = I(bx.lo, bx.hi);
    // y: unrelated, overlapping, touching, or equal to x.
    bounds<T> by = s.interval();
    switch (s.bits() % 4) {
    case 0:
      by = {bx.hi, std::max(bx.hi, by.hi)};
      break;
    case 1:
      by = {std::min(bx.lo, by.lo), std::max(bx.lo, std::min(bx.hi, by.hi))};
      break;
    case 2:
      if (s.coin()) by = bx;
      break;
    default:
      break;
    }
    y = I(by.lo, by.hi);

    const T m = mid(x), r = rad(x), w = width(x);
    if (!contains(x, m)) fail("mid");
    if (!(W(m) - W(r) <= W(x.lower()) && W(x.upper()) <= W(m) + W(r))) fail("rad");
    if (!(W(w) >= W(x.upper()) - W(x.lower()))) fail("width");
    if (!(r <= w)) fail("rad <= width");
    if (!(w <= steps_up(static_cast<T>(W(x.upper()) - W(x.lower())), 2))) fail("width tight");

    const I h = hull(x, y), c = intersect(x, y);
    if (!contains(h, x) || !contains(h, y) || !(h.lower() == std::min(x.lower(), y.lower())))
      fail("hull");
    const bool overlap = std::max(x.lower(), y.lower()) <= std::min(x.upper(), y.upper());
    if (overlap == c.is_empty() || !contains(x, c) || !contains(y, c)) fail("intersect");

    // certainly: every pair of ends; possibly: some pair. The ends are the
    // extremes, so that is every and some pair of members.
    const T xs[] = {x.lower(), x.upper()}, ys[] = {y.lower(), y.upper()};
    bool all_lt = true, all_le = true, any_lt = false, any_le = false, all_eq = true;
    for (const T a : xs)
      for (const T b : ys) {
        all_lt = all_lt && a < b;
        all_le = all_le && a <= b;
        any_lt = any_lt || a < b;
        any_le = any_le || a <= b;
        all_eq = all_eq && a == b;
      }
    if (certainly_lt(x, y) != all_lt || certainly_le(x, y) != all_le) fail("certainly");
    if (possibly_lt(x, y) != any_lt || possibly_le(x, y) != any_le) fail("possibly");
    if (certainly_gt(y, x) != all_lt || certainly_ge(y, x) != all_le) fail("certainly_g");
    if (possibly_gt(y, x) != any_lt || possibly_ge(y, x) != any_le) fail("possibly_g");
    if (certainly_eq(x, y) != all_eq || possibly_ne(x, y) == all_eq) fail("eq");
    if (possibly_eq(x, y) != overlap || certainly_ne(x, y) == overlap) fail("ne");
  }
  INFO(first);
  REQUIRE(failures == 0);
}

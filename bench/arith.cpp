// bench/arith.cpp: the cost of one inclusion evaluation, rangecast against
// Boost.Interval, side by side in one run of one binary.
//
// Workloads: the Mitchell, Torus and expanded Double torus surfaces (the
// catalog's call operators, surfaces.hpp) on a ray segment x,y,z = E + t*v
// through the middle of each surface's view, t an interval around the ray's
// first hit: the evaluation a ray caster's root finder repeats millions of
// times. Every variant runs the same generic code. The summary gives the
// median time, the ratio to the matching Boost mode (or to outward IA), and
// the range each variant computed; then the cost of a normal at a hit, by
// three directional duals or one dual with three partials; then the same
// surfaces parsed at run time (expression.hpp): the tape interpreter against
// the compiled call operator, per number type; and the same tapes run once
// on a packet of N points or segments (packet.hpp), per lane.
// Limits: one segment, so every branch is perfectly predicted (as for coherent
// rays); iterations are independent, so an out-of-order CPU overlaps them (this
// is throughput, not latency); it times evaluation, not root finding (that is
// bench/tables).
#include <benchmark/benchmark.h>
#include <boost/numeric/interval.hpp>
#include <boost/version.hpp>

#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/packet.hpp>
#include <rangecast/reduced_affine.hpp>
#include <rangecast/surfaces.hpp>

#include <array>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <unistd.h>

#include "machine.hpp"

// ---- Boost.Interval in the shared API ----

namespace boost::numeric {
/// The shared API's x^2 (Boost calls it square), found by ADL. Boost's own
/// pow(x, int) already has the shared signature; a second one would be ambiguous.
template <class T, class P>
interval<T, P> sqr(const interval<T, P>& x) {
  return square(x);
}
} // namespace boost::numeric

namespace {

namespace bi = boost::numeric::interval_lib;
/// Boost's default: switches the FPU to upward rounding and back in every operation.
using boost_protected = boost::numeric::interval<double>;
/// Boost's documented fast mode: the same arithmetic without the switches, valid
/// only while a boost_protected::traits_type::rounding object holds the mode.
using boost_fast = bi::unprotect<boost_protected>::type;
/// No rounding control, as rounding::none, checking for empty operands as
/// rangecast does (the documented exact policy with the basic checking)...
using boost_exact = boost::numeric::interval<
    double, bi::policies<bi::rounded_arith_exact<double>, bi::checking_base<double>>>;
/// ...and with the default checking, which checks nothing at all: the cost of the checks.
using boost_exact_strict =
    bi::change_rounding<boost_protected,
                        bi::save_state_nothing<bi::rounded_arith_exact<double>>>::type;

// ---- the workloads: Table 1 surfaces on a ray, one generic code for every type ----

/// A ray through the middle of a surface's own view, and a segment of it
/// around its first hit: the evaluation a ray caster's root finder repeats
/// millions of times.
struct ray_segment {
  const char* surface;
  std::array<double, 3> eye;
  std::array<double, 3> dir; // unit length
  double t_lo, t_hi;
  double hit; // the first hit, by sampling and bisection on doubles
};

/// h at E + t*v, for a point t (double) or a segment t (an interval type).
template <class Surface, class Number>
Number h_at(const Surface& h, const ray_segment& s, const Number& t) {
  const auto at = [&](int i) { return t * s.dir[i] + s.eye[i]; };
  return h(at(0), at(1), at(2));
}

template <class Surface>
ray_segment make_ray(const Surface& h) {
  const rangecast::scene view = h.view();
  const glm::dvec3 d = glm::normalize(view.view.target - view.view.eye);
  ray_segment s{Surface::name.data(),
                {view.view.eye.x, view.view.eye.y, view.view.eye.z},
                {d.x, d.y, d.z},
                0,
                0,
                0};
  const auto span = rangecast::clip(view.bounds, view.view.eye, d);
  const double a = span ? span->first : 0, b = span ? span->second : 1;
  // The first sign change on a fine grid, refined by bisection.
  double lo = a, hi = b;
  const int steps = 4096;
  for (int k = 1; k <= steps; ++k) {
    const double t = a + (b - a) * k / steps;
    if ((h_at(h, s, t) > 0) != (h_at(h, s, a) > 0)) {
      lo = a + (b - a) * (k - 1) / steps, hi = t;
      break;
    }
  }
  const bool lo_positive = h_at(h, s, lo) > 0;
  for (int i = 0; i < 60; ++i) {
    const double m = (lo + hi) / 2;
    ((h_at(h, s, m) > 0) == lo_positive ? lo : hi) = m;
  }
  s.hit = lo;
  // The segment's width scales with the box: 0.5 for Mitchell's.
  const double half = view.bounds.diagonal() / 28;
  s.t_lo = s.hit - half;
  s.t_hi = s.hit + half;
  return s;
}

/// t = [lo, hi] as a Number: an interval from its bounds; an affine form on
/// a fresh symbol, a reduced one on its symbol 0 (the ray parameter's).
template <class Number>
Number segment(double lo, double hi) {
  if constexpr (rangecast::reduced_affine_number<Number>) {
    const rangecast::interval<double> t(lo, hi);
    return Number(mid(t), rad(t), 0);
  } else if constexpr (requires { typename Number::interval_type; }) {
    return Number(typename Number::interval_type(lo, hi));
  } else {
    return Number(lo, hi);
  }
}

// ---- one benchmark per (surface, number type) ----

/// What a number type needs alive around an evaluation; nothing for most.
struct no_guard {};

template <class Surface, class Number, class Guard>
void bench_eval(benchmark::State& state) {
  const Surface h;
  ray_segment s = make_ray(h);
  for (auto _ : state) {
    // Boost fast mode: the rounding mode is saved, set and restored once per evaluation.
    [[maybe_unused]] const Guard guard;
    // s "may have changed" (after the guard): nothing is folded or hoisted out of the loop.
    benchmark::DoNotOptimize(s);
    Number r = h_at(h, s, segment<Number>(s.t_lo, s.t_hi));
    benchmark::DoNotOptimize(r);
  }
}

/// The range one evaluation computes, exactly as in the loop above: the ray is
/// made before the guard (in round-to-nearest) and opaque after it, else GCC
/// folds Boost's operations at compile time, in round-to-nearest.
template <class Surface, class Number, class Guard>
std::pair<double, double> range_of() {
  const Surface h;
  ray_segment s = make_ray(h);
  [[maybe_unused]] const Guard guard;
  benchmark::DoNotOptimize(s);
  const Number r = h_at(h, s, segment<Number>(s.t_lo, s.t_hi));
  if constexpr (requires { to_interval(r); }) {
    const auto i = to_interval(r);
    return {i.lower(), i.upper()};
  } else {
    return {r.lower(), r.upper()};
  }
}

struct variant {
  std::string name;     // surface/variant
  std::string baseline; // the variant whose time the ratio divides by, or ""
  void (*run)(benchmark::State&);
  std::pair<double, double> (*range)();
};

template <class Surface, class Number, class Guard = no_guard>
variant make_variant(const char* name, const char* baseline = "") {
  const std::string prefix = std::string(Surface::name) + "/";
  return {prefix + name, *baseline ? prefix + baseline : std::string(),
          bench_eval<Surface, Number, Guard>, range_of<Surface, Number, Guard>};
}

namespace rc = rangecast;

/// One line per number type, for one surface. The targets: each rangecast
/// policy no slower than its Boost counterpart (ratio <= 1), reduced AA at
/// most twice outward IA.
template <class Surface>
std::vector<variant> variants_of() {
  return {
      make_variant<Surface, rc::interval<double, rc::rounding::outward>>("rangecast/outward",
                                                                         "boost/fast"),
      make_variant<Surface, rc::interval<double, rc::rounding::none>>("rangecast/none",
                                                                      "boost/exact"),
      make_variant<Surface, boost_fast, boost_protected::traits_type::rounding>("boost/fast"),
      make_variant<Surface, boost_exact>("boost/exact"),
      make_variant<Surface, boost_exact_strict>("boost/exact-strict"),
      // Affine arithmetic: reduced (its own type; and the general one with one
      // symbol, as it was before that type), and full for these functions
      // (they make up to 16 symbols), each against outward intervals.
      make_variant<Surface, rc::reduced_affine<double>>("rangecast/reduced", "rangecast/outward"),
      make_variant<Surface, rc::affine<double, 1>>("rangecast/affine1", "rangecast/outward"),
      make_variant<Surface, rc::affine<double, 16>>("rangecast/affine16", "rangecast/outward"),
      make_variant<Surface, rc::affine<double, 16, rc::rounding::none>>("rangecast/affine16-none",
                                                                        "rangecast/none"),
  };
}

// ---- the normal at a hit: three directional duals, or one with three partials ----

template <std::size_t N>
void bench_normal(benchmark::State& state) {
  const rc::surfaces::mitchell h;
  const ray_segment s = make_ray(h);
  std::array<double, 3> p{};
  for (int i = 0; i < 3; ++i)
    p[size_t(i)] = s.eye[size_t(i)] + s.hit * s.dir[size_t(i)];
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    std::array<double, 3> g;
    if constexpr (N == 1) {
      using d = rc::dual<double>;
      g = {h(d::variable(p[0]), d(p[1]), d(p[2])).derivative(),
           h(d(p[0]), d::variable(p[1]), d(p[2])).derivative(),
           h(d(p[0]), d(p[1]), d::variable(p[2])).derivative()};
    } else {
      using d = rc::dual<double, 3>;
      const d f = h(d::variable(p[0], 0), d::variable(p[1], 1), d::variable(p[2], 2));
      g = {f.partial(0), f.partial(1), f.partial(2)};
    }
    benchmark::DoNotOptimize(g);
  }
}

// ---- tapes against compiled equations (expression.hpp) ----
// Mitchell's ray segment for all; each equation's tape (parse) beside its compiled call
// operator, which computes exactly what the tape computes (surfaces.hpp), so
// the ratio is the cost of interpreting. Targets: 1.5 on interval and reduced
// AA, 2 on double (where a compiled operation is a single instruction, cheaper
// than any dispatch).

/// The Chmutov octic T8(x) + T8(y) + T8(z) = 0, T8 = 128t^8 - 256t^6 + 160t^4
/// - 32t^2 + 1 the Chebyshev polynomial: 38 operations, no two alike.
struct chmutov {
  static constexpr std::string_view equation =
      "128x^8 - 256x^6 + 160x^4 - 32x^2 + 1 + 128y^8 - 256y^6 + 160y^4 - 32y^2 + 1 + "
      "128z^8 - 256z^6 + 160z^4 - 32z^2 + 1";
  template <class X>
  X operator()(const X& x, const X& y, const X& z) const {
    using rangecast::pow;
    using rangecast::sqr;
    const X x8 = pow(x, 8), x6 = pow(x, 6), x4 = pow(x, 4), x2 = sqr(x);
    const X y8 = pow(y, 8), y6 = pow(y, 6), y4 = pow(y, 4), y2 = sqr(y);
    const X z8 = pow(z, 8), z6 = pow(z, 6), z4 = pow(z, 4), z2 = sqr(z);
    return 128.0 * x8 - 256.0 * x6 + 160.0 * x4 - 32.0 * x2 + 1.0 + 128.0 * y8 - 256.0 * y6 +
           160.0 * y4 - 32.0 * y2 + 1.0 + 128.0 * z8 - 256.0 * z6 + 160.0 * z4 - 32.0 * z2 + 1.0;
  }
};

/// h on the segment's t (an interval or a form), or at its midpoint (a double).
template <class Number, class H>
Number h_along(const ray_segment& s, const H& h) {
  if constexpr (std::floating_point<Number>)
    return h_at(h, s, (s.t_lo + s.t_hi) / 2);
  else
    return h_at(h, s, segment<Number>(s.t_lo, s.t_hi));
}

/// The segment every tape row runs on.
const ray_segment& tape_segment() {
  static const ray_segment s = make_ray(rangecast::surfaces::mitchell{});
  return s;
}

/// The surface's equation, parsed once.
template <class Surface>
const rangecast::expression& tape_of() {
  static const rangecast::expression tape = rangecast::parse(Surface::equation);
  return tape;
}

template <class Number, class Surface, bool Tape>
Number tape_or_compiled(const ray_segment& s) {
  if constexpr (Tape)
    return h_along<Number>(s, tape_of<Surface>());
  else
    return h_along<Number>(s, Surface{});
}

template <class Number, class Surface, bool Tape>
void bench_tape(benchmark::State& state) {
  ray_segment s = tape_segment();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    Number r = tape_or_compiled<Number, Surface, Tape>(s);
    benchmark::DoNotOptimize(r);
  }
}

/// One result as its range (a double as a point), to show both compute the same.
template <class Number>
std::pair<double, double> range_of_result(const Number& r) {
  if constexpr (std::floating_point<Number>) {
    return {r, r};
  } else {
    const auto i = to_interval(r);
    return {i.lower(), i.upper()};
  }
}

template <class Number, class Surface>
bool tape_same() {
  return range_of_result(tape_or_compiled<Number, Surface, false>(tape_segment())) ==
         range_of_result(tape_or_compiled<Number, Surface, true>(tape_segment()));
}

// ---- batched: the tape run once on a packet of N lanes (packet.hpp) ----
// Lane k runs what a row above runs, on a segment of its own: the tape
// segment's width, the centres spread evenly over its middle half (a double:
// each centre), so that the N lanes are N different evaluations. Targets,
// per lane against the compiled equation at one point: 2 on double, 1.3 on
// interval and reduced AA.

/// Lane k of N: the tape segment shifted by its offset (a double: its centre).
template <class Number>
Number lane_t(const ray_segment& s, std::size_t k, std::size_t n) {
  const double offset = n == 1 ? 0.0 : (s.t_hi - s.t_lo) / 2 * (double(k) / double(n - 1) - 0.5);
  if constexpr (std::floating_point<Number>)
    return (s.t_lo + s.t_hi) / 2 + offset;
  else
    return segment<Number>(s.t_lo + offset, s.t_hi + offset);
}

template <class Number, std::size_t N>
rangecast::packet<Number, N> lanes_t(const ray_segment& s) {
  rangecast::packet<Number, N> t;
  for (std::size_t k = 0; k < N; ++k)
    t[k] = lane_t<Number>(s, k, N);
  return t;
}

template <class Number, std::size_t N, class Surface>
void bench_batch(benchmark::State& state) {
  ray_segment s = tape_segment();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    auto r = h_at(tape_of<Surface>(), s, lanes_t<Number, N>(s));
    benchmark::DoNotOptimize(r);
  }
}

/// Every lane of the batched tape is the compiled equation on that lane's own
/// segment, bit for bit (the same range; a double, the same value).
template <class Number, std::size_t N, class Surface>
bool batch_same() {
  const ray_segment& s = tape_segment();
  const rangecast::packet<Number, N> r = h_at(tape_of<Surface>(), s, lanes_t<Number, N>(s));
  for (std::size_t k = 0; k < N; ++k)
    if (range_of_result(r[k]) != range_of_result(h_at(Surface{}, s, lane_t<Number>(s, k, N))))
      return false;
  return true;
}

struct tape_row {
  std::string compiled, tape; // benchmark names
  const char* surface;
  const char* number;
  std::size_t lanes; // 1: the tape on one number; else on a packet, timed per lane
  std::size_t operations;
  double target;
  void (*run_compiled)(benchmark::State&);
  void (*run_tape)(benchmark::State&);
  bool (*same)();
};

template <class Number, class Surface>
tape_row make_tape_row(const char* surface, const char* number, double target) {
  const std::string name = std::string(surface) + "/" + number;
  return {"compiled/" + name,
          "tape/" + name,
          surface,
          number,
          1,
          tape_of<Surface>().operations(),
          target,
          bench_tape<Number, Surface, false>,
          bench_tape<Number, Surface, true>,
          tape_same<Number, Surface>};
}

/// The batched row beside a row's compiled equation.
template <class Number, std::size_t N, class Surface>
tape_row make_batch_row(const char* surface, const char* number, double target) {
  const std::string name = std::string(surface) + "/" + number;
  return {"compiled/" + name,
          "tape/" + name + "/x" + std::to_string(N),
          surface,
          number,
          N,
          tape_of<Surface>().operations(),
          target,
          bench_tape<Number, Surface, false>,
          bench_batch<Number, N, Surface>,
          batch_same<Number, N, Surface>};
}

template <class Surface>
void add_tape_rows(std::vector<tape_row>& rows, const char* surface) {
  using rangecast::interval, rangecast::reduced_affine;
  rows.push_back(make_tape_row<interval<double>, Surface>(surface, "interval", 1.5));
  rows.push_back(make_batch_row<interval<double>, 8, Surface>(surface, "interval", 1.3));
  rows.push_back(make_tape_row<reduced_affine<double>, Surface>(surface, "reduced", 1.5));
  rows.push_back(make_batch_row<reduced_affine<double>, 8, Surface>(surface, "reduced", 1.3));
  rows.push_back(make_tape_row<double, Surface>(surface, "double", 2.0));
  rows.push_back(make_batch_row<double, 16, Surface>(surface, "double", 2.0));
}

const std::vector<tape_row>& tape_rows() {
  static const std::vector<tape_row> rows = [] {
    std::vector<tape_row> r;
    add_tape_rows<rangecast::surfaces::mitchell>(r, "mitchell");
    add_tape_rows<rangecast::surfaces::torus>(r, "torus");
    add_tape_rows<chmutov>(r, "chmutov");
    return r;
  }();
  return rows;
}

// ---- output ----

/// The usual console output; also keeps each benchmark's median and
/// coefficient of variation over the repetitions (CPU time: less disturbed by
/// other processes on a shared machine). Without repetitions, the one run.
class summary_reporter : public benchmark::ConsoleReporter {
public:
  // Colour only on a terminal, so that a redirected run is plain text.
  summary_reporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Defaults : OO_Tabular) {}
  std::map<std::string, double> median_ns, cv;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const std::string& name = run.run_name.function_name;
      if (run.aggregate_name == "median" || (run.aggregate_name.empty() && !median_ns.count(name)))
        median_ns[name] = run.GetAdjustedCPUTime();
      if (run.aggregate_name == "cv") cv[name] = run.cpu_accumulated_time; // a fraction
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

void print_header() {
  std::printf("bench/arith: one inclusion evaluation of a Table 1 surface on a ray segment\n");
  bench::print_machine(1);
  std::printf("against:  Boost.Interval %s\n", BOOST_LIB_VERSION);
  const auto ray = [](const auto& h) {
    const ray_segment s = make_ray(h);
    std::printf("ray:      %-18s E = (%g, %g, %g), v = (%.6f, %.6f, %.6f), t in [%.6f, %.6f]"
                " around the first hit t = %.6f\n",
                s.surface, s.eye[0], s.eye[1], s.eye[2], s.dir[0], s.dir[1], s.dir[2], s.t_lo,
                s.t_hi, s.hit);
  };
  ray(rc::surfaces::mitchell{});
  ray(rc::surfaces::torus{});
  ray(rc::surfaces::double_torus_plus{});
  std::printf("\n");
}

void print_summary(const summary_reporter& rep, const std::vector<variant>& variants) {
  std::printf("\n%-36s %9s %6s  %-30s %5s   %-42s %s\n", "variant", "median ns", "cv", "ratio to",
              "ratio", "range [lo, hi]", "width");
  for (const variant& v : variants) {
    if (!rep.median_ns.count(v.name)) continue; // filtered out
    const double t = rep.median_ns.at(v.name);
    const auto [lo, hi] = v.range();
    char cv[16] = "-", ratio[16] = "-";
    if (rep.cv.count(v.name)) std::snprintf(cv, sizeof cv, "%.1f%%", 100 * rep.cv.at(v.name));
    if (!v.baseline.empty() && rep.median_ns.count(v.baseline))
      std::snprintf(ratio, sizeof ratio, "%.2f", t / rep.median_ns.at(v.baseline));
    std::printf("%-36s %9.2f %6s  %-30s %5s   [%.17g, %.17g] %.16g\n", v.name.c_str(), t, cv,
                v.baseline.c_str(), ratio, lo, hi, hi - lo);
  }
  const char* duals = "normal/3-duals";
  for (const char* name : {duals, "normal/gradient"}) {
    if (!rep.median_ns.count(name)) continue;
    const bool gradient = name != duals;
    char cv[16] = "-", ratio[16] = "-";
    if (rep.cv.count(name)) std::snprintf(cv, sizeof cv, "%.1f%%", 100 * rep.cv.at(name));
    if (gradient && rep.median_ns.count(duals))
      std::snprintf(ratio, sizeof ratio, "%.2f", rep.median_ns.at(name) / rep.median_ns.at(duals));
    std::printf("%-36s %9.2f %6s  %-30s %5s\n", name, rep.median_ns.at(name), cv,
                gradient ? duals : "", ratio);
  }
}

void print_tape_summary(const summary_reporter& rep) {
  bool header = false;
  for (const tape_row& row : tape_rows()) {
    if (!rep.median_ns.count(row.compiled) || !rep.median_ns.count(row.tape)) continue;
    if (!header) {
      std::printf(
          "\ntapes: each equation parsed (expression.hpp) beside its compiled call operator, "
          "on the segment above (a double: at its midpoint); lanes > 1: the tape run once on a "
          "packet of that many segments or points (packet.hpp), tape ns per lane\n");
      std::printf("%-9s %-9s %5s %4s %12s %6s %9s %6s %6s %6s %4s  %s\n", "equation", "number",
                  "lanes", "ops", "compiled ns", "cv", "tape ns", "cv", "ratio", "target", "met",
                  "same result");
      header = true;
    }
    const double compiled = rep.median_ns.at(row.compiled),
                 tape = rep.median_ns.at(row.tape) / double(row.lanes);
    const auto cv = [&](const std::string& name) {
      char text[16] = "-";
      if (rep.cv.count(name)) std::snprintf(text, sizeof text, "%.1f%%", 100 * rep.cv.at(name));
      return std::string(text);
    };
    const double ratio = tape / compiled;
    std::printf("%-9s %-9s %5zu %4zu %12.2f %6s %9.2f %6s %6.2f %6.1f %4s  %s\n", row.surface,
                row.number, row.lanes, row.operations, compiled, cv(row.compiled).c_str(), tape,
                cv(row.tape).c_str(), ratio, row.target, ratio <= row.target ? "yes" : "no",
                row.same() ? "yes" : "no");
  }
}

} // namespace

int main(int argc, char** argv) {
  // Defaults first, so that the same flags given on the command line win.
  std::vector<char*> args{argv[0]};
  std::string reps = "--benchmark_repetitions=9",
              aggregates = "--benchmark_report_aggregates_only=true";
  args.push_back(reps.data());
  args.push_back(aggregates.data());
  args.insert(args.end(), argv + 1, argv + argc);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  print_header();
  std::vector<variant> variants;
  for (auto&& list : {variants_of<rc::surfaces::mitchell>(), variants_of<rc::surfaces::torus>(),
                      variants_of<rc::surfaces::double_torus_plus>()})
    variants.insert(variants.end(), list.begin(), list.end());
  for (const variant& v : variants)
    benchmark::RegisterBenchmark(v.name.c_str(), v.run);
  benchmark::RegisterBenchmark("normal/3-duals", bench_normal<1>);
  benchmark::RegisterBenchmark("normal/gradient", bench_normal<3>);
  // Each tape beside its compiled equation, so that both see the same machine state.
  // A batched row follows its number's row, and shares its compiled equation.
  for (const tape_row& row : tape_rows()) {
    if (row.lanes == 1) benchmark::RegisterBenchmark(row.compiled.c_str(), row.run_compiled);
    benchmark::RegisterBenchmark(row.tape.c_str(), row.run_tape);
  }
  summary_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_summary(reporter, variants);
  print_tape_summary(reporter);
  benchmark::Shutdown();
}

// bench/stability/methods.hpp: the methods the stability study compares,
// five of ours and four point methods (bench/baselines.hpp), and how each
// runs on a case's problem.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>

#include <rangecast/raycast.hpp>

#include "../baselines.hpp"
#include "../measure.hpp"
#include "cases.hpp"

namespace stability {

using bench::config;

inline const std::array<config, 5> our_methods = {{
    {"IA pure", arithmetic::ia, root_method::pure, false},
    {"AA pure", arithmetic::aa, root_method::pure, true},
    {"AA' pure", arithmetic::aa, root_method::pure, false},
    {"RAA Brent", arithmetic::raa, root_method::hybrid_brent, true},
    {"RAA Newton", arithmetic::raa, root_method::hybrid_newton, true},
}};

/// The two of ours the prose and the pictures single out.
constexpr std::size_t ia_pure = 0, aa_pure = 1;

enum class baseline_kind { march, newton, bisection };

struct baseline_method {
  const char* label;
  const char* slug; ///< for file names
  baseline_kind kind;
  int steps; ///< march only
};

inline constexpr std::array<baseline_method, 4> baseline_methods = {{
    {"march+bisect 64", "march64", baseline_kind::march, 64},
    {"march+bisect 256", "march256", baseline_kind::march, 256},
    {"Newton", "newton", baseline_kind::newton, 0},
    {"bisection", "bisection", baseline_kind::bisection, 0},
}};

/// Positions in baseline_methods that the prose singles out.
constexpr std::size_t coarse_march = 0, newton = 2, bisection = 3;

/// Our configuration m on problem p, under rounding R: p's tolerance and
/// budget, m's method and narrowing.
template <rounding_policy R = rounding::outward, class P>
first_root_result<double> run_ours(const config& m, const P& p) {
  root_options o = p.options();
  o.method = m.method;
  o.narrowing = m.narrowing;
  return with_arithmetic<R>(m.arith, [&](auto number) {
    return first_root<typename decltype(number)::type>(p.f(), p.a, p.b, o);
  });
}

/// A point method on f over [a, b].
template <class F>
bench::baselines::result run_baseline(const baseline_method& m, const F& f, double a, double b,
                                      double tolerance) {
  namespace bl = bench::baselines;
  switch (m.kind) {
  case baseline_kind::march:
    return bl::march_bisect(f, a, b, m.steps, tolerance);
  case baseline_kind::newton:
    return bl::newton(f, a, b, tolerance);
  case baseline_kind::bisection:
    return bl::bisection(f, a, b, tolerance);
  }
  throw std::logic_error("unknown baseline");
}

/// render<X> for the number type X that m names under rounding R, of the two
/// the study renders whole (IA and AA): only their ray casters are compiled.
template <rounding_policy R, class H>
frame render_as(const config& m, const H& h, const scene& s, const render_options& o) {
  switch (m.arith) {
  case arithmetic::ia:
    return render<number_type_t<arithmetic::ia, R>>(h, s, m.applied_to(o));
  case arithmetic::aa:
    return render<number_type_t<arithmetic::aa, R>>(h, s, m.applied_to(o));
  case arithmetic::raa:
    break;
  }
  throw std::logic_error("the stability study renders whole images with IA and AA only");
}

} // namespace stability

// tests/stability_support.hpp: what the stability tests share: every
// search and every render configuration of a case's problems and views, the
// checks every frame must pass, and small helpers for the assertions. The
// cases themselves are bench/stability/cases.hpp, shared with the report.
#pragma once

#include "catch.hpp"

#include "stability/cases.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace rctest {

using namespace rangecast;

template <class X>
struct type_tag {
  using type = X;
};

inline constexpr root_method methods[] = {root_method::pure, root_method::hybrid_bisection,
                                          root_method::hybrid_brent, root_method::hybrid_newton};

/// Calls run(type_tag<X>{}, options) for IA, AA and reduced AA, every method
/// and, for the affine types, narrowing on and off (AA and AA'), with p's
/// tolerance and budget.
template <class Run>
void for_each_search(const stability::problem& p, Run&& run) {
  INFO(p.statement);
  const auto with = [&](auto tag, const char* arith) {
    using X = typename decltype(tag)::type;
    for (const root_method m : methods)
      for (const bool narrowing : {true, false}) {
        if (!affine_form<X> && !narrowing) continue;
        root_options o = p.options();
        o.method = m;
        o.narrowing = narrowing;
        INFO(arith << (narrowing ? "" : "'") << ' ' << to_string(m) << ", tolerance "
                   << o.tolerance);
        run(tag, o);
      }
  };
  with(type_tag<interval<double>>{}, "ia");
  with(type_tag<affine<double, 16>>{}, "aa");
  with(type_tag<reduced_affine<double>>{}, "raa");
}

/// The same for render(): every arithmetic, method and narrowing on top of
/// base; run renders with the rounding it needs, so that only those ray
/// casters are compiled.
template <class Run>
void for_each_render(const render_options& base, Run&& run) {
  for (const arithmetic a : {arithmetic::ia, arithmetic::aa, arithmetic::raa})
    for (const root_method m : methods)
      for (const bool narrowing : {true, false}) {
        if (a == arithmetic::ia && !narrowing) continue;
        render_options o = base;
        o.arith = a;
        o.method = m;
        o.narrowing = narrowing;
        INFO(to_string(a) << (narrowing ? "" : "'") << ' ' << to_string(m));
        run(o);
      }
}

/// Options for a view: its size, two threads, the defaults otherwise.
inline render_options options_for(const stability::view& v) {
  render_options o;
  o.width = o.height = v.size;
  o.threads = 2;
  return o;
}

inline bool holds(const interval<double>& e, double v, double slack = 0) {
  return e.lower() - slack <= v && v <= e.upper() + slack;
}

inline double ulp(double v) { return std::nextafter(std::abs(v), INFINITY) - std::abs(v); }

inline std::string show(const root_estimate<double>& r) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "t = %.17g, enclosure [%.17g, %.17g], %s%s", r.t,
                r.enclosure.lower(), r.enclosure.upper(), to_string(r.status),
                r.unique ? ", unique" : "");
  return buffer;
}

inline bool is_finite(const glm::vec3& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

/// What every frame must satisfy: colours finite and in [0, 1] (a singular
/// normal falls back, never to NaN), finite depth exactly on hits, the flag
/// only on hits, totals that add up, no pixel out of budget (unless allowed).
inline void check_frame(const frame& f, bool budget_allowed = false) {
  std::size_t bad_color = 0, bad_depth = 0, bad_flag = 0, flagged = 0, budget = 0;
  for (std::size_t k = 0; k < f.color.size(); ++k) {
    const glm::vec3 c = f.color[k];
    if (!is_finite(c) || glm::any(glm::lessThan(c, glm::vec3(0))) ||
        glm::any(glm::greaterThan(c, glm::vec3(1))))
      ++bad_color;
    const bool hit = f.status[k] != pixel_status::miss;
    if (hit != std::isfinite(f.depth[k])) ++bad_depth;
    if (f.singular[k] && !hit) ++bad_flag;
    flagged += f.singular[k];
    budget += f.status[k] == pixel_status::budget;
  }
  CHECK(bad_color == 0);
  CHECK(bad_depth == 0);
  CHECK(bad_flag == 0);
  if (!budget_allowed) CHECK(budget == 0);
  CHECK(f.totals.singular_normals == flagged);
}

/// Whether case C names file (__FILE__ of its TEST_CASE) as its test's:
/// the doc links each row there.
template <class C>
bool asserted_here(std::string_view file) {
  return file.ends_with(std::string("/") + C::test_file);
}

} // namespace rctest

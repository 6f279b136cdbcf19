// bench/stability: where root finders fail, ours and the point methods they
// replace (issue 7). Each stability case is a 1-D problem f(t) on [a, b]
// with its known roots (or none); every method runs on it and its outcome
// is judged against them. Then every Table 1 surface is rendered with
// root-status pictures, cost heatmaps near a silhouette and the pixels where
// point methods miss. Writes <out>/stability.md, <out>/stability.csv and
// <out>/stability/*.png; every number in the doc comes from this run, and
// every sentence saying what a method did is chosen by what it did.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "baselines.hpp"
#include "images.hpp"
#include "machine.hpp"
#include "measure.hpp"

using namespace rangecast;
namespace fs = std::filesystem;
namespace oiio = OIIO;

namespace {

// ---- formatting ----

/// printf into a string, for text with several numbers (one: bench::format).
__attribute__((format(printf, 1, 2))) std::string strf(const char* format, ...) {
  va_list args;
  va_start(args, format);
  char buffer[1024];
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

/// A number for prose: enough digits to tell neighbours apart, no more.
std::string num(double x) { return std::isnan(x) ? "NaN" : bench::format("%.9g", x); }

/// A share as a percentage of a whole, "0%" for an empty whole.
std::string percent(std::size_t part, std::size_t whole, const char* spec = "%.1f%%") {
  return whole ? bench::format(spec, 100.0 * double(part) / double(whole)) : "0%";
}

/// A markdown table column: its label, and whether it holds numbers
/// (aligned right).
struct column {
  std::string label;
  bool numeric = false;
};

/// A markdown table's head row and separator row.
std::string table_head(const std::vector<column>& columns) {
  std::string head = "|", rule = "|";
  for (const column& c : columns) {
    head += ' ' + c.label + " |";
    rule += c.numeric ? "---:|" : "---|";
  }
  return head + '\n' + rule + '\n';
}

/// "a, b and c".
std::string listing(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t k = 0; k < items.size(); ++k)
    s += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  return s;
}

/// A claim about what happened, made only when it did: otherwise the
/// sentence that says what did.
std::string claim(bool happened, const std::string& said, const std::string& otherwise) {
  return happened ? said : otherwise;
}

// ---- the methods ----

using bench::config;

const std::array<config, 5> our_methods = {{
    {"IA pure", arithmetic::ia, root_method::pure, false},
    {"AA pure", arithmetic::aa, root_method::pure, true},
    {"AA' pure", arithmetic::aa, root_method::pure, false},
    {"RAA Brent", arithmetic::raa, root_method::hybrid_brent, true},
    {"RAA Newton", arithmetic::raa, root_method::hybrid_newton, true},
}};

/// The two of ours the prose and the pictures single out.
constexpr std::size_t ia_pure = 0, aa_pure = 1;

/// A configuration's search on one ray: the root_options path of config.
root_options search_options(const config& m, double tolerance) {
  root_options o;
  o.tolerance = tolerance;
  o.method = m.method;
  o.narrowing = m.narrowing;
  return o;
}

enum class baseline_kind { march, newton, bisection };

struct baseline_method {
  const char* label;
  const char* slug; ///< for file names
  baseline_kind kind;
  int steps; ///< march only
};

const std::array<baseline_method, 4> baseline_methods = {{
    {"march+bisect 64", "march64", baseline_kind::march, 64},
    {"march+bisect 256", "march256", baseline_kind::march, 256},
    {"Newton", "newton", baseline_kind::newton, 0},
    {"bisection", "bisection", baseline_kind::bisection, 0},
}};

/// Positions in baseline_methods that the prose singles out.
constexpr std::size_t coarse_march = 0, newton = 2, bisection = 3;

template <rounding_policy R = rounding::outward, class F>
first_root_result<double> run_ours(const config& m, F& f, double a, double b, double tolerance) {
  const root_options o = search_options(m, tolerance);
  switch (m.arith) {
  case arithmetic::ia:
    return first_root<interval<double, R>>(f, a, b, o);
  case arithmetic::aa:
    return first_root<affine<double, 16, R>>(f, a, b, o);
  case arithmetic::raa:
    return first_root<affine<double, 1, R>>(f, a, b, o);
  }
  throw std::logic_error("unknown arithmetic");
}

template <class F>
bench::baselines::result run_baseline(const baseline_method& m, F& f, double a, double b,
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

/// f(t) = h(origin + t dir), generic like h.
template <class H>
auto along(H h, glm::dvec3 origin, glm::dvec3 dir) {
  return [=](const auto& t) {
    return h(origin.x + t * dir.x, origin.y + t * dir.y, origin.z + t * dir.z);
  };
}

// ---- outcomes ----

enum class outcome { found, no_root, wrong_root, missed, false_hit, unverified, budget, error };

const char* to_string(outcome o) {
  switch (o) {
  case outcome::found:
    return "found";
  case outcome::no_root:
    return "no root";
  case outcome::wrong_root:
    return "wrong root";
  case outcome::missed:
    return "missed";
  case outcome::false_hit:
    return "false hit";
  case outcome::unverified:
    return "unverified";
  case outcome::budget:
    return "budget";
  case outcome::error:
    return "error";
  }
  return "?";
}

/// Outcomes that are wrong answers for one of ours: the study's alarms.
bool alarming(outcome o) {
  return o == outcome::wrong_root || o == outcome::missed || o == outcome::false_hit ||
         o == outcome::error;
}

/// A 1-D problem with its known answer.
struct problem {
  std::string id;
  std::string statement; ///< markdown: f and the domain
  double a, b, tolerance;
  /// Where f vanishes in [a, b], ascending: points, or a segment where f
  /// vanishes throughout. Empty: there is no root.
  std::vector<interval<double>> zeros;

  std::optional<double> first_root() const {
    return zeros.empty() ? std::nullopt : std::optional<double>(zeros.front().lower());
  }
};

/// Units in the last place a reported root may be off where the tolerance
/// is finer than that.
constexpr int found_ulps = 8;

double ulp(double x) {
  x = std::abs(x);
  return std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
}

/// How close to zero k of p a reported t must be to count as it: the
/// tolerance, or found_ulps ulps where that is wider, but less than halfway to
/// a neighbouring zero, so that one root is never taken for the next.
double slack(const problem& p, std::size_t k) {
  const interval<double>& z = p.zeros[k];
  double s = std::max(p.tolerance, found_ulps * std::max(ulp(z.lower()), ulp(z.upper())));
  if (k > 0) s = std::min(s, (z.lower() - p.zeros[k - 1].upper()) / 2);
  if (k + 1 < p.zeros.size()) s = std::min(s, (p.zeros[k + 1].lower() - z.upper()) / 2);
  return s;
}

/// The zero of p that t is, within its slack; nullopt when t is no root.
std::optional<std::size_t> zero_at(const problem& p, double t) {
  for (std::size_t k = 0; k < p.zeros.size(); ++k) {
    const double off = std::max({p.zeros[k].lower() - t, t - p.zeros[k].upper(), 0.0});
    if (off <= slack(p, k)) return k;
  }
  return std::nullopt;
}

/// Whether an enclosure holds the first root, give or take found_ulps ulps.
bool holds_first_root(const problem& p, const interval<double>& e) {
  const std::optional<double> first = p.first_root();
  if (!first) return false;
  const double give = found_ulps * ulp(*first);
  return e.lower() - give <= *first && *first <= e.upper() + give;
}

/// A point method's root, judged by the known zero nearest to t: within the
/// tolerance (or found_ulps ulps) of it, t is that root, the first or a
/// later one (the first skipped); farther from every zero it is no root.
outcome judge_point(const problem& p, double t) {
  if (std::isnan(t)) return outcome::error;
  std::optional<std::size_t> nearest;
  double nearest_off = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.zeros.size(); ++k) {
    const double off = std::max({p.zeros[k].lower() - t, t - p.zeros[k].upper(), 0.0});
    if (off < nearest_off) nearest = k, nearest_off = off;
  }
  if (!nearest) return outcome::false_hit;
  const interval<double>& z = p.zeros[*nearest];
  const double reach = std::max(p.tolerance, found_ulps * std::max(ulp(z.lower()), ulp(z.upper())));
  if (nearest_off > reach) return outcome::false_hit;
  return *nearest == 0 ? outcome::found : outcome::wrong_root;
}

/// One of our roots, judged. An enclosure that holds the first root answers
/// to within its width whatever its status; one that does not, with t past
/// the first root, skipped it. A budget enclosure is everything not yet
/// excluded, so a first root outside it was excluded: lost.
outcome judge_ours(const problem& p, const root_estimate<double>& r) {
  if (std::isnan(r.t)) return outcome::error;
  const std::optional<double> first = p.first_root();
  const bool holds = holds_first_root(p, r.enclosure);
  if (r.status == root_status::budget) return !first || holds ? outcome::budget : outcome::missed;
  const std::optional<std::size_t> zero = zero_at(p, r.t);
  const bool at_first = holds || (zero && *zero == 0);
  if (first && !at_first && r.t > *first + slack(p, 0))
    return zero ? outcome::wrong_root : outcome::false_hit;
  if (r.status != root_status::verified) return outcome::unverified;
  return at_first ? outcome::found : outcome::false_hit;
}

outcome judge_nothing(const problem& p) {
  return p.first_root() ? outcome::missed : outcome::no_root;
}

/// One method on one problem.
struct attempt {
  std::string method;
  outcome result;
  std::optional<double> t;
  std::size_t evaluations;           ///< calls of f on any number type
  std::string note;                  ///< ours: the root's status and enclosure
  std::optional<root_status> status; ///< ours, when it reported a root
};

template <rounding_policy R = rounding::outward, class F>
attempt attempt_ours(const config& m, const problem& p, F& f) {
  attempt at{m.label, outcome::error, std::nullopt, 0, {}, std::nullopt};
  try {
    const auto r = run_ours<R>(m, f, p.a, p.b, p.tolerance);
    at.evaluations = r.stats.inclusion_evaluations() + r.stats.point_evaluations;
    if (!r.root) {
      at.result = judge_nothing(p);
      return at;
    }
    at.t = r.root->t;
    at.status = r.root->status;
    at.note = strf("%s in [%s, %s]", to_string(r.root->status),
                   num(r.root->enclosure.lower()).c_str(), num(r.root->enclosure.upper()).c_str());
    at.result = judge_ours(p, *r.root);
  } catch (const std::exception& e) {
    at.note = e.what();
  }
  return at;
}

template <class F>
attempt attempt_baseline(const baseline_method& m, const problem& p, F& f) {
  namespace bl = bench::baselines;
  const bl::result r = run_baseline(m, f, p.a, p.b, p.tolerance);
  attempt at{m.label, outcome::error, std::nullopt, r.evaluations, {}, std::nullopt};
  switch (r.end) {
  case bl::ending::root:
    at.t = r.t;
    at.result = judge_point(p, r.t);
    break;
  case bl::ending::none:
    at.result = judge_nothing(p);
    break;
  case bl::ending::budget:
    at.result = outcome::budget;
    break;
  case bl::ending::error:
    at.result = outcome::error;
    break;
  }
  return at;
}

/// A case: its problem, every method's attempt, and why ours did what it did.
struct case_row {
  problem p;
  std::vector<attempt> attempts; ///< ours, then the baselines, in table order
  std::string why;

  const attempt& ours(std::size_t k) const { return attempts[k]; }
  const attempt& point(std::size_t k) const { return attempts[our_methods.size() + k]; }
};

template <class F>
case_row run_case(problem p, F f) {
  case_row row{std::move(p), {}, {}};
  for (const config& m : our_methods)
    row.attempts.push_back(attempt_ours(m, row.p, f));
  for (const baseline_method& m : baseline_methods)
    row.attempts.push_back(attempt_baseline(m, row.p, f));
  return row;
}

/// "unverified at t = 3 (tolerance in [...], 48 evaluations)", for prose.
std::string told(const attempt& a) {
  std::string s = to_string(a.result);
  if (a.t) s += " at t = " + num(*a.t);
  s += " (";
  if (!a.note.empty()) s += a.note + ", ";
  return s + strf("%zu evaluations)", a.evaluations);
}

/// "AA pure: found at t = ...", for prose.
std::string said(const attempt& a) { return a.method + ": " + told(a); }

/// Whether pred holds for every one of ours on r.
template <class P>
bool all_ours(const case_row& r, P pred) {
  return std::all_of(r.attempts.begin(), r.attempts.begin() + our_methods.size(), pred);
}

bool all_ours(const case_row& r, outcome o) {
  return all_ours(r, [o](const attempt& a) { return a.result == o; });
}

/// Whether none of ours proved a root on r.
bool none_of_ours_proves(const case_row& r) {
  return all_ours(r, [](const attempt& a) { return a.status != root_status::verified; });
}

/// The point methods of r for which pred holds.
template <class P>
std::vector<std::string> points_where(const case_row& r, P pred) {
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < baseline_methods.size(); ++k)
    if (pred(k, r.point(k))) labels.push_back(r.point(k).method);
  return labels;
}

/// The outcomes of attempts [first, last), grouped: "found by IA pure, AA
/// pure; unverified by AA' pure", or "found by all 5".
std::string summary(const case_row& r, std::size_t first, std::size_t last) {
  std::vector<std::pair<outcome, std::vector<std::string>>> groups;
  for (std::size_t k = first; k < last; ++k) {
    const attempt& a = r.attempts[k];
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto& x) { return x.first == a.result; });
    if (g == groups.end()) {
      groups.push_back({a.result, {}});
      g = groups.end() - 1;
    }
    g->second.push_back(a.method);
  }
  if (groups.size() == 1) return strf("%s by all %zu", to_string(groups[0].first), last - first);
  std::string s;
  for (const auto& [o, methods] : groups) {
    if (!s.empty()) s += "; ";
    s += std::string(to_string(o)) + " by ";
    for (std::size_t k = 0; k < methods.size(); ++k)
      s += (k ? ", " : "") + methods[k];
  }
  return s;
}

std::string ours_summary(const case_row& r) { return summary(r, 0, our_methods.size()); }

/// The point methods' outcomes, as a closing sentence.
std::string points_said(const case_row& r) {
  return " Point methods: " + summary(r, our_methods.size(), r.attempts.size()) + ".";
}

/// The march step on p's domain, for every march baseline: "0.0938 with 64
/// steps and 0.0234 with 256".
std::string march_steps(const problem& p) {
  std::vector<std::string> steps;
  for (const baseline_method& m : baseline_methods)
    if (m.kind == baseline_kind::march)
      steps.push_back(bench::format("%.3g", (p.b - p.a) / m.steps) + " with " +
                      std::to_string(m.steps) + (steps.empty() ? " steps" : ""));
  return listing(steps);
}

/// The narrowest march step on p's domain.
double finest_march_step(const problem& p) {
  double finest = std::numeric_limits<double>::infinity();
  for (const baseline_method& m : baseline_methods)
    if (m.kind == baseline_kind::march) finest = std::min(finest, (p.b - p.a) / m.steps);
  return finest;
}

/// |grad h| at p, by dual numbers.
template <class H>
double gradient_length(const H& h, const glm::dvec3& p) {
  using d = dual<double>;
  return glm::length(glm::dvec3(h(d::variable(p.x), d(p.y), d(p.z)).derivative(),
                                h(d(p.x), d::variable(p.y), d(p.z)).derivative(),
                                h(d(p.x), d(p.y), d::variable(p.z)).derivative()));
}

// ---- the cases ----

std::vector<case_row> run_cases() {
  std::vector<case_row> rows;
  const double tol = 1e-6;

  { // A ray touching the unit sphere at t = 3. In doubles f is ((t - 3)^2 + 1) - 1,
    // which rounds to 0 wherever (t - 3)^2 is below half an ulp of 1.
    const glm::dvec3 o(-3, 1, 0), d(1, 0, 0);
    case_row r = run_case({"tangent-sphere",
                           "the ray (-3, 1, 0) + t (1, 0, 0) touches the unit sphere at t = 3: "
                           "f = (t - 3)^2, a double root with no sign change, on [0, 5]",
                           0,
                           5,
                           tol,
                           {3.0}},
                          along(surfaces::sphere{}, o, d));
    r.why = "Every piece around t = 3 keeps 0 in its inclusion, but f does not change sign" +
            claim(none_of_ours_proves(r), ", so no end-point test can prove a root: ours reports ",
                  ", yet ours reports ") +
            ours_summary(r) + " (" + said(r.ours(aa_pure)) + ")" +
            claim(all_ours(r, outcome::unverified),
                  ", which says exactly what is known: a root or a near miss within the "
                  "tolerance.",
                  ".") +
            points_said(r);
    rows.push_back(std::move(r));
  }

  { // A ray passing delta outside the sphere, oblique so no arithmetic is exact.
    const double delta = 1e-10;
    const glm::dvec3 d(0.6, 0.8, 0), n(-0.8, 0.6, 0);
    const glm::dvec3 o = (1 + delta) * n - 3.0 * d;
    case_row r = run_case({"near-miss",
                           strf("an oblique ray passes %g outside the unit sphere at t = 3 "
                                "(closest f = %.3g): no root on [0, 5]",
                                delta, (1 + delta) * (1 + delta) - 1),
                           0,
                           5,
                           tol,
                           {}},
                          along(surfaces::sphere{}, o, d));
    const attempt &ia = r.ours(ia_pure), &aa = r.ours(aa_pure);
    r.why = "IA's inclusion of the piece at the closest point overestimates by about its width" +
            claim(ia.result == outcome::unverified,
                  ", so it cannot exclude the pieces narrower than the tolerance there",
                  ", which here did not keep " + ia.method + " from deciding") +
            "; AA's error is quadratic in the width, so it can exclude the whole ray once pieces "
            "are about sqrt(" +
            num(delta) + ") wide" +
            claim(aa.result == outcome::no_root, ", and does", ", yet " + aa.method + " did not") +
            ". Ours: " + ours_summary(r) + ". " + said(ia) + "; " + said(aa) + "." +
            claim(std::any_of(r.attempts.begin(), r.attempts.begin() + our_methods.size(),
                              [](const attempt& a) { return a.result == outcome::unverified; }),
                  " An unverified report is the honest answer for a gap below the tolerance, "
                  "not a false hit.",
                  "") +
            points_said(r);
    rows.push_back(std::move(r));
  }

  { // A thin spherical shell, hit radially: in at 2 - delta and 2, out at 4 and 4 + delta.
    const double delta = 1e-7;
    const glm::dvec3 u(0.48, 0.6, 0.64);
    const auto shell = [delta](const auto& x, const auto& y, const auto& z) {
      const auto r2 = sqr(x) + sqr(y) + sqr(z);
      return (r2 - 1.0) * (r2 - (1 + delta) * (1 + delta));
    };
    case_row r = run_case({"close-roots",
                           strf("a radial ray from distance 3 through the shell h = (r^2 - 1)(r^2 "
                                "- (1 + %g)^2): roots at t = 2 - %g and t = 2 going in, 4 and 4 + "
                                "%g going out, on [0, 5]",
                                delta, delta, delta),
                           0,
                           5,
                           tol,
                           {2.0 - delta, 2.0, 4.0, 4.0 + delta}},
                          along(shell, 3.0 * u, -u));
    const attempt& ia = r.ours(ia_pure);
    r.why =
        "Both roots fit in one piece at the tolerance, and f has the same sign at its ends, "
        "so that piece can be proven to hold a root only if a split falls between the "
        "roots. One of our roots counts as the first only within " +
        num(slack(r.p, 0)) +
        " of it (half the gap) or when its enclosure holds it; a point method's t counts as "
        "the root nearest to it. Ours: " +
        ours_summary(r) + " (" + said(ia) + ")." +
        (ia.t ? " " + ia.method + "'s t is " + num(std::abs(*ia.t - (2 - delta))) +
                    " from the first root."
              : std::string()) +
        points_said(r) +
        (r.point(newton).t ? " Newton's t is " + num(std::abs(*r.point(newton).t - (2 - delta))) +
                                 " from the first root."
                           : std::string());
    rows.push_back(std::move(r));
  }

  { // Edge-on through the double torus just below its top: thin slivers at |x| near 1.
    const double z0 = 0.495, s = std::sqrt(0.25 - z0 * z0);
    // On y = 0, h = 0 where 4x^2(1 - x^2) = +-s: x^2 = (1 +- sqrt(1 -+ s)) / 2.
    const double outer = std::sqrt((1 + std::sqrt(1 + s)) / 2),
                 inner = std::sqrt((1 + std::sqrt(1 - s)) / 2),
                 centre = std::sqrt((1 - std::sqrt(1 - s)) / 2);
    const glm::dvec3 o(-3, 0, z0), d(1, 0, 0);
    case_row r = run_case(
        {"double-torus-edge-on",
         strf("the double torus seen edge-on: the ray (-3, 0, %g) + t (1, 0, 0) crosses a sliver "
              "%.3g wide at x = %.6f first, then the body near x = 0, on [0, 6]",
              z0, outer - inner, -outer),
         0,
         6,
         tol,
         {3 - outer, 3 - inner, 3 - centre, 3 + centre, 3 + inner, 3 + outer}},
        along(surfaces::double_torus{}, o, d));
    r.why = "Interval bisection visits pieces from near to far and discards a piece only when "
            "its inclusion excludes 0, so" +
            claim(all_ours(r, outcome::found), " the sliver is found before the body behind it",
                  " the sliver should be found before the body behind it, but it is not by all "
                  "of ours") +
            ", however thin (march steps are " + march_steps(r.p) + "): " + ours_summary(r) + " (" +
            said(r.ours(aa_pure)) + ")." + points_said(r) + " " + said(r.point(coarse_march)) + ".";
    rows.push_back(std::move(r));
  }

  { // Steiner: a ray crossing the z axis above the body, where h = 0.49 x^2.
    const glm::dvec3 o(-2, 0, 0.7), d(1, 0, 0);
    const surfaces::steiner steiner;
    case_row r = run_case({"steiner-singular",
                           "the ray (-2, 0, 0.7) + t (1, 0, 0) crosses the z axis, which lies in "
                           "Steiner's zero set, at t = 2: h = 0.49 x^2 there, a double root "
                           "with zero gradient, on [0, 5]",
                           0,
                           5,
                           tol,
                           {2.0}},
                          along(steiner, o, d));
    const attempt& aa = r.ours(aa_pure);
    const glm::dvec3 crossing = o + 2.0 * d;
    const bool singular = !surface_normal(steiner, crossing);
    const double reported_gradient = aa.t ? gradient_length(steiner, o + *aa.t * d) : 0.0;
    // A ray along the x axis lies in the zero set over all of its box span.
    const glm::dvec3 axis_o(-2, 0, 0);
    const auto span = clip(steiner.view().bounds, axis_o, d);
    auto f_axis = along(steiner, axis_o, d);
    const problem axis{"steiner-axis", "",  span->first,
                       span->second,   tol, {interval<double>(span->first, span->second)}};
    const attempt on_axis = attempt_ours(our_methods[aa_pure], axis, f_axis);
    const bool near_end = on_axis.t && std::abs(*on_axis.t - axis.a) <= slack(axis, 0);
    r.why =
        "The axis is a curve, not a surface: the ray only touches the zero set, so as for "
        "the tangent ray" +
        claim(none_of_ours_proves(r), " no sign change can prove the hit: ",
              " no sign change should prove the hit, yet: ") +
        ours_summary(r) + " (" + said(aa) + "). The gradient " +
        (singular ? "vanishes on the axis (surface_normal gives none there)"
                  : "does not vanish on the axis") +
        " and has length " + num(reported_gradient) + " at " + aa.method +
        "'s t, so such hits are shaded with a fallback or near-arbitrary normal. A ray along "
        "the x axis lies in the zero set on its whole box span [" +
        num(axis.a) + ", " + num(axis.b) + "]: " + on_axis.method + " reports " + told(on_axis) +
        claim(near_end, ", the near end: the axis stubs the paper shows.", ", not the near end.") +
        points_said(r);
    rows.push_back(std::move(r));
  }

  { // A horizontal ray through the Drop's thin tip, just below the cusp.
    const double z0 = 0.99;
    const long double u = 1.0L - z0; // exact: Sterbenz
    const double half_chord = double(std::sqrt((1 + (long double)z0) * u * u * u) / 2);
    const glm::dvec3 o(-1, 0, z0), d(1, 0, 0);
    case_row r = run_case({"drop-cusp",
                           strf("a horizontal ray at z = %g, %g below the Drop's cusp at z = 1, "
                                "crosses its tip, %.3g wide, at t = %.9f, on [0, 1.9]",
                                z0, double(u), 2 * half_chord, 1 - half_chord),
                           0,
                           1.9,
                           tol,
                           {1 - half_chord, 1 + half_chord}},
                          along(surfaces::drop{}, o, d));
    r.why = "The tip is " +
            claim(2 * half_chord < finest_march_step(r.p), "narrower than", "no narrower than") +
            " a march step (" + march_steps(r.p) +
            "), but an inclusion covers every point of its piece, so the tip cannot fall "
            "between samples" +
            claim(all_ours(r, outcome::found), "; the sign change across it is proven: ",
                  "; still, not all of ours prove the sign change across it: ") +
            ours_summary(r) + " (" + said(r.ours(aa_pure)) + ")." + points_said(r);
    rows.push_back(std::move(r));
  }

  { // Drop+ (expanded) near the cusp: terms of size 1 cancel to values near 1e-18.
    const double eps = 1e-9, tight = 1e-9;
    const glm::dvec3 o(eps, 0, 2), d(0, 0, -1);
    // The factored Drop along the ray: (2 - u) u^3 = 4 eps^2 with u = t - 1,
    // one root near the cusp and one near u = 2, by Newton in long double.
    const auto solve = [eps](long double u) {
      for (int k = 0; k < 20; ++k)
        u -= ((2 - u) * u * u * u - 4.0L * eps * eps) / (6 * u * u - 4 * u * u * u);
      return u;
    };
    const long double u = solve(std::cbrt(2.0L * eps * eps));
    const double root = double(1 + u), far_root = double(1 + solve(2.0L));
    auto f = along(surfaces::drop_plus{}, o, d);
    case_row r = run_case({"cancellation",
                           strf("Drop+ (the expanded Drop) along the ray (%g, 0, 2) + t (0, 0, -1) "
                                "by its cusp: first root at t = 1 + %.4g, where the terms of "
                                "size 1 cancel to %.2g, the other at t = %.9g, on [0, 4]",
                                eps, double(u), 4 * eps * eps, far_root),
                           0,
                           4,
                           tight,
                           {root, far_root}},
                          f);
    const attempt ia_none = attempt_ours<rounding::none>(our_methods[ia_pure], r.p, f);
    const attempt aa_none = attempt_ours<rounding::none>(our_methods[aa_pure], r.p, f);
    const attempt &ia = r.ours(ia_pure), &aa = r.ours(aa_pure);
    const bool undecided = none_of_ours_proves(r) && all_ours(r, [](const attempt& a) {
                             return a.result != outcome::no_root && a.result != outcome::missed;
                           });
    const std::string ia_why =
        ia.result == outcome::budget && ia.t
            ? " IA's overestimation grows with a piece's width while f shrinks like (1 - z)^3 "
              "towards the cusp, so IA can exclude only ever narrower pieces, and its budget "
              "runs out " +
                  num(root - *ia.t) + " before the root."
            : "";
    const std::vector<std::string> noise_hits = points_where(r, [&](std::size_t, const attempt& a) {
      return a.result == outcome::false_hit && a.t && *a.t < root;
    });
    r.why =
        "Near the cusp the expanded polynomial evaluates to rounding noise, so under outward "
        "rounding" +
        claim(undecided, " no piece there can be excluded and no sign can be proven: ours reports ",
              " pieces there are hard to exclude and signs hard to prove: ours reports ") +
        ours_summary(r) + " (" + said(ia) + "; " + said(aa) + ")." + ia_why +
        (aa.result == outcome::unverified && aa.t && *aa.t < root
             ? " " + aa.method + " stops " + num(root - *aa.t) +
                   " before the first root, at the first piece whose inclusion the noise keeps "
                   "from excluding 0."
             : std::string()) +
        " Without rounding control the same search says: " + said(ia_none) + ", " + said(aa_none) +
        "." + points_said(r) +
        claim(!noise_hits.empty(),
              " " + listing(noise_hits) + " take the noise before the first root for a root.", "") +
        " " + said(r.point(newton)) +
        ". Whole renders under both roundings are compared in the section on cancellation "
        "below.";
    rows.push_back(std::move(r));
  }

  { // Drop+ up its axis with the far plane at 1e200: z^4 and z^3 overflow to inf - inf.
    const double far = 1e200;
    const glm::dvec3 o(0, 0, -3), d(0, 0, 1);
    auto f = along(surfaces::drop_plus{}, o, d);
    case_row r = run_case({"overflow-far-plane",
                           strf("Drop+ up its axis from (0, 0, -3) with the far plane at T = %g: "
                                "z^4 - 2z^3 is inf - inf = NaN for large t; roots at t = 2 (the "
                                "first) and 4, on [0, T]",
                                far),
                           0,
                           far,
                           tol,
                           {2.0, 4.0}},
                          f);
    std::vector<std::string> nan_samples;
    for (const baseline_method& m : baseline_methods)
      if (m.kind == baseline_kind::march) {
        int nans = 0;
        for (int k = 0; k <= m.steps; ++k)
          nans += std::isnan(f(r.p.a + k * ((r.p.b - r.p.a) / m.steps)));
        nan_samples.push_back(std::string(m.label) + " samples NaN at " + std::to_string(nans) +
                              " of its " + std::to_string(m.steps + 1) + " points");
      }
    r.why = "An overflowing inclusion is entire, never NaN, so it keeps its piece; bisection "
            "halves the domain about log2(T) times until the pieces are small enough to "
            "evaluate" +
            claim(all_ours(r, outcome::found),
                  ", and finds the root as usual: ", ", but not all of ours find the root: ") +
            ours_summary(r) + " (" + said(r.ours(ia_pure)) + "; " + said(r.ours(aa_pure)) + "). " +
            listing(nan_samples) + "; f(T) is " + num(f(far)) +
            " for classical bisection, and f = " + num(f(0.0)) + " at t = 0, where Newton starts." +
            points_said(r);
    rows.push_back(std::move(r));
  }

  { // sqrt below its domain.
    const auto f = [](const auto& t) { return sqrt(t - 2.0) - 1.0; };
    case_row r =
        run_case({"nan-domain",
                  "f = sqrt(t - 2) - 1 on [-1, 5]: NaN in doubles for t < 2; root at t = 3",
                  -1,
                  5,
                  tol,
                  {3.0}},
                 f);
    const auto g = [](const auto& t) { return log(t) - 1.0; };
    const problem log_problem{"nan-domain-log", "", -1, 5, tol, {std::numbers::e}};
    const attempt log_aa = attempt_ours(our_methods[aa_pure], log_problem, g);
    const attempt log_ia = attempt_ours(our_methods[ia_pure], log_problem, g);
    const bool marches_find =
        points_where(r, [](std::size_t k, const attempt& a) {
          return baseline_methods[k].kind == baseline_kind::march && a.result != outcome::found;
        }).empty();
    r.why = "Inclusions keep only the part of an argument where sqrt is real (an empty "
            "interval where there is none), so" +
            claim(all_ours(r, outcome::found),
                  " the pieces left of t = 2 are excluded instead of poisoning the search: ",
                  " the pieces left of t = 2 should be excluded, yet not all of ours find the "
                  "root: ") +
            ours_summary(r) + " (" + said(r.ours(ia_pure)) +
            "). For log(t) - 1 on [-1, 5] (root e): " + said(log_ia) + ", " + said(log_aa) +
            ". f(-1) is " + num(f(-1.0)) +
            " in doubles, where Newton starts and which bisection "
            "signs" +
            claim(marches_find, "; marching skips the NaN samples.", ".") + points_said(r);
    rows.push_back(std::move(r));
  }

  { // A pole: a sign change with no root.
    const double pole = 1;
    const auto f = [pole](const auto& t) { return 1.0 / (t - pole); };
    case_row r = run_case({"pole",
                           "f = 1/(t - 1) on [0, 3]: the sign changes at the pole t = 1, but there "
                           "is no root",
                           0,
                           3,
                           tol,
                           {}},
                          f);
    const std::vector<std::string> on_pole = points_where(r, [&](std::size_t, const attempt& a) {
      return a.t && std::abs(*a.t - pole) <= std::max(r.p.tolerance, found_ulps * ulp(pole));
    });
    r.why = "Division by an interval holding 0 gives the entire line, so the pieces around the "
            "pole are kept down to the tolerance" +
            claim(all_ours(r, outcome::unverified),
                  ", and the one left is reported unproven: its ends' signs differ, but a sign "
                  "change proves a root only where a bounded inclusion rules a pole out",
                  "; a sign change proves a root only where a bounded inclusion rules a pole "
                  "out") +
            ". Ours: " + ours_summary(r) + " (" + said(r.ours(aa_pure)) + "). " +
            claim(!on_pole.empty(), listing(on_pole) + " converge on the pole instead.",
                  "No point method reports the pole.") +
            points_said(r);
    rows.push_back(std::move(r));
  }

  { // Tolerance 0, where doubles near the root are 1.5e-8 apart.
    const double c = 1e8;
    const auto f = [c](const auto& t) { return sqr(t - c) - 2.0; };
    const double root = c - std::numbers::sqrt2;
    const double spacing = ulp(root);
    case_row r = run_case({"tolerance-zero",
                           strf("f = (t - 10^8)^2 - 2 on [0, 10^8] with tolerance 0: the root "
                                "10^8 - sqrt 2 has neighbouring doubles %.3g apart",
                                spacing),
                           0,
                           c,
                           0.0,
                           {root}},
                          f);
    const double below = spacing / 1000;
    const problem fine{"tolerance-below-ulp", "", 0, c, below, {root}};
    const attempt& ia = r.ours(ia_pure);
    const attempt ia_fine = attempt_ours(our_methods[ia_pure], fine, f);
    r.why = "With tolerance 0 a piece is split until its midpoint is one of its ends" +
            claim(all_ours(r, outcome::found),
                  ", and the point enclosures at two neighbouring doubles still prove the sign "
                  "change: ",
                  "; ours: ") +
            ours_summary(r) + " (" + said(ia) + "). At tolerance " + num(below) +
            ", a thousandth of that spacing, " + ia.method +
            claim(ia_fine.result == ia.result && ia_fine.t == ia.t,
                  " ends the same way: ", " ends differently: ") +
            told(ia_fine) +
            ". The point methods loop while 'width > tolerance' or until '|step| < tolerance', "
            "which at tolerance 0 need not ever end: " +
            summary(r, our_methods.size(), r.attempts.size()) + " (" + said(r.point(bisection)) +
            ").";
    rows.push_back(std::move(r));
  }

  { // Roots exactly at both ends of the domain.
    const double end = 5;
    const auto f = [end](const auto& t) { return t * (t - end); };
    case_row r =
        run_case({"root-at-ends",
                  "f = t (t - 5) on [0, 5]: roots exactly at both ends; the first is t = 0",
                  0,
                  end,
                  tol,
                  {0.0, end}},
                 f);
    const auto g = [end](const auto& t) { return (t - end) * (t + 1.0); };
    const problem far_end{"root-at-far-end", "", 0, end, tol, {end}};
    const attempt far_aa = attempt_ours(our_methods[aa_pure], far_end, g);
    const bool at_tolerance = all_ours(r, [](const attempt& a) {
      return a.result == outcome::unverified && a.status == root_status::tolerance;
    });
    r.why = "A root on an end gives a point enclosure that contains 0, so that end has no "
            "provable sign" +
            claim(at_tolerance, " and the first piece is reported at the tolerance: ", ": ") +
            ours_summary(r) + " (" + said(r.ours(aa_pure)) +
            "). With the only root at the far end, (t - 5)(t + 1) on [0, 5], " + said(far_aa) +
            "." + points_said(r);
    rows.push_back(std::move(r));
  }

  { // Camera inside the sphere, looking back past the centre.
    const glm::dvec3 o(0.3, -0.2, 0.1), d = glm::normalize(glm::dvec3(-1, 0.5, 0.2));
    const long double b = glm::dot(o, d), c = glm::dot(o, o) - 1;
    const double exit = double(-b + std::sqrt(b * b - c)),
                 behind = double(-b - std::sqrt(b * b - c));
    const auto span = clip(surfaces::sphere::view().bounds, o, d);
    auto f = along(surfaces::sphere{}, o, d);
    case_row r = run_case(
        {"camera-inside",
         strf("the camera at (0.3, -0.2, 0.1) inside the unit sphere, looking back past the "
              "centre: f(0) = %.3g and the first hit is the exit at t = %.9f, on the box span "
              "[0, %.4f]",
              f(0.0), exit, span->second),
         0,
         span->second,
         tol,
         {exit}},
        f);
    const auto at_0 = f(dual<double>::variable(0.0));
    const double newton_first = -at_0.value() / at_0.derivative();
    r.why =
        "Nothing assumes the ray starts outside: f(0) and f at the exit have opposite "
        "signs" +
        claim(all_ours(r, outcome::found),
              ", both proven, so the exit is a verified first "
              "root: ",
              ", yet ours reports ") +
        ours_summary(r) + " (" + said(r.ours(ia_pure)) + "). Newton's first step from t = 0 " +
        "lands at t = " + num(newton_first) +
        claim(newton_first < 0, ", towards the root behind the camera at t = " + num(behind), "") +
        "." + points_said(r);
    rows.push_back(std::move(r));
  }
  return rows;
}

// ---- pictures ----

/// A square of a frame, in pixels.
struct window {
  int x = 0, y = 0, side = 1;
};

/// The side x side window holding the most silhouette pixels: hits with a
/// miss among their four neighbours, or misses with a hit.
window silhouette_window(const frame& f, int side) {
  const int w = f.width, h = f.height;
  const auto hit = [&](int i, int j) {
    return f.status[std::size_t(j) * std::size_t(w) + std::size_t(i)] != pixel_status::miss;
  };
  // A summed-area table of silhouette pixels makes every window's count O(1).
  std::vector<int> sum(std::size_t(w + 1) * std::size_t(h + 1), 0);
  const auto at = [&](int i, int j) -> int& { return sum[std::size_t(j) * (w + 1) + i]; };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      bool edge = false;
      const int neighbours[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& [x, y] : neighbours)
        if (x >= 0 && x < w && y >= 0 && y < h && hit(x, y) != hit(i, j)) edge = true;
      at(i + 1, j + 1) = int(edge) + at(i, j + 1) + at(i + 1, j) - at(i, j);
    }
  window best{(w - side) / 2, (h - side) / 2, side};
  int most = -1;
  for (int y = 0; y + side <= h; ++y)
    for (int x = 0; x + side <= w; ++x) {
      const int n = at(x + side, y + side) - at(x, y + side) - at(x + side, y) + at(x, y);
      if (n > most) most = n, best = {x, y, side};
    }
  return best;
}

/// The scene seen through a window of its size x size image: the same eye,
/// aimed at the window's centre, with the field of view narrowed to it.
scene zoomed(const scene& s, int size, const window& win) {
  const image_plane plane(s.view, size, size);
  const double cx = win.x + win.side / 2.0, cy = win.y + win.side / 2.0;
  const double u = (2 * cx / size - 1) * plane.half, v = (1 - 2 * cy / size) * plane.half;
  scene z = s;
  z.view.target = s.view.eye + glm::normalize(plane.forward + u * plane.right + v * plane.up);
  z.view.fov_degrees = 2 * glm::degrees(std::atan(plane.half * win.side / size));
  return z;
}

void write_png(oiio::ImageBuf& buf, const fs::path& path) {
  images::write_image(buf, path.string(), oiio::TypeDesc::UINT8);
}

/// The render, greyed, with marked pixels in colour: what a mask shows best on.
oiio::ImageBuf marked(const frame& f, const std::vector<std::uint8_t>& marks,
                      const std::vector<glm::vec3>& palette) {
  std::vector<float> pixels(f.color.size() * 3);
  for (std::size_t k = 0; k < f.color.size(); ++k) {
    const float grey = 0.45f + 0.5f * images::to_srgb(images::luma(f.color[k]));
    const glm::vec3 c = marks[k] ? palette[marks[k]] : glm::vec3(grey);
    for (int ch = 0; ch < 3; ++ch)
      pixels[3 * k + ch] = c[ch];
  }
  oiio::ImageBuf buf(oiio::ImageSpec(f.width, f.height, 3, oiio::TypeDesc::FLOAT));
  buf.set_pixels(buf.roi(), oiio::TypeDesc::FLOAT, pixels.data());
  return buf;
}

/// Rows 0..rows-1 handed to body on `threads` threads.
template <class Body>
void parallel_rows(int rows, unsigned threads, Body body) {
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int j; (j = next.fetch_add(1)) < rows;)
      body(j);
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < threads; ++w)
    pool.emplace_back(work);
  work();
  for (auto& t : pool)
    t.join();
}

/// A point method's pixel, against our verified first hit.
enum class verdict : std::uint8_t { agree, missed, later, false_hit, no_reference };

const std::vector<glm::vec3> verdict_palette = {
    {0, 0, 0}, {0.92f, 0.08f, 0.08f}, {1.0f, 0.62f, 0.0f}, {0.85f, 0.15f, 0.9f}, {0, 0, 0}};

struct baseline_counts {
  std::size_t missed = 0, later = 0, false_hits = 0;
};

/// What one surface's pictures show, for the doc.
struct surface_report {
  std::string name, title;
  render_totals totals; ///< the AA pure render
  window win;
  double cost_scale = 1;
  double ia_mean = 0, aa_mean = 0; ///< evaluations per pixel in the zoomed view
  std::size_t reference = 0;       ///< pixels with a verified hit of ours
  std::array<baseline_counts, baseline_methods.size()> baselines;
};

/// size x size on `threads` threads, the defaults otherwise.
render_options options(int size, unsigned threads) {
  render_options o;
  o.width = o.height = size;
  o.threads = threads;
  return o;
}

double mean_cost(const frame& f) {
  double total = 0;
  for (const float c : f.cost)
    total += c;
  return total / double(f.cost.size());
}

template <class S>
surface_report picture_surface(const S& surface, const fs::path& dir, int size, unsigned threads) {
  surface_report rep;
  rep.name = surface.name;
  rep.title = surface.title;
  const scene view = surface.view();
  const frame base = render<rounding::outward>(
      surface, view, our_methods[aa_pure].applied_to(options(size, threads)));
  rep.totals = base.totals;

  // The render with the zoom window outlined, and the status picture.
  rep.win = silhouette_window(base, std::max(4, size / 4));
  oiio::ImageBuf color = images::color_image(base, false);
  const float outline[3] = {0.1f, 0.35f, 1.0f};
  oiio::ImageBufAlgo::render_box(color, rep.win.x, rep.win.y, rep.win.x + rep.win.side - 1,
                                 rep.win.y + rep.win.side - 1, outline);
  write_png(color, dir / (rep.name + "-render.png"));
  oiio::ImageBuf status = images::status_image(base);
  write_png(status, dir / (rep.name + "-status.png"));

  // Cost near the silhouette, IA and AA on one scale.
  const scene zoom = zoomed(view, size, rep.win);
  const frame ia = render<rounding::outward>(
      surface, zoom, our_methods[ia_pure].applied_to(options(size, threads)));
  const frame aa = render<rounding::outward>(
      surface, zoom, our_methods[aa_pure].applied_to(options(size, threads)));
  rep.cost_scale = std::max(*std::max_element(ia.cost.begin(), ia.cost.end()),
                            *std::max_element(aa.cost.begin(), aa.cost.end()));
  rep.ia_mean = mean_cost(ia);
  rep.aa_mean = mean_cost(aa);
  oiio::ImageBuf ia_cost = images::cost_image(ia, rep.cost_scale);
  oiio::ImageBuf aa_cost = images::cost_image(aa, rep.cost_scale);
  write_png(ia_cost, dir / (rep.name + "-cost-ia.png"));
  write_png(aa_cost, dir / (rep.name + "-cost-aa.png"));
  oiio::ImageBuf zoomed_color = images::color_image(aa, false);
  write_png(zoomed_color, dir / (rep.name + "-zoom.png"));

  // Every point method on every pixel's box span, against our verified hits.
  const double tolerance = render_options{}.tolerance * view.bounds.diagonal();
  const image_plane plane(view.view, size, size);
  const std::size_t n = base.status.size();
  std::vector<std::vector<std::uint8_t>> verdicts(baseline_methods.size(),
                                                  std::vector<std::uint8_t>(n));
  parallel_rows(size, threads, [&](int j) {
    for (int i = 0; i < size; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(size) + std::size_t(i);
      const pixel_status ours = base.status[k];
      const glm::dvec3 d = plane.direction(i, j);
      const auto span = clip(view.bounds, view.view.eye, d);
      for (std::size_t m = 0; m < baseline_methods.size(); ++m) {
        std::optional<double> t;
        if (span) {
          auto f = along(surface, view.view.eye, d);
          const auto r = run_baseline(baseline_methods[m], f, span->first, span->second, tolerance);
          if (r.end == bench::baselines::ending::root) t = r.t;
        }
        verdict v = verdict::agree;
        if (ours == pixel_status::verified) {
          const double reference = base.depth[k];
          const double close = 2 * tolerance;
          if (!t)
            v = verdict::missed;
          else if (*t > reference + close)
            v = verdict::later;
          else if (*t < reference - close)
            v = verdict::false_hit;
        } else if (ours == pixel_status::miss) {
          if (t) v = verdict::false_hit;
        } else {
          v = verdict::no_reference;
        }
        verdicts[m][k] = std::uint8_t(v);
      }
    }
  });
  rep.reference = base.totals.status_counts[int(pixel_status::verified)];
  for (std::size_t m = 0; m < baseline_methods.size(); ++m) {
    for (std::uint8_t& v : verdicts[m]) {
      rep.baselines[m].missed += v == std::uint8_t(verdict::missed);
      rep.baselines[m].later += v == std::uint8_t(verdict::later);
      rep.baselines[m].false_hits += v == std::uint8_t(verdict::false_hit);
      if (v == std::uint8_t(verdict::no_reference)) v = std::uint8_t(verdict::agree);
    }
    oiio::ImageBuf mask = marked(base, verdicts[m], verdict_palette);
    write_png(mask, dir / (rep.name + "-" + baseline_methods[m].slug + ".png"));
  }
  return rep;
}

// ---- cancellation: the expanded surfaces under both roundings ----

struct rounding_comparison {
  std::string title, config;
  double tolerance;          ///< relative, as render_options
  std::size_t hits = 0;      ///< outward
  std::size_t lost = 0;      ///< hit under outward rounding only: rounding none lost it
  std::size_t gained = 0;    ///< hit under rounding none only, on a ray outward proved empty
  std::size_t deeper = 0;    ///< hit under both, none's more than the tolerance behind
                             ///< outward's verified one
  std::size_t nearer = 0;    ///< hit under both, none's more than the tolerance nearer
  std::size_t status = 0;    ///< hit under both, with different statuses
  std::size_t differing = 0; ///< pixels marked for any of the above, or a
                             ///< farther hit behind an unverified one
  std::size_t unverified_outward = 0; ///< hits at tolerance or resolution, outward
  std::size_t unverified_none = 0;    ///< the same without rounding control
};

/// The comparisons of one surface, and the picture of the one with the most
/// differing pixels.
struct rounding_study {
  std::string title;
  std::vector<rounding_comparison> comparisons;
  std::string image, image_config;
};

/// The tolerances (relative) and methods each rounding comparison runs.
const std::array<double, 2> rounding_tolerances = {render_options{}.tolerance, 1e-9};
constexpr std::array<std::size_t, 2> rounding_methods = {ia_pure, aa_pure};

template <class S>
rounding_study compare_roundings(const S& surface, const fs::path& dir, int size,
                                 unsigned threads) {
  rounding_study study{std::string(surface.title), {}, {}, {}};
  std::size_t most = 0;
  for (const double tolerance : rounding_tolerances)
    for (const std::size_t method : rounding_methods) {
      const config& m = our_methods[method];
      render_options o = m.applied_to(options(size, threads));
      o.tolerance = tolerance;
      const frame outward = render<rounding::outward>(surface, surface.view(), o);
      const frame none = render<rounding::none>(surface, surface.view(), o);
      rounding_comparison c{study.title, m.label, tolerance};
      const double absolute = tolerance * surface.view().bounds.diagonal();
      const auto unverified = [](pixel_status s) {
        return s == pixel_status::tolerance || s == pixel_status::resolution;
      };
      std::vector<std::uint8_t> marks(outward.status.size());
      for (std::size_t k = 0; k < marks.size(); ++k) {
        const bool hit_o = outward.status[k] != pixel_status::miss,
                   hit_n = none.status[k] != pixel_status::miss;
        c.hits += hit_o;
        c.unverified_outward += unverified(outward.status[k]);
        c.unverified_none += unverified(none.status[k]);
        if (hit_o != hit_n) {
          ++(hit_o ? c.lost : c.gained);
          marks[k] = 1;
        } else if (hit_o && std::abs(outward.depth[k] - none.depth[k]) > absolute) {
          if (none.depth[k] < outward.depth[k])
            ++c.nearer;
          else if (outward.status[k] == pixel_status::verified)
            ++c.deeper;
          marks[k] = 2;
        }
        if (hit_o && hit_n && outward.status[k] != none.status[k]) {
          ++c.status;
          if (!marks[k]) marks[k] = 3;
        }
        c.differing += marks[k] != 0;
      }
      if (study.image.empty() || c.differing > most) {
        most = c.differing;
        oiio::ImageBuf buf = marked(outward, marks, verdict_palette);
        study.image = std::string(surface.name) + "-rounding.png";
        study.image_config = std::string(m.label) + ", tolerance " + num(tolerance);
        write_png(buf, dir / study.image);
      }
      study.comparisons.push_back(c);
    }
  return study;
}

// ---- output ----

std::string csv_number(const std::optional<double>& x) {
  return x && std::isfinite(*x) ? bench::format("%.17g", *x) : "none";
}

void write_csv(const fs::path& path, const std::vector<case_row>& rows) {
  std::ofstream csv(path);
  csv << "case,method,outcome,t,true_t,evaluations\n";
  for (const case_row& r : rows)
    for (const attempt& a : r.attempts)
      csv << r.p.id << ',' << a.method << ',' << to_string(a.result) << ',' << csv_number(a.t)
          << ',' << csv_number(r.p.first_root()) << ',' << a.evaluations << '\n';
  if (!csv) throw std::runtime_error("cannot write " + path.string());
}

std::string picture(const std::string& alt, const std::string& file) {
  return "![" + alt + "](stability/" + file + ")";
}

struct run_info {
  std::string command;
  int size;
  unsigned threads;
  double seconds;
};

void write_doc(const fs::path& path, const run_info& info, const std::vector<case_row>& rows,
               const std::vector<surface_report>& surfaces,
               const std::vector<rounding_study>& roundings) {
  std::ostringstream md;
  md << "*Generated by `bench/stability` (`" << info.command
     << "`); never edit by hand: rerun the command.*\n\n";
  md << "# Where methods fail: a stability study\n\n";
  md << "Interval methods exist because point methods fail: a sign test cannot see two roots "
        "closer than its step, Newton goes where its basin leads, classical bisection needs a "
        "sign change at the ends. Interval methods have failure modes of their own: a root "
        "without a sign change cannot be proven, rounding can hide a zero, overflow and "
        "functions outside their domain make values meaningless. This study puts "
     << rows.size() << " such cases to " << our_methods.size() << " of our methods and "
     << baseline_methods.size()
     << " point methods, then shows every Table 1 surface: what the root search knew at "
        "each pixel, what it cost near a silhouette, and where the point methods go wrong.\n\n";

  // The case table.
  md << "## The cases\n\n";
  md << "Each case is a 1-D problem f(t) on [a, b] with its roots known (or none). A "
        "point method's t is taken for the known root nearest to it when it lies within the "
        "tolerance of it (or "
     << found_ulps
     << " units in the last place, where that is wider); one of ours, within the same reach "
        "but never more than halfway to the next root, or when its enclosure holds the first "
        "root. "
        "Outcomes:\n\n"
        "| outcome | meaning |\n|---|---|\n"
        "| found | the first root (ours: verified) |\n"
        "| no root | no root reported, and there is none: the right answer |\n"
        "| wrong root | a later root reported: the first was skipped |\n"
        "| missed | no root reported, but there is one; or ours ran out of budget with the first "
        "root already excluded |\n"
        "| false hit | a root reported where there is none |\n"
        "| unverified | ours: a piece that could not be excluded nor proven to hold a root "
        "(status tolerance or resolution), not past the first root |\n"
        "| budget | the evaluation budget (ours; the first root not excluded yet) or the iteration "
        "limit (Newton) ran out |\n"
        "| error | NaN met, an exception, or a loop that would never end |\n\n";
  md << "Cells give the outcome and the evaluations of f it took (inclusions, point "
        "enclosures and plain values alike; one dual evaluation gives f and f'). Ours run "
        "with outward rounding, verification on and the default budget of "
     << root_options{}.max_evaluations
     << " inclusions; the point methods use the same tolerance, Newton at most "
     << bench::baselines::newton_iterations
     << " iterations. The last column names the Catch2 test (in "
        "[tests/stability_test.cpp](../tests/stability_test.cpp), tag `[stability]`) that "
        "asserts our behaviour.\n\n";
  std::vector<column> case_columns = {{"case"}, {"first root", true}};
  for (const attempt& a : rows.front().attempts)
    case_columns.push_back({a.method});
  case_columns.push_back({"test"});
  md << table_head(case_columns);
  std::vector<std::string> alarms;
  for (const case_row& r : rows) {
    md << "| " << r.p.id << " | " << (r.p.first_root() ? num(*r.p.first_root()) : "none") << " |";
    for (std::size_t k = 0; k < r.attempts.size(); ++k) {
      const attempt& a = r.attempts[k];
      const bool ours = k < our_methods.size();
      const bool alarm = ours && alarming(a.result);
      if (alarm) alarms.push_back(r.p.id + " / " + a.method + ": " + told(a));
      md << ' ' << (alarm ? "**" : "") << to_string(a.result) << (alarm ? "**" : "") << " ("
         << a.evaluations << ") |";
    }
    md << " [`" << r.p.id << "`](../tests/stability_test.cpp) |\n";
  }
  md << '\n';
  if (alarms.empty())
    md << "None of ours gives a wrong root, a lost root, a false hit or an error on any case.\n\n";
  else {
    md << "**Wrong answers of ours** (in bold above):\n\n";
    for (const std::string& a : alarms)
      md << "- " << a << '\n';
    md << '\n';
  }

  md << "### Why ours behaves as it does\n\n";
  for (const case_row& r : rows)
    md << "- **" << r.p.id << "**: " << r.p.statement << ", tolerance " << num(r.p.tolerance)
       << ". " << r.why << "\n";
  md << '\n';

  // The per-surface pictures.
  md << "## Per surface: root status and cost near the silhouette\n\n";
  const std::string ia_label = our_methods[ia_pure].label, aa_label = our_methods[aa_pure].label;
  md << "Each Table 1 surface rendered with " << aa_label << " and the default options ("
     << info.size << " px, tolerance " << render_options{}.tolerance
     << " of the box diagonal, box domain). The root-status picture colours each pixel by "
        "what the search knew, shaded by the render's brightness:\n\n"
        "| colour | status |\n|---|---|\n"
        "| ⬜ grey | miss: every piece of the ray excluded |\n"
        "| 🟩 green | verified: a sign change or an interval Newton step proves the root |\n"
        "| 🟧 amber | tolerance: a piece narrower than the tolerance, not excluded, not proven "
        "|\n"
        "| 🟪 purple | resolution: a piece that cannot be split in doubles, not proven |\n"
        "| 🟥 red | budget: the evaluation budget ran out |\n"
        "| 🟦 blue | singular normal: the gradient vanished at the hit (neighbours half blue) "
        "|\n\n";
  md << "The cost heatmaps zoom on the silhouette: the " << surfaces.front().win.side << " x "
     << surfaces.front().win.side
     << " px window of the render (outlined in blue) with the most silhouette pixels (a hit "
        "beside a miss), rendered again at "
     << info.size << " px through a camera narrowed to that window (the zoomed view, " << aa_label
     << "'s render), with " << ia_label << " and with " << aa_label
     << ". Both "
        "heatmaps of a surface share one log scale, black (0) to yellow (the larger maximum of "
        "the two, given below), so they compare directly.\n\n";
  md << table_head({{"surface"},
                    {"render"},
                    {"root status"},
                    {"zoomed view"},
                    {ia_label + " cost"},
                    {aa_label + " cost"}});
  for (const surface_report& s : surfaces)
    md << "| " << s.title << " | " << picture(s.title + " render", s.name + "-render.png") << " | "
       << picture(s.title + " status", s.name + "-status.png") << " | "
       << picture(s.title + " zoomed", s.name + "-zoom.png") << " | "
       << picture(s.title + " IA cost", s.name + "-cost-ia.png") << " | "
       << picture(s.title + " AA cost", s.name + "-cost-aa.png") << " |\n";
  md << '\n'
     << table_head({{"surface"},
                    {"hits", true},
                    {"verified", true},
                    {"tolerance", true},
                    {"resolution", true},
                    {"budget", true},
                    {"singular normals", true},
                    {"scale max", true},
                    {ia_label + " evals/px", true},
                    {aa_label + " evals/px", true}});
  for (const surface_report& s : surfaces) {
    const auto& c = s.totals.status_counts;
    md << "| " << s.title << " | " << s.totals.hits << " | " << c[int(pixel_status::verified)]
       << " | " << c[int(pixel_status::tolerance)] << " | " << c[int(pixel_status::resolution)]
       << " | " << c[int(pixel_status::budget)] << " | " << s.totals.singular_normals << " | "
       << s.cost_scale << " | " << bench::format("%.1f", s.ia_mean) << " | "
       << bench::format("%.1f", s.aa_mean) << " |\n";
  }
  std::size_t hits = 0, verified = 0, aa_cheaper = 0;
  for (const surface_report& s : surfaces) {
    hits += s.totals.hits;
    verified += s.totals.status_counts[int(pixel_status::verified)];
    aa_cheaper += s.aa_mean < s.ia_mean;
  }
  md << "\nOver all surfaces " << verified << " of " << hits << " hits are verified ("
     << percent(verified, hits, "%.3f%%")
     << "); the zoomed views cost fewer evaluations per pixel with " << aa_label << " than with "
     << ia_label << " on " << aa_cheaper << " of " << surfaces.size() << " surfaces.\n\n";

  // The point methods per pixel.
  md << "## Point methods on the Table 1 views\n\n";
  md << "The same views, every pixel's ray searched on its box span by each point method with "
        "the same absolute tolerance, and compared with our first hit where ours is verified "
        "(the reference) or where ours excluded the whole ray. Counted per method: **missed** "
        "(no root where ours proves one), **later** (a root more than twice the tolerance "
        "beyond ours: a farther sheet), **false** (a root before our proven first hit, or on a "
        "ray ours proved empty). Pixels where ours is unverified are not counted.\n\n";
  std::vector<column> count_columns = {{"surface"}, {"reference px", true}};
  for (const baseline_method& m : baseline_methods)
    count_columns.push_back({std::string(m.label) + " missed / later / false", true});
  md << table_head(count_columns);
  std::array<baseline_counts, baseline_methods.size()> total{};
  std::size_t reference = 0;
  for (const surface_report& s : surfaces) {
    md << "| " << s.title << " | " << s.reference << " |";
    reference += s.reference;
    for (std::size_t m = 0; m < baseline_methods.size(); ++m) {
      const baseline_counts& c = s.baselines[m];
      md << ' ' << c.missed << " / " << c.later << " / " << c.false_hits << " |";
      total[m].missed += c.missed;
      total[m].later += c.later;
      total[m].false_hits += c.false_hits;
    }
    md << '\n';
  }
  md << "| all | " << reference << " |";
  for (const baseline_counts& c : total)
    md << ' ' << c.missed << " / " << c.later << " / " << c.false_hits << " |";
  md << "\n\n";
  for (std::size_t m = 0; m < baseline_methods.size(); ++m)
    md << "- " << baseline_methods[m].label << " misses " << percent(total[m].missed, reference)
       << " of the reference pixels and takes a later root on "
       << percent(total[m].later, reference) << ".\n";
  md << "\nIn the pictures the render is grey; 🟥 red: missed, 🟧 orange: later root, "
        "🟪 magenta: false hit.\n\n";
  std::vector<column> picture_columns = {{"surface"}};
  for (const baseline_method& m : baseline_methods)
    picture_columns.push_back({m.label});
  md << table_head(picture_columns);
  for (const surface_report& s : surfaces) {
    md << "| " << s.title << " |";
    for (const baseline_method& m : baseline_methods)
      md << ' ' << picture(s.title + " " + m.label, s.name + "-" + m.slug + ".png") << " |";
    md << '\n';
  }
  md << '\n';

  // Rounding.
  md << "## Cancellation: rounding none against outward\n\n";
  std::vector<std::string> method_labels, tolerance_labels;
  for (const std::size_t m : rounding_methods)
    method_labels.push_back(our_methods[m].label);
  for (const double tolerance : rounding_tolerances)
    tolerance_labels.push_back(num(tolerance));
  const std::size_t configs_per_surface = rounding_methods.size() * rounding_tolerances.size();
  md << "The expanded surfaces Drop+ and Double torus+ sum terms that cancel near their "
        "roots; the factored Drop and Double torus are the control. Rendered at "
     << info.size << " px with each rounding (" << listing(method_labels) << ", at tolerances "
     << listing(tolerance_labels)
     << " of the box diagonal), pixels that differ, taking outward rounding as the reference "
        "(its misses are proofs, its verified hits are proven sign changes): **lost**, a hit "
        "only under outward, so rounding none excluded a root; **gained**, a hit only under "
        "none; **deeper**, a hit under none more than the tolerance behind outward's verified "
        "one; **nearer**, a hit under none more than the tolerance nearer than outward's; "
        "**status**, hits under both whose status differs; **differing**, the pixels with any "
        "of these (or a hit under none farther behind an unverified one), each once.\n\n"
     << table_head({{"surface"},
                    {"method"},
                    {"tolerance", true},
                    {"hits (outward)", true},
                    {"lost", true},
                    {"gained", true},
                    {"deeper", true},
                    {"nearer", true},
                    {"status", true},
                    {"differing", true},
                    {"unverified outward", true},
                    {"unverified none", true}});
  std::size_t differing_configs = 0, configs = 0;
  std::string per_surface;
  for (const rounding_study& study : roundings) {
    std::size_t lost = 0, deeper = 0;
    for (const rounding_comparison& c : study.comparisons) {
      md << "| " << c.title << " | " << c.config << " | " << num(c.tolerance) << " | " << c.hits
         << " | " << c.lost << " | " << c.gained << " | " << c.deeper << " | " << c.nearer << " | "
         << c.status << " | " << c.differing << " | " << c.unverified_outward << " | "
         << c.unverified_none << " |\n";
      lost += c.lost;
      deeper += c.deeper;
      differing_configs += c.differing > 0;
      ++configs;
    }
    per_surface +=
        (per_surface.empty() ? "" : "; ") + study.title + strf(" %zu and %zu", lost, deeper);
  }
  md << "\nRounding changes pixels in " << differing_configs << " of " << configs
     << " configurations. First hits lost outright and hits pushed farther than the tolerance "
        "behind the proven first hit, over the "
     << configs_per_surface << " configurations of each surface: " << per_surface << ".\n";
  md << "\nFor each surface, the configuration with the most differing pixels (red: lost or "
        "gained, orange: deeper or nearer, magenta: status only):\n\n| surface | configuration | "
        "pixels that differ "
        "|\n|---|---|---|\n";
  for (const rounding_study& study : roundings)
    md << "| " << study.title << " | " << study.image_config << " | "
       << picture(study.title + " rounding differences", study.image) << " |\n";
  md << '\n';

  // Setup.
  md << "## Setup\n\n";
  md << "- machine: " << bench::cpu_model() << ", " << std::thread::hardware_concurrency()
     << " hardware threads; " << info.threads << " threads used\n";
#ifdef __clang__
  md << "- compiler: clang " << __clang_version__ << '\n';
#else
  md << "- compiler: g++ " << __VERSION__ << '\n';
#endif
  md << "- flags: " << RANGECAST_BUILD_FLAGS << '\n';
  md << "- images " << info.size << " px; the whole run took "
     << bench::format("%.1f", info.seconds) << " s\n";
  std::ofstream file(path);
  file << md.str();
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Where root finders fail: the stability cases for our methods and point "
               "methods, and per-surface status, cost and miss pictures.",
               "stability"};
  std::string out = "docs";
  int size = 160;
  bool smoke = false;
  unsigned threads = 2;
  app.add_option("--out", out, "Directory for stability.md, stability.csv and stability/*.png")
      ->capture_default_str();
  app.add_option("--size", size, "Image side in pixels")
      ->check(CLI::Range(8, 2048))
      ->capture_default_str();
  app.add_flag("--smoke", smoke, "Tiny images (16 px), everything still produced");
  app.add_option("-j,--threads", threads, "Render threads")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (smoke) size = 16;

  const auto start = std::chrono::steady_clock::now();
  bench::print_machine(threads);
  std::string command = "bench/stability";
  for (int k = 1; k < argc; ++k)
    command += std::string(" ") + argv[k];

  try {
    const fs::path dir = fs::path(out) / "stability";
    fs::create_directories(dir);

    const std::vector<case_row> rows = run_cases();
    std::printf("\n%-22s", "case");
    for (const attempt& a : rows.front().attempts)
      std::printf(" %-16s", a.method.c_str());
    std::printf("\n");
    for (const case_row& r : rows) {
      std::printf("%-22s", r.p.id.c_str());
      for (const attempt& a : r.attempts)
        std::printf(" %-16s", to_string(a.result));
      std::printf("\n");
    }
    std::fflush(stdout);
    write_csv(fs::path(out) / "stability.csv", rows);

    std::vector<surface_report> reports;
    surfaces::for_each([&](auto surface) {
      reports.push_back(picture_surface(surface, dir, size, threads));
      std::printf("pictures: %s\n", reports.back().title.c_str());
      std::fflush(stdout);
    });

    // The expanded surfaces, and their factored forms as the control.
    const std::vector<rounding_study> roundings = {
        compare_roundings(surfaces::drop_plus{}, dir, size, threads),
        compare_roundings(surfaces::double_torus_plus{}, dir, size, threads),
        compare_roundings(surfaces::drop{}, dir, size, threads),
        compare_roundings(surfaces::double_torus{}, dir, size, threads)};

    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_doc(fs::path(out) / "stability.md", {command, size, threads, seconds}, rows, reports,
              roundings);
    std::printf("wrote %s/stability.md, stability.csv and stability/*.png in %.1f s\n", out.c_str(),
                seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stability: %s\n", e.what());
    return 1;
  }
}

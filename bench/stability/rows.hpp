// bench/stability/rows.hpp: a row of the doc's case table: one case's
// headline problem, every method's attempt on it, and why ours did what it
// did; with the phrases that prose is made of, each saying only what the
// attempts show.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <rangecast/dual.hpp>

#include "cases.hpp"
#include "format.hpp"
#include "judge.hpp"
#include "methods.hpp"

namespace stability {

struct case_row {
  std::string id, test_file, shows;
  problem p;
  std::vector<attempt> attempts; ///< ours, then the baselines, in table order
  std::string why;

  const attempt& ours(std::size_t k) const { return attempts[k]; }
  const attempt& point(std::size_t k) const { return attempts[our_methods.size() + k]; }
};

/// Every method on case C's headline problem; the why is the caller's.
template <class C>
case_row run_case(const C&) {
  const auto headline = C::headline();
  case_row row{C::id, C::test_file, C::shows, headline, {}, {}};
  for (const config& m : our_methods)
    row.attempts.push_back(attempt_ours(m, headline));
  for (const baseline_method& m : baseline_methods)
    row.attempts.push_back(attempt_baseline(m, headline));
  return row;
}

/// Every case's row, why included, in the doc's order (rows.cpp).
std::vector<case_row> run_cases();

/// "unverified at t = 3 (tolerance in [...], 48 evaluations)", for prose.
inline std::string told(const attempt& a) {
  std::string s = to_string(a.result);
  if (a.t) s += " at t = " + num(*a.t);
  s += " (";
  if (!a.note.empty()) s += a.note + ", ";
  return s + strf("%zu evaluations)", a.evaluations);
}

/// "AA pure: found at t = ...", for prose.
inline std::string said(const attempt& a) { return a.method + ": " + told(a); }

/// Whether pred holds for every one of ours on r.
template <class P>
bool all_ours(const case_row& r, P pred) {
  return std::all_of(r.attempts.begin(), r.attempts.begin() + our_methods.size(), pred);
}

inline bool all_ours(const case_row& r, outcome o) {
  return all_ours(r, [o](const attempt& a) { return a.result == o; });
}

/// Whether none of ours proved a root on r.
inline bool none_of_ours_proves(const case_row& r) {
  return all_ours(r, [](const attempt& a) { return a.status != root_status::verified; });
}

/// The point methods of r for which pred(position, attempt) holds.
template <class P>
std::vector<std::string> points_where(const case_row& r, P pred) {
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < baseline_methods.size(); ++k)
    if (pred(k, r.point(k))) labels.push_back(r.point(k).method);
  return labels;
}

/// The outcomes of attempts [first, last), grouped: "found by IA pure, AA
/// pure; unverified by AA' pure", or "found by all 5".
inline std::string summary(const case_row& r, std::size_t first, std::size_t last) {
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

inline std::string ours_summary(const case_row& r) { return summary(r, 0, our_methods.size()); }

inline std::string points_summary(const case_row& r) {
  return summary(r, our_methods.size(), r.attempts.size());
}

/// The point methods' outcomes, as a closing sentence.
inline std::string points_said(const case_row& r) {
  return " Point methods: " + points_summary(r) + ".";
}

/// The march step on p's domain, for every march baseline: "0.0938 with 64
/// steps and 0.0234 with 256".
inline std::string march_steps(const problem& p) {
  std::vector<std::string> steps;
  for (const baseline_method& m : baseline_methods)
    if (m.kind == baseline_kind::march)
      steps.push_back(bench::format("%.3g", (p.b - p.a) / m.steps) + " with " +
                      std::to_string(m.steps) + (steps.empty() ? " steps" : ""));
  return listing(steps);
}

/// The narrowest march step on p's domain.
inline double finest_march_step(const problem& p) {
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

} // namespace stability

// bench/stability/judge.hpp: what one method did on one problem, judged
// against the problem's known zeros: the outcomes, and the attempts of our
// methods and of the point methods.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <optional>
#include <string>

#include "cases.hpp"
#include "format.hpp"
#include "methods.hpp"

namespace stability {

enum class outcome { found, no_root, wrong_root, missed, false_hit, unverified, budget, error };

inline const char* to_string(outcome o) {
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
inline bool alarming(outcome o) {
  return o == outcome::wrong_root || o == outcome::missed || o == outcome::false_hit ||
         o == outcome::error;
}

/// Units in the last place a reported root may be off where the tolerance
/// is finer than that.
constexpr int found_ulps = 8;

inline double ulp(double x) {
  x = std::abs(x);
  return std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
}

/// How far t lies outside zero k of p (0 inside it).
inline double distance_to_zero(const problem& p, std::size_t k, double t) {
  return std::max({p.zeros[k].lower() - t, t - p.zeros[k].upper(), 0.0});
}

/// How close to zero k a point method's t must be to count as it: the
/// tolerance, or found_ulps ulps where that is wider.
inline double reach(const problem& p, std::size_t k) {
  const interval<double>& z = p.zeros[k];
  return std::max(p.tolerance, found_ulps * std::max(ulp(z.lower()), ulp(z.upper())));
}

/// The same for one of ours, but less than halfway to a neighbouring zero,
/// so that one root is never taken for the next.
inline double slack(const problem& p, std::size_t k) {
  double s = reach(p, k);
  if (k > 0) s = std::min(s, (p.zeros[k].lower() - p.zeros[k - 1].upper()) / 2);
  if (k + 1 < p.zeros.size()) s = std::min(s, (p.zeros[k + 1].lower() - p.zeros[k].upper()) / 2);
  return s;
}

/// The zero of p that t is, within its slack; nullopt when t is no root.
inline std::optional<std::size_t> zero_at(const problem& p, double t) {
  for (std::size_t k = 0; k < p.zeros.size(); ++k)
    if (distance_to_zero(p, k, t) <= slack(p, k)) return k;
  return std::nullopt;
}

/// Whether an enclosure holds the first root, give or take found_ulps ulps.
inline bool holds_first_root(const problem& p, const interval<double>& e) {
  const std::optional<double> first = p.first_root();
  if (!first) return false;
  const double give = found_ulps * ulp(*first);
  return e.lower() - give <= *first && *first <= e.upper() + give;
}

/// A point method's root, judged by the known zero nearest to t: within its
/// reach t is that root, the first or a later one (the first skipped);
/// farther from every zero it is no root.
inline outcome judge_point(const problem& p, double t) {
  if (std::isnan(t)) return outcome::error;
  std::optional<std::size_t> nearest;
  double nearest_off = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.zeros.size(); ++k)
    if (const double off = distance_to_zero(p, k, t); off < nearest_off)
      nearest = k, nearest_off = off;
  if (!nearest || nearest_off > reach(p, *nearest)) return outcome::false_hit;
  return *nearest == 0 ? outcome::found : outcome::wrong_root;
}

/// One of our roots, judged. An enclosure that holds the first root answers
/// to within its width whatever its status; one that does not, with t past
/// the first root, skipped it. A budget enclosure is everything not yet
/// excluded, so a first root outside it was excluded: lost.
inline outcome judge_ours(const problem& p, const root_estimate<double>& r) {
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

inline outcome judge_nothing(const problem& p) {
  return p.first_root() ? outcome::missed : outcome::no_root;
}

/// One method on one problem.
struct attempt {
  std::string method;
  outcome result = outcome::error;
  std::optional<double> t;
  std::size_t evaluations = 0;       ///< calls of f on any number type
  std::string note;                  ///< ours: the root's status and enclosure
  std::optional<root_status> status; ///< ours, when it reported a root
};

template <rounding_policy R = rounding::outward, class P>
attempt attempt_ours(const config& m, const P& p) {
  attempt at;
  at.method = m.label;
  try {
    const auto r = run_ours<R>(m, p);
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

template <class P>
attempt attempt_baseline(const baseline_method& m, const P& p) {
  namespace bl = bench::baselines;
  const bl::result r = run_baseline(m, p.f(), p.a, p.b, p.tolerance);
  attempt at;
  at.method = m.label;
  at.evaluations = r.evaluations;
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

} // namespace stability

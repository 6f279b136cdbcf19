// bench/stability/rows.cpp: every case's row of the doc's table, and why ours
// did what it did there: each sentence is chosen by what the attempts show,
// and some run one of ours on another of the case's problems.
#include "rows.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace stability {

namespace {

std::string why(const tangent_sphere&, const case_row& r) {
  return "Every piece around t = " + num(*r.p.first_root()) +
         " keeps 0 in its inclusion, but f does not change sign" +
         claim(none_of_ours_proves(r), ", so no end-point test can prove a root: ours reports ",
               ", yet ours reports ") +
         ours_summary(r) + " (" + said(r.ours(aa_pure)) + ")" +
         claim(all_ours(r, outcome::unverified),
               ", which says exactly what is known: a root or a near miss within the tolerance.",
               ".") +
         points_said(r);
}

std::string why(const near_miss&, const case_row& r) {
  const attempt &ia = r.ours(ia_pure), &aa = r.ours(aa_pure);
  return "IA's inclusion of the piece at the closest point overestimates by about its width" +
         claim(ia.result == outcome::unverified,
               ", so it cannot exclude the pieces narrower than the tolerance there",
               ", which here did not keep " + ia.method + " from deciding") +
         "; AA's error is quadratic in the width, so it can exclude the whole ray once pieces "
         "are about sqrt(" +
         num(near_miss::shown) + ") wide" +
         claim(aa.result == outcome::no_root, ", and does", ", yet " + aa.method + " did not") +
         ". Ours: " + ours_summary(r) + ". " + said(ia) + "; " + said(aa) + "." +
         claim(std::any_of(r.attempts.begin(), r.attempts.begin() + our_methods.size(),
                           [](const attempt& a) { return a.result == outcome::unverified; }),
               " An unverified report is the honest answer for a gap below the tolerance, not a "
               "false hit.",
               "") +
         points_said(r);
}

std::string why(const close_roots&, const case_row& r) {
  const attempt& ia = r.ours(ia_pure);
  const double first = *r.p.first_root();
  return "Both roots fit in one piece at the tolerance, and f has the same sign at its ends, so "
         "that piece can be proven to hold a root only if a split falls between the roots. One "
         "of our roots counts as the first only within " +
         num(slack(r.p, 0)) +
         " of it (half the gap) or when its enclosure holds it; a point method's t counts as the "
         "root nearest to it. Ours: " +
         ours_summary(r) + " (" + said(ia) + ")." +
         (ia.t ? " " + ia.method + "'s t is " + num(std::abs(*ia.t - first)) +
                     " from the first root."
               : std::string()) +
         points_said(r) +
         (r.point(newton).t ? " Newton's t is " + num(std::abs(*r.point(newton).t - first)) +
                                  " from the first root."
                            : std::string());
}

std::string why(const double_torus_edge_on&, const case_row& r) {
  return "Interval bisection visits pieces from near to far and discards a piece only when its "
         "inclusion excludes 0, so" +
         claim(all_ours(r, outcome::found), " the sliver is found before the body behind it",
               " the sliver should be found before the body behind it, but it is not by all of "
               "ours") +
         ", however thin (march steps are " + march_steps(r.p) + "): " + ours_summary(r) + " (" +
         said(r.ours(aa_pure)) + ")." + points_said(r) + " " + said(r.point(coarse_march)) + ".";
}

std::string why(const steiner_singular&, const case_row& r) {
  const attempt& aa = r.ours(aa_pure);
  const auto crossing = steiner_singular::crossing();
  const bool singular = !surface_normal(crossing.surface, crossing.at(*r.p.first_root()));
  const double reported_gradient =
      aa.t ? gradient_length(crossing.surface, crossing.at(*aa.t)) : 0.0;
  const attempt beside = attempt_ours(our_methods[aa_pure], steiner_singular::beside());
  const auto axis = steiner_singular::axis();
  const attempt on_axis = attempt_ours(our_methods[aa_pure], axis);
  const bool near_end = on_axis.t && std::abs(*on_axis.t - axis.a) <= slack(axis, 0);
  return "The axis is a curve, not a surface: the ray only touches the zero set, so as for the "
         "tangent ray" +
         claim(none_of_ours_proves(r), " no sign change can prove the hit: ",
               " no sign change should prove the hit, yet: ") +
         ours_summary(r) + " (" + said(aa) + "); 1e-3 beside the axis, " + said(beside) +
         ". The gradient " +
         (singular ? "vanishes on the axis (surface_normal gives none there)"
                   : "does not vanish on the axis") +
         " and has length " + num(reported_gradient) + " at " + aa.method +
         "'s t, so such hits are shaded with a fallback or near-arbitrary normal. A ray along the "
         "x axis lies in the zero set on its whole box span [" +
         num(axis.a) + ", " + num(axis.b) + "]: " + on_axis.method + " reports " + told(on_axis) +
         claim(near_end, ", the near end: the axis stubs the paper shows.", ", not the near end.") +
         points_said(r);
}

std::string why(const drop_cusp&, const case_row& r) {
  const double width = r.p.zeros[1].lower() - r.p.zeros[0].upper();
  const bool singular = !surface_normal(surfaces::drop{}, drop_cusp::cusp());
  const attempt into_cusp = attempt_ours(our_methods[aa_pure], drop_cusp::into_cusp());
  return "The tip is " +
         claim(width < finest_march_step(r.p), "narrower than", "no narrower than") +
         " a march step (" + march_steps(r.p) +
         "), but an inclusion covers every point of its piece, so the tip cannot fall between "
         "samples" +
         claim(all_ours(r, outcome::found), "; the sign change across it is proven: ",
               "; still, not all of ours prove the sign change across it: ") +
         ours_summary(r) + " (" + said(r.ours(aa_pure)) + ")." +
         " Down the axis into the cusp, a triple root with a sign change, " + said(into_cusp) +
         claim(singular,
               "; the gradient vanishes there (surface_normal gives none), so a pixel that hits "
               "the cusp is shaded with the fallback normal and flagged.",
               "; the gradient does not vanish there.") +
         points_said(r);
}

std::string why(const cancellation&, const case_row& r) {
  const auto ray = cancellation::ray();
  const double root = *r.p.first_root();
  const attempt ia_none = attempt_ours<rounding::none>(our_methods[ia_pure], ray);
  const attempt aa_none = attempt_ours<rounding::none>(our_methods[aa_pure], ray);
  const attempt &ia = r.ours(ia_pure), &aa = r.ours(aa_pure);
  const bool undecided = none_of_ours_proves(r) && all_ours(r, [](const attempt& a) {
                           return a.result != outcome::no_root && a.result != outcome::missed;
                         });
  const std::string ia_why =
      ia.result == outcome::budget && ia.t
          ? " IA's overestimation grows with a piece's width while f shrinks like (1 - z)^3 "
            "towards the cusp, so IA can exclude only ever narrower pieces, and its budget runs "
            "out " +
                num(root - *ia.t) + " before the root."
          : "";
  const std::vector<std::string> noise_hits = points_where(r, [&](std::size_t, const attempt& a) {
    return a.result == outcome::false_hit && a.t && *a.t < root;
  });
  return "Near the cusp the expanded polynomial evaluates to rounding noise, so under outward "
         "rounding" +
         claim(undecided,
               " no piece there can be excluded and no sign can be proven: ours reports ",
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
               " " + listing(noise_hits) + " take the noise before the first root for a root.",
               "") +
         " " + said(r.point(newton)) +
         ". Whole renders under both roundings are compared in the section on cancellation "
         "below.";
}

std::string why(const overflow_far_plane&, const case_row& r) {
  const auto ray = overflow_far_plane::headline();
  const auto f = ray.f();
  std::vector<std::string> nan_samples;
  for (const baseline_method& m : baseline_methods)
    if (m.kind == baseline_kind::march) {
      int nans = 0;
      for (int k = 0; k <= m.steps; ++k)
        nans += std::isnan(f(r.p.a + k * ((r.p.b - r.p.a) / m.steps)));
      nan_samples.push_back(std::string(m.label) + " samples NaN at " + std::to_string(nans) +
                            " of its " + std::to_string(m.steps + 1) + " points");
    }
  const attempt power = attempt_ours(our_methods[aa_pure], overflow_far_plane::high_power());
  return "An overflowing inclusion is entire, never NaN, so it keeps its piece; bisection halves "
         "the domain about log2(T) times until the pieces are small enough to evaluate" +
         claim(all_ours(r, outcome::found),
               ", and finds the root as usual: ", ", but not all of ours find the root: ") +
         ours_summary(r) + " (" + said(r.ours(ia_pure)) + "; " + said(r.ours(aa_pure)) +
         "). For (t - 1)^16 - 1e-32 on [0, 1e300], which overflows past t = 1e19, " + said(power) +
         ". " + listing(nan_samples) + "; f(T) is " + num(f(r.p.b)) +
         " for classical bisection, and f = " + num(f(r.p.a)) + " at t = 0, where Newton starts." +
         points_said(r);
}

std::string why(const nan_domain&, const case_row& r) {
  const auto f = nan_domain::headline().f();
  const attempt log_ia = attempt_ours(our_methods[ia_pure], nan_domain::log_minus_one());
  const attempt log_aa = attempt_ours(our_methods[aa_pure], nan_domain::log_minus_one());
  const bool marches_find =
      points_where(r, [](std::size_t k, const attempt& a) {
        return baseline_methods[k].kind == baseline_kind::march && a.result != outcome::found;
      }).empty();
  return "Inclusions keep only the part of an argument where sqrt is real (an empty interval "
         "where there is none), so" +
         claim(
             all_ours(r, outcome::found),
             " the pieces left of t = 2 are excluded instead of poisoning the search: ",
             " the pieces left of t = 2 should be excluded, yet not all of ours find the root: ") +
         ours_summary(r) + " (" + said(r.ours(ia_pure)) +
         "). For log(t) - 1 on [-1, 5] (root e): " + said(log_ia) + ", " + said(log_aa) + ". f(" +
         num(r.p.a) + ") is " + num(f(r.p.a)) +
         " in doubles, where Newton starts and which bisection signs" +
         claim(marches_find, "; marching skips the NaN samples.", ".") + points_said(r);
}

std::string why(const pole&, const case_row& r) {
  const std::vector<std::string> on_pole = points_where(r, [&](std::size_t, const attempt& a) {
    return a.t && std::abs(*a.t - pole::at) <= std::max(r.p.tolerance, found_ulps * ulp(pole::at));
  });
  return "Division by an interval holding 0 gives the entire line, so the pieces around the pole "
         "are kept down to the tolerance" +
         claim(all_ours(r, outcome::unverified),
               ", and the one left is reported unproven: its ends' signs differ, but a sign "
               "change proves a root only where a bounded inclusion rules a pole out",
               "; a sign change proves a root only where a bounded inclusion rules a pole out") +
         ". Ours: " + ours_summary(r) + " (" + said(r.ours(aa_pure)) + "). " +
         claim(!on_pole.empty(), listing(on_pole) + " converge on the pole instead.",
               "No point method reports the pole.") +
         points_said(r);
}

std::string why(const tolerance_zero&, const case_row& r) {
  const attempt& ia = r.ours(ia_pure);
  const attempt at_zero = attempt_ours(our_methods[ia_pure], tolerance_zero::linear(0.0));
  const double below = tolerance_zero::tolerances[1];
  const attempt below_ulp = attempt_ours(our_methods[ia_pure], tolerance_zero::linear(below));
  return "With tolerance 0 a piece is split until its midpoint is one of its ends" +
         claim(all_ours(r, outcome::found),
               ", and the point enclosures at two neighbouring doubles still prove the sign "
               "change: ",
               "; ours: ") +
         ours_summary(r) + " (" + said(ia) + ")." +
         claim(std::any_of(r.attempts.begin(), r.attempts.begin() + our_methods.size(),
                           [](const attempt& a) { return a.status == root_status::resolution; }),
               " A piece that doubles cannot split further, with f at its ends within rounding "
               "error of 0, has no provable sign change: status resolution, unverified.",
               "") +
         " For t - c, c = " + num(tolerance_zero::c) + ", whose neighbouring doubles are " +
         bench::format("%.3g", ulp(tolerance_zero::c)) + " apart, " + ia.method +
         " at tolerance 0 reports " + told(at_zero) + "; at tolerance " + num(below) +
         ", below that spacing, it ends " +
         claim(below_ulp.result == at_zero.result && below_ulp.t == at_zero.t,
               "the same way: ", "differently: ") +
         told(below_ulp) +
         ". The point methods loop while 'width > tolerance' or until '|step| < tolerance', "
         "which at tolerance 0 need not ever end: " +
         points_summary(r) + " (" + said(r.point(bisection)) + ").";
}

std::string why(const root_at_ends&, const case_row& r) {
  const auto far_end = root_at_ends::sphere_rays()[2];
  const attempt far_aa = attempt_ours(our_methods[aa_pure], far_end);
  const bool at_tolerance = all_ours(r, [](const attempt& a) {
    return a.result == outcome::unverified && a.status == root_status::tolerance;
  });
  return "A root on an end gives a point enclosure that contains 0, so that end has no provable "
         "sign" +
         claim(at_tolerance, " and the first piece is reported at the tolerance: ", ": ") +
         ours_summary(r) + " (" + said(r.ours(aa_pure)) + "). With the only root at the far end, " +
         far_end.statement + ", " + said(far_aa) + "." + points_said(r);
}

std::string why(const camera_inside&, const case_row& r) {
  const auto ray = camera_inside::headline();
  const auto at_0 = ray.f()(dual<double>::variable(0.0));
  const double behind = sphere_hits(ray.eye, ray.dir)->first;
  std::string newton_step;
  if (at_0.derivative() == 0)
    newton_step = " Newton's first step from t = 0 divides by f'(0) = 0.";
  else {
    const double lands = -at_0.value() / at_0.derivative();
    newton_step =
        " Newton's first step from t = 0 lands at t = " + num(lands) +
        claim(lands < 0, ", towards the root behind the camera at t = " + num(behind), "") + ".";
  }
  return "Nothing assumes the ray starts outside: f(0) and f at the exit have opposite signs" +
         claim(all_ours(r, outcome::found),
               ", both proven, so the exit is a verified first root: ", ", yet ours reports ") +
         ours_summary(r) + " (" + said(r.ours(ia_pure)) + ")." + newton_step + points_said(r);
}

} // namespace

std::vector<case_row> run_cases() {
  std::vector<case_row> rows;
  for_each_case([&](const auto& c) {
    case_row row = run_case(c);
    row.why = why(c, row);
    rows.push_back(std::move(row));
  });
  return rows;
}

} // namespace stability

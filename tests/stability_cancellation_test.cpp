// Where root finding gets hard: one TEST_CASE per case of
// bench/stability/cases.hpp, named by the case's id, on that case's
// problems and views; docs/stability.md, written by bench/stability from the
// same table, names each row's test by that id and file. Each case asserts,
// for every arithmetic (IA, AA, reduced AA), every method and, for AA,
// narrowing on and off, what the search must find and what it may claim.
//
// This file: cancellation, where outward rounding is right wherever it
// disagrees with rounding "none".
#include "catch.hpp"

#include "stability_support.hpp"

#include <cmath>
#include <cstddef>

using namespace rangecast;
using namespace stability;
using namespace rctest;

// ---- cancellation ----

namespace {

/// The first root of h along eye + t dir in [t0, t1], in long double: the
/// first sign change on a fine grid, bisected. Independent of rangecast's
/// root finders.
template <class H>
double reference_first_root(const H& h, const glm::dvec3& eye, const glm::dvec3& dir, double t0,
                            double t1) {
  const auto f = [&](long double t) {
    return h((long double)eye.x + t * dir.x, (long double)eye.y + t * dir.y,
             (long double)eye.z + t * dir.z);
  };
  constexpr int samples = 20000;
  long double a = t0, fa = f(a);
  for (int i = 1; i <= samples; ++i) {
    const long double b = t0 + (t1 - t0) * (long double)i / samples, fb = f(b);
    if ((fa > 0) != (fb > 0)) {
      long double lo = a, hi = b;
      for (int k = 0; k < 80; ++k) {
        const long double m = (lo + hi) / 2;
        ((f(m) > 0) == (fa > 0) ? lo : hi) = m;
      }
      return double(lo);
    }
    a = b, fa = fb;
  }
  return INFINITY;
}

/// How the frames of one configuration under rounding outward and none differ.
struct rounding_difference {
  std::size_t differ = 0;          ///< status or depth not the same
  std::size_t only_none_hits = 0;  ///< none hits where outward misses
  std::size_t outward_behind = 0;  ///< outward's hit farther than none's
  std::size_t none_lost_first = 0; ///< none misses or hits past the reference first root
  std::size_t outward_wrong = 0;   ///< outward verified off the reference first root
  std::size_t signs_lost = 0;      ///< same depth, outward tolerance, none verified
};

template <class H, class Reference>
rounding_difference compare_roundings(const H& h, const Reference& reference, const scene& s,
                                      const render_options& o) {
  const frame out = render<rounding::outward>(h, s, o);
  const frame none = render<rounding::none>(h, s, o);
  // IA's pure search of Double torus+ at 1e-13 runs out of budget on a few pixels.
  check_frame(out, true);
  check_frame(none, true);
  const double tolerance = o.tolerance * s.bounds.diagonal();
  const image_plane plane(s.view, o.width, o.height);
  rounding_difference d;
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(o.width) + std::size_t(i);
      // Depths within the tolerance are the same hit: rounding moves the last digits.
      const bool same_depth =
          out.depth[k] == none.depth[k] || std::abs(out.depth[k] - none.depth[k]) <= tolerance;
      if (out.status[k] == none.status[k] && same_depth) continue;
      ++d.differ;
      const bool out_hit = out.status[k] != pixel_status::miss;
      const bool none_hit = none.status[k] != pixel_status::miss;
      const double slack = tolerance + 4 * ulp(out.depth[k]);
      if (none_hit && !out_hit) ++d.only_none_hits;
      if (none_hit && out_hit && out.depth[k] > none.depth[k] + slack) ++d.outward_behind;
      if (same_depth && out.status[k] == pixel_status::tolerance &&
          none.status[k] == pixel_status::verified)
        ++d.signs_lost;
      if (out.status[k] == pixel_status::verified && (!none_hit || none.depth[k] > out.depth[k])) {
        const glm::dvec3 dir = plane.direction(i, j);
        const auto span = clip(s.bounds, s.view.eye, dir);
        REQUIRE(span);
        const double truth =
            reference_first_root(reference, s.view.eye, dir, span->first, span->second);
        if (std::abs(out.depth[k] - truth) > slack) ++d.outward_wrong;
        if (!none_hit || none.depth[k] > truth + slack) ++d.none_lost_first;
      }
    }
  return d;
}

} // namespace

TEST_CASE(cancellation::id, "[stability]") {
  CHECK(asserted_here<cancellation>(__FILE__));
  SECTION("the ray by the cusp: no first root lost, no false proof") {
    // Under outward rounding every piece before the reported one is proven
    // empty, and a proof (or the budget's rest) holds the first root.
    const auto p = cancellation::ray();
    const double first = *p.first_root();
    for_each_search(p, [&](auto tag, const root_options& o) {
      using X = typename decltype(tag)::type;
      const auto r = first_root<X>(p.f(), p.a, p.b, o);
      REQUIRE(r.root);
      INFO(show(*r.root));
      CHECK(r.root->enclosure.lower() <= first + 4 * ulp(first));
      if (r.root->status == root_status::verified || r.root->status == root_status::budget)
        CHECK(holds(r.root->enclosure, first, 4 * ulp(first)));
    });
  }
  SECTION("whole views under rounding none and outward") {
    // The expanded equations sum terms far larger than their result near the
    // surface (Double torus+: 16x^4 - 32x^6 + 16x^8 ~ 0 at x ~ 1), so each
    // evaluation carries a rounding error of ~1e-15 that the factored forms
    // lack. At the default tolerance the last pieces' f values dwarf it and
    // both roundings give the same frames. At 1e-13 the last pieces are
    // ~3e-13 wide and f changes by less than that error across one: outward
    // rounding then loses the ends' signs (tolerance where none claims
    // verified, same depth), and under none the unrounded inclusions,
    // narrowed by AA to a sliver, miss the root: none loses first hits, which
    // outward keeps. Hybrid methods stop splitting at monotone pieces, far
    // above the rounding error, and agree. Outward is never the one that
    // errs, on the factored controls either.
    render_options base;
    base.width = base.height = cancellation::size;
    base.threads = 2;
    // The per-ray search, the paper's: its roundings are what this studies
    // (raycast_beam_test holds the tile pass to per-ray's answers).
    base.beams = false;
    std::size_t lost_by_none = 0, signs_lost = 0;
    const auto run = [&](const auto& h, const auto& reference, bool expanded) {
      for (const double relative : cancellation::tolerances) {
        render_options at = base;
        at.tolerance = relative;
        for_each_render(at, [&](const render_options& o) {
          INFO(h.title << ", tolerance " << relative);
          const rounding_difference d = compare_roundings(h, reference, h.view(), o);
          INFO("differ " << d.differ << ", signs lost " << d.signs_lost << ", none lost first "
                         << d.none_lost_first);
          CHECK(d.only_none_hits == 0);
          CHECK(d.outward_behind == 0);
          CHECK(d.outward_wrong == 0);
          if (relative > 1e-6 || o.method != root_method::pure) {
            CHECK(d.differ <= std::size_t(o.width * o.height / 100));
            CHECK(d.none_lost_first == 0);
          }
          if (expanded && relative < 1e-6) {
            lost_by_none += d.none_lost_first;
            signs_lost += d.signs_lost;
          }
        });
      }
    };
    cancellation::for_each_surface([&](const auto& expanded, const auto& factored) {
      run(expanded, factored, true);
      run(factored, factored, false);
    });
    // The effect is there to be seen, not an artefact of a lax comparison.
    CHECK(lost_by_none > 0);
    CHECK(signs_lost > 0);
  }
}

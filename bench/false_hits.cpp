// bench/false_hits: hits reported well before the surface (or where there is
// none), and what it costs to avoid them. For every Table 1 surface and
// arithmetic at the renderer's defaults (pure, narrowing, verification,
// beams, tolerance 1e-4 of the box diagonal), with the refinement of
// unproven candidates off (1, the paper's behaviour) and on (the default):
// the pixels hit before the reference's first crossing by more than 1% of
// the diagonal ("early"), hit where the reference proves a miss
// ("phantom"), the inclusion evaluations per pixel and the time per image.
//
// The reference is reduced AA with interval Newton at 1e-12, verification
// on; its unproven pixels are left out.
//
// Also issue 14's "mixed" mode, measured without building it into the
// number types: the surface evaluated on affine forms and, beside them, on
// the forms' ranges as intervals; where the interval excludes 0 the form is
// replaced by that interval (so the range test sees the intersection of
// the two ranges, and narrowing the form where it is kept).
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "catalog_render.hpp"
#include "machine.hpp"
#include "measure.hpp"

using namespace rangecast;

namespace {

/// h on forms, with IA's verdict beside: where IA on the forms' ranges
/// excludes 0, that range (as a form), else the form itself.
template <class H>
struct mixed {
  static constexpr std::string_view name = H::name;
  static constexpr std::string_view title = H::title;
  H h;
  static scene view() { return H::view(); }
  template <class V>
  V operator()(const V& x, const V& y, const V& z) const {
    if constexpr (affine_form<V>) {
      const V form = h(x, y, z);
      const auto range = h(to_interval(x), to_interval(y), to_interval(z));
      if (!contains(range, 0.0)) return V(intersect(range, to_interval(form)));
      return form;
    } else {
      return h(x, y, z);
    }
  }
};

bool proven(pixel_status s) { return s == pixel_status::miss || s == pixel_status::verified; }

struct counts {
  std::size_t early = 0, phantom = 0, unproven = 0;
};

counts false_hits(const frame& h, const frame& reference, double diagonal) {
  counts c;
  for (std::size_t k = 0; k < h.status.size(); ++k) {
    if (h.status[k] == pixel_status::tolerance || h.status[k] == pixel_status::resolution)
      ++c.unproven;
    if (!proven(reference.status[k]) || h.status[k] == pixel_status::miss) continue;
    if (reference.status[k] == pixel_status::miss)
      ++c.phantom;
    else if (h.depth[k] < reference.depth[k] - 0.01 * diagonal)
      ++c.early;
  }
  return c;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"False hits (early or phantom) and their cost, per Table 1 surface and arithmetic, "
               "with and without the refinement of unproven candidates.",
               "false_hits"};
  int size = 128, reps = 3;
  unsigned threads = 1;
  std::vector<double> refinements = {1.0, 1.0 / 64};
  app.add_option("--size", size, "Image side in pixels")->capture_default_str();
  app.add_option("--reps", reps, "Timed repetitions (after one warm-up)")->capture_default_str();
  app.add_option("-j,--threads", threads, "Render threads")->capture_default_str();
  app.add_option("--refinements", refinements, "unproven_refinement factors (1: off)");
  CLI11_PARSE(app, argc, argv);

  bench::print_machine(threads);
  std::printf("false_hits: %dx%d, %u threads, median of %d after 1 warm-up; the renderer's "
              "defaults; reference RAA Newton at 1e-12\n\n",
              size, size, threads, reps);
  std::printf("| surface | arithmetic | refinement | early | phantom | unproven px | evals/px | "
              "ms |\n|---|---|---:|---:|---:|---:|---:|---:|\n");
  surfaces::for_each([&](auto surface) {
    const scene view = surface.view();
    const double diagonal = view.bounds.diagonal();
    render_options base;
    base.width = base.height = size;
    base.threads = threads;
    render_options ro = base;
    ro.arith = arithmetic::raa;
    ro.method = root_method::hybrid_newton;
    ro.beams = false;
    ro.tolerance = 1e-12;
    const frame reference = examples::render_catalog(surface.name, ro, rounding_mode::outward);
    // Renders at o by `render`, reps times after a warm-up, and prints its row.
    const auto row = [&](const auto& render, const render_options& o, const std::string& label) {
      std::vector<double> ms;
      frame f;
      for (int rep = -1; rep < reps; ++rep) {
        f = render(o);
        if (rep >= 0) ms.push_back(1e3 * f.totals.seconds);
      }
      const counts c = false_hits(f, reference, diagonal);
      std::printf("| %s | %s | %s | %zu | %zu | %zu | %.1f | %.2f |\n",
                  std::string(surface.title).c_str(), label.c_str(),
                  bench::format("%.4g", o.unproven_refinement).c_str(), c.early, c.phantom,
                  c.unproven, double(f.totals.inclusion_evaluations()) / double(f.totals.pixels),
                  bench::median(ms));
      std::fflush(stdout);
    };
    for (const arithmetic a : {arithmetic::ia, arithmetic::aa, arithmetic::raa})
      for (const double refinement : refinements) {
        render_options o = base;
        o.arith = a;
        o.unproven_refinement = refinement;
        row(
            [&](const render_options& r) {
              return examples::render_catalog(surface.name, r, rounding_mode::outward);
            },
            o, to_string(a));
      }
    // Mixed: AA and RAA with IA's range beside (refinement at its default):
    // the two ray casters of their own that this benchmark compiles.
    const mixed<decltype(surface)> h{surface};
    render_options o = base;
    o.arith = arithmetic::aa;
    row(
        [&](const render_options& r) {
          return render<number_type_t<arithmetic::aa, rounding::outward>>(h, view, r);
        },
        o, "aa mixed");
    o.arith = arithmetic::raa;
    row(
        [&](const render_options& r) {
          return render<number_type_t<arithmetic::raa, rounding::outward>>(h, view, r);
        },
        o, "raa mixed");
  });
}

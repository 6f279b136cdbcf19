// Tests for the tile pass of rangecast/raycast.hpp (beams): on every Table 1
// surface, at two sizes (one not a multiple of the tile side), for IA, AA
// and reduced AA, the frame with beams agrees with the per-ray frame on
// every pixel whose answer is proven, and on its depth to within the
// tolerance; the pixels where either side is not proven are counted and
// shown, not hidden.
#include "catch.hpp"

#include "agreement.hpp"
#include "catalog_render.hpp"
#include "raycast_support.hpp"

namespace {

using bench::agreement;

// The catalog's ray casters (rangecast_catalog), the renderer's own.
template <class S>
void check_agreement(const S& surface, int size, arithmetic arith) {
  const scene view = surface.view();
  render_options o;
  o.width = o.height = size;
  o.threads = 2;
  o.arith = arith;
  o.beams = false;
  const frame ray = examples::render_catalog(surface.name, o, rounding_mode::outward);
  o.beams = true;
  const frame beam = examples::render_catalog(surface.name, o, rounding_mode::outward);
  check_frame(beam, view, o);
  const agreement a = bench::compare_frames(ray, beam, o.tolerance * view.bounds.diagonal());
  INFO(surface.name << ", " << to_string(arith) << ", " << size << "x" << size << ": "
                    << ray.totals.inclusion_evaluations() << " evaluations per-ray, "
                    << beam.totals.inclusion_evaluations() << " with beams; " << a.proven_both
                    << " pixels proven by both, " << a.unproven.size()
                    << " unproven pixels differ in hit or miss"
                    << (a.unproven.empty() ? std::string() : " (first: " + a.unproven[0] + ")"));
  CAPTURE(a.broken.size());
  CHECK(a.broken.empty());
  if (!a.broken.empty()) FAIL_CHECK(a.broken.front());
  // Unproven disagreements are rays that graze the surface closer than the
  // tolerance: a handful, never a region.
  CHECK(a.unproven.size() <= a.compared / 100 + 2);
}

void check_catalog(arithmetic arith) {
  surfaces::for_each([&](auto surface) {
    for (const int size : {32, 57}) // 57: tiles cut at the image's edge
      check_agreement(surface, size, arith);
  });
}

} // namespace

TEST_CASE("beams agree with per-ray on every proven pixel: IA", "[raycast][beams]") {
  check_catalog(arithmetic::ia);
}

TEST_CASE("beams agree with per-ray on every proven pixel: AA", "[raycast][beams]") {
  check_catalog(arithmetic::aa);
}

TEST_CASE("beams agree with per-ray on every proven pixel: reduced AA", "[raycast][beams]") {
  check_catalog(arithmetic::raa);
}

// Tests for shrinking tapes in rangecast/raycast.hpp (render_options::
// shrink_tapes): a parsed model rendered with its tape shrunk per leaf tile
// and per piece of each pixel's search must find the same first roots as
// with the whole tape everywhere, in IA, AA and reduced AA, with beams and
// without. A search may take another path (a shrunk tape's enclosure is
// the winner's own, tighter than a min of two enclosures), so frames are
// compared as beams are against per-ray: every proven pixel agrees to the
// tolerance, and unproven disagreements are a handful of grazing rays.
// Without min or max nothing shrinks, and the frame is the same bytes.
#include "catch.hpp"

#include "agreement.hpp"
#include "csg_support.hpp"
#include "raycast_support.hpp"

#include <rangecast/expression.hpp>

#include <string>

namespace {

scene model_view() {
  scene s;
  s.bounds = {glm::dvec3(-1.25), glm::dvec3(1.25)};
  s.view = camera{{2.6, -3.4, 2.2}, {0, 0, 0}, {0, 0, 1}, 44};
  return s;
}

template <class X>
void check_models(const char* arith) {
  rctest::rng g(77);
  const scene s = model_view();
  int seen = 0; // models whose surface the view shows
  std::size_t tile_proven = 0;
  for (int m = 0; m < 8; ++m) {
    const std::string text = rctest::csg(g, 2 + m % 2);
    const expression h = parse(text);
    for (const bool beams : {true, false}) {
      render_options o;
      o.width = o.height = beams ? 40 : 24;
      o.threads = 2;
      o.beams = beams;
      o.shrink_tapes = false;
      const frame whole = render<X>(h, s, o);
      o.shrink_tapes = true;
      const frame shrunk = render<X>(h, s, o);
      check_frame(shrunk, s, o);
      const bench::agreement a =
          bench::compare_frames(whole, shrunk, o.tolerance * s.bounds.diagonal());
      INFO(arith << ", model " << m << (beams ? ", beams" : ", per ray") << ": "
                 << whole.totals.hits << " hits, " << whole.totals.inclusion_evaluations()
                 << " evaluations whole, " << shrunk.totals.inclusion_evaluations() << " shrunk; "
                 << (a.broken.empty() ? std::string("none broken") : a.broken[0]) << "\n"
                 << text);
      CHECK(a.broken.empty());
      CHECK(a.unproven.size() <= a.compared / 100 + 2);
      seen += beams && whole.totals.hits > 0;
    }
    {
      // A coarse tolerance: leaf tiles prove hits themselves, on the tapes
      // they shrank (tile_proven_hits), and must agree with per-ray searches
      // of the whole tape.
      render_options o;
      o.width = o.height = 40;
      o.threads = 2;
      o.tolerance = 0.02;
      o.beams = false;
      o.shrink_tapes = false;
      const frame per_ray = render<X>(h, s, o);
      o.beams = true;
      o.shrink_tapes = true;
      const frame tiles = render<X>(h, s, o);
      check_frame(tiles, s, o);
      const bench::agreement a =
          bench::compare_frames(per_ray, tiles, o.tolerance * s.bounds.diagonal());
      tile_proven += tiles.totals.tile_proven_hits;
      INFO(arith << ", model " << m << " at tolerance 0.02: " << tiles.totals.tile_proven_hits
                 << " of " << tiles.totals.hits << " hits proven by tiles; "
                 << (a.broken.empty() ? std::string("none broken") : a.broken[0]) << "\n"
                 << text);
      CHECK(a.broken.empty());
      CHECK(a.unproven.size() <= a.compared / 100 + 2);
    }
  }
  CHECK(seen >= 4); // some random models are empty in the box, not most
  // IA's tiles have no form to bracket a root with; AA's do.
  if constexpr (std::same_as<X, interval<double>>)
    CHECK(tile_proven == 0);
  else
    CHECK(tile_proven > 50);
}

} // namespace

TEST_CASE("shrunk tapes find the whole tape's first roots on random CSG models: IA",
          "[raycast][shrink]") {
  check_models<interval<>>("ia");
}

TEST_CASE("shrunk tapes find the whole tape's first roots on random CSG models: AA",
          "[raycast][shrink]") {
  check_models<affine<double, 16>>("aa");
}

TEST_CASE("shrunk tapes find the whole tape's first roots on random CSG models: reduced AA",
          "[raycast][shrink]") {
  check_models<reduced_affine<>>("raa");
}

TEST_CASE("without min or max, shrinking changes nothing", "[raycast][shrink]") {
  // Table 1's torus and Mitchell's surface, parsed: the same bytes either way.
  for (const char* text :
       {"(x^2 + y^2 + z^2 - 1 - 0.25)^2 - 4(x^2 + y^2)",
        "4(x^4 + (y^2 + z^2)^2) + 17x^2(y^2 + z^2) - 20(x^2 + y^2 + z^2) + 17"}) {
    const expression h = parse(text);
    scene s = model_view();
    s.bounds = {glm::dvec3(-2.0), glm::dvec3(2.0)};
    render_options o;
    o.width = o.height = 32;
    o.shrink_tapes = false;
    const frame whole = render<reduced_affine<>>(h, s, o);
    o.shrink_tapes = true;
    const frame shrunk = render<reduced_affine<>>(h, s, o);
    INFO(text);
    CHECK(whole.totals.hits > 0);
    CHECK(whole.depth == shrunk.depth);
    CHECK(whole.status == shrunk.status);
    CHECK(whole.cost == shrunk.cost);
    CHECK(whole.instructions == shrunk.instructions);
    CHECK(whole.totals.instructions == shrunk.totals.instructions);
  }
}

TEST_CASE("instructions per pixel: counted for tapes, and shrinking runs fewer",
          "[raycast][shrink]") {
  // 27 balls on a grid: near any one, the other 26 are decided away.
  std::string text = "min(";
  for (int k = 0; k < 27; ++k)
    text += (k ? ", " : "") + std::string("sqrt((x - ") + std::to_string(0.8 * (k % 3 - 1)) +
            ")^2 + (y - " + std::to_string(0.8 * (k / 3 % 3 - 1)) + ")^2 + (z - " +
            std::to_string(0.8 * (k / 9 - 1)) + ")^2) - 0.3";
  text += ")";
  const expression h = parse(text);
  const scene s = model_view();
  for (const bool beams : {true, false}) {
    INFO((beams ? "beams" : "per ray"));
    render_options o;
    o.width = o.height = 48;
    o.beams = beams;
    o.shrink_tapes = false;
    const frame whole = render<reduced_affine<>>(h, s, o);
    o.shrink_tapes = true;
    const frame shrunk = render<reduced_affine<>>(h, s, o);
    check_frame(whole, s, o);
    check_frame(shrunk, s, o);
    CHECK(whole.totals.hits == shrunk.totals.hits);
    // The whole tape runs all of itself on every evaluation, the normals'
    // and point checks' included: at least its length per inclusion.
    CHECK(double(whole.totals.instructions) >=
          double(h.operations()) * double(whole.totals.inclusion_evaluations()));
    CHECK(shrunk.totals.instructions > 0);
    // Per ray each search starts on the whole tape; the tiles hand theirs
    // over shrunk.
    CHECK(shrunk.totals.instructions * (beams ? 4 : 1) < whole.totals.instructions);
  }
  // A compiled surface has no tape to count.
  render_options o;
  o.width = o.height = 16;
  const frame lambda = render<reduced_affine<>>(
      [](const auto& x, const auto& y, const auto& z) { return x * x + y * y + z * z - 1.0; },
      model_view(), o);
  CHECK(lambda.totals.hits > 0);
  CHECK(lambda.totals.instructions == 0);
}

// Tests for what render_options give an application (raycast.hpp): a
// region of the frame renders the full frame's pixels, bit for bit, with
// beams (the tiles it cuts run whole) and without, for a compiled surface
// and a tape, in every size down to one pixel; a cancelled render returns
// early with a prefix of its rows or tiles, marked as cancelled; the tile
// pass's settings change its work, never a proven answer, and values
// outside their ranges are refused.
#include "catch.hpp"

#include "agreement.hpp"
#include "raycast_support.hpp"

#include <rangecast/expression.hpp>

#include <atomic>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace {

using raa = reduced_affine<double>;

/// The pixels of `full` inside r, row by row, against `part`, byte for byte.
template <class T>
bool same_region(const std::vector<T>& full, int full_width, const pixel_rect& r,
                 const std::vector<T>& part) {
  if (part.size() != std::size_t(r.width()) * std::size_t(r.height())) return false;
  for (int j = r.y0; j < r.y1; ++j)
    if (std::memcmp(&full[std::size_t(j) * std::size_t(full_width) + std::size_t(r.x0)],
                    &part[std::size_t(j - r.y0) * std::size_t(r.width())],
                    std::size_t(r.width()) * sizeof(T)) != 0)
      return false;
  return true;
}

void check_region(const frame& full, const frame& part, const render_options& o,
                  const pixel_rect& r) {
  INFO("region [" << r.x0 << ", " << r.x1 << ") x [" << r.y0 << ", " << r.y1 << ")");
  REQUIRE(part.width == r.width());
  REQUIRE(part.height == r.height());
  CHECK(same_region(full.depth, o.width, r, part.depth));
  CHECK(same_region(full.color, o.width, r, part.color));
  CHECK(same_region(full.status, o.width, r, part.status));
  CHECK(same_region(full.cost, o.width, r, part.cost));
  CHECK(same_region(full.instructions, o.width, r, part.instructions));
  CHECK(same_region(full.singular, o.width, r, part.singular));
  CHECK(same_region(full.beam_level, o.width, r, part.beam_level));
  // The totals count the region's pixels.
  std::size_t hits = 0;
  for (const pixel_status st : part.status)
    hits += st != pixel_status::miss;
  CHECK(part.totals.pixels == std::size_t(r.width()) * std::size_t(r.height()));
  CHECK(part.totals.hits == hits);
  CHECK_FALSE(part.totals.cancelled);
}

template <class H>
void check_regions(const H& h, const scene& s) {
  for (const bool beams : {true, false}) {
    render_options o;
    o.width = 53; // 3 tiles and a part across, 2 and a part down
    o.height = 37;
    o.threads = 2;
    o.beams = beams;
    const frame full = render<raa>(h, s, o);
    INFO((beams ? "beams" : "per ray"));
    REQUIRE(full.totals.hits > 0);
    for (const pixel_rect r :
         {pixel_rect{0, 0, 53, 37}, pixel_rect{0, 0, 1, 1}, pixel_rect{52, 36, 53, 37},
          pixel_rect{17, 5, 18, 30}, pixel_rect{15, 15, 17, 17}, pixel_rect{3, 9, 50, 33},
          pixel_rect{16, 16, 32, 32}, pixel_rect{20, 0, 53, 37}}) {
      o.region = r;
      check_region(full, render<raa>(h, s, o), o, r);
    }
  }
}

scene unit_view() {
  scene s;
  s.bounds = {glm::dvec3(-1.2), glm::dvec3(1.2)};
  s.view.eye = {2.6, -3.9, 2.4};
  s.view.up = {0, 0, 1};
  s.view.fov_degrees = 38;
  return s;
}

} // namespace

TEST_CASE("a region renders the full frame's pixels, bit for bit", "[raycast][options][region]") {
  SECTION("a compiled surface") { check_regions(surfaces::torus{}, surfaces::torus::view()); }
  SECTION("a tape shrinking per tile") {
    check_regions(parse("min(sqrt(x^2 + y^2 + z^2) - 0.8, max(abs(x) - 0.3, abs(z) - 1.1))"),
                  unit_view());
  }
  SECTION("an orthographic view") {
    scene s = unit_view();
    s.view.ortho_height = 2.6;
    check_regions(surfaces::sphere{}, s);
  }
}

TEST_CASE("a region outside the frame, or empty, is refused", "[raycast][options][region]") {
  render_options o;
  o.width = 20;
  o.height = 10;
  for (const pixel_rect r :
       {pixel_rect{0, 0, 0, 10}, pixel_rect{5, 5, 5, 6}, pixel_rect{-1, 0, 4, 4},
        pixel_rect{0, 0, 21, 10}, pixel_rect{0, 0, 20, 11}, pixel_rect{8, 3, 4, 6}}) {
    o.region = r;
    CHECK_THROWS_AS(render<raa>(surfaces::sphere{}, surfaces::sphere::view(), o),
                    std::invalid_argument);
  }
}

TEST_CASE("a cancelled render returns early with a prefix of its work, marked",
          "[raycast][options][cancel]") {
  const surfaces::mitchell h;
  const scene s = surfaces::mitchell::view();
  for (const bool beams : {true, false}) {
    INFO((beams ? "beams" : "per ray"));
    render_options o;
    o.width = o.height = 64;
    o.threads = 2;
    o.beams = beams;
    const frame full = render<raa>(h, s, o);
    CHECK_FALSE(full.totals.cancelled);

    // Stopped before it starts: nothing rendered.
    std::stop_source before;
    before.request_stop();
    o.cancel = before.get_token();
    const frame none = render<raa>(h, s, o);
    CHECK(none.totals.cancelled);
    CHECK(none.totals.hits == 0);
    CHECK(none.totals.inclusion_evaluations() == 0);
    CHECK(none.width == 64);

    // Stopped from the progress callback: a prefix of the rows (or tiles,
    // 16 x 16, row by row), each pixel the full frame's or not reached.
    std::stop_source during;
    o.cancel = during.get_token();
    o.progress = [&](std::size_t done, std::size_t all) {
      if (done * 4 >= all) during.request_stop();
    };
    const frame f = render<raa>(h, s, o);
    CHECK(f.totals.cancelled);
    const auto item_of = [&](std::size_t k) {
      const std::size_t i = k % 64, j = k / 64;
      return beams ? j / 16 * 4 + i / 16 : j;
    };
    std::vector<int> reached(64, 0), works(64, 0);
    std::size_t other = 0;
    for (std::size_t k = 0; k < f.depth.size(); ++k) {
      const bool same = std::memcmp(&f.depth[k], &full.depth[k], sizeof(double)) == 0 &&
                        f.color[k] == full.color[k] && f.status[k] == full.status[k] &&
                        f.cost[k] == full.cost[k];
      const bool untouched = f.status[k] == pixel_status::miss && f.cost[k] == 0 &&
                             f.color[k] == glm::vec3(s.background);
      if (!same && !untouched) ++other;
      if (full.cost[k] > 0) works[item_of(k)] = 1;
      if (f.cost[k] > 0) reached[item_of(k)] = 1;
    }
    std::size_t last = 0, done = 0, missed_before_last = 0, with_work = 0;
    for (std::size_t item = 0; item < 64; ++item)
      if (reached[item]) last = item, ++done;
    for (std::size_t item = 0; item < 64; ++item) {
      with_work += works[item];
      if (item < last && works[item] && !reached[item]) ++missed_before_last;
    }
    CAPTURE(done, last, with_work, other, missed_before_last);
    CHECK(other == 0);              // every pixel is the full frame's, or not reached
    CHECK(done > 0);                // some work was done
    CHECK(done < with_work);        // not all of it
    CHECK(missed_before_last == 0); // a prefix
  }
}

TEST_CASE("the tile pass's settings change its work, not its answers",
          "[raycast][options][beams]") {
  const surfaces::torus h;
  const scene s = surfaces::torus::view();
  render_options o;
  o.width = o.height = 48;
  o.threads = 2;
  o.beams = false;
  const frame per_ray = render<raa>(h, s, o);
  o.beams = true;
  const frame defaults = render<raa>(h, s, o);
  for (const beam_settings b : {beam_settings{8, 2, 2.0, 48}, beam_settings{32, 8, 2.0, 48},
                                beam_settings{16, 16, 2.0, 48}, beam_settings{1, 1, 2.0, 48},
                                beam_settings{16, 4, 0.25, 4}, beam_settings{16, 1, 50.0, 1}}) {
    INFO("top " << b.top << ", smallest " << b.smallest << ", stall " << b.stall << ", budget "
                << b.budget);
    o.beam = b;
    const frame f = render<raa>(h, s, o);
    check_frame(f, s, o);
    const bench::agreement a = bench::compare_frames(per_ray, f, o.tolerance * s.bounds.diagonal());
    CHECK(a.broken.empty());
    CHECK(a.unproven.size() <= a.compared / 100 + 2);
    CHECK(f.totals.hits > 0);
  }
  // Other settings: other work.
  o.beam = beam_settings{8, 2, 2.0, 48};
  CHECK(render<raa>(h, s, o).totals.beam_evaluations != defaults.totals.beam_evaluations);
}

TEST_CASE("beam settings out of range are refused", "[raycast][options][beams]") {
  render_options o;
  o.width = o.height = 8;
  for (const beam_settings b : {beam_settings{0, 1, 2.0, 48}, beam_settings{2048, 4, 2.0, 48},
                                beam_settings{16, 0, 2.0, 48}, beam_settings{16, 32, 2.0, 48},
                                beam_settings{16, 4, 0.0, 48}, beam_settings{16, 4, -1.0, 48},
                                beam_settings{16, 4, std::numeric_limits<double>::quiet_NaN(), 48},
                                beam_settings{16, 4, 2.0, 0}}) {
    o.beam = b;
    CHECK_THROWS_AS(render<raa>(surfaces::sphere{}, surfaces::sphere::view(), o),
                    std::invalid_argument);
  }
  o.beam = {};
  CHECK_NOTHROW(render<raa>(surfaces::sphere{}, surfaces::sphere::view(), o));
}

TEST_CASE("suited_arithmetic: IA for sin and cos or 20 min and max, reduced AA otherwise",
          "[raycast][options]") {
  const auto suited = [](std::string_view text) {
    return suited_arithmetic(parse(text).as_tape());
  };
  const auto union_of_balls = [](int n) {
    std::string text = "sqrt(x^2 + y^2 + z^2) - 0.1";
    for (int k = 1; k < n; ++k)
      text = "min(" + text + ", sqrt((x - " + std::to_string(k) + ")^2 + y^2 + z^2) - 0.1)";
    return text;
  };
  surfaces::for_each([&](auto surface) {
    INFO(surface.name);
    CHECK(suited(surface.equation) == arithmetic::raa);
  });
  CHECK(suited("sin(x)cos(y) + sin(y)cos(z) + sin(z)cos(x)") == arithmetic::ia);
  CHECK(suited("x^2 + y^2 + z^2 - 1 + 0.01 sin(10x)") == arithmetic::ia);
  CHECK(suited(union_of_balls(20)) == arithmetic::raa); // 19 min
  CHECK(suited(union_of_balls(21)) == arithmetic::ia);  // 20 min
  CHECK(suited("max(x^2 + y^2 + z^2 - 1, 0.25 - x^2 - y^2)") == arithmetic::raa);
  // Folded away, a constant's min and sin do not count.
  CHECK(suited("x^2 + y^2 + z^2 - min(1, 2) + sin(0)") == arithmetic::raa);
}

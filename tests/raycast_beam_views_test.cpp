// Tests for the tile pass of rangecast/raycast.hpp (beams) at the edges of
// the camera: fields of view from 1e-4 to 179.9 degrees, eyes from inside
// the box to a million box sizes away, images much wider than tall. The
// promises the tile pass stands on are checked exactly, in rationals: every
// pixel's direction, taken to unit depth, lies within direction_slack of
// F + u R + v U, and every end of a ray's box overlap lies in clip_box. Then
// whole frames with beams must agree with the per-ray frames, in IA, AA
// and reduced AA, and the hand-off from tile to pixel must keep std::clamp's
// and the root search's preconditions (this file runs in the hardened build).
#include "catch.hpp"

#include "agreement.hpp"
#include "raycast_support.hpp"
#include "sanitizer.hpp"
#include "test_support.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <array>
#include <cmath>
#include <string>

namespace {

using Q = boost::multiprecision::cpp_rational; // from a double: exact

/// A camera looking at the origin from `distance` along a direction that
/// no axis rounds exactly, with a field of view of `fov` degrees.
camera tilted_camera(double distance, double fov) {
  const glm::dvec3 from = glm::normalize(glm::dvec3(0.37, -0.81, 0.45));
  return {distance * from, glm::dvec3(0.0), glm::dvec3(0.11, 0.23, 0.97), fov};
}

/// The field of view at which a box of radius r at distance d just fills
/// the frame's height.
double filling_fov(double r, double d) { return 2 * std::atan(r / d) * 180 / 3.141592653589793; }

struct view_case {
  double distance, fov;
  int width, height;
};

/// The views the tests below walk: wide angles from inside and just outside
/// the box, the default, and far eyes with tiny fields of view.
std::vector<view_case> views() {
  std::vector<view_case> out;
  for (const double fov : {1.0, 32.0, 90.0, 150.0, 170.0, 179.0, 179.9})
    out.push_back({1.6, fov, 25, 25}); // odd: a pixel looks straight ahead
  out.push_back({1.6, 179.0, 65, 9});  // much wider than tall: |u| near 800
  for (const double d : {1e3, 1e6})
    out.push_back({6 * d, filling_fov(2.0, 6 * d), 24, 24});
  return out;
}

std::string describe(const view_case& c) {
  return "eye at " + std::to_string(c.distance) +
         (c.fov > 0 ? ", fov " + std::to_string(c.fov) : ", ortho " + std::to_string(-c.fov)) +
         ", " + std::to_string(c.width) + "x" + std::to_string(c.height);
}

/// |a - b| as a rational.
Q distance(const Q& a, const Q& b) { return a > b ? Q(a - b) : Q(b - a); }

} // namespace

TEST_CASE("every pixel's direction lies within direction_slack of F + u R + v U, exactly",
          "[raycast][beams][views]") {
  // The largest deviation seen, as a fraction of the slack, and of the
  // old bound 64 eps (1 + |u| + |v|), which wide views exceed.
  double worst_of_slack = 0, worst_of_old = 0;
  rctest::rng g(20261218);
  const int samples = int(400 / rctest::sanitizer_divisor);
  for (const view_case& c : views()) {
    const image_plane plane(tilted_camera(c.distance, c.fov), c.width, c.height);
    const glm::dvec3 f = plane.forward, r = plane.right, up = plane.up;
    const auto check_pixel = [&](int i, int j) {
      const double u = plane.u(i), v = plane.v(j);
      const double slack = detail::direction_slack(f, r, up)(std::abs(u), std::abs(v));
      REQUIRE(slack < 1e-6);
      const glm::dvec3 dir = plane.direction(u, v);
      const Q forward = Q(dir.x) * Q(f.x) + Q(dir.y) * Q(f.y) + Q(dir.z) * Q(f.z);
      const double old =
          64 * std::numeric_limits<double>::epsilon() * (1 + std::abs(u) + std::abs(v));
      for (int k = 0; k < 3; ++k) {
        const Q exact = Q(f[k]) + Q(u) * Q(r[k]) + Q(v) * Q(up[k]);
        const Q deviation = distance(Q(dir[k]) / forward, exact);
        INFO(describe(c) << ", pixel " << i << "," << j << ", axis " << k << ": deviation "
                         << double(deviation) << ", slack " << slack);
        CHECK(deviation <= Q(slack));
        worst_of_slack = std::max(worst_of_slack, double(deviation / slack));
        worst_of_old = std::max(worst_of_old, double(deviation / old));
      }
    };
    // The corners (largest |u| and |v|) and pixels at random.
    for (const int i : {0, c.width - 1})
      for (const int j : {0, c.height - 1})
        check_pixel(i, j);
    for (int n = 0; n < samples / int(views().size()); ++n)
      check_pixel(int(g.next() % std::uint64_t(c.width)), int(g.next() % std::uint64_t(c.height)));
  }
  INFO("largest deviation: " << worst_of_slack << " of the slack, " << worst_of_old
                             << " of 64 eps (1 + |u| + |v|)");
  CHECK(worst_of_slack <= 1);
  CHECK(worst_of_slack > 1e-2); // and not vacuous: met within a factor 100 (0.12 when written)
  CHECK(worst_of_old > 1);      // the views where the old bound failed are still tried
}

TEST_CASE("parallel rays' points lie within parallel_slack of the chunks' points, exactly",
          "[raycast][beams][views][ortho]") {
  // Orthographic views from near and far eyes, small and large heights.
  double worst_origin = 0;
  for (const double eye_distance : {1.6, 1e3, 1e6})
    for (const double height : {1e-3, 2.0, 1e4}) {
      camera c = tilted_camera(eye_distance, 32);
      c.ortho_height = height;
      const image_plane plane(c, 31, 17);
      const glm::dvec3 f = plane.forward, r = plane.right, up = plane.up;
      const detail::parallel_slack slack(c.eye, f, r, up);
      for (int j = 0; j < plane.height; j += 4)
        for (int i = 0; i < plane.width; i += 5) {
          const double u = plane.u(i), v = plane.v(j);
          const glm::dvec3 dir = plane.direction(i, j), o = plane.origin(i, j);
          REQUIRE(dir == f);
          const double origin_slack = slack.origin(std::abs(u), std::abs(v));
          const Q forward = Q(dir.x) * Q(f.x) + Q(dir.y) * Q(f.y) + Q(dir.z) * Q(f.z);
          for (int k = 0; k < 3; ++k) {
            INFO("eye at " << eye_distance << ", height " << height << ", pixel " << i << "," << j
                           << ", axis " << k);
            // D = dir / (dir . F) against F
            CHECK(distance(Q(dir[k]) / forward, Q(f[k])) <= Q(slack.direction()));
            const Q exact = Q(c.eye[k]) + Q(u) * Q(r[k]) + Q(v) * Q(up[k]);
            const Q off = distance(Q(o[k]), exact);
            CHECK(off <= Q(origin_slack));
            if (origin_slack > 0) worst_origin = std::max(worst_origin, double(off / origin_slack));
          }
        }
    }
  INFO("largest origin deviation: " << worst_origin << " of the slack");
  CHECK(worst_origin <= 1);
  CHECK(worst_origin > 1e-3); // not vacuous
}

TEST_CASE("direction_slack gives up where its bound does not hold", "[raycast][beams][views]") {
  const glm::dvec3 f(0, 0, 1), r(1, 0, 0), up(0, 1, 0);
  CHECK(detail::direction_slack(f, r, up)(0, 0) > 0);
  // It grows as (1 + |u| + |v|)^2: a few ulps of the directions' size at 1e3.
  CHECK(detail::direction_slack(f, r, up)(1e3, 1e3) < 1e-8);
  CHECK(std::isinf(detail::direction_slack(f, r, up)(1e16, 0)));
  // A basis that is not orthonormal widens it: the defects count.
  const glm::dvec3 skewed = glm::normalize(glm::dvec3(1, 0, 1e-9));
  CHECK(detail::direction_slack(f, skewed, up)(100, 100) >
        100 * detail::direction_slack(f, r, up)(100, 100));
  // The frames the tile pass serves stay well inside the bound: at its
  // widest, a millionth of the directions' size (about 2^26).
  const double widest = detail::beam_max_plane_coordinate;
  CHECK(detail::direction_slack(f, r, up)(widest, widest) < 1e-6 * widest);
}

TEST_CASE("every end of a ray's box overlap lies in clip_box, for near and far eyes",
          "[raycast][beams][views]") {
  rctest::rng g(7);
  for (const view_case& c : views()) {
    scene s;
    s.bounds = {glm::dvec3(-2.0), glm::dvec3(2.0)};
    s.view = tilted_camera(c.distance, c.fov);
    const double far = detail::far_plane(s);
    const box cut = detail::clip_box(s, far);
    const image_plane plane(s.view, c.width, c.height);
    std::size_t ends = 0;
    for (int n = 0; n < int(200 / rctest::sanitizer_divisor); ++n) {
      const int i = int(g.next() % std::uint64_t(c.width)),
                j = int(g.next() % std::uint64_t(c.height));
      const glm::dvec3 dir = plane.direction(i, j);
      const auto span = clip(s.bounds, s.view.eye, dir);
      if (!span) continue;
      for (const double t : {span->first, span->second}) {
        ++ends;
        for (int k = 0; k < 3; ++k) {
          const Q at = Q(s.view.eye[k]) + Q(t) * Q(dir[k]);
          INFO(describe(c) << ", pixel " << i << "," << j << ", t " << t << ", axis " << k);
          CHECK(at >= Q(cut.lo[k]));
          CHECK(at <= Q(cut.hi[k]));
        }
      }
    }
    INFO(describe(c));
    CHECK(ends > 0);
  }
}

TEST_CASE("every end of a parallel ray's box overlap lies in clip_box",
          "[raycast][beams][views][ortho]") {
  rctest::rng g(11);
  for (const double distance : {1.6, 1e3, 1e6})
    for (const double height : {1e-3, 3.0, 1e4}) {
      scene s;
      s.bounds = {glm::dvec3(-2.0), glm::dvec3(2.0)};
      s.view = tilted_camera(distance, 32);
      s.view.ortho_height = height;
      const image_plane plane(s.view, 29, 23);
      const double far = detail::far_plane(s);
      const box cut = detail::clip_box(s, far, std::abs(plane.u(0)) + std::abs(plane.v(0)));
      std::size_t ends = 0;
      for (int n = 0; n < 100; ++n) {
        const int i = int(g.next() % 29u), j = int(g.next() % 23u);
        const glm::dvec3 dir = plane.direction(i, j), o = plane.origin(i, j);
        const auto span = clip(s.bounds, o, dir);
        if (!span) continue;
        for (const double t : {span->first, span->second}) {
          ++ends;
          for (int k = 0; k < 3; ++k) {
            const Q at = Q(o[k]) + Q(t) * Q(dir[k]);
            INFO("eye at " << distance << ", height " << height << ", t " << t << ", axis " << k);
            CHECK(at >= Q(cut.lo[k]));
            CHECK(at <= Q(cut.hi[k]));
          }
        }
      }
      INFO("eye at " << distance << ", height " << height);
      // A view 1e-3 tall may pass beside the box, one 1e4 tall between its pixels.
      if (height == 3.0) CHECK(ends > 0);
    }
}

TEST_CASE("the hand-off from tile to pixel keeps from <= first_end <= to, or is empty",
          "[raycast][beams][views]") {
  detail::beam_ray r;
  r.t0 = 1;
  r.t1 = 2;
  r.forward = interval<double>(0.5); // depth s = t / 2
  const auto rest = [&](double front, double reach) {
    r.front = front;
    r.reach = reach;
    return r.rest();
  };
  // The front passed the exit (s = 1.5 is t = 3): the whole ray is proven empty.
  CHECK(rest(1.5, 1.5).empty());
  CHECK(rest(1.5, 0.1).empty());
  // Otherwise the search starts at the front (rounded down: an ulp early is
  // safe, late is not), or at the entry if that is later.
  const auto near = [](double x, double y) { return std::abs(x - y) < 1e-12; };
  CHECK(rest(0.0, 0.8).from == 1.0);
  const auto mid = rest(0.75, 0.8);
  CHECK_FALSE(mid.empty());
  CHECK(mid.from <= 1.5);
  CHECK(near(mid.from, 1.5));
  CHECK(mid.first_end >= 1.6);
  CHECK(near(mid.first_end, 1.6));
  CHECK(mid.to == 2.0);
  // The first piece ends inside [from, to] whatever the reach says.
  CHECK(rest(0.75, 5.0).first_end == 2.0);
  CHECK(rest(0.75, 0.1).first_end == rest(0.75, 0.1).from);
  CHECK(rest(0.75, std::numeric_limits<double>::quiet_NaN()).first_end == 2.0);
  CHECK(rest(0.75, std::numeric_limits<double>::infinity()).first_end == 2.0);
  // The front exactly at the exit leaves the exit itself.
  const auto at_exit = rest(1.0, 1.0);
  CHECK_FALSE(at_exit.empty());
  CHECK(at_exit.from <= 2.0);
  CHECK(at_exit.first_end == 2.0);
}

namespace {

/// A sphere or a torus, chosen at run time: one type, one ray caster per
/// arithmetic.
struct sphere_or_torus {
  bool torus;
  template <class V>
  V operator()(const V& x, const V& y, const V& z) const {
    using rangecast::sqr;
    if (torus) return sqr(sqr(x) + sqr(y) + sqr(z) - 1.25) - 4 * (sqr(x) + sqr(y));
    return sqr(x) + sqr(y) + sqr(z) - 1.0;
  }
};

template <class X>
void check_views(const char* arith) {
  std::vector<view_case> cases = views();
  // Orthographic (fov < 0 here: its height is -fov): near and far eyes, a
  // view filling the frame, a sliver of it, and the box small inside.
  for (const double distance : {1.6, 1e3})
    for (const double height : {0.05, 4.5, 20.0})
      cases.push_back({distance, -height, 25, 21}); // odd: the centre ray through the origin
  for (const view_case& c : cases)
    for (const bool torus : {false, true}) {
      scene s;
      s.bounds = {glm::dvec3(-2.0), glm::dvec3(2.0)};
      s.view = tilted_camera(c.distance, c.fov > 0 ? c.fov : 32);
      if (c.fov < 0) s.view.ortho_height = -c.fov;
      render_options o;
      o.width = c.width;
      o.height = c.height;
      o.threads = 2;
      const sphere_or_torus h{torus};
      o.beams = false;
      const frame ray = render<X>(h, s, o);
      o.beams = true;
      const frame beam = render<X>(h, s, o);
      check_frame(beam, s, o);
      const bench::agreement a =
          bench::compare_frames(ray, beam, o.tolerance * s.bounds.diagonal());
      std::size_t hits = 0;
      for (const pixel_status p : beam.status)
        hits += p != pixel_status::miss;
      INFO(arith << ", " << (torus ? "torus" : "sphere") << ", " << describe(c) << ": " << hits
                 << " hits, " << beam.totals.beam_evaluations << " tile evaluations, "
                 << a.proven_both << " proven by both; "
                 << (a.broken.empty() ? std::string("none broken") : a.broken.front()));
      CHECK(a.broken.empty());
      CHECK(a.unproven.size() <= a.compared / 100 + 2);
      CHECK(hits > 0);                         // each view sees the surface
      CHECK(beam.totals.beam_evaluations > 0); // and the tile pass ran
    }
}

} // namespace

TEST_CASE("beams agree with per-ray from 1e-4 to 179.9 degrees and from near and far: IA",
          "[raycast][beams][views]") {
  check_views<interval<>>("ia");
}

TEST_CASE("beams agree with per-ray from 1e-4 to 179.9 degrees and from near and far: AA",
          "[raycast][beams][views]") {
  check_views<affine<double, 16>>("aa");
}

TEST_CASE("beams agree with per-ray from 1e-4 to 179.9 degrees and from near and far: "
          "reduced AA",
          "[raycast][beams][views]") {
  check_views<reduced_affine<>>("raa");
}

TEST_CASE("a view wider than the tile pass serves is cast per ray", "[raycast][beams][views]") {
  scene s;
  s.bounds = {glm::dvec3(-2.0), glm::dvec3(2.0)};
  s.view = tilted_camera(1.6, 179.9999999);
  render_options o;
  o.width = o.height = 15; // odd: the centre pixel looks straight ahead
  const frame f = render<reduced_affine<>>(sphere_or_torus{false}, s, o);
  check_frame(f, s, o);
  CHECK(f.totals.beam_evaluations == 0);
  CHECK(f.totals.hits > 0);
}

// Tests for the packets of raycast.hpp (render_options::packets): the pixel
// stage computing several pixels per step (a tile row's rays, the hits'
// normals and shading) renders the frame of one pixel at a time, bit for
// bit, in every plane and total: on every Table 1 surface, compiled (the
// renderer's own ray casters, rangecast_catalog) and parsed, in IA, AA and
// reduced AA, in both ray domains and both views; on random quadrics,
// quartics and CSG models (their tapes shrinking or not); at image sizes
// that leave partial tiles and partial packets; with the AVX2 copies and
// without; and the shading lanes at the gradients' edges. One pixel at a
// time is the reference.
#include "catch.hpp"

#include "catalog_render.hpp"
#include "csg_support.hpp"
#include "raycast_support.hpp"

#include <rangecast/expression.hpp>

#include <cstring>
#include <limits>
#include <string>

namespace {

render_options with_packets(render_options o, bool packets) {
  o.packets = packets;
  return o;
}

/// h rendered in reduced AA and in IA, packets against one pixel at a time.
void check_tape(const expression& h, const scene& s, render_options o) {
  for (const bool shrink : {true, false}) {
    o.shrink_tapes = shrink;
    using raa = number_type_t<arithmetic::raa>;
    using ia = number_type_t<arithmetic::ia>;
    const frame a = render<raa>(h, s, with_packets(o, true)),
                b = render<raa>(h, s, with_packets(o, false));
    check_same_frame(a, b);
    const frame c = render<ia>(h, s, with_packets(o, true)),
                d = render<ia>(h, s, with_packets(o, false));
    check_same_frame(c, d);
  }
}

scene unit_view() {
  scene s;
  s.bounds = {glm::dvec3(-1.0), glm::dvec3(1.0)};
  s.view.eye = {2.6, -3.4, 2.2};
  s.view.fov_degrees = 36;
  return s;
}

} // namespace

TEST_CASE("packets render the frame of one pixel at a time: Table 1, compiled and parsed",
          "[raycast][packets]") {
  for (const arithmetic a : {arithmetic::ia, arithmetic::aa, arithmetic::raa})
    for (const ray_domain domain : {ray_domain::box, ray_domain::far_plane}) {
      render_options o;
      o.width = 37; // partial tiles, and rows of 16 + 16 + 5 pixels
      o.height = 29;
      o.arith = a;
      o.domain = domain;
      o.threads = 2;
      surfaces::for_each([&](auto surface) {
        INFO(surface.name << ", " << to_string(a)
                          << (domain == ray_domain::box ? ", box" : ", far"));
        const frame p = examples::render_catalog(surface.name, with_packets(o, true));
        const frame q = examples::render_catalog(surface.name, with_packets(o, false));
        CHECK(p.totals.hits > 0);
        check_same_frame(p, q);
        if (a == arithmetic::raa && domain == ray_domain::box) // a tape's normals in packets
          check_tape(parse(surface.equation), surface.view(), o);
      });
    }
}

TEST_CASE("packets render the frame of one pixel at a time: random quadrics, quartics, CSG",
          "[raycast][packets]") {
  rctest::rng g(20261218);
  const scene s = unit_view();
  render_options o;
  o.width = 43;
  o.height = 35;
  o.threads = 2;
  const auto c = [&](double lo, double hi) { return rctest::number(g.uniform(lo, hi)); };
  for (int round = 0; round < 6; ++round) {
    const std::string quadric = c(0.3, 2) + "x^2 + " + c(-1, 2) + "y^2 + " + c(0.3, 2) + "z^2 + " +
                                c(-1, 1) + "xy + " + c(-1, 1) + "z - " + c(0.1, 0.6);
    const std::string quartic = "x^4 + y^4 + z^4 - " + c(0.5, 1.5) + "(x^2 + y^2 + z^2) + " +
                                c(-0.2, 0.4) + " + " + c(-0.5, 0.5) + "xyz";
    const std::string model = rctest::csg(g, 2);
    for (const std::string& text : {quadric, quartic, model}) {
      INFO(text);
      check_tape(parse(text), s, o);
    }
  }
}

TEST_CASE("the pixel stage's AVX2 copies render the frame of the build's own, in both views",
          "[raycast][packets]") {
  const bool cpu = detail::avx2_dispatch();
  if (!cpu) WARN("no AVX2 copy runs here (not x86-64, built for AVX2, or the CPU lacks it)");
  render_options o;
  o.width = 37;
  o.height = 29;
  o.threads = 2;
  surfaces::for_each([&](auto surface) {
    for (const bool ortho : {false, true})
      for (const ray_domain domain : {ray_domain::box, ray_domain::far_plane}) {
        INFO(surface.name << (ortho ? ", orthographic" : "")
                          << (domain == ray_domain::box ? ", box" : ", far"));
        scene view = surface.view();
        if (ortho) view.view.ortho_height = 1.2 * glm::length(view.bounds.hi - view.bounds.lo);
        o.domain = domain;
        o.packets = true;
        const frame a = examples::render_catalog(surface.name, o, view);
        const frame b = [&] {
          const detail::dispatch_to own_copy(false);
          return examples::render_catalog(surface.name, o, view);
        }();
        o.packets = false; // and one pixel at a time, the reference
        const frame c = examples::render_catalog(surface.name, o, view);
        CHECK(a.totals.hits > 0);
        check_same_frame(a, b);
        check_same_frame(a, c);
      }
  });
}

TEST_CASE("hits shaded in lanes: unit_normal and shade, bit for bit, at the edges",
          "[raycast][packets]") {
  // Gradients a pixel can meet: ordinary, facing away from the viewer,
  // vanishing (of either sign), tiny (a length that underflows), huge
  // (overflows), infinite, NaN; directions along the light, against it,
  // tangent to the first gradient, and NaN.
  const double inf = std::numeric_limits<double>::infinity(),
               nan = std::numeric_limits<double>::quiet_NaN();
  const glm::dvec3 gradients[] = {
      {0.3, -1.2, 0.8}, {0, 0, 0},   {-0.0, -0.0, -0.0}, {1e-200, 0, 0},   {1e300, 1e300, 0},
      {inf, 0, 1},      {nan, 1, 0}, {-2, 0.5, 0.1},     {-0.0, 0, -1e-3}, {5, 5, 5}};
  scene s;
  const glm::dvec3 light = glm::normalize(s.sun.direction);
  const glm::dvec3 dirs[] = {glm::normalize(glm::dvec3(0.2, 0.9, -0.4)),
                             -light,
                             light,
                             glm::normalize(glm::dvec3(-1, 0.1, 0.3)),
                             glm::normalize(glm::cross(gradients[0], glm::dvec3(0, 0, 1))),
                             {nan, 0, 0}};
  const bool cpu = detail::avx2_dispatch();
  std::size_t lane = 0, lanes_checked = 0, singular = 0;
  detail::hit_lanes l{};
  glm::dvec3 g_of[detail::pixel_lanes], d_of[detail::pixel_lanes];
  const auto run = [&] {
    for (const bool copy : {cpu, false}) {
      const detail::dispatch_to this_copy(copy);
      detail::hit_lanes out = l;
      detail::shade_lanes(s.color, light, out);
      for (std::size_t k = 0; k < lane; ++k) {
        const auto normal = unit_normal(g_of[k]);
        const glm::vec3 expect(shade(s, light, normal.value_or(-d_of[k]), d_of[k]));
        const glm::vec3 got(out.color[0][k], out.color[1][k], out.color[2][k]);
        CHECK(std::memcmp(&expect, &got, sizeof got) == 0);
        CHECK(out.singular[k] == !normal);
        singular += !normal;
        ++lanes_checked;
      }
    }
    lane = 0;
  };
  for (const glm::dvec3& g : gradients)
    for (const glm::dvec3& d : dirs) {
      for (int a = 0; a < 3; ++a) {
        l.g[a][lane] = g[a];
        l.dir[a][lane] = d[a];
      }
      g_of[lane] = g;
      d_of[lane] = d;
      if (++lane == std::size_t(detail::pixel_lanes)) run();
    }
  run();
  CHECK(lanes_checked == 2 * std::size(gradients) * std::size(dirs));
  // Singular: the two vanishing, the underflowing, overflowing, infinite and NaN gradients.
  CHECK(singular == 2 * 6 * std::size(dirs));
}

// Tests for rangecast/raycast.hpp and rangecast/scene.hpp: clip, the option
// checks, the sphere against its closed form for every arithmetic, method,
// rounding and ray domain, surface normals, cast_ray.
#include "catch.hpp"

#include "raycast_support.hpp"

TEST_CASE("clip: the ray's part inside a box", "[raycast][clip]") {
  const box b{glm::dvec3(-1.0), glm::dvec3(1.0)};
  const auto near = [](const std::optional<std::pair<double, double>>& span, double enter,
                       double exit) {
    REQUIRE(span);
    CHECK(span->first == Approx(enter).margin(1e-12));
    CHECK(span->second == Approx(exit).margin(1e-12));
  };

  SECTION("head on, from outside") {
    near(clip(b, {0, 0, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {-3, 0, 0}, {1, 0, 0}), 2, 4);
  }
  SECTION("from inside: the span starts at 0") {
    near(clip(b, {0, 0, 0}, {1, 0, 0}), 0, 1);
    near(clip(b, {0.5, 0.5, 0.5}, {0, -1, 0}), 0, 1.5);
  }
  SECTION("along the diagonal") {
    const double s3 = std::sqrt(3.0);
    near(clip(b, glm::dvec3(-3), glm::normalize(glm::dvec3(1))), 2 * s3, 4 * s3);
  }
  SECTION("parallel to two slabs, inside them") {
    near(clip(b, {0.5, -0.25, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {0.5, -0.25, 5}, {-0.0, 0, -1}), 4, 6);
  }
  SECTION("parallel to a slab, in its boundary plane: inside (0 * inf is NaN there)") {
    near(clip(b, {1, 0, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {-1, 0, 5}, {0, 0, -1}), 4, 6);
    near(clip(b, {-1, 1, 5}, {0, 0, -1}), 4, 6);
  }
  SECTION("parallel to a slab, outside it: a miss whatever the zero's sign") {
    CHECK_FALSE(clip(b, {2, 0, 5}, {0, 0, -1}));
    CHECK_FALSE(clip(b, {-2, 0, 5}, {0, 0, -1}));
    CHECK_FALSE(clip(b, {2, 0, 5}, {-0.0, 0, -1}));
    CHECK_FALSE(clip(b, {-2, 0, 5}, {-0.0, 0, -1}));
    CHECK_FALSE(clip(b, {0, 1.5, 5}, {0, 0, -1}));
  }
  SECTION("misses") {
    CHECK_FALSE(clip(b, {0, 0, 5}, {0, 0, 1}));                           // the box is behind
    CHECK_FALSE(clip(b, {0, 0, -5}, {0, 0, -1}));                         // behind, the other side
    CHECK_FALSE(clip(b, {3, 0, 0}, glm::normalize(glm::dvec3(0, 1, 1)))); // passes beside it
    CHECK_FALSE(clip(b, {0, 0, 3}, glm::normalize(glm::dvec3(1, 0, -0.2))));
  }
  SECTION("a box off the origin") {
    const box c{{1, 2, 3}, {2, 4, 7}};
    near(clip(c, {1.5, 3, 0}, {0, 0, 1}), 3, 7);
    near(clip(c, {1.5, 0, 5}, {0, 1, 0}), 2, 4);
    CHECK_FALSE(clip(c, {0, 0, 0}, {1, 0, 0}));
  }
}

TEST_CASE("render rejects a bad size or tolerance", "[raycast][options]") {
  const surfaces::sphere s;
  const scene view = s.view();
  const auto with = [](int w, int h, double tolerance) {
    render_options o;
    o.width = w;
    o.height = h;
    o.tolerance = tolerance;
    return o;
  };
  CHECK_THROWS_AS(render(s, view, with(0, 8, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 0, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(0, 0, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(-5, 8, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, (1 << 20) + 1, 1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, 0)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, -1)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, -1e-4)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, 1)), std::invalid_argument);
  CHECK_THROWS_AS(render(s, view, with(8, 8, std::numeric_limits<double>::quiet_NaN())),
                  std::invalid_argument);
  CHECK_NOTHROW(render(s, view, with(1, 1, 1e-4)));
  CHECK_NOTHROW(render(s, view, with(3, 2, 0.5)));
}

TEST_CASE("the sphere against its closed form", "[raycast][sphere]") {
  const surfaces::sphere s;
  const scene view = s.view();
  constexpr int size = 48;
  std::size_t renders = 0, tolerated_total = 0, worst = 0;
  for (const config& c : all_configs()) {
    for (const rounding_mode r : {rounding_mode::outward, rounding_mode::none}) {
      for (const ray_domain d : {ray_domain::box, ray_domain::far_plane}) {
        render_options o = options_for(c, size);
        o.rounding = r;
        o.domain = d;
        INFO(name_of(c) << (r == rounding_mode::outward ? ", outward" : ", no rounding")
                        << (d == ray_domain::box ? ", box" : ", far plane"));
        const frame f = render(s, view, o);
        check_frame(f, view, o);
        ++renders;

        const double tol = o.tolerance * view.bounds.diagonal();
        // Only rays this close to tangency may disagree with the closed form.
        const double tangent_band = 4 * tol;
        std::size_t hits = 0, tolerated = 0, lost = 0, untolerated = 0, depth_errors = 0;
        double depth_error = 0;
        for (int j = 0; j < size; ++j) {
          for (int i = 0; i < size; ++i) {
            const std::size_t k = std::size_t(j) * size + std::size_t(i);
            const sphere_truth truth =
                sphere_hit(view.view.eye, ray_direction(view.view, size, size, i, j));
            const bool near_tangent = std::abs(truth.distance - 1) < tangent_band;
            hits += truth.t.has_value();
            if (is_hit(f, k) != truth.t.has_value()) {
              // A root is never lost where rounding is outward: only a ray that
              // grazes the sphere to within rounding may be missed.
              if (truth.t && r == rounding_mode::outward && 1 - truth.distance > 1e-12) ++lost;
              if (near_tangent)
                ++tolerated;
              else
                ++untolerated;
              continue;
            }
            if (!truth.t) continue;
            const double error = std::abs(double(f.depth[k]) - *truth.t);
            // A verified hit encloses the root to the tolerance; an unproven
            // one (a tangent ray) only says no root lies before it.
            if (f.status[k] == pixel_status::verified || !near_tangent) {
              depth_error = std::max(depth_error, error);
              if (error > tol + 1e-6 * *truth.t) ++depth_errors;
            } else if (error > tol) {
              ++tolerated;
            }
          }
        }
        CAPTURE(hits, tolerated, lost, untolerated, depth_errors, depth_error, tol);
        CHECK(hits > std::size_t(size * size / 8));
        CHECK(lost == 0);
        CHECK(untolerated == 0);
        CHECK(depth_errors == 0);
        CHECK(tolerated <= 6);
        tolerated_total += tolerated;
        worst = std::max(worst, tolerated);
      }
    }
  }
  std::printf("sphere: %zu renders of %dx%d, %zu near-tangent pixels tolerated (at most %zu in "
              "one)\n",
              renders, size, size, tolerated_total, worst);
}

TEST_CASE("an orthographic view of the sphere against its closed form", "[raycast][ortho]") {
  const surfaces::sphere s;
  scene view = s.view();
  view.view.ortho_height = 2.5;
  constexpr int width = 41, height = 33;
  SECTION("the rays: parallel to the view, from the plane through the eye") {
    const glm::dvec3 forward = glm::normalize(view.view.target - view.view.eye);
    for (const auto& [i, j] : {std::pair{0, 0}, std::pair{20, 16}, std::pair{40, 32}}) {
      CHECK(ray_direction(view.view, width, height, i, j) == forward);
      const glm::dvec3 o = ray_origin(view.view, width, height, i, j);
      CHECK(std::abs(glm::dot(o - view.view.eye, forward)) < 1e-14);
    }
    // The centre pixel's ray starts at the eye; the corners' span the height.
    CHECK(glm::length(ray_origin(view.view, width, height, 20, 16) - view.view.eye) < 1e-14);
    const double span = glm::length(ray_origin(view.view, width, height, 0, 0) -
                                    ray_origin(view.view, width, height, 0, height - 1));
    CHECK(span == Approx(2.5 * (height - 1) / height).epsilon(1e-12));
  }
  SECTION("every configuration finds the closed form's hits, with beams and per ray") {
    for (const config& c : all_configs())
      for (const ray_domain d : {ray_domain::box, ray_domain::far_plane})
        for (const bool beams : {true, false}) {
          render_options o = options_for(c, width);
          o.beams = beams;
          o.width = width;
          o.height = height;
          o.domain = d;
          INFO(name_of(c) << (d == ray_domain::box ? ", box" : ", far plane")
                          << (beams ? ", beams" : ", per ray"));
          const frame f = render(s, view, o);
          check_frame(f, view, o);
          const double tol = o.tolerance * view.bounds.diagonal();
          std::size_t hits = 0, wrong = 0, depth_errors = 0, tiled = 0;
          for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) {
              const std::size_t k = std::size_t(j) * width + std::size_t(i);
              const sphere_truth truth = sphere_hit(ray_origin(view.view, width, height, i, j),
                                                    ray_direction(view.view, width, height, i, j));
              tiled += f.beam_level[k] != 0;
              if (std::abs(truth.distance - 1) < 4 * tol) continue; // grazing rays
              hits += truth.t.has_value();
              if (is_hit(f, k) != truth.t.has_value()) {
                ++wrong;
                continue;
              }
              if (truth.t && std::abs(f.depth[k] - *truth.t) > tol + 1e-6 * *truth.t)
                ++depth_errors;
            }
          CAPTURE(hits, wrong, depth_errors, tiled);
          // The disc of radius 1 in a 2.5-tall view: about half the pixels.
          CHECK(hits > std::size_t(width * height / 3));
          CHECK(wrong == 0);
          CHECK(depth_errors == 0);
          CHECK((tiled > 0) == beams); // the tile pass serves parallel rays too
        }
  }
  SECTION("a bad height is refused; 0 is the pinhole") {
    render_options o;
    o.width = o.height = 8;
    for (const double bad : {-1.0, std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()}) {
      view.view.ortho_height = bad;
      CHECK_THROWS_AS(render(s, view, o), std::invalid_argument);
    }
    view.view.ortho_height = 0;
    CHECK(render(s, view, o).totals.hits > 0);
  }
}

TEST_CASE("surface normals: unit at regular points, none at singular ones", "[raycast][normal]") {
  SECTION("sphere: the normal is the position") {
    const surfaces::sphere s;
    for (const glm::dvec3 p :
         {glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(1, 2, -3))}) {
      const auto n = surface_normal(s, p);
      REQUIRE(n);
      CHECK(glm::length(*n) == Approx(1).margin(1e-14));
      CHECK(glm::length(*n - p) < 1e-14);
    }
  }
  SECTION("torus: radial on the outer equator, vertical on top of the tube") {
    const surfaces::torus t;
    const auto outer = surface_normal(t, {2.5, 0, 0});
    REQUIRE(outer);
    CHECK(glm::length(*outer - glm::dvec3(1, 0, 0)) < 1e-14);
    const auto top = surface_normal(t, {0, 1, 1.5});
    REQUIRE(top);
    CHECK(glm::length(*top - glm::dvec3(0, 0, 1)) < 1e-14);
  }
  SECTION("Steiner: singular at the origin and on the axes, regular elsewhere") {
    const surfaces::steiner s;
    CHECK_FALSE(surface_normal(s, {0, 0, 0}));
    CHECK_FALSE(surface_normal(s, {0, 0, 0.3}));
    CHECK_FALSE(surface_normal(s, {-0.7, 0, 0}));
    CHECK_FALSE(surface_normal(s, {0, 2, 0}));
    // (-1/3, -1/3, -1/3) lies on the surface (3/81 - 1/27 = 0); each partial
    // derivative there is 2x(y^2 + z^2) + yz = -4/27 + 3/27 = -1/27.
    const auto n = surface_normal(s, glm::dvec3(-1.0 / 3));
    REQUIRE(n);
    CHECK(glm::length(*n) == Approx(1).margin(1e-14));
    CHECK(glm::length(*n - glm::normalize(glm::dvec3(-1))) < 1e-12);
  }
  SECTION("a gradient that is not finite gives no normal") {
    const auto h = [](const auto& x, const auto& y, const auto& z) {
      return x * 1e308 * 1e308 + y + z;
    };
    CHECK_FALSE(surface_normal(h, {0, 0, 0}));
  }
}

TEST_CASE("cast_ray finds the sphere's first hit", "[raycast][cast_ray]") {
  const surfaces::sphere s;
  root_options ro;
  ro.tolerance = 1e-9;
  const auto r = cast_ray<interval<double>>(s, {0, 0, 5}, {0, 0, -1}, 0.0, 10.0, ro);
  REQUIRE(r.root);
  CHECK(r.root->t == Approx(4).margin(1e-9));
  CHECK(r.root->status == root_status::verified);
  const auto miss = cast_ray<affine<double, 16>>(s, {0, 2, 5}, {0, 0, -1}, 0.0, 10.0, ro);
  CHECK_FALSE(miss.root);
}

TEST_CASE("a blank frame: every plane filled, on any thread count", "[raycast][frame]") {
  scene s;
  s.background = {0.25, 0.5, 0.75};
  // 300 x 300 is past the size whose planes fill in parallel; 7 x 5 is not.
  for (const auto& [width, height] : {std::pair{300, 300}, std::pair{7, 5}})
    for (const unsigned threads : {1u, 2u, 3u}) {
      const frame f = detail::blank_frame(s, width, height, threads);
      const std::size_t n = std::size_t(width) * std::size_t(height);
      INFO(width << "x" << height << " on " << threads << " threads");
      REQUIRE(f.width == width);
      REQUIRE(f.height == height);
      REQUIRE(f.color.size() == n);
      REQUIRE(f.depth.size() == n);
      REQUIRE(f.cost.size() == n);
      REQUIRE(f.instructions.size() == n);
      REQUIRE(f.status.size() == n);
      REQUIRE(f.singular.size() == n);
      REQUIRE(f.beam_level.size() == n);
      std::size_t wrong = 0;
      for (std::size_t k = 0; k < n; ++k)
        wrong += f.color[k] != glm::vec3(s.background) ||
                 f.depth[k] != std::numeric_limits<double>::infinity() || f.cost[k] != 0 ||
                 f.instructions[k] != 0 || f.status[k] != pixel_status::miss ||
                 f.singular[k] != 0 || f.beam_level[k] != 0;
      CHECK(wrong == 0);
    }
}

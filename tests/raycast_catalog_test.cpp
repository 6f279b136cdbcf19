// Tests for rangecast/raycast.hpp on every Table 1 surface: finite frames,
// agreement between the configurations, thread-count independence, and
// Steiner's singular axes.
#include "catch.hpp"

#include "catalog_render.hpp"

#include "raycast_support.hpp"

TEST_CASE("every Table 1 surface: finite, agreeing, thread-independent", "[raycast][catalog]") {
  constexpr int size = 64;
  const std::vector<config> configs = all_configs();
  surfaces::for_each([&](auto surface) {
    const scene view = surface.view();
    const std::string name(surface.name);
    INFO(name);
    std::vector<frame> frames;
    for (const config& c : configs) {
      const render_options o = options_for(c, size);
      INFO(name_of(c));
      frames.push_back(examples::render_catalog(surface.name, o, rounding_mode::outward));
      check_frame(frames.back(), view, o);
    }

    // Which pixels hit: a hit one configuration verified (a proven root in
    // the box) no other may miss; the rest may differ only where no
    // configuration could prove its hit: tolerance-level near misses, which
    // lie on silhouettes (a neighbour some configuration misses) and are few.
    const std::size_t n = std::size_t(size) * size;
    const double tol = render_options{}.tolerance * view.bounds.diagonal();
    std::vector<std::size_t> hit_count(n, 0);
    std::size_t union_hits = 0, disputed = 0, interior = 0, lost = 0, depth_errors = 0, beyond = 0;
    double depth_spread = 0;
    for (std::size_t k = 0; k < n; ++k)
      for (const frame& f : frames)
        hit_count[k] += is_hit(f, k);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const std::size_t k = std::size_t(j) * size + std::size_t(i);
        std::size_t verified = 0;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const frame& f : frames) {
          if (f.status[k] == pixel_status::verified) {
            ++verified;
            lo = std::min(lo, f.depth[k]);
            hi = std::max(hi, f.depth[k]);
          }
        }
        union_hits += hit_count[k] > 0;
        if (hit_count[k] > 0 && hit_count[k] < frames.size()) {
          ++disputed;
          if (verified > 0) ++lost;
          bool silhouette = false;
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              const int ni = i + di, nj = j + dj;
              if (ni < 0 || nj < 0 || ni >= size || nj >= size ||
                  hit_count[std::size_t(nj) * size + std::size_t(ni)] < frames.size())
                silhouette |= di != 0 || dj != 0;
            }
          if (!silhouette) ++interior;
        }
        if (verified > 0) {
          // Verified hits all enclose the first root, so their depths agree,
          // and no configuration reports its first hit beyond that root.
          depth_spread = std::max(depth_spread, double(hi - lo));
          if (hi - lo > 2 * tol + 1e-6 * hi) ++depth_errors;
          for (const frame& f : frames)
            if (is_hit(f, k) && f.depth[k] > lo + 2 * tol + 1e-6 * lo) ++beyond;
        }
      }
    }
    CAPTURE(union_hits, disputed, interior, lost, depth_errors, beyond, depth_spread, tol);
    CHECK(union_hits > 0);
    CHECK(lost == 0);
    CHECK(interior == 0);
    CHECK(depth_errors == 0);
    CHECK(beyond == 0);
    CHECK(double(disputed) <= std::max(2.0, 0.02 * double(union_hits)));

    // Unit normals on every hit, recomputed from the stored depth.
    std::size_t normals = 0, singular = 0, bad_normals = 0;
    for (std::size_t fi = 0; fi < frames.size(); ++fi) {
      const frame& f = frames[fi];
      for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
          const std::size_t k = std::size_t(j) * size + std::size_t(i);
          if (!is_hit(f, k)) continue;
          const glm::dvec3 p =
              view.view.eye + double(f.depth[k]) * ray_direction(view.view, size, size, i, j);
          const auto normal = surface_normal(surface, p);
          if (!normal) {
            ++singular;
            continue;
          }
          ++normals;
          if (!(std::abs(glm::length(*normal) - 1) < 1e-12)) ++bad_normals;
        }
    }
    CAPTURE(normals, singular);
    CHECK(normals > 0);
    CHECK(bad_normals == 0);

    // The same bytes on one thread as on two, and as with progress reports.
    std::size_t thread_mismatches = 0;
    for (std::size_t fi = 0; fi < frames.size(); fi += 5) {
      render_options o = options_for(configs[fi], size, 1);
      const frame one = examples::render_catalog(surface.name, o, rounding_mode::outward);
      o.threads = 3;
      int calls = 0;
      o.progress = [&calls](std::size_t, std::size_t) { ++calls; };
      const frame three = examples::render_catalog(surface.name, o, rounding_mode::outward);
      CHECK(calls > 0);
      for (const frame* f : {&one, &three}) {
        const frame& two = frames[fi];
        const bool same = same_bytes(f->color, two.color) && same_bytes(f->depth, two.depth) &&
                          same_bytes(f->cost, two.cost) && same_bytes(f->status, two.status) &&
                          same_bytes(f->singular, two.singular) &&
                          same_stats(f->totals.stats, two.totals.stats) &&
                          f->totals.singular_normals == two.totals.singular_normals;
        if (!same) ++thread_mismatches;
      }
    }
    CHECK(thread_mismatches == 0);

    std::printf("%-18s %4zu hit pixels, %2zu disputed (%.1f%%), verified depth spread %.2g "
                "(tolerance %.2g), %zu singular normals\n",
                name.c_str(), union_hits, disputed,
                union_hits ? 100.0 * double(disputed) / double(union_hits) : 0.0, depth_spread, tol,
                frames.front().totals.singular_normals);
  });
}

TEST_CASE("any thread count gives the same frame", "[raycast][threads]") {
  const surfaces::torus t;
  render_options o = options_for({arithmetic::aa, root_method::hybrid_newton, true}, 24, 1);
  o.height = 8;
  const frame one = examples::render_catalog(t.name, o, rounding_mode::outward);
  REQUIRE(one.totals.hits > 0);
  // 0 is one per core; more threads than rows are not all started.
  for (const unsigned threads : {0u, 2u, 7u, 8u, 9u, 100000u}) {
    INFO(threads << " threads");
    o.threads = threads;
    const frame f = examples::render_catalog(t.name, o, rounding_mode::outward);
    check_same_frame(f, one);
  }
}

TEST_CASE("Steiner's axes: singular pixels stay finite and are counted", "[raycast][steiner]") {
  const surfaces::steiner s;
  SECTION("the default view") {
    render_options o = options_for({arithmetic::aa, root_method::pure, true}, 32);
    const scene view = s.view();
    const frame f = examples::render_catalog(s.name, o, rounding_mode::outward);
    check_frame(f, view, o);
    std::printf("steiner default view: %zu hits, %zu singular normals\n", f.totals.hits,
                f.totals.singular_normals);
  }
  SECTION("looking down the z axis: the centre ray runs along it") {
    // An odd size puts a pixel centre on the optical axis: its ray is
    // exactly (0, 0, -1), and h vanishes along all of it.
    scene view = s.view();
    view.view = camera{{0, 0, 3}, glm::dvec3(0), {0, 1, 0}, 30};
    for (const config& c : all_configs()) {
      INFO(name_of(c));
      const render_options o = options_for(c, 9);
      const frame f = render<rounding::outward>(s, view, o);
      check_frame(f, view, o);
      const std::size_t centre = 4 * 9 + 4;
      REQUIRE(ray_direction(view.view, 9, 9, 4, 4) == glm::dvec3(0, 0, -1));
      REQUIRE(is_hit(f, centre));
      CHECK(f.status[centre] != pixel_status::verified); // a double root: nothing to prove
      CHECK(f.depth[centre] == Approx(3 - 0.8).margin(2 * o.tolerance * view.bounds.diagonal()));
      CHECK(f.singular[centre] == 1);
      CHECK(f.totals.singular_normals >= 1);
      CHECK(is_finite(f.color[centre]));
    }
  }
}

// rangecast/raycast.hpp: ray casting an implicit surface h(x, y, z) = 0 with
// guaranteed first hits (the paper's Section 1).
//
// Per pixel: the ray E + t v, its domain (the box overlap, or the paper's
// [0, T]), the first root of f(t) = h(E + t v) by the chosen arithmetic and
// method, the normal from the gradient (dual numbers), two-sided Blinn-Phong
// shading. Rows run on all cores; every pixel depends on its ray alone, so the
// frame is bit-identical for any thread count. No file I/O here.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "affine.hpp"
#include "dual.hpp"
#include "interval.hpp"
#include "roots.hpp"
#include "scene.hpp"

namespace rangecast {

/// The number type inclusions are computed in.
enum class arithmetic {
  ia,  ///< interval<double>
  aa,  ///< affine<double, 16>: full AA for every Table 1 surface's symbol count or near it
  raa, ///< affine<double, 1>: reduced AA, the ray parameter's symbol only
};

enum class rounding_mode { outward, none };

/// Where along the ray roots are searched.
enum class ray_domain {
  box,       ///< the ray's overlap with the surface's box: fewer evaluations, same hits inside it
  far_plane, ///< the paper's [0, T], T the distance to the farthest box corner
};

inline const char* to_string(arithmetic a) noexcept {
  switch (a) {
  case arithmetic::ia:
    return "ia";
  case arithmetic::aa:
    return "aa";
  case arithmetic::raa:
    return "raa";
  }
  return "?";
}

struct render_options {
  int width = 512;
  int height = 512;
  arithmetic arith = arithmetic::aa;
  root_method method = root_method::pure;
  bool narrowing = true; ///< AA's parallelogram (the paper's "AA"; false gives "AA'")
  rounding_mode rounding = rounding_mode::outward;
  ray_domain domain = ray_domain::box;
  double tolerance = 1e-4; ///< root tolerance, relative to the box diagonal
  bool verify = true;      ///< prove hits where it is cheap (see root_options::verify)
  std::size_t max_evaluations = std::size_t(1) << 14; ///< per pixel
  unsigned threads = 0;                               ///< 0: one per core
  /// Called on the calling thread with (rows done, rows in all), now and then.
  std::function<void(int, int)> progress{};
};

/// What the search found for a pixel.
enum class pixel_status : std::uint8_t { miss, verified, tolerance, resolution, budget };

inline const char* to_string(pixel_status s) noexcept {
  switch (s) {
  case pixel_status::miss:
    return "miss";
  case pixel_status::verified:
    return "verified";
  case pixel_status::tolerance:
    return "tolerance";
  case pixel_status::resolution:
    return "resolution";
  case pixel_status::budget:
    return "budget";
  }
  return "?";
}

struct render_totals {
  root_stats stats; ///< summed over all pixels
  std::size_t pixels = 0;
  std::size_t hits = 0;
  std::size_t status_counts[5] = {}; ///< by pixel_status
  std::size_t singular_normals = 0;  ///< hits where the gradient vanished
  double seconds = 0;                ///< wall time of the render
};

/// One rendered image and what it cost; row-major, top row first.
struct frame {
  int width = 0, height = 0;
  std::vector<glm::vec3> color;    ///< linear RGB in [0, 1]
  std::vector<double> depth;       ///< t along the unit ray direction; +inf where missed
  std::vector<std::uint32_t> cost; ///< inclusion evaluations (F and G) per pixel
  std::vector<pixel_status> status;
  std::vector<std::uint8_t> singular; ///< 1 where the fallback normal was used
  render_totals totals;
};

/// A camera's image plane for a width x height image: the frame, set up once,
/// and the ray through any pixel.
struct image_plane {
  image_plane(const camera& c, int width, int height) noexcept
      : forward(glm::normalize(c.target - c.eye)), right(glm::normalize(glm::cross(forward, c.up))),
        up(glm::cross(right, forward)), half(std::tan(glm::radians(c.fov_degrees) / 2)),
        width(width), height(height) {}

  /// The unit direction of the ray through the centre of pixel (i, j).
  glm::dvec3 direction(int i, int j) const noexcept {
    const double u = (2.0 * (i + 0.5) / width - 1.0) * half * width / height;
    const double v = (1.0 - 2.0 * (j + 0.5) / height) * half;
    return glm::normalize(forward + u * right + v * up);
  }

  glm::dvec3 forward, right, up;
  double half; ///< tan of half the vertical field of view
  int width, height;
};

/// The unit direction of the ray through the centre of pixel (i, j).
inline glm::dvec3 ray_direction(const camera& c, int width, int height, int i, int j) noexcept {
  return image_plane(c, width, height).direction(i, j);
}

/// The unit normal of h at p, from the gradient by dual numbers; nullopt where
/// the gradient vanishes or is not finite (singular points, Steiner's axes).
template <class H>
std::optional<glm::dvec3> surface_normal(const H& h, const glm::dvec3& p) {
  using d = dual<double>;
  const glm::dvec3 g(h(d::variable(p.x), d(p.y), d(p.z)).derivative(),
                     h(d(p.x), d::variable(p.y), d(p.z)).derivative(),
                     h(d(p.x), d(p.y), d::variable(p.z)).derivative());
  const double length = glm::length(g);
  if (!(length > 0 && length < std::numeric_limits<double>::infinity())) return std::nullopt;
  return g / length;
}

/// Two-sided Blinn-Phong: the normal is turned towards the viewer, so inner
/// sides (seen through a cut box) are lit as well.
inline glm::dvec3 shade(const scene& s, glm::dvec3 normal, const glm::dvec3& dir) noexcept {
  if (glm::dot(normal, dir) > 0) normal = -normal;
  const glm::dvec3 to_light = glm::normalize(s.sun.direction);
  const glm::dvec3 halfway = glm::normalize(to_light - dir);
  const double diffuse = std::max(0.0, glm::dot(normal, to_light));
  const double specular = std::pow(std::max(0.0, glm::dot(normal, halfway)), 48.0);
  return glm::clamp(s.color * (0.18 + 0.82 * diffuse) + glm::dvec3(0.35 * specular), 0.0, 1.0);
}

/// The first hit of one ray: f(t) = h(origin + t dir) on [t0, t1].
template <class X, class H>
first_root_result<double> cast_ray(const H& h, const glm::dvec3& origin, const glm::dvec3& dir,
                                   double t0, double t1, const root_options& options) {
  const auto f = [&](const auto& t) {
    return h(origin.x + t * dir.x, origin.y + t * dir.y, origin.z + t * dir.z);
  };
  return first_root<X>(f, t0, t1, options);
}

namespace detail {

inline void check(const render_options& o) {
  constexpr int max_side = 1 << 15;
  if (o.width <= 0 || o.height <= 0 || o.width > max_side || o.height > max_side)
    throw std::invalid_argument("render: image size must be 1.." + std::to_string(max_side) +
                                " per side, got " + std::to_string(o.width) + "x" +
                                std::to_string(o.height));
  if (!(o.tolerance > 0 && o.tolerance < 1))
    throw std::invalid_argument(
        "render: tolerance must be in (0, 1) (relative to the box diagonal), got " +
        std::to_string(o.tolerance));
}

inline void check(const scene& s) {
  for (int axis = 0; axis < 3; ++axis)
    if (!(std::abs(s.bounds.lo[axis]) < 1e300 && std::abs(s.bounds.hi[axis]) < 1e300 &&
          s.bounds.lo[axis] < s.bounds.hi[axis]))
      throw std::invalid_argument(
          "render: the scene's box must be finite with lo < hi on every axis");
  const glm::dvec3 forward = s.view.target - s.view.eye;
  if (!(glm::length(forward) > 0) || !(glm::length(glm::cross(forward, s.view.up)) > 0))
    throw std::invalid_argument(
        "render: the camera needs eye != target and an up vector not along the view");
  if (!(s.view.fov_degrees > 0 && s.view.fov_degrees < 180))
    throw std::invalid_argument("render: the field of view must be in (0, 180) degrees, got " +
                                std::to_string(s.view.fov_degrees));
}

template <class X, class H>
frame render_with(const H& h, const scene& s, const render_options& o) {
  const auto start = std::chrono::steady_clock::now();
  frame out;
  out.width = o.width;
  out.height = o.height;
  const std::size_t n = std::size_t(o.width) * std::size_t(o.height);
  out.color.assign(n, glm::vec3(s.background));
  out.depth.assign(n, std::numeric_limits<double>::infinity());
  out.cost.assign(n, 0);
  out.status.assign(n, pixel_status::miss);
  out.singular.assign(n, 0);

  root_options ro;
  ro.tolerance = o.tolerance * s.bounds.diagonal();
  ro.method = o.method;
  ro.narrowing = o.narrowing;
  ro.verify = o.verify;
  ro.max_evaluations = o.max_evaluations;
  double far = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 c(corner & 1 ? s.bounds.hi.x : s.bounds.lo.x,
                       corner & 2 ? s.bounds.hi.y : s.bounds.lo.y,
                       corner & 4 ? s.bounds.hi.z : s.bounds.lo.z);
    far = std::max(far, glm::length(c - s.view.eye));
  }

  const image_plane plane(s.view, o.width, o.height);
  const auto render_row = [&](int j, root_stats& stats) {
    for (int i = 0; i < o.width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(o.width) + std::size_t(i);
      const glm::dvec3 dir = plane.direction(i, j);
      double t0 = 0, t1 = far;
      if (o.domain == ray_domain::box) {
        const auto span = clip(s.bounds, s.view.eye, dir);
        if (!span) continue;
        std::tie(t0, t1) = *span;
      }
      const auto result = cast_ray<X>(h, s.view.eye, dir, t0, t1, ro);
      stats += result.stats;
      out.cost[k] =
          std::uint32_t(std::min<std::size_t>(result.stats.inclusion_evaluations(), UINT32_MAX));
      if (!result.root) continue;
      const double t = result.root->t;
      out.status[k] = pixel_status(1 + int(result.root->status));
      out.depth[k] = t;
      const glm::dvec3 p = s.view.eye + t * dir;
      const auto normal = surface_normal(h, p);
      out.singular[k] = !normal;
      out.color[k] = glm::vec3(shade(s, normal.value_or(-dir), dir));
    }
  };

  // Rows go to whichever thread is free; each thread keeps its own counts.
  // No more threads than rows; fewer if the system refuses more (any count
  // gives the same frame).
  const unsigned threads =
      std::min(std::max(1u, o.threads ? o.threads : std::thread::hardware_concurrency()),
               unsigned(o.height));
  std::atomic<int> next_row{0}, rows_done{0};
  std::vector<root_stats> stats(threads);
  // The first exception of any thread stops the others and is rethrown here.
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto guarded = [&](auto&& body) {
    try {
      body();
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next_row = o.height;
    }
  };
  const auto work = [&](unsigned w) {
    guarded([&] {
      for (int j; (j = next_row.fetch_add(1)) < o.height; ++rows_done)
        render_row(j, stats[w]);
    });
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned w = 1; w < threads; ++w)
      pool.emplace_back(work, w);
  } catch (const std::system_error&) {
  }
  if (o.progress) {
    // The calling thread reports progress and renders too, a row at a time.
    guarded([&] {
      for (int j; (j = next_row.fetch_add(1)) < o.height; ++rows_done) {
        render_row(j, stats[0]);
        o.progress(rows_done.load() + 1, o.height);
      }
    });
  } else {
    work(0);
  }
  for (auto& t : pool)
    t.join();
  if (failure) std::rethrow_exception(failure);
  if (o.progress) o.progress(o.height, o.height);

  render_totals& totals = out.totals;
  for (const auto& st : stats)
    totals.stats += st;
  totals.pixels = n;
  for (std::size_t k = 0; k < n; ++k) {
    ++totals.status_counts[int(out.status[k])];
    totals.singular_normals += out.singular[k];
  }
  totals.hits = n - totals.status_counts[int(pixel_status::miss)];
  totals.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

template <rounding_policy R, class H>
frame render_rounded(const H& h, const scene& s, const render_options& o) {
  switch (o.arith) {
  case arithmetic::ia:
    return render_with<interval<double, R>>(h, s, o);
  case arithmetic::aa:
    return render_with<affine<double, 16, R>>(h, s, o);
  case arithmetic::raa:
    return render_with<affine<double, 1, R>>(h, s, o);
  }
  throw std::invalid_argument("render: unknown arithmetic");
}

} // namespace detail

/// Renders h = 0 as seen in scene s. Throws std::invalid_argument for a bad
/// size or tolerance.
template <class H>
frame render(const H& h, const scene& s, const render_options& options = {}) {
  detail::check(options);
  detail::check(s);
  if (options.rounding == rounding_mode::none)
    return detail::render_rounded<rounding::none>(h, s, options);
  return detail::render_rounded<rounding::outward>(h, s, options);
}

} // namespace rangecast

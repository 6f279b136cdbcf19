// rangecast/raycast.hpp: ray casting an implicit surface h(x, y, z) = 0 with
// guaranteed first hits (the paper's Section 1).
//
// Per pixel: the ray E + t v, its domain (the box overlap, or the paper's
// [0, T]), the first root of f(t) = h(E + t v) by the chosen arithmetic and
// method, the normal from the gradient (dual numbers), two-sided Blinn-Phong
// shading. With beams (the default) a tile pass clears empty space for a
// tile of 16 x 16 pixels before their own searches (detail/beam.hpp), so a
// pixel depends on its ray and its tile; tiles (or, without beams, rows) run
// on all cores, and are fixed by the image size, so the frame is
// bit-identical for any thread count. h is called from several threads at
// once: it must be safe to call concurrently (a pure function, as every
// expression tape and lambda of the shared API is). No file I/O here.
//
// render<X>(h, scene, options) compiles one ray caster, for the number type
// X you name; render<rounding::outward>(h, scene, options) the three of one
// rounding, picking the arithmetic from options.arith at run time;
// render(h, scene, options) picks both at run time, and compiles all six.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <new>
#include <optional>
#include <span>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "affine.hpp"
#include "detail/beam.hpp"
#include "detail/parallel.hpp"
#include "dual.hpp"
#include "interval.hpp"
#include "packet.hpp"
#include "reduced_affine.hpp"
#include "roots.hpp"
#include "scene.hpp"
#include "tape.hpp"

namespace rangecast {

/// The number type inclusions are computed in, chosen at run time.
enum class arithmetic {
  ia,  ///< interval<double>
  aa,  ///< affine<double, 16>: full AA for every Table 1 surface's symbol count or near it
  raa, ///< reduced_affine<double>: reduced AA, the ray parameter's symbol only
};

/// The rounding policy, chosen at run time: rounding::outward or rounding::none.
enum class rounding_mode { outward, none };

/// Where along the ray roots are searched.
enum class ray_domain {
  box,       ///< the ray's overlap with the surface's box: fewer evaluations, same hits inside it
  far_plane, ///< the paper's [0, T], T the distance to the farthest box corner
};

// The enumerations' names: a switch each (roots.hpp's too), so that
// -Wswitch flags an enumerator without a name; alike on purpose.
/// The arithmetic's name, as the command lines spell it.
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

/// The min and max from which suited_arithmetic picks interval arithmetic.
inline constexpr std::size_t ia_from_choices = 20;

/// The arithmetic that renders tape t fastest, by a rule measured on
/// bench/models' models and the README's equations: interval arithmetic
/// where t has sin or cos (reduced AA's are several evaluations of sin or
/// cos each, and narrow no better: IA took a quarter to a half of reduced
/// AA's time on the gyroid, with the same evaluations per pixel) or at
/// least ia_from_choices min and max (their kinks leave narrowing little
/// to prove, and an undecided min is an abs linearized: on bench/models'
/// models IA took 0.4 to 0.75 of reduced AA's time with 27 or more,
/// reduced AA 0.4 to 0.8 of IA's with 14 or fewer, and the threshold lies
/// between); reduced AA otherwise, the polynomials of Table 1 among
/// them. A heuristic: bench/models times both arithmetics; time your own
/// model both ways (`-a ia`, `-a raa`).
inline arithmetic suited_arithmetic(const tape& t) noexcept {
  return t.trigonometric() > 0 || t.choices() >= ia_from_choices ? arithmetic::ia : arithmetic::raa;
}

/// The number type that an arithmetic names under rounding policy R.
template <arithmetic A, rounding_policy R = rounding::outward>
using number_type_t = std::conditional_t<
    A == arithmetic::ia, interval<double, R>,
    std::conditional_t<A == arithmetic::aa, affine<double, 16, R>, reduced_affine<double, 1, R>>>;

/// Calls f(std::type_identity<X>{}) for the X that a names under rounding R
/// and returns what f returns: the run-time choice made a compile-time type,
/// instantiating f for the three arithmetics of one rounding only.
template <rounding_policy R, class F>
decltype(auto) with_arithmetic(arithmetic a, F&& f) {
  switch (a) {
  case arithmetic::ia:
    return f(std::type_identity<number_type_t<arithmetic::ia, R>>{});
  case arithmetic::aa:
    return f(std::type_identity<number_type_t<arithmetic::aa, R>>{});
  case arithmetic::raa:
    break;
  }
  return f(std::type_identity<number_type_t<arithmetic::raa, R>>{});
}

/// The same with the rounding chosen at run time too: all six types.
template <class F>
decltype(auto) with_arithmetic(arithmetic a, rounding_mode r, F&& f) {
  if (r == rounding_mode::none) return with_arithmetic<rounding::none>(a, std::forward<F>(f));
  return with_arithmetic<rounding::outward>(a, std::forward<F>(f));
}

/// The tile pass's settings (beam.hpp: what each does, and how the
/// defaults were chosen). render() refuses values outside: top in [1, 1024],
/// smallest in [1, top], stall in (0, 1e6], budget in [1, 1e6].
using beam_settings = detail::beam_settings;

/// The largest width or height render() accepts, in pixels: the sides fit
/// image_plane's int arithmetic; the memory a size needs is the caller's to
/// judge (frame::bytes_per_pixel), allocation failures say it.
inline constexpr int max_image_side = 1 << 20;

/// A rectangle of a frame's pixels: columns [x0, x1), rows [y0, y1).
struct pixel_rect {
  ///@{
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0; ///< the corners: columns [x0, x1), rows [y0, y1)
  ///@}
  int width() const noexcept { return x1 - x0; }  ///< x1 - x0
  int height() const noexcept { return y1 - y0; } ///< y1 - y0
};

/// How render() casts a frame: its size, each ray's search, the tile pass
/// and the threads.
struct render_options {
  int width = 512;  ///< the frame's, in pixels
  int height = 512; ///< the frame's, in pixels
  /// Only these pixels of the width x height frame: the frame returned is
  /// the region's size, its pixels the full frame's, bit for bit (the tile
  /// pass runs the tiles the region cuts whole, as the full frame does).
  /// For progressive display, or a frame split across processes. Its
  /// totals count the region's pixels; stats and beam_evaluations the work
  /// done, which includes the rest of those tiles. nullopt: the whole frame.
  std::optional<pixel_rect> region{};
  /// render(h, s, o) only; render<X> uses X. Reduced AA: at most 14% more
  /// evaluations than full AA on the Table 1 surfaces (bench/tables, Table
  /// 3), and faster. For a tape, suited_arithmetic(tape) is often faster.
  arithmetic arith = arithmetic::raa;
  root_method method = root_method::pure; ///< how each ray's pieces are processed
  bool narrowing = true; ///< AA's parallelogram (the paper's "AA"; false gives "AA'")
  rounding_mode rounding = rounding_mode::outward; ///< render(h, s, o) only; render<X> uses X's
  ray_domain domain = ray_domain::box;             ///< where along each ray roots are searched
  double tolerance = 1e-4;                         ///< root tolerance, relative to the box diagonal
  bool verify = true; ///< prove hits where it is cheap (see root_options::verify)
  /// Unproven candidates are searched again at the tolerance times this
  /// before they become a pixel (see root_options::unproven_refinement).
  double unproven_refinement = 1.0 / 64;
  std::size_t max_evaluations = std::size_t(1) << 14; ///< per pixel
  /// Beams: a tile pass clears empty space for whole tiles of rays before
  /// each pixel's own search (same answers, far fewer evaluations); false
  /// casts every ray from its box entry, as the paper does. Views within
  /// about 2e-6 degrees of 180 are cast per ray either way (beams_serve).
  bool beams = true;
  beam_settings beam{}; ///< how the tile pass splits and stalls (see beam_settings)
  /// A surface with a tape (a parsed expression) runs it shrunk per region:
  /// each min and max decided there replaced by its winner (tape.hpp), per
  /// chunk of the tile pass (which then cuts its depths in halves, each
  /// running the tape shrunk to the chunk it came from: beam.hpp) and per
  /// piece of every ray's search. The same roots; false runs the whole tape
  /// everywhere, for comparison.
  bool shrink_tapes = true;
  /// Packets: the pixel stage computes several pixels per step where their
  /// work is alike (the rays of a tile row, the hits' normals and shading,
  /// in SIMD lanes: AVX2's where the CPU has it), the same frame bit for
  /// bit (where the build does not fuse a*b + c into one rounding, as
  /// x86-64's default flags do not: -march=x86-64-v3 may fuse the lanes'
  /// and one pixel's operations differently, a few depths apart in their
  /// last bits); false does one pixel at a time, the reference the tests
  /// compare against.
  bool packets = true;
  unsigned threads = 0; ///< 0: one per core
  /// Called on the calling thread with (work done, work in all), now and
  /// then: rows or tiles, 64-bit (a large image has more than 2^31 tiles).
  detail::progress_callback progress{};
  /// A stop requested here (from any thread) ends the render early: no row
  /// or tile starts after it, the running ones finish, and render returns
  /// the frame so far with totals.cancelled set. Rows and tiles start in
  /// order (rows top down, tiles row by row), so what was rendered is a
  /// prefix of them; the pixels not reached are misses.
  std::stop_token cancel{};
};

/// What the search found for a pixel.
enum class pixel_status : std::uint8_t { miss, verified, tolerance, resolution, budget };

/// The status's name, for output.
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

/// What a render did and found: its frame's (or region's) sums.
struct render_totals {
  root_stats stats;                  ///< summed over all pixels
  std::size_t pixels = 0;            ///< the frame's, or with a region the region's
  std::size_t hits = 0;              ///< pixels whose status is not miss
  std::size_t status_counts[5] = {}; ///< by pixel_status
  std::size_t singular_normals = 0;  ///< hits where the gradient vanished
  std::size_t beam_evaluations = 0;  ///< chunk inclusions of the tile pass (beams)
  /// Hits the tile pass proved itself, with no inclusion of their own
  /// (beams, AA: the tile's form brackets the pixel's first root to the
  /// tolerance; see beam_ray::root_in_band).
  std::size_t tile_proven_hits = 0;
  /// Tape instructions run, every evaluation's (a surface with a tape, such
  /// as a parsed expression; 0 for any other).
  std::size_t instructions = 0;
  bool cancelled = false; ///< stopped early by render_options::cancel: part of the frame is blank
  double seconds = 0;     ///< wall time of the render
  /// Every inclusion evaluated: the rays' (F and G) and the tiles'.
  std::size_t inclusion_evaluations() const noexcept {
    return stats.inclusion_evaluations() + beam_evaluations;
  }
};

/// One rendered image and what it cost; row-major, top row first.
struct frame {
  ///@{
  int width = 0, height = 0; ///< in pixels
  ///@}
  std::vector<glm::vec3> color; ///< linear RGB in [0, 1]
  std::vector<double> depth;    ///< t along the unit ray direction; +inf where missed
  /// Inclusion evaluations per pixel: its ray's (F and G), plus with beams
  /// an equal share of each tile inclusion among the tile's pixels that meet
  /// the box, so that the cost sums to totals.inclusion_evaluations().
  std::vector<float> cost;
  /// For a surface with a tape: the tape instructions run per pixel, shared
  /// out as cost is (summing to totals.instructions); else 0.
  std::vector<float> instructions;
  std::vector<pixel_status> status;   ///< what each pixel's search found
  std::vector<std::uint8_t> singular; ///< 1 where the fallback normal was used
  /// With beams: the level of the tile whose front the pixel's search
  /// started from (1: the top tile, 2: a quarter of it, ...); 0 without.
  std::vector<std::uint8_t> beam_level;
  render_totals totals; ///< the sums over the pixels, and the time taken

  /// The memory a frame takes per pixel, for estimates before a render.
  static constexpr std::size_t bytes_per_pixel = sizeof(glm::vec3) + sizeof(double) +
                                                 2 * sizeof(float) + sizeof(pixel_status) +
                                                 2 * sizeof(std::uint8_t);
};

/// A camera's image plane for a width x height image: the frame, set up once,
/// and the ray through any pixel.
struct image_plane {
  /// The plane of camera c for a width x height image.
  image_plane(const camera& c, int width, int height) noexcept
      : forward(glm::normalize(c.target - c.eye)), right(glm::normalize(glm::cross(forward, c.up))),
        up(glm::cross(right, forward)), eye(c.eye), ortho(c.ortho_height > 0),
        half(ortho ? c.ortho_height / 2 : std::tan(glm::radians(c.fov_degrees) / 2)), width(width),
        height(height) {}

  /// Pixel column i's centre on the plane at unit distance along forward
  /// (orthographic: on the plane through the eye), in units of right
  /// (non-decreasing in i, also in floating point).
  double u(int i) const noexcept { return (2.0 * (i + 0.5) / width - 1.0) * half * width / height; }
  /// Pixel row j's centre, in units of up (non-increasing in j).
  double v(int j) const noexcept { return (1.0 - 2.0 * (j + 0.5) / height) * half; }

  /// The unit direction of the ray through the centre of pixel (i, j).
  glm::dvec3 direction(int i, int j) const noexcept { return direction(u(i), v(j)); }
  /// Where that ray starts: the eye, or orthographic, the pixel's centre on
  /// the plane through the eye.
  glm::dvec3 origin(int i, int j) const noexcept {
    return ortho ? eye + u(i) * right + v(j) * up : eye;
  }
  /// The same from the pixel's u(i) and v(j), where a loop has them already
  /// (the same bits: u and v are pure functions of i and j). Spelled out as
  /// glm::normalize computes it: the tile pass's direction_slack bounds the
  /// rounding of exactly these steps (w, then one scale for all three axes).
  glm::dvec3 direction(double u_i, double v_j) const noexcept {
    if (ortho) return forward;
    const glm::dvec3 w = forward + u_i * right + v_j * up;
    return w * (1.0 / std::sqrt(glm::dot(w, w)));
  }

  ///@{

  /// The view's orthonormal frame (right = forward x camera::up, up = right
  /// x forward, normalized) and the eye.
  glm::dvec3 forward, right, up, eye;
  ///@}
  bool ortho;  ///< parallel rays from the plane through the eye
  double half; ///< tan of half the vertical field of view; orthographic: half the height
  ///@{
  int width, height; ///< the image's size, in pixels
  ///@}
};

/// The unit direction of the ray through the centre of pixel (i, j).
inline glm::dvec3 ray_direction(const camera& c, int width, int height, int i, int j) noexcept {
  return image_plane(c, width, height).direction(i, j);
}
/// Where that ray starts (the eye, for a pinhole).
inline glm::dvec3 ray_origin(const camera& c, int width, int height, int i, int j) noexcept {
  return image_plane(c, width, height).origin(i, j);
}

/// h restricted to a ray: f(t) = h(origin + t dir), as generic as h, so that
/// one restriction serves every number type of a root search.
template <class H>
struct along_ray {
  const H& h; ///< the surface, by reference: an along_ray lasts one search
  ///@{
  glm::dvec3 origin, dir; ///< the ray origin + t dir
  ///@}

  /// f(t), on t's number type.
  template <class V>
  auto operator()(const V& t) const {
    return h(origin.x + t * dir.x, origin.y + t * dir.y, origin.z + t * dir.z);
  }
};

/// For a tape: the same, and a piecewise_function of the root search where
/// h has buffers for it (h.pieces): each piece the search splits off runs
/// the tape shrunk to the piece it was split from.
template <>
struct along_ray<tape_ref> {
  const tape_ref& h; ///< the tape, and its buffers for shrinking (h.pieces)
  ///@{
  glm::dvec3 origin, dir; ///< the ray origin + t dir
  ///@}

  /// @name The version of the tape selected, by its level (root_search)
  /// State of one search, as along_ray is.
  ///@{
  mutable const tape* current = h.code; ///< the tape that version runs
  mutable std::uint32_t level = 0;      ///< 0: h.code; k > 0: h.pieces->tapes[k]
  mutable bool recorded = false; ///< h.pieces->record holds what the last recording() decided
  ///@}

  /// f(t) on the version selected, counting the instructions it runs.
  template <class V>
  auto operator()(const V& t) const {
    if (h.pieces) h.pieces->instructions += current->operations();
    return (*current)(origin.x + t * dir.x, origin.y + t * dir.y, origin.z + t * dir.z);
  }
  /// Runs the version of level k from now on.
  void select(std::uint32_t k) const {
    level = k;
    current = k == 0 ? h.code : &h.pieces->tapes[k];
    recorded = false;
  }
  /// f(t), recording what each min and max decides on t's piece (where the
  /// version has such choices and shrinking is on).
  template <class V>
  V recording(const V& t) const {
    if (!h.pieces || !h.pieces->shrink || current->choices() == 0) return (*this)(t);
    recorded = true;
    h.pieces->instructions += current->operations();
    return (*current)(origin.x + t * dir.x, origin.y + t * dir.y, origin.z + t * dir.z,
                      h.pieces->record);
  }
  /// The level of the version shrunk by the last recording(), made on the
  /// first call after it; the current level if that decided nothing.
  std::uint32_t shrunk_level() const {
    if (!recorded || h.pieces->record.decided == 0) return level;
    recorded = false;
    std::vector<tape>& tapes = h.pieces->tapes;
    if (tapes.size() <= level + 1) tapes.resize(level + 2); // may move them: current is found anew
    const tape& from = level == 0 ? *h.code : tapes[level];
    from.shrink(h.pieces->record, tapes[level + 1], h.pieces->scratch);
    current = &from;
    return level + 1;
  }
};

/// The number type normals are computed in: a value and three partials.
using gradient_t = dual<double, 3>;

/// A surface h(x, y, z) that render<X> can cast rays at: callable on three
/// X, on three doubles and on three dual<double, 3> (the normal). render
/// calls one h from all its threads at once, so a call must not change
/// shared state: a pure function (every lambda of the shared API and every
/// parsed expression is one) or one that locks what it shares.
template <class H, class X>
concept implicit_surface =
    inclusion_number<X> && std::invocable<const H&, const X&, const X&, const X&> &&
    std::invocable<const H&, double, double, double> &&
    std::invocable<const H&, const gradient_t&, const gradient_t&, const gradient_t&>;

/// The unit normal along the gradient g; nullopt where it vanishes or is
/// not finite.
inline std::optional<glm::dvec3> unit_normal(const glm::dvec3& g) noexcept {
  const double length = glm::length(g);
  if (!(length > 0 && length < std::numeric_limits<double>::infinity())) return std::nullopt;
  return g / length;
}
/// The same from h's value and gradient at a point, by dual numbers.
inline std::optional<glm::dvec3> unit_normal(const gradient_t& f) noexcept {
  return unit_normal(glm::dvec3(f.partial(0), f.partial(1), f.partial(2)));
}

/// h and its gradient at p by dual numbers (three partials, one
/// evaluation). Out of line: one copy per surface, whichever number types
/// render it.
template <class H>
RANGECAST_NOINLINE gradient_t surface_gradient(const H& h, const glm::dvec3& p) {
  return h(gradient_t::variable(p.x, 0), gradient_t::variable(p.y, 1),
           gradient_t::variable(p.z, 2));
}
/// The unit normal of h at p, from its gradient; nullopt where the gradient
/// vanishes or is not finite (singular points, Steiner's axes).
template <class H>
std::optional<glm::dvec3> surface_normal(const H& h, const glm::dvec3& p) {
  return unit_normal(surface_gradient(h, p));
}

/// Two-sided Blinn-Phong towards `to_light`, a unit vector: the normal is
/// turned towards the viewer, so inner sides (seen through a cut box) are
/// lit as well.
inline glm::dvec3 shade(const scene& s, const glm::dvec3& to_light, glm::dvec3 normal,
                        const glm::dvec3& dir) noexcept {
  if (glm::dot(normal, dir) > 0) normal = -normal;
  const glm::dvec3 halfway = glm::normalize(to_light - dir);
  const double diffuse = std::max(0.0, glm::dot(normal, to_light));
  // x^48 by five squarings of x^3: a libm pow would cost as much as a root search step.
  const double c = std::max(0.0, glm::dot(normal, halfway));
  double specular = c * c * c;
  for (int k = 0; k < 4; ++k)
    specular *= specular;
  return glm::clamp(s.color * (0.18 + 0.82 * diffuse) + glm::dvec3(0.35 * specular), 0.0, 1.0);
}

/// The same, lit by s's sun.
inline glm::dvec3 shade(const scene& s, const glm::dvec3& normal, const glm::dvec3& dir) noexcept {
  return shade(s, glm::normalize(s.sun.direction), normal, dir);
}

/// The first hit of one ray: f(t) = h(origin + t dir) on [t0, t1].
template <class X, class H>
first_root_result<double> cast_ray(const H& h, const glm::dvec3& origin, const glm::dvec3& dir,
                                   double t0, double t1, const root_options& options) {
  return first_root<X>(along_ray<H>{h, origin, dir}, t0, t1, options);
}

// The sentence a surface of the wrong shape is refused with.
#define RANGECAST_SURFACE_SHAPE                                                                    \
  "h must be callable as h(x, y, z) with three arguments, on the number type, double and "         \
  "dual<double, 3> alike (a generic lambda [](auto x, auto y, auto z) { ... })"

namespace detail {

inline void check(const render_options& o) {
  if (o.width <= 0 || o.height <= 0 || o.width > max_image_side || o.height > max_image_side)
    throw std::invalid_argument("render: image size must be 1.." + std::to_string(max_image_side) +
                                " per side, got " + std::to_string(o.width) + "x" +
                                std::to_string(o.height));
  if (!(o.tolerance > 0 && o.tolerance < 1))
    throw std::invalid_argument(
        "render: tolerance must be in (0, 1) (relative to the box diagonal), got " +
        std::to_string(o.tolerance));
  if (const auto& r = o.region; r && !(0 <= r->x0 && r->x0 < r->x1 && r->x1 <= o.width &&
                                       0 <= r->y0 && r->y0 < r->y1 && r->y1 <= o.height))
    throw std::invalid_argument("render: the region [" + std::to_string(r->x0) + ", " +
                                std::to_string(r->x1) + ") x [" + std::to_string(r->y0) + ", " +
                                std::to_string(r->y1) + ") must be a non-empty part of the " +
                                std::to_string(o.width) + "x" + std::to_string(o.height) +
                                " frame");
  const beam_settings& b = o.beam;
  if (!(1 <= b.top && b.top <= 1024 && 1 <= b.smallest && b.smallest <= b.top && b.stall > 0 &&
        b.stall <= 1e6 && 1 <= b.budget && b.budget <= 1000000))
    throw std::invalid_argument("render: beam settings out of range: top " + std::to_string(b.top) +
                                " (1..1024), " + "smallest " + std::to_string(b.smallest) +
                                " (1..top), stall " + std::to_string(b.stall) +
                                " ((0, 1e6]), budget " + std::to_string(b.budget) + " (1..1e6)");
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
  if (s.view.ortho_height != 0) {
    if (!(s.view.ortho_height > 0 && s.view.ortho_height < 1e300))
      throw std::invalid_argument(
          "render: an orthographic view's height must be finite and > 0 (0: a pinhole), got " +
          std::to_string(s.view.ortho_height));
  } else if (!(s.view.fov_degrees > 0 && s.view.fov_degrees < 180)) {
    throw std::invalid_argument("render: the field of view must be in (0, 180) degrees, got " +
                                std::to_string(s.view.fov_degrees));
  }
}

/// A frame of n pixels, every pixel a miss, its planes filled on up to
/// `threads` threads (their first touch is the system zeroing each page: a
/// quarter of a 2048 x 2048 render on one thread, by perf); says how much
/// memory it wanted when there is not enough.
inline frame blank_frame(const scene& s, int width, int height, unsigned threads = 1) {
  frame out;
  out.width = width;
  out.height = height;
  const std::size_t n = std::size_t(width) * std::size_t(height);
  try {
    // Reserved here, so that a frame's memory comes from one allocator
    // arena (the render's peak stays what --dry-run estimates), then filled
    // within that room, the largest planes first so that the threads end
    // together.
    out.color.reserve(n);
    out.depth.reserve(n);
    out.cost.reserve(n);
    out.instructions.reserve(n);
    out.status.reserve(n);
    out.singular.reserve(n);
    out.beam_level.reserve(n);
    parallel_for(7, n >= (std::size_t(1) << 16) ? threads : 1, [&](std::size_t plane, unsigned) {
      switch (plane) {
      case 0:
        return out.color.assign(n, glm::vec3(s.background));
      case 1:
        return out.depth.assign(n, std::numeric_limits<double>::infinity());
      case 2:
        return out.cost.assign(n, 0.0f);
      case 3:
        return out.instructions.assign(n, 0.0f);
      case 4:
        return out.status.assign(n, pixel_status::miss);
      case 5:
        return out.singular.assign(n, std::uint8_t(0));
      default:
        return out.beam_level.assign(n, std::uint8_t(0));
      }
    });
  } catch (const std::bad_alloc&) {
    throw std::length_error("render: a " + std::to_string(width) + "x" + std::to_string(height) +
                            " frame needs " +
                            std::to_string(double(n * frame::bytes_per_pixel) / (1 << 30)) +
                            " GiB, more than could be allocated");
  }
  return out;
}

/// The root finder's settings for a render: the tolerance scaled to the box.
inline root_options search_options(const scene& s, const render_options& o) {
  root_options ro;
  ro.tolerance = o.tolerance * s.bounds.diagonal();
  ro.method = o.method;
  ro.narrowing = o.narrowing;
  ro.verify = o.verify;
  ro.unproven_refinement = o.unproven_refinement;
  ro.uniqueness = false; // a pixel needs its first root proven, not proven alone
  ro.max_evaluations = o.max_evaluations;
  return ro;
}

/// The paper's T: the distance from the eye to the box's farthest corner.
inline double far_plane(const scene& s) {
  double far = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 c(corner & 1 ? s.bounds.hi.x : s.bounds.lo.x,
                       corner & 2 ? s.bounds.hi.y : s.bounds.lo.y,
                       corner & 4 ? s.bounds.hi.z : s.bounds.lo.z);
    far = std::max(far, glm::length(c - s.view.eye));
  }
  return far;
}

/// Fills the totals from the per-pixel buffers and the workers' counts.
inline void sum_up(frame& out, const std::vector<root_stats>& stats) {
  render_totals& totals = out.totals;
  for (const auto& st : stats)
    totals.stats += st;
  totals.pixels = out.status.size();
  for (std::size_t k = 0; k < totals.pixels; ++k) {
    ++totals.status_counts[int(out.status[k])];
    totals.singular_normals += out.singular[k];
  }
  totals.hits = totals.pixels - totals.status_counts[int(pixel_status::miss)];
}

} // namespace detail

namespace detail {

/// What the casting steps below share: the scene, the options, the frame
/// being filled, the search's settings, the image plane and the unit
/// vector towards the light.
struct frame_job {
  const scene& s;
  const render_options& o;
  frame& out;
  root_options ro;
  double far;
  image_plane plane;
  /// The pixels `out` holds: the frame's, the region's, or with beams the
  /// region's tiles.
  pixel_rect held;
  glm::dvec3 to_light = glm::normalize(s.sun.direction);

  /// Where pixel (i, j) of the full frame is in `out`.
  std::size_t index(int i, int j) const noexcept {
    return std::size_t(j - held.y0) * std::size_t(held.width()) + std::size_t(i - held.x0);
  }
};

/// Both passes' last step for one pixel: its own search, part of its ray
/// by part, front to back, then depth, status, normal and colour. A short
/// first part lets narrowing converge at once where the tile pass left the
/// front near the surface; the tile pass hands the later parts over with
/// the surface shrunk to each.
template <class X, class H>
class pixel_search {
public:
  /// `shared`: what the tile pass spent on the pixel, in inclusions and
  /// instructions (0 without beams); `counter`: the instructions its thread
  /// has run (tape_pieces), or null. With `defer_shading`, a hit's normal
  /// and colour wait to be computed with other pixels' (shading_lanes).
  pixel_search(const frame_job& job, std::size_t k, const glm::dvec3& origin, const glm::dvec3& dir,
               double shared, double shared_instructions, const std::size_t* counter,
               bool defer_shading = false) noexcept
      : job_(job), k_(k), origin_(origin), dir_(dir), shared_(shared),
        shared_instructions_(shared_instructions), counter_(counter),
        defer_shading_(defer_shading) {}

  /// Searches [lo, hi] with h, if the parts before held no root: false
  /// once one has (the pixel is drawn, with h's normal). The parts must
  /// come front to back, every t between them proven to hold no root.
  bool search(const H& h, double lo, double hi) {
    if (!pending_) return false;
    // What an earlier part searched is not searched again (t is finite:
    // before the first part, searched_ = -inf excludes nothing).
    lo = std::max(lo, searched_);
    if (!(lo <= hi) || hi <= searched_) return true;
    searched_ = hi;
    const std::size_t run_before = counter_ ? *counter_ : 0;
    root_options left = job_.ro;
    left.max_evaluations -= std::min(left.max_evaluations, stats_.inclusion_evaluations());
    const auto result = cast_ray<X>(h, origin_, dir_, lo, hi, left);
    stats_ += result.stats;
    if (result.root) record_hit(h, result.root->t, result.root->status);
    if (counter_) instructions_ += *counter_ - run_before;
    return pending_;
  }
  /// A root the tile pass proved in [lo, hi], narrower than the tolerance,
  /// with every t before it proven to hold none: the pixel's hit, at the
  /// midpoint, as the search's proven roots are.
  void proven(const H& h, double lo, double hi) {
    record_hit(h, std::midpoint(lo, hi), root_status::verified);
  }
  /// The hit waits for its colour (defer_shading).
  bool unshaded() const noexcept { return unshaded_; }
  const glm::dvec3& hit() const noexcept { return hit_; }
  const glm::dvec3& dir() const noexcept { return dir_; }
  /// The pixel's place in the frame's planes.
  std::size_t pixel() const noexcept { return k_; }
  /// Draws the hit with this normal.
  void shade(const std::optional<glm::dvec3>& normal) {
    unshaded_ = false;
    job_.out.singular[k_] = !normal;
    job_.out.color[k_] =
        glm::vec3(rangecast::shade(job_.s, job_.to_light, normal.value_or(-dir_), dir_));
  }
  /// The deferred hit was drawn (shading_lanes); its normal cost `instructions`.
  void shaded(std::size_t instructions) noexcept {
    unshaded_ = false;
    instructions_ += instructions;
  }
  void share(double cost, double instructions) noexcept {
    shared_ += cost;
    shared_instructions_ += instructions;
  }
  void stop() noexcept { pending_ = false; }
  bool pending() const noexcept { return pending_; }
  /// The pixel's cost, and its evaluations added to `stats`.
  void finish(root_stats& stats) const {
    stats += stats_;
    job_.out.cost[k_] = float(shared_ + double(stats_.inclusion_evaluations()));
    job_.out.instructions[k_] = float(shared_instructions_ + double(instructions_));
  }

private:
  void record_hit(const H& h, double t, root_status status) {
    pending_ = false;
    job_.out.status[k_] = pixel_status(1 + int(status));
    job_.out.depth[k_] = t;
    hit_ = origin_ + t * dir_;
    if (defer_shading_)
      unshaded_ = true;
    else
      shade(surface_normal(h, hit_));
  }

  const frame_job& job_;
  std::size_t k_;
  glm::dvec3 origin_, dir_, hit_{0.0};
  double shared_, shared_instructions_;
  const std::size_t* counter_;
  std::size_t instructions_ = 0;
  root_stats stats_{};
  double searched_ = -std::numeric_limits<double>::infinity();
  bool pending_ = true, defer_shading_, unshaded_ = false;
};

/// The ray's search domain: its overlap with the box, or the paper's [0, T].
/// False, and t0 and t1 untouched, when there is none.
inline bool ray_domain_of(const scene& s, const render_options& o, double far,
                          const glm::dvec3& origin, const glm::dvec3& dir, double& t0, double& t1) {
  if (o.domain == ray_domain::far_plane) {
    t0 = 0;
    t1 = far;
    return true;
  }
  const auto span = clip(s.bounds, origin, dir);
  if (!span) return false;
  std::tie(t0, t1) = *span;
  return true;
}

/// The box the tile pass cuts chunks to: the scene's, widened by more than
/// the rounding of the rays' box overlaps. clip() computes an end t as
/// (b - E_k) (1 / dir_k) in three roundings, within gamma_3 |t| of the
/// exact t, so the point E + t dir lies within gamma_3 |t| |dir| <= gamma_3
/// far (on the other axes) or gamma_3 |b - E_k| (on axis k) of the box:
/// both at most gamma_3 (far + |b| + |E|) <= gamma_3 (2 far + 2 |b|), with
/// far the distance from the eye to the farthest corner (far_plane). The
/// margin is about twenty times that, so a distant eye widens it too.
/// Parallel rays start at origins o, |o| <= |E| + `reach` (the largest |u|
/// plus the largest |v|), and run t <= far: the same with |b - o_k|, so
/// reach is added.
inline box clip_box(const scene& s, double far, double reach = 0) {
  const double corner = glm::length(glm::max(glm::abs(s.bounds.lo), glm::abs(s.bounds.hi)));
  const double margin = 64 * std::numeric_limits<double>::epsilon() * (far + corner + reach);
  return {s.bounds.lo - margin, s.bounds.hi + margin};
}

/// Whether the tile pass serves a frame's view: an orthographic one always
/// (its chunks are boxes), a pinhole's with its pixel centres' u and v
/// within beam_max_plane_coordinate (beam.hpp); a wider view is cast per ray.
inline bool beams_serve(const image_plane& plane) noexcept {
  if (plane.ortho) return true;
  const double u = std::max(std::abs(plane.u(0)), std::abs(plane.u(plane.width - 1)));
  const double v = std::max(std::abs(plane.v(0)), std::abs(plane.v(plane.height - 1)));
  return u <= beam_max_plane_coordinate && v <= beam_max_plane_coordinate;
}

/// h, and for a tape h with `pieces` for its root searches to shrink it in.
template <class H>
const H& with_pieces(const H& h, tape_pieces*) {
  return h;
}
inline tape_ref with_pieces(const tape_ref& h, tape_pieces* pieces) { return {h.code, pieces}; }

/// One thread's tape_pieces each, shrinking or not (they count instructions
/// either way).
inline std::vector<tape_pieces> pieces_for(unsigned workers, bool shrink) {
  std::vector<tape_pieces> pieces(workers);
  for (tape_pieces& p : pieces)
    p.shrink = shrink;
  return pieces;
}

/// Where h counts the instructions it runs: a tape's pieces, or nowhere.
template <class H>
const std::size_t* counter_of(const H& h) {
  if constexpr (std::same_as<H, tape_ref>)
    return h.pieces ? &h.pieces->instructions : nullptr;
  else
    return nullptr;
}

/// Region r widened to the tile pass's top tiles it cuts, within the frame.
inline pixel_rect whole_tiles(const pixel_rect& r, const render_options& o) {
  const int top = o.beam.top;
  return {r.x0 / top * top, r.y0 / top * top, std::min(o.width, (r.x1 + top - 1) / top * top),
          std::min(o.height, (r.y1 + top - 1) / top * top)};
}

/// Cuts f, holding the pixels `held`, down to `wanted` (inside held).
inline void crop(frame& f, const pixel_rect& held, const pixel_rect& wanted) {
  const auto cut = [&](auto& plane) {
    std::remove_reference_t<decltype(plane)> part;
    part.reserve(std::size_t(wanted.width()) * std::size_t(wanted.height()));
    for (int j = wanted.y0; j < wanted.y1; ++j) {
      const auto row =
          plane.begin() + std::ptrdiff_t(std::size_t(j - held.y0) * std::size_t(held.width()) +
                                         std::size_t(wanted.x0 - held.x0));
      part.insert(part.end(), row, row + wanted.width());
    }
    plane = std::move(part);
  };
  cut(f.color);
  cut(f.depth);
  cut(f.cost);
  cut(f.instructions);
  cut(f.status);
  cut(f.singular);
  cut(f.beam_level);
  f.width = wanted.width();
  f.height = wanted.height();
}

/// Without beams: rows go to whichever thread is free, each worker keeping
/// its own counts; every ray is searched from its box entry.
template <class X, class H>
void cast_rows(const H& h, frame_job& job, std::vector<root_stats>& stats, bool shrink) {
  const render_options& o = job.o;
  const pixel_rect& held = job.held;
  const std::size_t rows = std::size_t(held.height());
  const unsigned workers = worker_count(rows, o.threads);
  stats.resize(workers);
  std::vector<tape_pieces> pieces = pieces_for(workers, shrink);
  const bool complete = parallel_for(
      rows, o.threads,
      [&](std::size_t row, unsigned worker) {
        // A reference: for a tape a temporary ref, for any other h h itself,
        // not a copy per row.
        const H& surface = with_pieces(h, &pieces[worker]);
        const std::size_t* counter = counter_of(surface);
        const int j = held.y0 + int(row);
        for (int i = held.x0; i < held.x1; ++i) {
          const glm::dvec3 dir = job.plane.direction(i, j);
          double t0, t1;
          const glm::dvec3 origin = job.plane.origin(i, j);
          if (!ray_domain_of(job.s, o, job.far, origin, dir, t0, t1)) continue;
          pixel_search<X, H> pixel(job, job.index(i, j), origin, dir, 0.0, 0.0, counter);
          pixel.search(surface, t0, t1);
          pixel.finish(stats[worker]);
        }
      },
      o.progress, o.cancel);
  job.out.totals.cancelled = !complete;
  for (const tape_pieces& p : pieces)
    job.out.totals.instructions += p.instructions;
}

/// The rays of the pixels of tile t, for the tile pass: directions, search
/// domains, and their depths along F; one ray at a time, the reference
/// beam_rays_in_lanes must equal.
inline void beam_rays_of(const frame_job& job, const pixel_tile& t, const double* us,
                         const double* vs, std::vector<beam_ray>& rays) {
  rays.clear(); // then row-major, as pixel_tile::index counts
  for (int j = t.j0; j < t.j1; ++j)
    for (int i = t.i0; i < t.i1; ++i) {
      const glm::dvec3 dir = job.plane.direction(us[i], vs[j]);
      double t0 = 0, t1 = -1;
      if (ray_domain_of(job.s, job.o, job.far, job.plane.origin(i, j), dir, t0, t1))
        rays.emplace_back(dir, t0, t1, job.plane.forward);
      else
        rays.emplace_back(dir);
    }
}

/// The pixels the pixel stage's lane loops compute together: a tile row's
/// rays (beam_rays_in_lanes), hits drawn at once (shade_lanes).
inline constexpr int pixel_lanes = 16;

/// std::sqrt of each of pixel_lanes lanes, the same bits, two per instruction:
/// std::sqrt may set errno, which keeps GCC from making its loops SIMD.
RANGECAST_INLINE void sqrt_in_lanes(double* x) noexcept {
#if defined(__SSE2__)
  for (int k = 0; k < pixel_lanes; k += 2)
    _mm_storeu_pd(x + k, _mm_sqrt_pd(_mm_loadu_pd(x + k)));
#else
  for (int k = 0; k < pixel_lanes; ++k)
    x[k] = std::sqrt(x[k]);
#endif
}

/// The same rays, bit for bit, computed a row of up to pixel_lanes pixels at
/// a time, each step over all of them: image_plane::direction and clip()
/// spelled out per axis in the same operations, in loops without a chain
/// from one pixel to the next, so that the divisions and square roots of
/// the row overlap (and -O3 makes the divisions SIMD), where one ray at a
/// time waits for each in turn. Every loop runs all pixel_lanes lanes (a
/// fixed count, which GCC makes SIMD), so `us` must hold pixel_lanes entries
/// past the tile's last column; only the tile's own rays are kept.
RANGECAST_INLINE void beam_rays_kernel(const frame_job& job, const pixel_tile& t, const double* us,
                                       const double* vs, std::vector<beam_ray>& rays) {
  rays.clear(); // then row-major, as pixel_tile::index counts
  const image_plane& plane = job.plane;
  const bool in_box = job.o.domain == ray_domain::box;
  const box& b = job.s.bounds;
  const glm::dvec3& eye = job.s.view.eye;
  double w[3][pixel_lanes], enter[pixel_lanes], exit[pixel_lanes];
  for (int j = t.j0; j < t.j1; ++j)
    for (int i0 = t.i0; i0 < t.i1; i0 += pixel_lanes) {
      const int n = std::min(pixel_lanes, t.i1 - i0);
      const double v = vs[j];
      for (int axis = 0; axis < 3; ++axis)
        for (int k = 0; k < pixel_lanes; ++k)
          w[axis][k] = (plane.forward[axis] + us[i0 + k] * plane.right[axis]) + v * plane.up[axis];
      double scale[pixel_lanes];
      for (int k = 0; k < pixel_lanes; ++k)
        scale[k] = (w[0][k] * w[0][k] + w[1][k] * w[1][k]) + w[2][k] * w[2][k];
      sqrt_in_lanes(scale);
      for (int k = 0; k < pixel_lanes; ++k)
        scale[k] = 1.0 / scale[k];
      for (int axis = 0; axis < 3; ++axis)
        for (int k = 0; k < pixel_lanes; ++k)
          w[axis][k] *= scale[k]; // now the direction
      for (int k = 0; k < pixel_lanes; ++k) {
        enter[k] = 0.0;
        exit[k] = in_box ? std::numeric_limits<double>::infinity() : job.far;
      }
      if (in_box)
        for (int axis = 0; axis < 3; ++axis)
          for (int k = 0; k < pixel_lanes; ++k) {
            // clip()'s slab step; std::max(a, b) is a < b ? b : a, so a NaN slab end leaves it.
            const double inv = 1.0 / w[axis][k];
            const double a = (b.lo[axis] - eye[axis]) * inv, c = (b.hi[axis] - eye[axis]) * inv;
            const double first = a > c ? c : a, last = a > c ? a : c;
            enter[k] = enter[k] < first ? first : enter[k];
            exit[k] = last < exit[k] ? last : exit[k];
          }
      for (int k = 0; k < n; ++k) {
        const glm::dvec3 dir(w[0][k], w[1][k], w[2][k]);
        if (enter[k] <= exit[k])
          rays.emplace_back(dir, enter[k], exit[k], plane.forward);
        else
          rays.emplace_back(dir);
      }
    }
}
inline void beam_rays_in_lanes(const frame_job& job, const pixel_tile& t, const double* us,
                               const double* vs, std::vector<beam_ray>& rays) {
  dispatched<beam_rays_kernel>(job, t, us, vs, rays);
}

/// Up to pixel_lanes hits, drawn together: each hit's gradient and ray
/// direction in, its colour and singular flag out.
struct hit_lanes {
  double g[3][pixel_lanes], dir[3][pixel_lanes];
  float color[3][pixel_lanes];
  bool singular[pixel_lanes];
};

/// unit_normal and shade for every lane of l, bit for bit as one pixel at a
/// time: their glm operations spelled out per component in the same order
/// (dot: (x + y) + z; normalize: v * (1 / sqrt(dot)); max, min: glm's
/// comparisons), each step over all lanes, so that the square roots and
/// divisions of many pixels overlap and run two or four per instruction.
RANGECAST_INLINE void shade_lanes_kernel(const glm::dvec3& base, const glm::dvec3& light,
                                         hit_lanes& l) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double n[3][pixel_lanes], length[pixel_lanes], halfway[3][pixel_lanes], scale[pixel_lanes];
  for (int k = 0; k < pixel_lanes; ++k)
    length[k] = (l.g[0][k] * l.g[0][k] + l.g[1][k] * l.g[1][k]) + l.g[2][k] * l.g[2][k];
  sqrt_in_lanes(length);
  for (int k = 0; k < pixel_lanes; ++k)
    l.singular[k] = !(length[k] > 0 && length[k] < inf); // unit_normal's nullopt
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < pixel_lanes; ++k) {
      const double unit = l.g[a][k] / length[k]; // on every lane, so that the loop goes SIMD
      n[a][k] = l.singular[k] ? -l.dir[a][k] : unit;
    }
  for (int k = 0; k < pixel_lanes; ++k) { // turned towards the viewer
    const bool away = (n[0][k] * l.dir[0][k] + n[1][k] * l.dir[1][k]) + n[2][k] * l.dir[2][k] > 0;
    for (int a = 0; a < 3; ++a)
      n[a][k] = away ? -n[a][k] : n[a][k];
  }
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < pixel_lanes; ++k)
      halfway[a][k] = light[a] - l.dir[a][k];
  for (int k = 0; k < pixel_lanes; ++k)
    scale[k] = (halfway[0][k] * halfway[0][k] + halfway[1][k] * halfway[1][k]) +
               halfway[2][k] * halfway[2][k];
  sqrt_in_lanes(scale);
  for (int k = 0; k < pixel_lanes; ++k)
    scale[k] = 1.0 / scale[k];
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < pixel_lanes; ++k)
      halfway[a][k] *= scale[k];
  for (int k = 0; k < pixel_lanes; ++k) {
    const double d = (n[0][k] * light[0] + n[1][k] * light[1]) + n[2][k] * light[2];
    const double diffuse = 0.0 < d ? d : 0.0;
    const double h = (n[0][k] * halfway[0][k] + n[1][k] * halfway[1][k]) + n[2][k] * halfway[2][k];
    const double c = 0.0 < h ? h : 0.0;
    double specular = c * c * c;
    for (int s = 0; s < 4; ++s)
      specular *= specular;
    for (int a = 0; a < 3; ++a) {
      const double x = base[a] * (0.18 + 0.82 * diffuse) + 0.35 * specular;
      const double above = x < 0.0 ? 0.0 : x;
      l.color[a][k] = float(1.0 < above ? 1.0 : above);
    }
  }
}
inline void shade_lanes(const glm::dvec3& base, const glm::dvec3& light, hit_lanes& l) {
  dispatched<shade_lanes_kernel>(base, light, l);
}

/// The hits of pixel searches that deferred their shading, drawn
/// pixel_lanes at a time (shade_lanes) from the gradients added.
template <class Search>
class shading_lanes {
public:
  explicit shading_lanes(const frame_job& job) noexcept : job_(job) {}
  /// p's hit has gradient f, which cost `instructions`.
  void add(Search& p, const gradient_t& f, std::size_t instructions) {
    for (int a = 0; a < 3; ++a) {
      lanes_.g[a][n_] = f.partial(std::size_t(a));
      lanes_.dir[a][n_] = p.dir()[a];
    }
    hits_[n_] = &p;
    instructions_[n_] = instructions;
    if (++n_ == pixel_lanes) flush();
  }
  /// Draws the hits added since the last flush.
  void flush() {
    if (n_ == 0) return;
    for (int k = n_; k < pixel_lanes; ++k) // spare lanes: a harmless direction, not read
      for (int a = 0; a < 3; ++a)
        lanes_.g[a][k] = lanes_.dir[a][k] = 1.0;
    shade_lanes(job_.s.color, job_.to_light, lanes_);
    for (int k = 0; k < n_; ++k) {
      const std::size_t pixel = hits_[std::size_t(k)]->pixel();
      job_.out.color[pixel] = glm::vec3(lanes_.color[0][k], lanes_.color[1][k], lanes_.color[2][k]);
      job_.out.singular[pixel] = lanes_.singular[k];
      hits_[std::size_t(k)]->shaded(instructions_[std::size_t(k)]);
    }
    n_ = 0;
  }

private:
  const frame_job& job_;
  hit_lanes lanes_;
  std::array<Search*, pixel_lanes> hits_{};
  std::array<std::size_t, pixel_lanes> instructions_{};
  int n_ = 0;
};

/// The gradients at the hits `searches` found but have not shaded, computed
/// lanes at a time and handed to `out`: the tape h runs each instruction
/// once for a packet of hit points in dual numbers, each lane the bits of
/// surface_gradient's own evaluation (packet.hpp). Each pixel's
/// instructions, and h's count, as one evaluation per hit.
template <class Search>
void gradient_packets(const tape_ref& h, std::span<Search> searches, shading_lanes<Search>& out) {
  constexpr std::size_t lanes = 8;
  using P = packet<gradient_t, lanes>;
  std::array<Search*, lanes> batch{};
  std::size_t n = 0;
  const auto flush = [&] {
    P x, y, z;
    for (std::size_t k = 0; k < lanes; ++k) {
      const glm::dvec3& p = batch[k < n ? k : 0]->hit(); // spare lanes repeat the first
      x[k] = gradient_t::variable(p.x, 0);
      y[k] = gradient_t::variable(p.y, 1);
      z[k] = gradient_t::variable(p.z, 2);
    }
    const P f = (*h.code)(x, y, z);
    const std::size_t cost = h.code->operations();
    if (h.pieces) h.pieces->instructions += cost * n;
    for (std::size_t k = 0; k < n; ++k)
      out.add(*batch[k], f[k], cost);
    n = 0;
  };
  for (Search& p : searches)
    if (p.unshaded()) {
      batch[n++] = &p;
      if (n == lanes) flush();
    }
  if (n) flush();
}

/// What the tile pass hands its leaf tiles' pixels to (beam_pass::run):
/// their searches, part by part.
template <class X, class H>
struct leaf_caster {
  const frame_job& job;
  const pixel_tile& top;
  std::vector<beam_ray>& rays;
  std::vector<pixel_search<X, H>>& searches; // the tile's, row-major
  root_stats& stats;
  std::size_t& tile_proven; ///< hits proven by the tile (proven_by_tile)
  const std::size_t* counter;
  /// Hits drawn in lanes (options.packets; false: each search shades its
  /// hit, the reference the packets are tested against).
  bool shade_in_lanes = false;

  beam_ray& ray(int i, int j) const { return rays[top.index(i, j)]; }
  /// The hits found since the last call drawn, pixel_lanes at a time (a
  /// tape's normals in packets too; a compiled surface's dual evaluation
  /// costs no dispatch, so one at a time).
  void shade_hits(const H& h) {
    if (!shade_in_lanes) return;
    using Search = pixel_search<X, H>;
    shading_lanes<Search> lanes(job);
    if constexpr (std::same_as<H, tape_ref>) {
      gradient_packets(h, std::span(searches), lanes);
    } else {
      for (Search& p : searches)
        if (p.unshaded()) lanes.add(p, surface_gradient(h, p.hit()), 0);
    }
    lanes.flush();
  }
  /// Each active pixel of t searches from its front to its reach.
  bool first(const pixel_tile& t, const H& h) {
    searches.clear();
    bool pending = false;
    for (int j = t.j0; j < t.j1; ++j)
      for (int i = t.i0; i < t.i1; ++i) {
        const beam_ray& r = ray(i, j);
        if (!r.active()) continue;
        searches.emplace_back(job, job.index(i, j), job.plane.origin(i, j), r.dir, r.shared_cost,
                              r.shared_instructions, counter, shade_in_lanes);
        const beam_ray::remainder rest = r.rest();
        if (rest.empty())
          searches.back().stop(); // the tile proved the whole ray empty
        else if (proven_by_tile(r, rest)) {
          searches.back().proven(h, rest.from, rest.first_end);
          ++tile_proven;
        } else
          pending = searches.back().search(h, rest.from, rest.first_end) || pending;
      }
    shade_hits(h);
    return pending;
  }
  /// Whether the tile's form proved r's first root in [rest.from,
  /// rest.first_end] (beam_ray::root_in_band), strictly inside the ray's
  /// domain, and to the tolerance: then its search has nothing to add.
  bool proven_by_tile(const beam_ray& r, const beam_ray::remainder& rest) const {
    return X::rounding_type::encloses && r.root_in_band && job.ro.verify && r.t0 < rest.from &&
           rest.first_end < r.t1 && rest.first_end - rest.from < job.ro.tolerance;
  }
  /// The pixels without a root search the depths [lo, hi], cut to their rays.
  bool next(const pixel_tile& t, const H& h, double lo, double hi, const tile_cost& cost) {
    share(cost);
    bool left = false;
    std::size_t n = 0;
    for (int j = t.j0; j < t.j1; ++j)
      for (int i = t.i0; i < t.i1; ++i) {
        const beam_ray& r = ray(i, j);
        if (!r.active()) continue;
        pixel_search<X, H>& p = searches[n++];
        if (!p.pending()) continue;
        // Depth to t, rounded outward (infinite ends: the whole ray that way).
        const double from = std::isinf(lo) ? lo : (interval<double>(lo) / r.forward).lower(),
                     to = std::isinf(hi) ? hi : (interval<double>(hi) / r.forward).upper();
        left = p.search(h, from, std::min(to, r.t1)) || left;
      }
    shade_hits(h);
    return left;
  }
  void finish(const pixel_tile&, const tile_cost& cost) {
    share(cost);
    for (const auto& p : searches)
      p.finish(stats);
  }
  /// Tile inclusions made for the pixels without a root: theirs.
  void share(const tile_cost& cost) {
    if (cost.evaluations == 0 && cost.instructions == 0) return;
    std::size_t pending = 0;
    for (const auto& p : searches)
      pending += p.pending();
    for (auto& p : searches)
      if (p.pending())
        p.share(double(cost.evaluations) / double(pending),
                double(cost.instructions) / double(pending));
  }
};

/// With beams: tiles go to whichever thread is free; the tile pass, then
/// each pixel's own search from its front, with the surface the pass hands
/// over (h, or h's tape shrunk to the pixel's tile). Tiles are fixed by the
/// image size, so the frame is the same for any thread count.
template <class X, class H>
void cast_tiles(const H& h, frame_job& job, std::vector<root_stats>& stats, bool shrink) {
  const render_options& o = job.o;
  const beam_settings& settings = o.beam;
  // The tiles of the pixels held (whole tiles: held_pixels). 64-bit: at the
  // largest sides, 2^16 x 2^16 tiles of 16 x 16.
  const int tx0 = job.held.x0 / settings.top, ty0 = job.held.y0 / settings.top;
  const std::size_t tiles_x = std::size_t((job.held.x1 - 1) / settings.top + 1 - tx0),
                    tiles_y = std::size_t((job.held.y1 - 1) / settings.top + 1 - ty0);
  // Padded to whole lanes past the last column (beam_rays_in_lanes).
  std::vector<double> us(std::size_t(o.width) + pixel_lanes), vs(std::size_t(o.height));
  for (int i = 0; i < o.width + pixel_lanes; ++i)
    us[std::size_t(i)] = job.plane.u(std::min(i, o.width - 1));
  for (int j = 0; j < o.height; ++j)
    vs[std::size_t(j)] = job.plane.v(j);
  const double reach = job.plane.ortho ? std::abs(job.plane.u(0)) + std::abs(job.plane.v(0)) : 0.0;
  const box cut = clip_box(job.s, job.far, reach);
  const unsigned workers = worker_count(tiles_x * tiles_y, o.threads);
  stats.resize(workers);
  std::vector<std::size_t> tile_evaluations(workers), tile_proven(workers);
  std::vector<std::vector<beam_ray>> buffers(workers);
  std::vector<tile_tapes> tapes(shrink ? workers : 0);
  std::vector<tape_pieces> pieces = pieces_for(workers, shrink);
  std::vector<std::vector<pixel_search<X, H>>> searches(workers);
  using B = beam_number_t<X>;
  const bool complete = parallel_for(
      tiles_x * tiles_y, o.threads,
      [&](std::size_t item, unsigned worker) {
        const int i0 = (tx0 + int(item % tiles_x)) * settings.top,
                  j0 = (ty0 + int(item / tiles_x)) * settings.top;
        const pixel_tile top{i0, j0, std::min(i0 + settings.top, o.width),
                             std::min(j0 + settings.top, o.height)};
        std::vector<beam_ray>& rays = buffers[worker];
        if (o.packets && !job.plane.ortho) // parallel rays: one direction, per-pixel origins
          beam_rays_in_lanes(job, top, us.data(), vs.data(), rays);
        else
          beam_rays_of(job, top, us.data(), vs.data(), rays);
        const H& surface = with_pieces(h, &pieces[worker]);
        beam_pass<B, H> pass(surface, job.s.view.eye, job.plane.forward, job.plane.right,
                             job.plane.up, job.plane.ortho, us.data(), vs.data(),
                             o.domain == ray_domain::box ? &cut : nullptr, o.narrowing, settings,
                             shrink ? &tapes[worker] : nullptr);
        leaf_caster<X, H> cast_leaf{job,
                                    top,
                                    rays,
                                    searches[worker],
                                    stats[worker],
                                    tile_proven[worker],
                                    counter_of(surface),
                                    o.packets};
        tile_evaluations[worker] += pass.run(top, rays, cast_leaf);
        for (int j = top.j0; j < top.j1; ++j)
          for (int i = top.i0; i < top.i1; ++i)
            job.out.beam_level[job.index(i, j)] = cast_leaf.ray(i, j).tile_level;
      },
      o.progress, o.cancel);
  job.out.totals.cancelled = !complete;
  for (const std::size_t e : tile_evaluations)
    job.out.totals.beam_evaluations += e;
  for (const std::size_t n : tile_proven)
    job.out.totals.tile_proven_hits += n;
  for (const tape_pieces& p : pieces)
    job.out.totals.instructions += p.instructions;
}

template <class X, class H>
frame render_frame(const H& h, const scene& s, const render_options& o) {
  check(o);
  check(s);
  const auto start = std::chrono::steady_clock::now();
  const image_plane plane(s.view, o.width, o.height);
  const bool tiles = o.beams && beams_serve(plane);
  const pixel_rect wanted = o.region.value_or(pixel_rect{0, 0, o.width, o.height});
  const pixel_rect held = tiles ? whole_tiles(wanted, o) : wanted;
  frame out = blank_frame(s, held.width(), held.height(), o.threads);
  frame_job job{s, o, out, search_options(s, o), far_plane(s), plane, held};
  std::vector<root_stats> stats;
  // A surface with a tape is cast through a reference to it, so that its
  // tape shrunk per tile is the same type: one ray caster either way.
  const auto cast = [&](const auto& surface, bool shrink) {
    if (tiles)
      cast_tiles<X>(surface, job, stats, shrink);
    else
      cast_rows<X>(surface, job, stats, shrink);
  };
  if constexpr (tape_surface<H>)
    cast(tape_ref{&h.as_tape()}, o.shrink_tapes);
  else
    cast(h, false);
  if (held.x0 != wanted.x0 || held.y0 != wanted.y0 || held.x1 != wanted.x1 || held.y1 != wanted.y1)
    crop(out, held, wanted);
  sum_up(out, stats);
  out.totals.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace detail

/// Renders h = 0 as seen in scene s with inclusions of number type X (an
/// interval<double, R>, affine<double, N, R, A> or reduced_affine<double,
/// K, R, A>): one ray caster compiled, for X alone; options.arith and
/// options.rounding are not read (X says both). h must be an
/// implicit_surface for X; a callable of another shape is refused with one
/// readable error. h is called from options.threads threads concurrently
/// (implicit_surface). Throws std::invalid_argument for a bad size,
/// tolerance or scene.
template <class X, class H>
requires(!rounding_policy<X>) frame
    render(const H& h, const scene& s, const render_options& o = {}) {
  static_assert(
      inclusion_number<X>,
      "rangecast::render<X>: X must be an interval<double, R>, an affine<double, N, R, A> "
      "or a rounding policy");
  static_assert(!inclusion_number<X> || implicit_surface<H, X>,
                "rangecast::render<X>: " RANGECAST_SURFACE_SHAPE);
  if constexpr (implicit_surface<H, X>)
    return detail::render_frame<X>(h, s, o);
  else
    return {};
}

/// Renders h = 0 as seen in scene s with the arithmetic options.arith names
/// under rounding policy R (render<rounding::outward>, number_type_t): the
/// three ray casters of that rounding compiled, one chosen at run time;
/// options.rounding is not read (R says it). Otherwise as render<X>.
template <rounding_policy R, class H>
frame render(const H& h, const scene& s, const render_options& o = {}) {
  // One check for the three ray casters, so that a wrong h gives one error.
  static_assert(implicit_surface<H, interval<double, R>>,
                "rangecast::render: " RANGECAST_SURFACE_SHAPE);
  if constexpr (implicit_surface<H, interval<double, R>>)
    return with_arithmetic<R>(
        o.arith, [&](auto number) { return render<typename decltype(number)::type>(h, s, o); });
  else
    return {};
}

/// Renders h = 0 as seen in scene s, with the arithmetic and rounding that
/// options.arith and options.rounding name: a convenience that compiles all
/// six ray casters (render<X> compiles one). h is called from several threads
/// concurrently (implicit_surface). Throws std::invalid_argument for a bad
/// size, tolerance or scene.
template <class H>
frame render(const H& h, const scene& s, const render_options& options = {}) {
  static_assert(implicit_surface<H, interval<double>>,
                "rangecast::render: " RANGECAST_SURFACE_SHAPE);
  if constexpr (implicit_surface<H, interval<double>>) {
    if (options.rounding == rounding_mode::none) return render<rounding::none>(h, s, options);
    return render<rounding::outward>(h, s, options);
  } else {
    return frame{};
  }
}

} // namespace rangecast

#undef RANGECAST_SURFACE_SHAPE

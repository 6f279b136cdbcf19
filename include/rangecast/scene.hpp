// rangecast/scene.hpp: what a picture needs besides the surface: a box that
// holds it, a camera, one light, a background. Nothing more (no scene graph).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include <glm/glm.hpp>

namespace rangecast {

/// An axis-aligned box [lo, hi].
struct box {
  glm::dvec3 lo{-1.0}; ///< the least corner
  glm::dvec3 hi{1.0};  ///< the greatest corner

  glm::dvec3 center() const noexcept { return (lo + hi) * 0.5; } ///< the midpoint of lo and hi
  /// The length of the diagonal: the scene's size, which tolerances scale by.
  double diagonal() const noexcept { return glm::length(hi - lo); }
};

/// The part [t_enter, t_exit] of the ray origin + t dir, t >= 0, inside b
/// (the slab method); nullopt when the ray misses. Zero direction components
/// give infinite slab distances, which the comparisons handle.
inline std::optional<std::pair<double, double>> clip(const box& b, const glm::dvec3& origin,
                                                     const glm::dvec3& dir) noexcept {
  double enter = 0.0, exit = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const double inv = 1.0 / dir[axis];
    double t0 = (b.lo[axis] - origin[axis]) * inv, t1 = (b.hi[axis] - origin[axis]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    // 0 * inf is NaN for a ray lying in a slab's plane; such a ray is inside that slab.
    if (t0 == t0) enter = std::max(enter, t0);
    if (t1 == t1) exit = std::min(exit, t1);
  }
  if (!(enter <= exit)) return std::nullopt;
  return std::pair{enter, exit};
}

/// A pinhole camera, or with ortho_height > 0 an orthographic one: rays
/// parallel to target - eye, starting on the plane through eye across it
/// (a CAD view, or a heightmap as libfive and Fidget render them).
struct camera {
  glm::dvec3 eye{0.0, 0.0, 5.0}; ///< where the rays start (orthographic: the plane's centre)
  glm::dvec3 target{0.0};        ///< the point seen at the image's centre
  /// The image's up: any direction not parallel to target - eye (the image
  /// plane takes its part perpendicular to the view).
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_degrees = 40.0; ///< vertical field of view (pinhole)
  /// Orthographic: the view's height in scene units (its width follows the
  /// image's aspect), as fov_degrees is vertical; 0: the pinhole.
  double ortho_height = 0.0;
};

/// A directional light, given as the direction towards it.
struct light {
  glm::dvec3 direction{-0.4, 0.6, 0.7}; ///< towards the light, any length (shading normalizes it)
};

/// One surface's picture: where to look from, what lights it, what is behind.
struct scene {
  box bounds;  ///< holds the surface: each ray's search domain comes from it
  camera view; ///< where to look from
  light sun;   ///< what lights it
  glm::dvec3 background{0.93, 0.93, 0.95}; ///< the colour of pixels that miss (linear RGB)
  glm::dvec3 color{0.80, 0.28, 0.06};      ///< the surface's diffuse colour (linear RGB)
};

} // namespace rangecast

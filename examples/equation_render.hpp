// examples/equation_render.hpp: a user's equation in rangecast-render: its
// ray casters (compiled in equation_render.cpp, a unit of their own, as the
// catalog's are in catalog/catalog_render_*.cpp), the box a short search makes
// plausible, and a camera that frames any box as the Table 1 views do.
#pragma once

#include <optional>

#include <rangecast/expression.hpp>
#include <rangecast/raycast.hpp>

namespace rangecast::examples {

/// h = 0 rendered in s with o.arith and o.rounding: the six ray casters of
/// an expression.
frame render_equation(const expression& h, const scene& s, const render_options& o);

/// The search radius beyond which a surface counts as unbounded.
inline constexpr double search_reach = 100;

/// The box to show h = 0 in, when none is given: a cube around the sign
/// changes of h found along 400 rays from the origin (out to 10 times
/// search_reach, in steps of 2% from 0.001), 5% larger than they reach and
/// rounded to two significant digits; or
/// [-2, 2]^3 when there are none (a surface h only touches, or none near the
/// origin) or some lie beyond search_reach (an unbounded surface: a plane, a
/// cylinder, a height field). A heuristic: a part of the surface thinner
/// than the steps, or off every ray, can be missed.
box plausible_box(const expression& h);

/// The vertical field of view of --equation's camera when --fov is not
/// given, in degrees; bench/models frames its models with it too.
inline constexpr double default_fov = 32;

/// The view of box b for an image of that aspect (width / height): the
/// camera at `eye` looking at `target` (default: the box's centre) with a
/// vertical field of view of fov degrees; without an eye, on the Table 1
/// views' line of sight (from +x, -y, +z) just far enough that the whole
/// box is in the picture. Light as in the Table 1 views.
scene framing(const box& b, double aspect, double fov, std::optional<glm::dvec3> eye,
              std::optional<glm::dvec3> target);

} // namespace rangecast::examples

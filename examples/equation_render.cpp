// A user's equation in rangecast-render (see equation_render.hpp).
#include "equation_render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <rangecast/surfaces.hpp>

namespace rangecast::examples {

frame render_equation(const expression& h, const scene& s, const render_options& o) {
  return render(h, s, o);
}

box plausible_box(const expression& h) {
  const box fallback{glm::dvec3(-2.0), glm::dvec3(2.0)};
  constexpr int rays = 400;
  constexpr double first = 1e-3, step = 1.02, end = 10 * search_reach;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  bool found = false;
  const auto sign = [](double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }; // NaN: 0
  for (int k = 0; k < rays; ++k) {
    // Directions spread evenly over the sphere (a Fibonacci lattice).
    const double z = 1 - (2 * k + 1.0) / rays, rho = std::sqrt(1 - z * z);
    const double phi = k * std::numbers::pi * (3 - std::sqrt(5.0));
    const glm::dvec3 d(rho * std::cos(phi), rho * std::sin(phi), z);
    const auto f = [&](double t) { return h(t * d.x, t * d.y, t * d.z); };
    double t0 = 0, f0 = f(0);
    for (double t1 = first; t0 < end; t1 *= step) {
      const double f1 = f(t1);
      if (sign(f0) * sign(f1) < 0 || (f1 == 0 && sign(f0) != 0)) {
        double a = t0, b = t1;
        for (int i = 0; i < 40 && f1 != 0; ++i) {
          const double m = (a + b) / 2;
          (sign(f(m)) == sign(f0) ? a : b) = m;
        }
        const double t = f1 == 0 ? t1 : (a + b) / 2;
        if (t > search_reach) return fallback;
        lo = glm::min(lo, t * d);
        hi = glm::max(hi, t * d);
        found = true;
      }
      t0 = t1, f0 = f1;
    }
  }
  if (!found) return fallback;
  // The centre and half side on a grid of two significant digits of the
  // side, half side rounded up: a symmetric surface gets a symmetric box.
  const double side = std::max(1.05 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}),
                               1e-3 * std::max(1.0, glm::length(lo + hi)));
  const double grid = std::pow(10.0, std::floor(std::log10(side)) - 1);
  const glm::dvec3 centre = glm::round((lo + hi) * 0.5 / grid) * grid;
  const double half = std::ceil(side / 2 / grid) * grid;
  return {centre - half, centre + half};
}

scene framing(const box& b, double aspect, double fov, std::optional<glm::dvec3> eye,
              std::optional<glm::dvec3> target) {
  const glm::dvec3 aim = target.value_or(b.center());
  if (!eye) {
    // The Table 1 line of sight; the distance at which every corner of the
    // box falls inside the picture, horizontally and vertically.
    const glm::dvec3 back = glm::normalize(glm::dvec3(3.0, -4.2, 2.4));
    const glm::dvec3 right = glm::normalize(glm::cross(-back, glm::dvec3(0, 0, 1)));
    const glm::dvec3 up = glm::cross(right, -back);
    const double tan_v = std::tan(glm::radians(fov) / 2), tan_h = tan_v * aspect;
    double distance = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 c(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y,
                         corner & 4 ? b.hi.z : b.lo.z);
      const glm::dvec3 p = c - aim;
      const double along = glm::dot(p, back);
      distance = std::max({distance, along + std::abs(glm::dot(p, right)) / tan_h,
                           along + std::abs(glm::dot(p, up)) / tan_v, along + 0.05 * b.diagonal()});
    }
    eye = aim + distance * back;
  }
  return surfaces::framed(b, *eye, fov, aim);
}

} // namespace rangecast::examples

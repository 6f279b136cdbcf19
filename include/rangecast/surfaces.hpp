// rangecast/surfaces.hpp: the paper's Table 1, the nine implicit surfaces
// h(x, y, z) = 0 of its experiments, each with a box and a view.
//
// Each surface is a small struct: its name (for command lines and files), its
// Table 1 title and equation as the paper prints it, one generic call
// operator written as that equation (the expanded "+" rows really expanded,
// so AA sees their extra correlations), and a scene that frames it. The call
// operator runs on double, interval, affine and dual alike.
//
// Each call operator computes exactly what parse(equation) computes
// (expression.hpp): what the equation repeats is computed once, in a local,
// and the operations that make a noise symbol in AA (products, squares,
// powers) run in the order the equation is read. C++ leaves the order of a
// + b's operands open, and in AA that order decides which symbols a result
// keeps; the locals fix it.
#pragma once

#include <string_view>
#include <tuple>
#include <utility>

#include "interval.hpp"
#include "scalar.hpp"
#include "scene.hpp"

/// The paper's Table 1. Each surface is a struct with the same members: its
/// name (for command lines and file names), Table 1's title and equation as
/// text, a generic call operator h(x, y, z) written as that equation (on
/// double, interval, affine and dual alike), and view(), a scene that frames it.
namespace rangecast::surfaces {

/// The view every surface uses but for its eye: z up, a light from above
/// left of the viewer, so the lit side faces the camera. For boxes of your
/// own too; eye - target must not be vertical.
inline scene framed(box bounds, glm::dvec3 eye, double fov_degrees,
                    glm::dvec3 target = glm::dvec3(0.0)) {
  scene s;
  s.bounds = bounds;
  s.view = camera{eye, target, glm::dvec3(0.0, 0.0, 1.0), fov_degrees};
  const glm::dvec3 back = glm::normalize(eye - target);
  const glm::dvec3 right = glm::normalize(glm::cross(back, s.view.up));
  s.sun.direction = glm::normalize(back * 0.8 - right * 0.5 + s.view.up * 0.6);
  return s;
}

// Nine structs of one shape, a row of Table 1 each: the catalogue, alike on
// purpose (each its own equation, written as the paper prints it).

/// The unit sphere.
struct sphere {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "sphere", title = "Sphere";
  static constexpr std::string_view equation = "x^2 + y^2 + z^2 - 1";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x2 = sqr(x), y2 = sqr(y), z2 = sqr(z);
    return x2 + y2 + z2 - 1.0;
  }
  static scene view() {
    return framed({glm::dvec3(-1.05), glm::dvec3(1.05)}, {3.0, -4.2, 2.4}, 28.0);
  }
  ///@}
};

/// A drop with its cusp at (0, 0, 1).
struct drop {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "drop", title = "Drop";
  static constexpr std::string_view equation = "4(x^2 + y^2) - (1 + z)(1 - z)^3";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x2 = sqr(x), y2 = sqr(y);
    return 4.0 * (x2 + y2) - (1.0 + z) * pow(1.0 - z, 3);
  }
  static scene view() {
    return framed({{-0.7, -0.7, -1.05}, {0.7, 0.7, 1.05}}, {2.6, -3.6, 1.5}, 30.0);
  }
  ///@}
};

/// Drop, expanded.
struct drop_plus {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "drop-plus", title = "Drop+";
  static constexpr std::string_view equation = "4x^2 + 4y^2 - 1 + 2z - 2z^3 + z^4";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x2 = sqr(x), y2 = sqr(y), z3 = pow(z, 3);
    return 4.0 * x2 + 4.0 * y2 - 1.0 + 2.0 * z - 2.0 * z3 + pow(z, 4);
  }
  static scene view() { return drop::view(); }
  ///@}
};

/// A spindle torus: (rho - 1)^2 + z^2 = 1.5^2 with rho = sqrt(x^2 + y^2), so the
/// tube passes through the axis; extent 2.5 across, 1.5 up.
struct torus {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "torus", title = "Torus";
  static constexpr std::string_view equation = "(x^2 + y^2 + z^2 - 1 - 0.25)^2 - 4(x^2 + y^2)";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x2 = sqr(x), y2 = sqr(y), rho2 = x2 + y2, z2 = sqr(z);
    return sqr(rho2 + z2 - 1.0 - 0.25) - 4.0 * rho2;
  }
  static scene view() {
    return framed({{-2.55, -2.55, -1.55}, {2.55, 2.55, 1.55}}, {5.5, -7.5, 6.0}, 32.0);
  }
  ///@}
};

/// Two holes side by side along x; |z| <= 0.5.
struct double_torus {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "double-torus", title = "Double torus";
  static constexpr std::string_view equation = "(4x^2(1 - x^2) - y^2)^2 + z^2 - 0.25";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x2 = sqr(x), lobes = 4.0 * x2 * (1.0 - x2), tube = sqr(lobes - sqr(y));
    return tube + sqr(z) - 0.25;
  }
  static scene view() {
    return framed({{-1.1, -1.25, -0.55}, {1.1, 1.25, 0.55}}, {2.2, -4.0, 4.4}, 34.0);
  }
  ///@}
};

/// Double torus, expanded.
struct double_torus_plus {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "double-torus-plus", title = "Double torus+";
  static constexpr std::string_view equation =
      "16x^4 - 32x^6 - 8x^2y^2 + 16x^8 + 8x^4y^2 + y^4 + z^2 - 0.25";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x4 = pow(x, 4), x6 = pow(x, 6), x2 = sqr(x), y2 = sqr(y);
    const auto eight_x2y2 = 8.0 * x2 * y2;
    const auto x8 = pow(x, 8);
    const auto eight_x4y2 = 8.0 * x4 * y2;
    const auto y4 = pow(y, 4);
    return 16.0 * x4 - 32.0 * x6 - eight_x2y2 + 16.0 * x8 + eight_x4y2 + y4 + sqr(z) - 0.25;
  }
  static scene view() { return double_torus::view(); }
  ///@}
};

/// Mitchell's surface [16]: a blob with six bumps, extent 1.98 on each axis.
struct mitchell {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "mitchell", title = "Mitchell";
  static constexpr std::string_view equation =
      "4(x^4 + (y^2 + z^2)^2) + 17x^2(y^2 + z^2) - 20(x^2 + y^2 + z^2) + 17";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x4 = pow(x, 4), y2 = sqr(y), z2 = sqr(z), r2 = y2 + z2, r4 = sqr(r2), x2 = sqr(x);
    return 4.0 * (x4 + r4) + 17.0 * x2 * r2 - 20.0 * (x2 + y2 + z2) + 17.0;
  }
  static scene view() {
    return framed({glm::dvec3(-2.05), glm::dvec3(2.05)}, {5.0, -7.0, 4.5}, 32.0);
  }
  ///@}
};

/// A height field, z = r^6 sin^2(3 theta) - r^8: six peaks of height 27/256 at
/// r^2 = 3/4, falling steeply outside. It is unbounded, so the box cuts it to
/// the square |x|, |y| <= 1 and z >= -0.6: a terrain patch, as in Figure 3.
struct six_peak {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "six-peak", title = "Six-peak";
  static constexpr std::string_view equation = "(3x^2 - y^2)^2 y^2 - (x^2 + y^2)^4 - z";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x2 = sqr(x), y2 = sqr(y), petals = sqr(3.0 * x2 - y2) * y2;
    return petals - pow(x2 + y2, 4) - z;
  }
  static scene view() {
    return framed({{-1.0, -1.0, -0.6}, {1.0, 1.0, 0.15}}, {1.9, -2.6, 2.1}, 34.0,
                  {0.0, 0.0, -0.15});
  }
  ///@}
};

/// Steiner's Roman surface: within |x|, |y|, |z| <= 1/2, but its zero set
/// also holds the three coordinate axes entirely (two coordinates 0 zero
/// every term), and along them the gradient vanishes. The box [-0.8, 0.8]^3
/// shows the axes as the stubs interval methods see, as the paper does.
struct steiner {
  /// @name Surface interface
  ///@{

  /// The members every surface has; rangecast::surfaces says what each is.
  static constexpr std::string_view name = "steiner", title = "Steiner";
  static constexpr std::string_view equation = "x^2y^2 + y^2z^2 + z^2x^2 + xyz";
  auto operator()(const auto& x, const auto& y, const auto& z) const {
    const auto x2 = sqr(x), y2 = sqr(y), x2y2 = x2 * y2, z2 = sqr(z), y2z2 = y2 * z2,
               z2x2 = z2 * x2;
    return x2y2 + y2z2 + z2x2 + x * y * z;
  }
  static scene view() {
    return framed({glm::dvec3(-0.8), glm::dvec3(0.8)}, {2.0, -2.7, 1.8}, 34.0);
  }
  ///@}
};

/// Table 1, in the paper's order.
using catalog = std::tuple<sphere, drop, drop_plus, torus, double_torus, double_torus_plus,
                           mitchell, six_peak, steiner>;

/// Calls f(surface) for every surface of Table 1, in order.
template <class F>
void for_each(F&& f) {
  std::apply([&](auto... s) { (f(s), ...); }, catalog{});
}

/// Calls f(surface) for the surface of that name; false if there is none.
template <class F>
bool visit(std::string_view name, F&& f) {
  bool found = false;
  for_each([&](auto s) {
    if (s.name == name) {
      found = true;
      f(s);
    }
  });
  return found;
}

} // namespace rangecast::surfaces

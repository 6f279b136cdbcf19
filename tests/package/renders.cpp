// Renders the unit sphere the way a user would, through the installed (or
// added) headers; exits 0 only when the picture is right: the centre pixel
// pixel hits near the closed-form depth 4, verified, and the corners miss.
#include <cmath>
#include <cstdio>
#include <rangecast/raycast.hpp>

int main() {
  using namespace rangecast;
  const auto sphere = [](const auto& x, const auto& y, const auto& z) {
    return sqr(x) + sqr(y) + sqr(z) - 1.0;
  };
  scene s; // eye at (0, 0, 5) looking at the origin, box [-1, 1]^3
  render_options o;
  o.width = o.height = 32;
  const frame f = render<affine<double, 1>>(sphere, s, o);
  const std::size_t centre = 16 * 32 + 16; // just off the axis
  std::printf("hits %zu of %zu, centre depth %.6f (%s)\n", f.totals.hits, f.totals.pixels,
              f.depth[centre], to_string(f.status[centre]));
  const bool ok = f.status[centre] == pixel_status::verified &&
                  std::abs(f.depth[centre] - 4.0) < 1e-2 && f.status[0] == pixel_status::miss &&
                  f.totals.hits > 100 && f.totals.hits < f.totals.pixels;
  return ok ? 0 : 1;
}

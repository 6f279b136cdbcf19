// The README's examples, compiled and run by the tests so they stay true.
#include <iostream>

#include <rangecast/affine.hpp>
#include <rangecast/io.hpp>
#include <rangecast/raycast.hpp>
#include <rangecast/roots.hpp>

int main() {
  using namespace rangecast;
  std::cout.precision(15);

  // One generic function on double, interval and affine (the paper's Section 3).
  auto y = [](auto x) { return x * (4.0 - x); };
  interval<> ia = y(interval<>(1.0, 3.0));
  affine<> aa = y(affine<>(interval<>(1.0, 3.0)));
  double pt = y(2.0);
  std::cout << "x(4 - x): IA " << ia << ", AA " << to_interval(aa) << ", at 2: " << pt << '\n';

  // The first root of your own function, proven.
  auto f = [](auto t) { return sqr(t) * t - 2.0 * t - 5.0; };
  root_options options{.tolerance = 1e-12, .method = root_method::hybrid_brent};
  auto result = first_root<affine<>>(f, 0.0, 10.0, options);
  if (result.root)
    std::cout << "root " << result.root->t << " in " << result.root->enclosure << ", "
              << to_string(result.root->status) << '\n';

  // Your own surface, rendered.
  auto gyroid = [](const auto& x, const auto& y, const auto& z) {
    return sin(x) * cos(y) + sin(y) * cos(z) + sin(z) * cos(x);
  };
  scene s;
  s.bounds = {glm::dvec3(-3.0), glm::dvec3(3.0)};
  s.view = camera{{9, -12, 8}, {0, 0, 0}, {0, 0, 1}, 35};
  frame image = render(gyroid, s, {.width = 64, .height = 64, .arith = arithmetic::raa});
  std::cout << "gyroid: " << image.totals.hits << " of " << image.totals.pixels << " pixels hit\n";
  return result.root && image.totals.hits > 0 ? 0 : 1;
}

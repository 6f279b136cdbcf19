// The README's examples, compiled and run by the tests so they stay true:
// each prints what the README says it prints, and main fails if any answer
// differs from the README's.
#include <cmath>
#include <cstdio>
#include <iostream>

#include <rangecast/affine.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/io.hpp>
#include <rangecast/raycast.hpp>
#include <rangecast/record.hpp>
#include <rangecast/roots.hpp>

namespace {

int failures = 0;

void expect(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "quickstart: the README says %s, but it is not so\n", what);
    ++failures;
  }
}

} // namespace

int main() {
  using namespace rangecast;
  std::cout.precision(15);

  // One generic function on double, interval and affine (the paper's Section 3).
  auto y = [](auto x) { return x * (4.0 - x); };
  interval<> ia = y(interval<>(1.0, 3.0));         // [1, 9]
  affine<> aa = y(affine<>(interval<>(1.0, 3.0))); // [3, 4], widened by rounding error
  double pt = y(2.0);                              // 4
  std::cout << "x(4 - x): IA " << ia << ", AA " << to_interval(aa) << ", at 2: " << pt << '\n';
  expect(ia.lower() <= 1 && ia.upper() >= 9 && ia.lower() > 1 - 1e-14 && ia.upper() < 9 + 1e-14,
         "IA gives [1, 9]");
  expect(contains(to_interval(aa), interval<>(3, 4)) && width(to_interval(aa)) < 1 + 1e-13,
         "AA gives [3, 4] up to 1e-14");
  expect(pt == 4, "x(4 - x) at 2 is 4");

  // The first root of your own function, proven.
  auto f = [](auto t) { return sqr(t) * t - 2.0 * t - 5.0; }; // Wallis's cubic
  root_options options{.tolerance = 1e-12, .method = root_method::hybrid_brent};
  auto result = first_root(f, 0.0, 10.0, options);
  if (result.root)
    std::cout << "root " << result.root->t << " in " << result.root->enclosure << ", "
              << to_string(result.root->status) << '\n'; // 2.09455148154233 ... verified
  expect(result.root && std::abs(result.root->t - 2.0945514815423265) < 1e-12 &&
             contains(result.root->enclosure, 2.0945514815423265) &&
             result.root->status == root_status::verified,
         "the cubic's root is 2.0945514815423..., verified");

  // Your own surface, rendered.
  auto gyroid = [](const auto& x, const auto& y, const auto& z) {
    return sin(x) * cos(y) + sin(y) * cos(z) + sin(z) * cos(x);
  };
  scene s;
  s.bounds = {glm::dvec3(-3.0), glm::dvec3(3.0)};
  s.view = camera{{9, -12, 8}, {0, 0, 0}, {0, 0, 1}, 35};
  frame image = render<reduced_affine<>>(gyroid, s, {.width = 64, .height = 64});
  std::cout << "gyroid: " << image.totals.hits << " of " << image.totals.pixels << " pixels hit\n";
  expect(image.totals.hits > 64 * 64 / 4 && image.totals.hits < 64 * 64,
         "the gyroid fills part of the picture");

  // The same from text.
  const expression drop = parse("4(x^2 + y^2) - (1 + z)(1 - z)^3");
  frame drop_image = render<reduced_affine<>>(drop, s, {.width = 64, .height = 64});
  double inside = drop(0.0, 0.0, 0.0); // -1
  std::cout << "drop: " << drop_image.totals.hits << " pixels hit, " << inside << " inside\n";
  expect(drop_image.totals.hits > 0 && drop_image.totals.hits < 64 * 64 / 4,
         "the drop, small in the gyroid's box, is in the picture");
  expect(inside == -1, "the drop's equation is -1 at the origin");

  // A lambda of your own, recorded: its tape shrinks per region.
  auto balls = [](const auto& x, const auto& y, const auto& z) {
    auto d = sqrt(sqr(x) + sqr(y) + sqr(z)) - 1.0;
    for (double c : {-1.5, 1.5})
      d = min(d, sqrt(sqr(x - c) + sqr(y) + sqr(z)) - 0.5);
    return d;
  };
  const expression balls_tape = record(balls);
  frame balls_image = render<reduced_affine<>>(balls_tape, s, {.width = 64, .height = 64});
  std::cout << "balls: " << balls_tape.operations() << " operations, " << balls_image.totals.hits
            << " pixels hit\n";
  expect(balls_tape(0.0, 0.0, 0.0) == balls(0.0, 0.0, 0.0) && balls_image.totals.hits > 0,
         "the recorded balls are the lambda's, and in the picture");
  return failures == 0 ? 0 : 1;
}

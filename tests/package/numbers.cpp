// Uses the installed (or added) number types the way a user would (no GLM
// needed); exits 0 only when the answers are right.
#include <cmath>
#include <iostream>
#include <rangecast/affine.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/io.hpp>
#include <rangecast/roots.hpp>
#include <rangecast/version.hpp>
#include <string>

int main() {
  using namespace rangecast;
  const auto y = [](auto x) { return x * (4.0 - x); };
  const auto ia = y(interval<>(1.0, 3.0));
  const auto aa = to_interval(y(affine<>(interval<>(1.0, 3.0))));
  const auto r = first_root<interval<>>([](auto t) { return sqr(t) - 2.0; }, 0.0, 3.0);
  // An equation from text, on the x axis: the unit sphere's root at x = 1.
  const expression h = parse("x^2 + y^2 + z^2 - 1");
  const auto on_x = [&](auto t) {
    using T = decltype(t);
    return h(t, T(0.0), T(0.0));
  };
  const auto s = first_root(on_x, 0.0, 3.0);
  std::cout << "IA " << ia << ", AA " << aa << ", sqrt(2) ~ " << (r.root ? r.root->t : -1)
            << ", the sphere at x ~ " << (s.root ? s.root->t : -1) << '\n';
  const bool ok = contains(ia, interval<>(1.0, 9.0)) && width(aa) < width(ia) && r.root &&
                  std::abs(r.root->t - std::sqrt(2.0)) < 1e-6 && s.root &&
                  std::abs(s.root->t - 1) < 1e-6;
#ifdef CONSUMER_FOUND_VERSION
  if (std::string(CONSUMER_FOUND_VERSION) != RANGECAST_VERSION) {
    std::cout << "find_package found " << CONSUMER_FOUND_VERSION << ", the headers say "
              << RANGECAST_VERSION << '\n';
    return 1;
  }
#endif
  return ok ? 0 : 1;
}

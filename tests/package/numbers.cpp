// Uses the installed (or added) number types the way a user would (no GLM
// needed); exits 0 only when the answers are right.
#include <cmath>
#include <iostream>
#include <rangecast/io.hpp>
#include <rangecast/affine.hpp>
#include <rangecast/roots.hpp>

int main() {
  using namespace rangecast;
  const auto y = [](auto x) { return x * (4.0 - x); };
  const auto ia = y(interval<>(1.0, 3.0));
  const auto aa = to_interval(y(affine<>(interval<>(1.0, 3.0))));
  const auto r = first_root<interval<>>([](auto t) { return sqr(t) - 2.0; }, 0.0, 3.0);
  std::cout << "IA " << ia << ", AA " << aa << ", sqrt(2) ~ " << (r.root ? r.root->t : -1) << '\n';
  const bool ok = contains(ia, interval<>(1.0, 9.0)) && width(aa) < width(ia) && r.root &&
                  std::abs(r.root->t - std::sqrt(2.0)) < 1e-6;
  return ok ? 0 : 1;
}

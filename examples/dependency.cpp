// The paper's dependency example (Section 3): y = x(4 - x) on [1, 3].
// The exact range is [3, 4]; interval arithmetic sees x and 4 - x as
// unrelated and returns [1, 9], eight times wider.
#include <iostream>
#include <rangecast/interval.hpp>
#include <rangecast/io.hpp>

int main() {
  using namespace rangecast;
  const auto y = [](auto x) { return x * (4.0 - x); };

  std::cout.precision(17);
  std::cout << "y = x(4 - x) for x in [1, 3]; exact range [3, 4]\n";
  std::cout << "  IA, no rounding control : " << y(fast_interval<>(1.0, 3.0)) << '\n';
  std::cout << "  IA, outward rounding    : " << y(interval<>(1.0, 3.0)) << '\n';

  std::cout << "\nx in [2 - u, 2 + u]: exact width u^2, IA width 8u\n";
  for (double u : {1.0, 0.1, 0.01, 0.001}) {
    const auto r = y(fast_interval<>(2.0 - u, 2.0 + u));
    std::cout << "  u = " << u << ": IA gives " << r << ", width " << width(r) << " = "
              << width(r) / (u * u) << " x exact\n";
  }
}

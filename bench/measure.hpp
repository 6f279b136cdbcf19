// bench/measure.hpp: what the image benchmarks share: a named configuration
// of the renderer, the median of repeated timings, printf-style formatting.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <rangecast/raycast.hpp>

namespace bench {

/// One column of a table or line of a chart: arithmetic, method, narrowing,
/// and whether a tile pass (beams) runs first; without, each ray is searched
/// from its domain's start, as in the paper.
struct config {
  const char* label;
  rangecast::arithmetic arith;
  rangecast::root_method method;
  bool narrowing;
  bool beams = false;

  rangecast::render_options applied_to(rangecast::render_options o) const {
    o.arith = arith;
    o.method = method;
    o.narrowing = narrowing;
    o.beams = beams;
    return o;
  }
};

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/// One number through a printf format, e.g. format("%.2f", x).
inline std::string format(const char* spec, double value) {
  char text[64];
  std::snprintf(text, sizeof text, spec, value);
  return text;
}

} // namespace bench

// bench/agreement.hpp: how two frames of one scene agree, pixel by pixel:
// the tests of beams assert it, bench/speed reports it.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <rangecast/raycast.hpp>

namespace bench {

/// The pixels where two frames differ, as far as the differences matter.
struct agreement {
  std::size_t compared = 0, proven_both = 0;
  std::vector<std::string> broken;   ///< a proven first root the other frame misses or passes
  std::vector<std::string> unproven; ///< hit or miss differs, neither side proven
};

/// Compares frames a and b pixel by pixel. A proven first root lies within
/// half the tolerance of its depth and nothing before it is a root: the
/// other frame must not miss it or report it later (it may report an
/// unproven hit before it: a ray that grazes the surface closer than the
/// tolerance), and where both prove a hit their depths agree to the
/// tolerance. Hits and misses neither side proves are counted apart.
inline agreement compare_frames(const rangecast::frame& a, const rangecast::frame& b,
                                double tolerance) {
  using rangecast::pixel_status;
  agreement out;
  for (std::size_t k = 0; k < a.status.size(); ++k) {
    ++out.compared;
    const bool a_hit = a.status[k] != pixel_status::miss, b_hit = b.status[k] != pixel_status::miss;
    const bool a_proven = a.status[k] == pixel_status::verified;
    const bool b_proven = b.status[k] == pixel_status::verified;
    const auto misses = [&](bool proven, double depth, bool other_hit, double other_depth) {
      return proven && !(other_hit && other_depth <= depth + tolerance);
    };
    const auto where = [&] {
      return "pixel " + std::to_string(k % std::size_t(a.width)) + "," +
             std::to_string(k / std::size_t(a.width)) + ": " + to_string(a.status[k]) + " at " +
             std::to_string(a.depth[k]) + " against " + to_string(b.status[k]) + " at " +
             std::to_string(b.depth[k]);
    };
    if (a_proven || b_proven) {
      if (misses(a_proven, a.depth[k], b_hit, b.depth[k]) ||
          misses(b_proven, b.depth[k], a_hit, a.depth[k]) ||
          (a_proven && b_proven && std::abs(a.depth[k] - b.depth[k]) > tolerance))
        out.broken.push_back(where());
      out.proven_both += a_proven && b_proven;
    } else if (a_hit != b_hit) {
      out.unproven.push_back(where());
    }
  }
  return out;
}

} // namespace bench

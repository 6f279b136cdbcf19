// bench/stability/pictures.hpp: every Table 1 surface's pictures: the
// render and its root status, IA and AA cost near a silhouette, and the
// pixels where each point method misses our verified first hit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <rangecast/raycast.hpp>

#include "methods.hpp"

namespace stability {

/// A square of a frame, in pixels.
struct window {
  int x = 0, y = 0, side = 1;
};

/// One point method's pixels that disagree with our verified first hits.
struct baseline_counts {
  std::size_t missed = 0, later = 0, false_hits = 0;
};

/// What one surface's pictures show, for the doc.
struct surface_report {
  std::string name, title;
  render_totals totals; ///< the AA pure render
  window win;           ///< where the cost heatmaps zoom in
  double cost_scale = 1;
  double ia_mean = 0, aa_mean = 0; ///< evaluations per pixel in the zoomed view
  std::size_t reference = 0;       ///< pixels with a verified hit of ours
  std::array<baseline_counts, baseline_methods.size()> baselines;
};

/// Every Table 1 surface's pictures, size x size, into dir (as
/// <surface>-<picture>.png), rendered on `threads` threads.
std::vector<surface_report> picture_surfaces(const std::filesystem::path& dir, int size,
                                             unsigned threads);

} // namespace stability

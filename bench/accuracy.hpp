// bench/accuracy.hpp: bench/accuracy's one error measure and its rankings.
// A side's image (one of our frames, or the peer's depth map) is measured
// against the verified reference pixel by pixel, the depth error in box
// heights (the view looks along -z, so a depth difference is a height
// difference); cells are ranked by that error, and the table under the
// chart picks the fastest cell of a tool that reaches an error.
// tests/accuracy_measure_test.cpp checks what is here.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <rangecast/raycast.hpp>

#include "measure.hpp"
#include "peer.hpp"

namespace bench {

/// A reference pixel that counts: a proven hit or a proven miss.
inline bool proven(rangecast::pixel_status s) {
  return s == rangecast::pixel_status::miss || s == rangecast::pixel_status::verified;
}

/// What one side says at one pixel.
enum class answer { miss, proven_hit, unproven_hit };

/// One side's image against the reference, over the reference's proven pixels.
struct comparison {
  std::size_t both_hit = 0, only_config = 0, only_reference = 0;
  std::size_t unproven_hits = 0;        ///< of the side's hits, those it did not prove
  double mean_error = 0, max_error = 0; ///< |depth - reference's| / box height, over both_hit
  std::size_t hits() const noexcept { return both_hit + only_config; }
};

/// The one measure: answer_at(k) is the side's answer at pixel k and
/// error_at(k) its depth error there in box heights, asked only where both
/// hit.
template <class AnswerAt, class ErrorAt>
comparison compare(const rangecast::frame& reference, AnswerAt answer_at, ErrorAt error_at) {
  comparison c;
  double sum = 0;
  for (std::size_t k = 0; k < reference.status.size(); ++k) {
    if (!proven(reference.status[k])) continue;
    const answer a = answer_at(k);
    const bool hit = a != answer::miss;
    const bool reference_hit = reference.status[k] != rangecast::pixel_status::miss;
    c.unproven_hits += a == answer::unproven_hit;
    if (hit && reference_hit) {
      const double error = error_at(k);
      ++c.both_hit;
      sum += error;
      c.max_error = std::max(c.max_error, error);
    } else if (hit) {
      ++c.only_config;
    } else if (reference_hit) {
      ++c.only_reference;
    }
  }
  if (c.both_hit) c.mean_error = sum / double(c.both_hit);
  return c;
}

/// One of our frames of the reference's view.
inline comparison compare_frame(const rangecast::frame& f, const rangecast::frame& reference,
                                double box_height) {
  using rangecast::pixel_status;
  return compare(
      reference,
      [&](std::size_t k) {
        return f.status[k] == pixel_status::miss       ? answer::miss
               : f.status[k] == pixel_status::verified ? answer::proven_hit
                                                       : answer::unproven_hit;
      },
      [&](std::size_t k) { return std::abs(f.depth[k] - reference.depth[k]) / box_height; });
}

/// The peer's depths on grid (one per pixel of the reference's view, which
/// looks along -z from eye_z): a depth is a sign change between two
/// samples, never proven; its z is fidget_grid::surface_z's, the nearer
/// reading where Fidget's clamp makes it ambiguous.
inline comparison compare_peer(const std::vector<std::uint32_t>& depth, const fidget_grid& grid,
                               const rangecast::frame& reference, double eye_z) {
  const double box_height = grid.bounds.hi.z - grid.bounds.lo.z;
  return compare(
      reference, [&](std::size_t k) { return depth[k] ? answer::unproven_hit : answer::miss; },
      [&](std::size_t k) {
        return grid.distance_in_voxels(eye_z - reference.depth[k], depth[k]) * grid.voxel_size().z /
               box_height;
      });
}

/// One point of the chart: a line (a configuration of ours, or the peer) at
/// one setting (a tolerance, or the peer's depth levels).
struct cell {
  std::size_t line;
  double setting;
  std::vector<double> ms;
  double evals_per_pixel = 0;
  comparison errors;
};

/// The error a cell is ranked by: a cell that hits nothing the reference
/// hits has measured nothing, and one that misses a proven hit is wrong.
inline double ranked_error(const cell& c) {
  if (c.errors.both_hit == 0 || c.errors.only_reference > 0)
    return std::numeric_limits<double>::infinity();
  return c.errors.mean_error;
}

/// Cells no other cell beats in both time and mean error, fastest first.
inline std::vector<const cell*> pareto_front(const std::vector<cell>& cells) {
  std::vector<const cell*> front;
  for (const cell& p : cells) {
    const double p_ms = median(p.ms), p_error = ranked_error(p);
    if (p_error == std::numeric_limits<double>::infinity()) continue;
    const bool dominated = std::any_of(cells.begin(), cells.end(), [&](const cell& q) {
      const double q_ms = median(q.ms), q_error = ranked_error(q);
      return q_ms <= p_ms && q_error <= p_error && (q_ms < p_ms || q_error < p_error);
    });
    if (!dominated) front.push_back(&p);
  }
  std::sort(front.begin(), front.end(),
            [](const cell* a, const cell* b) { return median(a->ms) < median(b->ms); });
  return front;
}

/// Of the cells of one tool (of_tool(cell)), the fastest whose ranked
/// error is at most target; nullptr if none reaches it.
template <class OfTool>
const cell* fastest_reaching(const std::vector<cell>& cells, double target, OfTool of_tool) {
  const cell* best = nullptr;
  for (const cell& c : cells)
    if (of_tool(c) && ranked_error(c) <= target && (!best || median(c.ms) < median(best->ms)))
      best = &c;
  return best;
}

/// Of the cells of one tool, the one with the least ranked error; nullptr
/// if every one misses proven hits or hits nothing.
template <class OfTool>
const cell* most_accurate(const std::vector<cell>& cells, OfTool of_tool) {
  const cell* best = nullptr;
  for (const cell& c : cells)
    if (of_tool(c) && ranked_error(c) < std::numeric_limits<double>::infinity() &&
        (!best || ranked_error(c) < ranked_error(*best)))
      best = &c;
  return best;
}

/// A time in ms, three digits and never an exponent: "0.123", "12.3", "1560".
inline std::string ms_text(double ms) { return format(ms >= 100 ? "%.0f" : "%.3g", ms); }

/// "every hit proven", "no hit proven" or "3 of 9000 hits unproven".
inline std::string proof_text(const comparison& c) {
  if (c.unproven_hits == 0) return "every hit proven";
  if (c.unproven_hits == c.hits()) return "no hit proven";
  return std::to_string(c.unproven_hits) + " of " + std::to_string(c.hits()) + " hits unproven";
}

/// The table's entry for one tool and target error: its fastest cell that
/// reaches it, "RAA beams 1e-03: 1.2 ms, 3.1e-04, every hit proven" (named
/// by name(cell)), or "not reached" and the tool's best.
template <class OfTool, class Name>
std::string reach_entry(const std::vector<cell>& cells, double target, OfTool of_tool, Name name) {
  const auto numbers = [&](const cell& c) {
    return ms_text(median(c.ms)) + " ms, " + format("%.1e", ranked_error(c));
  };
  if (const cell* c = fastest_reaching(cells, target, of_tool))
    return name(*c) + ": " + numbers(*c) + ", " + proof_text(c->errors);
  if (const cell* best = most_accurate(cells, of_tool))
    return "not reached (best " + name(*best) + ": " + numbers(*best) + ")";
  return "not reached (every setting misses proven hits)";
}

} // namespace bench

// bench/stability/roundings.hpp: the cancellation case's whole views under
// rounding none against outward: the expanded surfaces, whose terms cancel
// near their roots, and their factored forms as the control.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace stability {

/// One configuration's frames under both roundings, outward taken as the
/// reference: its misses are proofs, its verified hits proven sign changes.
struct rounding_comparison {
  std::string title, config;
  double tolerance;          ///< relative, as render_options
  std::size_t hits = 0;      ///< outward
  std::size_t lost = 0;      ///< hit under outward rounding only: rounding none lost it
  std::size_t gained = 0;    ///< hit under rounding none only, on a ray outward proved empty
  std::size_t deeper = 0;    ///< hit under both, none's more than the tolerance behind
                             ///< outward's verified one
  std::size_t nearer = 0;    ///< hit under both, none's more than the tolerance nearer
  std::size_t status = 0;    ///< hit under both, with different statuses
  std::size_t differing = 0; ///< pixels marked for any of the above, or a
                             ///< farther hit behind an unverified one
  std::size_t unverified_outward = 0; ///< hits at tolerance or resolution, outward
  std::size_t unverified_none = 0;    ///< the same without rounding control
};

/// The comparisons of one surface, and the picture of the one with the most
/// differing pixels.
struct rounding_study {
  std::string title;
  std::vector<rounding_comparison> comparisons;
  std::string image, image_config;
};

/// The tolerances each study runs at: the cancellation case's.
std::vector<double> rounding_tolerances();
/// The configurations each study runs: IA pure and AA pure.
std::vector<std::string> rounding_methods();

/// The expanded surfaces, then their factored forms, each compared size x
/// size at every tolerance and configuration; pictures into dir.
std::vector<rounding_study> compare_roundings(const std::filesystem::path& dir, int size,
                                              unsigned threads);

} // namespace stability

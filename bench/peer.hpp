// bench/peer.hpp: one render of Fidget's peer (bench/peers/fidget) on a
// Table 1 surface, in a process of its own, and the time it reports; the
// peer's voxel grid, an orthographic view whose pixels are its columns, and
// the depths it writes (--depth-out).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rangecast/raycast.hpp>

namespace bench {

/// Runs the peer on one surface (one warm-up, one timed render) and returns
/// the time it prints; extra is appended to its command line as it is
/// (--isotropic, --depth-out DIR: quote what needs quoting).
inline std::optional<double> run_peer(const std::string& peer, const std::string& surface, int size,
                                      unsigned threads, const std::string& extra = "") {
  const std::string command = peer + " --surface " + surface + " --size " + std::to_string(size) +
                              " --threads " + std::to_string(threads) + " --reps 1 --warmup 1" +
                              (extra.empty() ? "" : " " + extra);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return std::nullopt;
  char line[512];
  std::optional<double> ms;
  while (std::fgets(line, sizeof line, pipe.get())) {
    const std::string text(line);
    const auto at = text.find(" median_ms ");
    if (!ms && text.rfind("fidget", 0) == 0 && at != std::string::npos)
      ms = std::stod(text.substr(at + 11));
  }
  return ms; // read to the end: the peer has written its files when pclose returns
}

/// The peer's voxel grid: n x n columns of z_voxels voxels over box b, as
/// the peer renders it (bench/peers/fidget/src/main.rs, box_transform, and
/// Fidget 0.5.1). Fidget's screen_to_world (fidget-core
/// src/render/region.rs) takes the integer screen point (i, j, k) to
/// world = ((i, j, k) - (n/2, n/2 - 1, z_voxels/2)) * 2/m with y negated, m
/// the least of the sizes; the peer's world_to_model takes that to
/// centre + half * (m / size) * world per axis; and fidget-raster's voxel
/// renderer (src/voxel.rs, render_tile_pixels) evaluates voxel (i, j, k) at
/// that integer point, its corner. So voxel (i, j, k) is the model point
///   x = c_x - h_x + i d_x,  y = c_y + h_y - (j + 1) d_y,  z = c_z - h_z + k d_z,
/// d = 2h / (n, n, z_voxels): the columns run from lo to hi - d on x, from
/// hi - d (row 0, the image's top) down to lo on y, and the samples of a
/// column from lo_z to hi_z - d_z. With isotropic (the peer's --isotropic),
/// x and y share the larger of their half-extents, centred on the box.
struct fidget_grid {
  rangecast::box bounds;
  int n = 0;        ///< columns a side: the image's width and height (the peer's --size)
  int z_voxels = 0; ///< voxels along z, the depth levels (the peer's --z-voxels)
  bool isotropic = true;

  /// The half-extents per axis, as the peer's world_to_model scales.
  glm::dvec3 half() const noexcept {
    glm::dvec3 h = (bounds.hi - bounds.lo) * 0.5;
    if (isotropic) h.x = h.y = std::max(h.x, h.y);
    return h;
  }
  /// The voxel size per axis.
  glm::dvec3 voxel_size() const noexcept { return half() * 2.0 / glm::dvec3(n, n, z_voxels); }
  /// Voxel (i, j, k)'s sample point, composed as Fidget composes it.
  glm::dvec3 voxel(int i, int j, int k) const noexcept {
    const double scale = 2.0 / n;
    const glm::dvec3 world((i - n / 2.0) * scale, -(j - (n / 2.0 - 1)) * scale,
                           (k - z_voxels / 2.0) * (2.0 / z_voxels));
    return bounds.center() + half() * world;
  }
  /// The z the peer's depth d (1..z_voxels; 0 is a miss) stands for: the
  /// topmost sample with h < 0 is voxel d - 1 and the one above it, d, is
  /// not, so h changes sign between them; their midpoint. Fidget reports
  /// depth z_voxels - 1 as z_voxels too (fidget-raster's render clamps
  /// depths >= z_voxels - 1 to z_voxels), so d = z_voxels means voxel
  /// z_voxels - 2 or z_voxels - 1: see distance_in_voxels.
  double surface_z(std::uint32_t depth) const noexcept {
    return bounds.lo.z + (double(depth) - 0.5) * voxel_size().z;
  }
  /// The peer's |z - depth's z| in voxels, the nearer of the two readings
  /// of a depth z_voxels (z_voxels - 1 or z_voxels).
  double distance_in_voxels(double z, std::uint32_t depth) const noexcept {
    const double voxel = voxel_size().z, dz = std::abs(z - surface_z(depth)) / voxel;
    return depth == std::uint32_t(z_voxels)
               ? std::min(dz, std::abs(z - surface_z(depth - 1)) / voxel)
               : dz;
  }
};

/// The orthographic view along -z whose pixel (i, j), at n x n, is the
/// peer's voxel column (i, j) over s.bounds (fidget_grid, isotropic): the
/// view 2h high (h the larger x-y half-extent), up = +y so that row 0 is the
/// top as in Fidget's image, and the eye half a voxel below and left of the
/// box's centre in x and y, since image_plane puts pixel centres at
/// eye + (i + 1/2 - n/2) d and Fidget's columns at centre + (i - n/2) d (and
/// on y, centre + (n/2 - j - 1/2) d against centre + (n/2 - j - 1) d). The
/// eye stands one box height above the box; the rest of s (box, light,
/// colours) is kept.
inline rangecast::scene ortho_like_fidget(rangecast::scene s, int n) {
  const fidget_grid grid{s.bounds, n, n, true}; // its columns, whatever its depth levels
  const glm::dvec3 c = s.bounds.center(), d = grid.voxel_size();
  const double above = s.bounds.hi.z + (s.bounds.hi.z - s.bounds.lo.z);
  s.view.eye = glm::dvec3(c.x - d.x / 2, c.y - d.y / 2, above);
  s.view.target = glm::dvec3(s.view.eye.x, s.view.eye.y, s.bounds.lo.z);
  s.view.up = glm::dvec3(0.0, 1.0, 0.0);
  s.view.ortho_height = 2 * grid.half().y;
  s.sun.direction = glm::normalize(glm::dvec3(-0.4, 0.6, 0.7)); // from above, as Fidget's normals
  return s;
}

/// The largest distance, in x and y, between an orthographic view's pixel
/// centres (the rays' origins) and the peer's voxel columns, relative to a
/// voxel; and whether every ray runs along -z. The check that
/// ortho_like_fidget does what it says, for every pixel.
struct grid_match {
  double worst_offset = 0; ///< in voxels
  bool along_minus_z = true;
};
inline grid_match match_grid(const rangecast::scene& s, const fidget_grid& grid) {
  const rangecast::image_plane plane(s.view, grid.n, grid.n);
  grid_match out;
  const glm::dvec3 d = grid.voxel_size();
  for (int j = 0; j < grid.n; ++j)
    for (int i = 0; i < grid.n; ++i) {
      const glm::dvec3 o = plane.origin(i, j), v = grid.voxel(i, j, 0);
      out.worst_offset =
          std::max({out.worst_offset, std::abs(o.x - v.x) / d.x, std::abs(o.y - v.y) / d.y});
      out.along_minus_z = out.along_minus_z && plane.direction(i, j) == glm::dvec3(0, 0, -1);
    }
  return out;
}

/// The depths the peer wrote with --depth-out (n * n little-endian u32, its
/// image order, which is the frame's: row 0 at the top); nullopt if the
/// file is missing or not that size.
inline std::optional<std::vector<std::uint32_t>> read_peer_depth(const std::string& path, int n) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  const std::size_t pixels = std::size_t(n) * std::size_t(n);
  if (bytes.size() != 4 * pixels) return std::nullopt;
  std::vector<std::uint32_t> depth(pixels);
  for (std::size_t k = 0; k < pixels; ++k)
    depth[k] = std::uint32_t(bytes[4 * k]) | std::uint32_t(bytes[4 * k + 1]) << 8 |
               std::uint32_t(bytes[4 * k + 2]) << 16 | std::uint32_t(bytes[4 * k + 3]) << 24;
  return depth;
}

/// How an orthographic frame along -z (ortho_like_fidget) and the peer's
/// depths agree, pixel by pixel, as z heights: ours eye_z - t, the peer's
/// fidget_grid::surface_z.
struct depth_agreement {
  std::size_t pixels = 0;
  std::size_t both = 0;      ///< pixels both hit
  std::size_t within = 0;    ///< of those, |dz| <= one voxel (box z extent / z_voxels)
  std::size_t ours_only = 0; ///< we hit, the peer reports no depth
  std::size_t peer_only = 0; ///< the peer reports a depth, we miss
  double mean_dz = 0;        ///< mean |dz| over both, in voxels
  double worst_dz = 0;       ///< the largest |dz| over both, in voxels
  double within_fraction() const noexcept { return both ? double(within) / double(both) : 0.0; }
};
inline depth_agreement compare_depths(const rangecast::frame& f, const rangecast::scene& s,
                                      const fidget_grid& grid,
                                      const std::vector<std::uint32_t>& peer) {
  depth_agreement out;
  out.pixels = peer.size();
  double sum = 0;
  for (std::size_t k = 0; k < peer.size() && k < f.depth.size(); ++k) {
    const bool ours = f.status[k] != rangecast::pixel_status::miss, theirs = peer[k] != 0;
    out.ours_only += ours && !theirs;
    out.peer_only += theirs && !ours;
    if (ours && theirs) {
      const double dz = grid.distance_in_voxels(s.view.eye.z - f.depth[k], peer[k]);
      ++out.both;
      out.within += dz <= 1;
      sum += dz;
      out.worst_dz = std::max(out.worst_dz, dz);
    }
  }
  out.mean_dz = out.both ? sum / double(out.both) : 0.0;
  return out;
}

} // namespace bench

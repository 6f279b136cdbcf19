// bench/pixels: what the pixel stage costs. For Sphere, Torus and Mitchell
// at image sides 256 to 2048 (2 threads by default), interleaved round by
// round: the defaults' render, the same with one pixel at a time (packets
// off: the frame is the same, bit for bit), the defaults without the pixel
// stage's AVX2 copies where the CPU has them (the same frame, on SSE2's
// registers), and the floor a per-pixel renderer cannot go under, one plain
// double evaluation of h per pixel with the ray set up (direction, box
// overlap) and a depth written; their ratio, and how each grows with the
// pixel count. With --peer, Fidget renders the same surfaces at the same
// sides once all of ours are timed, as many times each, as a process of
// its own.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "catalog_render.hpp"
#include "machine.hpp"
#include "measure.hpp"
#include "peer.hpp"

using namespace rangecast;

namespace {

/// One double evaluation per pixel, at the middle of its ray's overlap
/// with the box, on the renderer's threads: milliseconds.
template <class H>
double floor_ms(const H& h, const scene& s, int size, unsigned threads, std::vector<double>& out) {
  const auto start = std::chrono::steady_clock::now();
  out.assign(std::size_t(size) * std::size_t(size), 0.0);
  const image_plane plane(s.view, size, size);
  detail::parallel_for(std::size_t(size), threads, [&](std::size_t row, unsigned) {
    const int j = int(row);
    for (int i = 0; i < size; ++i) {
      const glm::dvec3 dir = plane.direction(i, j);
      const auto span = clip(s.bounds, s.view.eye, dir);
      if (!span) continue;
      const double t = 0.5 * (span->first + span->second);
      const glm::dvec3 p = s.view.eye + t * dir;
      out[row * std::size_t(size) + std::size_t(i)] = h(p.x, p.y, p.z);
    }
  });
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

struct cell {
  std::string surface, title;
  int size;
  double defaults_ms, scalar_ms, floor_ms;
  std::optional<double> without_avx2_ms; ///< none where no AVX2 copy runs
  std::optional<double> peer_ms;
  std::size_t differing; ///< pixels whose depth, colour or status the packets or AVX2 changed
  double tile_proven;    ///< the share of hits the tiles proved (beam_ray::root_in_band)
};

/// Pixels where two frames differ in depth, colour, status or cost.
std::size_t differing_pixels(const frame& a, const frame& b) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.depth.size(); ++k)
    n += std::memcmp(&a.depth[k], &b.depth[k], sizeof(double)) != 0 || a.color[k] != b.color[k] ||
         a.status[k] != b.status[k] || a.cost[k] != b.cost[k];
  return n;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times the pixel stage: the defaults against one double evaluation per pixel, "
               "on Sphere, Torus and Mitchell at growing image sizes; optionally beside Fidget.",
               "pixels"};
  std::vector<int> sizes{256, 512, 1024, 2048};
  int reps = 5;
  unsigned threads = 2;
  std::string peer, markdown_path;
  bool smoke = false;
  app.add_option("--sizes", sizes, "Image sides in pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--reps", reps, "Timed rounds after one warm-up; medians are kept")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("-j,--threads", threads, "Render threads")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_option("--peer", peer, "Fidget's peer binary (bench/peers/fidget), run once per round");
  app.add_option("--markdown", markdown_path, "Also write the table as markdown");
  app.add_flag("--smoke", smoke, "A tiny run for the tests: 16 and 32 pixels, one round");
  CLI11_PARSE(app, argc, argv);
  if (smoke) sizes = {16, 32}, reps = 1;

  bench::print_machine(threads);
  const bool avx2 = detail::avx2_dispatch();
  if (!avx2)
    std::cerr
        << "pixels: no AVX2 copy runs here (not x86-64, built for AVX2, or the CPU lacks it)\n";
  std::vector<cell> cells;
  const auto measure = [&](auto surface) {
    const scene view = surface.view();
    for (const int size : sizes) {
      std::cerr << "pixels: " << surface.title << ' ' << size << "...\n";
      std::vector<double> rendered, scalar, without_avx2, floors, depths;
      std::size_t differing = 0;
      double tile_proven = 0;
      render_options o;
      o.width = o.height = size;
      o.threads = threads;
      render_options one_at_a_time = o;
      one_at_a_time.packets = false;
      for (int round = -1; round < reps; ++round) { // round -1: the warm-up
        const frame f = examples::render_catalog(surface.name, o);
        const frame g = examples::render_catalog(surface.name, one_at_a_time);
        std::optional<frame> sse2;
        if (avx2) {
          const detail::dispatch_to own_copy(false);
          sse2 = examples::render_catalog(surface.name, o);
        }
        const double floor = floor_ms(surface, view, size, threads, depths);
        if (round < 0) {
          differing = differing_pixels(f, g) + (sse2 ? differing_pixels(f, *sse2) : 0);
          tile_proven =
              f.totals.hits ? double(f.totals.tile_proven_hits) / double(f.totals.hits) : 0;
          continue;
        }
        rendered.push_back(f.totals.seconds * 1e3);
        scalar.push_back(g.totals.seconds * 1e3);
        if (sse2) without_avx2.push_back(sse2->totals.seconds * 1e3);
        floors.push_back(floor);
      }
      cells.push_back(
          {std::string(surface.name), std::string(surface.title), size, bench::median(rendered),
           bench::median(scalar), bench::median(floors),
           without_avx2.empty() ? std::nullopt : std::optional(bench::median(without_avx2)),
           std::nullopt, differing, tile_proven});
    }
  };
  measure(surfaces::sphere{});
  measure(surfaces::torus{});
  measure(surfaces::mitchell{});
  // Fidget after all of ours, as many renders a cell: for seconds after a
  // batch of its 2048 x 2048 renders, ours ran up to 1.7x slow (a pause of
  // a second did not help), which read as a packets' or AVX2's loss.
  for (cell& c : cells) {
    if (peer.empty()) break;
    std::cerr << "pixels: Fidget, " << c.title << ' ' << c.size << "...\n";
    std::vector<double> peers;
    for (int round = 0; round < reps; ++round)
      if (const auto t = bench::run_peer(peer, c.surface, c.size, threads)) peers.push_back(*t);
    if (!peers.empty()) c.peer_ms = bench::median(peers);
  }

  using bench::format;
  std::ostringstream md;
  md << "`bench/pixels`: " << threads << " threads, medians of " << reps
     << " rounds after one warm-up, interleaved; the floor is one double evaluation of h per "
        "pixel with its ray set up; one pixel at a time: the defaults without packets (the same "
        "frame); AVX2's speed-up: the defaults over the same without the pixel stage's AVX2 "
        "copies (the same frame; — where none runs); hits proven by tiles: the hits a leaf tile's "
        "form proved, with no search of "
        "their own.\n\n| surface | side | defaults ms | one pixel at a time ms | packets' speed-up "
        "| AVX2's speed-up | floor ms | defaults / floor | time / time at "
     << sizes.front() << " | hits proven by tiles |"
     << (peer.empty() ? "" : " Fidget ms | Fidget / defaults |")
     << " pixels that differ |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
     << (peer.empty() ? "" : "---:|---:|") << '\n';
  double first = 0;
  for (const cell& c : cells) {
    if (c.size == sizes.front()) first = c.defaults_ms;
    md << "| " << c.title << " | " << c.size << " | "
       << format(c.defaults_ms >= 100 ? "%.0f" : "%.2f", c.defaults_ms) << " | "
       << format(c.scalar_ms >= 100 ? "%.0f" : "%.2f", c.scalar_ms) << " | "
       << format("%.2fx", c.scalar_ms / c.defaults_ms) << " | "
       << (c.without_avx2_ms ? format("%.2fx", *c.without_avx2_ms / c.defaults_ms)
                             : std::string("—"))
       << " | " << format(c.floor_ms >= 100 ? "%.0f" : "%.2f", c.floor_ms) << " | "
       << format("%.1fx", c.defaults_ms / c.floor_ms) << " | "
       << format("%.1fx", c.defaults_ms / first) << " | " << format("%.0f%%", 100 * c.tile_proven)
       << " |";
    if (!peer.empty())
      md << ' ' << (c.peer_ms ? format("%.1f", *c.peer_ms) : std::string("—")) << " | "
         << (c.peer_ms ? format("%.2f", *c.peer_ms / c.defaults_ms) : std::string("—")) << " |";
    md << ' ' << c.differing << " |\n";
  }
  md << "\nmachine: " << bench::cpu_model() << "; compiler: " << bench::compiler()
     << "; flags: " << RANGECAST_BUILD_FLAGS << '\n';
  std::cout << '\n' << md.str();
  if (!markdown_path.empty()) {
    std::ofstream out(markdown_path);
    out << md.str();
    if (!out) {
      std::cerr << "pixels: cannot write '" << markdown_path << "'\n";
      return 1;
    }
  }
  // Packets that change a frame break their promise: fail loudly.
  for (const cell& c : cells)
    if (c.differing) {
      std::cerr << "pixels: " << c.title << " at " << c.size << ": " << c.differing
                << " pixels differ between packets and one pixel at a time, or with AVX2 and "
                   "without\n";
      return 3;
    }
}

// bench/speed: the renderer's speed on every Table 1 surface, at 512x512
// on 2 threads by default, with verification and outward rounding on:
// the per-ray defaults the renderer had before beams (full AA, every ray
// searched from its box entry), per-ray reduced AA, and today's defaults
// (reduced AA with beams), interleaved render by render so that machine
// noise falls on all alike; medians, speed-ups inside the run, inclusion
// evaluations per pixel (tile and ray), and the pixels where the beam frame
// and the per-ray one disagree. With --peer, Fidget (bench/peers/fidget)
// renders the same surface in the same rounds, as a process of its own.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#ifndef RANGECAST_BENCH_NATIVE
#include "catalog_render.hpp"
#endif
#include "agreement.hpp"
#include "machine.hpp"
#include "measure.hpp"
#include "peer.hpp"

using namespace rangecast;

namespace {

using bench::config;
using bench::format;
using bench::median;

/// The columns, in order: the old defaults first, today's last.
const std::vector<config> configs = {
    {"per-ray AA (old defaults)", arithmetic::aa, root_method::pure, true, false},
    {"per-ray RAA", arithmetic::raa, root_method::pure, true, false},
    {"beams RAA (defaults)", arithmetic::raa, root_method::pure, true, true},
};
constexpr std::size_t old_defaults = 0, per_ray_raa = 1, defaults = 2;

struct row {
  std::string name, title;
  std::vector<double> ms;           ///< median per configuration
  std::vector<double> evals_per_px; ///< tile + ray inclusions per pixel
  std::size_t disputed = 0;         ///< hit or miss differs, neither side proven
  std::size_t contradicted = 0;     ///< a proven answer the other side does not give
  std::optional<double> peer_ms;    ///< Fidget, when run
};

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times the renderer on every Table 1 surface: the per-ray defaults before beams, "
               "per-ray reduced AA and today's defaults (reduced AA with beams), interleaved; "
               "optionally beside Fidget.",
               "speed"};
  int size = 512, reps = 7;
  unsigned threads = 2;
  std::string peer, markdown_path, csv_path;
  bool smoke = false;
  app.add_option("--size", size, "Image side in pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--reps", reps, "Timed rounds after one warm-up; medians are kept")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("-j,--threads", threads, "Render threads")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_option("--peer", peer,
                 "Fidget's peer binary (bench/peers/fidget), run once per surface and round");
  app.add_option("--markdown", markdown_path, "Also write the table as markdown");
  app.add_option("--csv", csv_path, "Also write every cell as CSV");
  app.add_flag("--smoke", smoke, "A tiny run for the tests: 16x16, one round");
  CLI11_PARSE(app, argc, argv);
  if (smoke) size = 16, reps = 1;

  bench::print_machine(threads);
  std::vector<row> rows;
  surfaces::for_each([&](auto surface) {
    std::cerr << "speed: " << surface.title << "...\n";
    const scene view = surface.view();
    row r{std::string(surface.name), std::string(surface.title), {}, {}, 0, 0, std::nullopt};
    std::vector<std::vector<double>> times(configs.size());
    std::vector<double> peer_times;
    r.evals_per_px.resize(configs.size());
    for (int round = -1; round < reps; ++round) { // round -1: the warm-up
      std::vector<frame> frames;
      for (std::size_t c = 0; c < configs.size(); ++c) {
        render_options o;
        o.width = o.height = size;
        o.threads = threads;
#ifdef RANGECAST_BENCH_NATIVE // built for x86-64-v3: its own ray casters
        frames.push_back(render<rounding::outward>(surface, view, configs[c].applied_to(o)));
#else // the casters the renderer uses, compiled once (rangecast_catalog)
        frames.push_back(examples::render_catalog(surface.name, configs[c].applied_to(o),
                                                  rounding_mode::outward));
#endif
        const frame& f = frames.back();
        if (round >= 0) times[c].push_back(f.totals.seconds * 1e3);
        r.evals_per_px[c] = double(f.totals.inclusion_evaluations()) / double(f.totals.pixels);
      }
      if (round == -1) {
        const bench::agreement a =
            bench::compare_frames(frames[per_ray_raa], frames[defaults],
                                  render_options{}.tolerance * view.bounds.diagonal());
        r.disputed = a.unproven.size();
        r.contradicted = a.broken.size();
      }
      if (round >= 0 && !peer.empty())
        if (const auto t = bench::run_peer(peer, r.name, size, threads)) peer_times.push_back(*t);
    }
    for (const auto& t : times)
      r.ms.push_back(median(t));
    if (!peer_times.empty()) r.peer_ms = median(peer_times);
    rows.push_back(std::move(r));
  });

  std::ostringstream md;
  md << "`bench/speed`: " << size << "x" << size << ", " << threads
     << " threads, verification and outward rounding on, medians of " << reps
     << " rounds after one warm-up, configurations interleaved";
  if (!peer.empty())
    md << "; Fidget "
       << (rows.front().peer_ms ? "(JIT, in each round, its own process)"
                                : "(asked for, but it printed no time)");
  md << ".\n\n| surface |";
  for (const config& c : configs)
    md << ' ' << c.label << " ms |";
  md << " speed-up | evaluations / px, old defaults | beams (tile + ray) | fewer |"
     << (peer.empty() ? "" : " Fidget ms | Fidget / beams |") << " disputed px |\n|---|";
  for (std::size_t k = 0; k < configs.size() + 5 + (peer.empty() ? 0 : 2); ++k)
    md << "---:|";
  md << '\n';
  for (const row& r : rows) {
    md << "| " << r.title << " |";
    for (const double t : r.ms)
      md << ' ' << format(t >= 100 ? "%.0f" : "%.1f", t) << " |";
    md << ' ' << format("%.1fx", r.ms[old_defaults] / r.ms[defaults]) << " | "
       << format("%.2f", r.evals_per_px[old_defaults]) << " | "
       << format("%.2f", r.evals_per_px[defaults]) << " | "
       << format("%.1fx", r.evals_per_px[old_defaults] / r.evals_per_px[defaults]) << " |";
    if (!peer.empty())
      md << ' ' << (r.peer_ms ? format("%.1f", *r.peer_ms) : std::string("—")) << " | "
         << (r.peer_ms ? format("%.2f", *r.peer_ms / r.ms[defaults]) : std::string("—")) << " |";
    md << ' ' << r.disputed
       << (r.contradicted ? " (" + std::to_string(r.contradicted) + " contradicted)"
                          : std::string())
       << " |\n";
  }
  md << "\nDisputed: pixels where beams and per-ray reduced AA differ in hit or miss with "
        "neither side proven (rays grazing the surface closer than the tolerance); a proven "
        "answer contradicted would be counted beside them. What each side computes: ours, "
        "perspective rays, the first root of h along each to the tolerance, proven where it "
        "can be, with a shaded normal; Fidget, the orthographic depth of a voxel grid of the "
        "same box (the first voxel with h < 0 from above, f32, no refinement), with normals.\n";
  md << "\nmachine: " << bench::cpu_model() << "; compiler: " << bench::compiler()
     << "; flags: " << RANGECAST_BUILD_FLAGS << '\n';
  std::cout << '\n' << md.str();
  if (!markdown_path.empty()) {
    std::ofstream out(markdown_path);
    out << md.str();
    if (!out) {
      std::cerr << "speed: cannot write '" << markdown_path << "'\n";
      return 1;
    }
  }
  if (!csv_path.empty()) {
    std::ofstream csv(csv_path);
    csv << "surface,configuration,median_ms,evals_per_pixel\n";
    for (const row& r : rows) {
      for (std::size_t c = 0; c < configs.size(); ++c)
        csv << r.name << ',' << configs[c].label << ',' << r.ms[c] << ',' << r.evals_per_px[c]
            << '\n';
      if (r.peer_ms) csv << r.name << ",Fidget," << *r.peer_ms << ",none\n";
    }
    if (!csv) {
      std::cerr << "speed: cannot write '" << csv_path << "'\n";
      return 1;
    }
  }
  // A contradicted proven answer is a lost root or a false proof: fail loudly.
  for (const row& r : rows)
    if (r.contradicted) {
      std::cerr << "speed: " << r.title << ": " << r.contradicted
                << " proven pixels differ between beams and per-ray\n";
      return 3;
    }
}

// bench/speed: the renderer's speed on every Table 1 surface, at 512x512
// on 2 threads by default, with verification and outward rounding on:
// the per-ray defaults the renderer had before beams (full AA, every ray
// searched from its box entry), per-ray reduced AA, and today's defaults
// (reduced AA with beams), interleaved render by render so that machine
// noise falls on all alike; medians, speed-ups inside the run, inclusion
// evaluations per pixel (tile and ray), and the pixels where the beam frame
// and the per-ray one disagree. Beside them, in the same rounds, the
// defaults on an orthographic view along -z whose pixels are Fidget's voxel
// columns (bench/peer.hpp: ortho_like_fidget). With --peer, Fidget
// (bench/peers/fidget) renders every surface as many times once all of ours
// are timed, as a process of its own, and its depths are compared with the
// orthographic frame's pixel by pixel.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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
/// The orthographic rows: the defaults, on Fidget's grid.
const char* const ortho_label = "orthographic beams RAA (defaults)";

struct row {
  std::string name, title;
  std::vector<double> ms;           ///< median per configuration
  std::vector<double> evals_per_px; ///< tile + ray inclusions per pixel
  std::size_t disputed = 0;         ///< hit or miss differs, neither side proven
  std::size_t contradicted = 0;     ///< a proven answer the other side does not give
  std::optional<double> peer_ms;    ///< Fidget, when run
  // The orthographic view on Fidget's grid (ortho_like_fidget), the defaults:
  double ortho_ms = 0, ortho_evals_per_px = 0;
  std::size_t ortho_hits = 0;
  double grid_offset = 0;                       ///< pixel centres off the voxel columns, in voxels
  std::optional<double> peer_ortho_ms;          ///< Fidget on that grid (--isotropic)
  std::optional<bench::depth_agreement> agrees; ///< its depths against ours
};

/// The CSV's "none" for a count that was not measured.
std::string count_or_none(const std::optional<bench::depth_agreement>& a,
                          std::size_t bench::depth_agreement::*field) {
  return a ? std::to_string((*a).*field) : std::string("none");
}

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
  app.add_option(
      "--peer", peer,
      "Fidget's peer binary (bench/peers/fidget), run as many times per surface, after ours");
  app.add_option("--markdown", markdown_path, "Also write the table as markdown");
  app.add_option("--csv", csv_path, "Also write every cell as CSV");
  app.add_flag("--smoke", smoke, "A tiny run for the tests: 16x16, one round");
  CLI11_PARSE(app, argc, argv);
  if (smoke) size = 16, reps = 1;

  // Where the peer writes its depths (--depth-out), removed at the end.
  std::string depth_dir;
  if (!peer.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "rangecast-speed-XXXXXX");
    if (!mkdtemp(pattern.data())) {
      std::cerr << "speed: cannot make a directory for the peer's depths\n";
      return 1;
    }
    depth_dir = pattern;
  }

  bench::print_machine(threads);
  std::vector<row> rows;
  // What Fidget's runs need of a surface's: its row, and our frame on its grid.
  struct peer_job {
    std::size_t row;
    bool square;
    frame ortho_frame;
    scene ortho;
    bench::fidget_grid grid;
  };
  std::vector<peer_job> peer_jobs;
  surfaces::for_each([&](auto surface) {
    std::cerr << "speed: " << surface.title << "...\n";
    const scene view = surface.view();
    row r;
    r.name = surface.name;
    r.title = surface.title;
    std::vector<std::vector<double>> times(configs.size());
    std::vector<double> ortho_times;
    r.evals_per_px.resize(configs.size());
    // Fidget's grid and the orthographic view on it; checked for every pixel.
    const bench::fidget_grid grid{view.bounds, size, size, true};
    const scene ortho = bench::ortho_like_fidget(view, size);
    const bench::grid_match match = bench::match_grid(ortho, grid);
    r.grid_offset = match.along_minus_z ? match.worst_offset : HUGE_VAL;
    // A box as wide as it is deep is the peer's default grid: its one run
    // serves both tables. Otherwise the orthographic rows' Fidget is a run of
    // its own with --isotropic.
    const bool square = view.bounds.hi.x - view.bounds.lo.x == view.bounds.hi.y - view.bounds.lo.y;
    frame ortho_frame;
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
      {
        render_options o;
        o.width = o.height = size;
        o.threads = threads;
#ifdef RANGECAST_BENCH_NATIVE
        ortho_frame = render<rounding::outward>(surface, ortho, configs[defaults].applied_to(o));
#else
        ortho_frame = examples::render_catalog(surface.name, configs[defaults].applied_to(o), ortho,
                                               rounding_mode::outward);
#endif
        if (round >= 0) ortho_times.push_back(ortho_frame.totals.seconds * 1e3);
        r.ortho_evals_per_px =
            double(ortho_frame.totals.inclusion_evaluations()) / double(ortho_frame.totals.pixels);
        r.ortho_hits = ortho_frame.totals.hits;
      }
      if (round == -1) {
        const bench::agreement a =
            bench::compare_frames(frames[per_ray_raa], frames[defaults],
                                  render_options{}.tolerance * view.bounds.diagonal());
        r.disputed = a.unproven.size();
        r.contradicted = a.broken.size();
      }
    }
    for (const auto& t : times)
      r.ms.push_back(median(t));
    r.ortho_ms = median(ortho_times);
    if (!peer.empty())
      peer_jobs.push_back({rows.size(), square, std::move(ortho_frame), ortho, grid});
    rows.push_back(std::move(r));
  });
  // Fidget once all of ours are timed, as many renders a surface: for
  // seconds after a batch of its renders, ours ran up to 1.7x slow
  // (bench/pixels measured it), which would have read as our loss.
  for (const peer_job& job : peer_jobs) {
    row& r = rows[job.row];
    std::cerr << "speed: Fidget, " << r.title << "...\n";
    std::vector<double> peer_times, peer_ortho_times;
    for (int round = 0; round < reps; ++round) {
      // The first round also writes the depths of the grid ours matches.
      const std::string depth_out = round == 0 ? "--depth-out '" + depth_dir + "'" : "";
      const auto t = bench::run_peer(peer, r.name, size, threads, job.square ? depth_out : "");
      if (t) peer_times.push_back(*t);
      if (job.square) {
        if (t) peer_ortho_times.push_back(*t);
      } else if (const auto u =
                     bench::run_peer(peer, r.name, size, threads, "--isotropic " + depth_out)) {
        peer_ortho_times.push_back(*u);
      }
    }
    if (!peer_times.empty()) r.peer_ms = median(peer_times);
    if (!peer_ortho_times.empty()) r.peer_ortho_ms = median(peer_ortho_times);
    const std::string file = depth_dir + "/" + r.name + "-depth.bin";
    if (const auto depth = bench::read_peer_depth(file, size))
      r.agrees = bench::compare_depths(job.ortho_frame, job.ortho, job.grid, *depth);
    else
      std::cerr << "speed: " << r.title << ": no depths from the peer in " << file << '\n';
    std::filesystem::remove(file);
  }
  if (!depth_dir.empty()) std::filesystem::remove_all(depth_dir);

  std::ostringstream md;
  md << "`bench/speed`: " << size << "x" << size << ", " << threads
     << " threads, verification and outward rounding on, medians of " << reps
     << " rounds after one warm-up, configurations interleaved";
  if (!peer.empty())
    md << "; Fidget "
       << (rows.front().peer_ms ? "(JIT, its own process, as many renders once ours are timed)"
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
        "same box (the first voxel with h < 0 from above, f32, no refinement), with normals; "
        "the table below renders ours on Fidget's grid.\n";

  double worst_offset = 0;
  for (const row& r : rows)
    worst_offset = std::max(worst_offset, r.grid_offset);
  md << "\n**Orthographic, on Fidget's grid**: each surface seen along -z over the same box, "
     << size << "x" << size
     << ", each pixel's ray down the middle of one of the voxel columns of Fidget's heightmap "
        "(the pixels' centres on the columns' sample points to "
     << format("%.1e", worst_offset)
     << " voxels, checked for every pixel; where the box's x and y extents differ, the shorter "
        "widened to the longer about the centre, as the peer's --isotropic does), rendered with "
        "the defaults (beams, reduced AA) in the same rounds as the table above.";
  if (!peer.empty())
    md << " Fidget ms: its render of the same grid (the run of the table above where the box's x "
          "and y extents are equal, one with --isotropic where they differ). Its depths compared "
          "with ours pixel by pixel as z heights: ours the eye's z "
          "less the ray's t; Fidget's depth d (voxel d - 1 the topmost sample with h < 0) the z "
          "midway between voxels d - 1 and d, so that a crossing found exactly is at most half "
          "a voxel off (Fidget reports depth N - 1 as N: a depth N is read as either, the "
          "nearer). Within a voxel: of the pixels both hit, those whose z differ by at most "
          "the box's z extent / "
       << size
       << "; dz: the mean and the worst |dz| over those pixels; ours only, Fidget only: pixels one "
          "side hits and the "
          "other misses (Fidget sees h change sign between two samples; ours also sees h touch 0 "
          "without crossing it, as on Steiner's axes).";
  md << "\n\n| surface | orthographic ms | perspective ms | evaluations / px | hits |"
     << (peer.empty()
             ? ""
             : " Fidget ms | Fidget / orthographic | both hit | within a voxel | ours only "
               "| Fidget only | dz mean / worst, voxels |")
     << "\n|---|";
  for (std::size_t k = 0; k < 4 + (peer.empty() ? 0 : 7); ++k)
    md << "---:|";
  md << '\n';
  for (const row& r : rows) {
    const auto ms = [](double t) { return format(t >= 100 ? "%.0f" : "%.1f", t); };
    md << "| " << r.title << " | " << ms(r.ortho_ms) << " | " << ms(r.ms[defaults]) << " | "
       << format("%.2f", r.ortho_evals_per_px) << " | " << r.ortho_hits << " |";
    if (!peer.empty()) {
      const std::string none = "—";
      md << ' ' << (r.peer_ortho_ms ? ms(*r.peer_ortho_ms) : none) << " | "
         << (r.peer_ortho_ms ? format("%.2f", *r.peer_ortho_ms / r.ortho_ms) : none) << " | ";
      if (const auto& a = r.agrees)
        md << a->both << " | " << format("%.2f%%", 100 * a->within_fraction()) << " | "
           << a->ours_only << " | " << a->peer_only << " | " << format("%.2f", a->mean_dz) << " / "
           << format("%.2f", a->worst_dz) << " |";
      else
        md << none << " | " << none << " | " << none << " | " << none << " | " << none << " |";
    }
    md << '\n';
  }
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
    // The agreement columns (pixels: both hit, of those within a voxel, one
    // side only; |dz| in voxels over both) are the orthographic rows' with a
    // peer, "none" elsewhere.
    csv << "surface,configuration,median_ms,evals_per_pixel,both_hit,within_voxel,ours_only,"
           "peer_only,mean_dz_voxels,worst_dz_voxels\n";
    const std::string none = ",none,none,none,none,none,none\n";
    for (const row& r : rows) {
      for (std::size_t c = 0; c < configs.size(); ++c)
        csv << r.name << ',' << configs[c].label << ',' << r.ms[c] << ',' << r.evals_per_px[c]
            << none;
      if (r.peer_ms) csv << r.name << ",Fidget," << *r.peer_ms << ",none" << none;
      csv << r.name << ',' << ortho_label << ',' << r.ortho_ms << ',' << r.ortho_evals_per_px;
      using a = bench::depth_agreement;
      for (const auto field : {&a::both, &a::within, &a::ours_only, &a::peer_only})
        csv << ',' << count_or_none(r.agrees, field);
      if (r.agrees)
        csv << ',' << r.agrees->mean_dz << ',' << r.agrees->worst_dz << '\n';
      else
        csv << ",none,none\n";
      if (r.peer_ortho_ms)
        csv << r.name << ",Fidget orthographic," << *r.peer_ortho_ms << ",none" << none;
    }
    if (!csv) {
      std::cerr << "speed: cannot write '" << csv_path << "'\n";
      return 1;
    }
  }
  // Pixels off Fidget's columns would compare other points: the bench's own error.
  for (const row& r : rows)
    if (!(r.grid_offset <= 1e-9)) {
      std::cerr << "speed: " << r.title << ": the orthographic pixels miss Fidget's voxel columns ("
                << r.grid_offset << " voxels)\n";
      return 4;
    }
  // A contradicted proven answer is a lost root or a false proof: fail loudly.
  for (const row& r : rows)
    if (r.contradicted) {
      std::cerr << "speed: " << r.title << ": " << r.contradicted
                << " proven pixels differ between beams and per-ray\n";
      return 3;
    }
}

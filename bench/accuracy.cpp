// bench/accuracy: what each tolerance costs and what it buys, and what a
// voxel grid's resolution does for Fidget. For every Table 1 surface, seen
// orthographically along -z over its box (bench/peer.hpp,
// ortho_like_fidget: each pixel's ray down one of Fidget's voxel columns),
// each arithmetic and method runs with the root tolerance swept from 1e-1
// to 1e-9 of the box diagonal and, with --peer, Fidget renders the same
// pixels at several depth levels (the peer's --z-voxels); each cell records
// the median time per image and the depth error against a verified
// reference, in box heights. bench/plot.py charts time against error.
//
// The reference is reduced AA with interval Newton at 1e-12, verification
// on, outward rounding. Its pixels whose hit is not proven (status
// tolerance, resolution or budget) are left out of every comparison and
// counted; its misses are proofs (every piece excluded) and stay in.
// bench/accuracy.hpp holds the one measure both tools are put to.
//
// All cells of one surface run interleaved, repetition by repetition, so
// machine noise spreads over all of them alike.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib> // mkdtemp
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "accuracy.hpp"
#include "catalog_render.hpp"
#include "machine.hpp"
#include "measure.hpp"
#include "peer.hpp"

using namespace rangecast;

namespace {

using bench::cell;
using bench::config;
using bench::format;
using bench::median;

// One line each on the chart.
const std::vector<config> configs = {
    {"IA pure", arithmetic::ia, root_method::pure, false},
    {"IA Brent", arithmetic::ia, root_method::hybrid_brent, false},
    {"AA pure", arithmetic::aa, root_method::pure, true},
    {"AA Brent", arithmetic::aa, root_method::hybrid_brent, true},
    {"AA' pure", arithmetic::aa, root_method::pure, false},
    {"RAA pure", arithmetic::raa, root_method::pure, true},
    {"RAA Brent", arithmetic::raa, root_method::hybrid_brent, true},
    {"RAA Newton", arithmetic::raa, root_method::hybrid_newton, true},
    {"RAA beams", arithmetic::raa, root_method::pure, true, true}, // the renderer's defaults
};
/// The peer's line comes after ours.
const std::size_t peer_line = configs.size();
const char* const peer_label = "Fidget";

constexpr double reference_tolerance = 1e-12;
const config reference_config{"RAA Newton", arithmetic::raa, root_method::hybrid_newton, true};

/// The mean depth errors, in box heights, the table under the chart asks each tool for.
const std::vector<double> target_errors = {1e-3, 1e-5, 1e-7};

bool is_peer(const cell& c) { return c.line == peer_line; }
bool is_ours(const cell& c) { return !is_peer(c); }

std::string line_label(std::size_t line) {
  return line == peer_line ? peer_label : configs[line].label;
}

/// "RAA Newton 1e-06" or "Fidget 1024 levels".
std::string name(const cell& c) {
  return line_label(c.line) + " " +
         (is_peer(c) ? format("%.0f levels", c.setting) : format("%.0e", c.setting));
}

/// "RAA Newton 1e-06 (3.2 ms, 4.1e-10)", and the mismatched pixels if any.
std::string describe(const cell& c) {
  std::string s =
      name(c) + " (" + bench::ms_text(median(c.ms)) + " ms, " + format("%.1e", c.errors.mean_error);
  const std::size_t mismatched = c.errors.only_config + c.errors.only_reference;
  if (mismatched) s += ", " + std::to_string(mismatched) + " px mismatched";
  return s + ")";
}

/// One surface's cells, and its reference's pixels left out.
struct surface_cells {
  std::string title;
  long reference_unverified;
  std::vector<cell> cells;
};

/// Opens path for writing, or says why not.
bool open_output(std::ofstream& out, const std::string& path) {
  if (path.empty()) return true;
  out.open(path);
  if (!out) std::fprintf(stderr, "accuracy: cannot write %s\n", path.c_str());
  return bool(out);
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Time per image against depth error, as the root tolerance sweeps, for every "
               "Table 1 surface, arithmetic and method, in an orthographic view on Fidget's "
               "grid; optionally Fidget beside them at several depth levels.",
               "accuracy"};
  int size = 128, reps = 3;
  unsigned threads = 2;
  bool smoke = false;
  std::string csv_path, markdown_path, only, peer;
  std::vector<int> peer_levels = {128, 256, 512, 1024, 2048, 4096, 8192};
  std::vector<std::string> names;
  surfaces::for_each([&](auto s) { names.emplace_back(s.name); });
  app.add_option("--size", size, "Image side in pixels (and the peer's columns a side)")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  app.add_option("--reps", reps, "Timed repetitions (after one warm-up)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("-j,--threads", threads, "Render threads")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_option("-s,--surface", only, "Only this surface")->check(CLI::IsMember(names));
  app.add_option("--peer", peer,
                 "Fidget's peer binary (bench/peers/fidget): its line on the chart");
  app.add_option("--peer-levels", peer_levels, "The peer's depth levels (voxels along z)")
      ->check(CLI::Range(8, 65536))
      ->capture_default_str();
  app.add_option("--csv", csv_path, "Write every cell as CSV (for bench/plot.py)");
  app.add_option("--markdown", markdown_path,
                 "Write the errors reached and the Pareto fronts as markdown tables");
  app.add_flag("--smoke", smoke, "Tiny images, one repetition, two tolerances (for the tests)");
  CLI11_PARSE(app, argc, argv);

  std::vector<double> tolerances;
  if (smoke) {
    size = 8;
    reps = 1;
    tolerances = {1e-1, 1e-4};
    peer_levels = {8, 16};
  } else {
    for (int e = 1; e <= 9; ++e)
      tolerances.push_back(std::pow(10.0, -e));
  }
  if (peer.empty()) {
    std::fprintf(stderr, "accuracy: no --peer: Fidget skipped, rangecast alone\n");
    peer_levels.clear();
  }
  std::sort(peer_levels.begin(), peer_levels.end());

  // Where the peer writes its depths (--depth-out), removed at the end.
  std::string depth_dir;
  if (!peer.empty()) {
    std::string pattern = std::filesystem::temp_directory_path() / "rangecast-accuracy-XXXXXX";
    if (!mkdtemp(pattern.data())) {
      std::fprintf(stderr, "accuracy: cannot make a directory for the peer's depths\n");
      return 1;
    }
    depth_dir = pattern;
  }

  std::string setup = "accuracy: " + std::to_string(size) + "x" + std::to_string(size) +
                      ", orthographic along -z on Fidget's grid, " + std::to_string(threads) +
                      " threads, median of " + std::to_string(reps) + " after 1 warm-up; " +
                      std::to_string(tolerances.size()) + " tolerances " +
                      format("%.0e", tolerances.front()) + ".." +
                      format("%.0e", tolerances.back()) +
                      " of the box diagonal, box domain, verification on, outward rounding; "
                      "reference " +
                      reference_config.label + " at " + format("%.0e", reference_tolerance) +
                      "; depth errors in box heights";
  if (!peer_levels.empty()) {
    setup += "; Fidget (JIT, its own process, one warm-up and one timed render a repetition) at";
    for (const int levels : peer_levels)
      setup += " " + std::to_string(levels);
    setup += " depth levels";
  }
  bench::print_machine(threads);
  std::printf("%s\n\n", setup.c_str());
  std::ofstream csv, markdown;
  if (!open_output(csv, csv_path) || !open_output(markdown, markdown_path)) return 1;
  if (csv.is_open())
    csv << "surface,tool,configuration,setting,median_ms,evals_per_pixel,both_hit,"
           "mean_depth_error,max_depth_error,only_config,only_reference,unproven_hits,"
           "reference_unverified,reference,reference_tolerance,reference_tolerance_in_heights\n";

  std::vector<surface_cells> results;
  const auto started = std::chrono::steady_clock::now();
  std::size_t surface_index = 0;
  int failure = 0; // the exit status: 1 the peer failed, 4 our pixels miss its columns
  surfaces::for_each([&](auto surface) {
    ++surface_index;
    if (failure || (!only.empty() && only != surface.name)) return;
    const std::string title(surface.title);
    std::fprintf(stderr, "accuracy: %s (%zu/%zu)...", title.c_str(), surface_index, names.size());
    const auto surface_started = std::chrono::steady_clock::now();
    const scene view = bench::ortho_like_fidget(surface.view(), size);
    const double box_height = view.bounds.hi.z - view.bounds.lo.z;
    // Pixels off the peer's columns would measure it at other points than ours.
    const bench::grid_match match =
        bench::match_grid(view, bench::fidget_grid{view.bounds, size, size, true});
    if (!match.along_minus_z || !(match.worst_offset <= 1e-9)) {
      std::fprintf(stderr, "\naccuracy: %s: the pixels miss Fidget's columns (%g voxels)\n",
                   title.c_str(), match.worst_offset);
      failure = 4;
      return;
    }

    render_options base;
    base.width = base.height = size;
    base.threads = threads;
    render_options reference_options = reference_config.applied_to(base);
    reference_options.tolerance = reference_tolerance;
    const frame reference =
        examples::render_catalog(surface.name, reference_options, view, rounding_mode::outward);
    const auto reference_unverified =
        std::count_if(reference.status.begin(), reference.status.end(),
                      [](pixel_status s) { return !bench::proven(s); });

    std::vector<cell> cells;
    for (std::size_t c = 0; c < configs.size(); ++c)
      for (double tolerance : tolerances)
        cells.push_back({c, tolerance, {}, 0, {}});
    for (const int levels : peer_levels)
      cells.push_back({peer_line, double(levels), {}, 0, {}});
    const std::string surface_name(surface.name);
    const std::string depth_file = depth_dir + "/" + surface_name + "-depth.bin";
    for (int rep = -1; rep < reps && !failure; ++rep) // rep -1: the warm-up, and the errors
      for (cell& x : cells) {
        if (is_peer(x)) {
          const bench::fidget_grid grid{view.bounds, size, int(x.setting), true};
          const std::string depth_out = rep < 0 ? " --depth-out '" + depth_dir + "'" : "";
          const auto ms = bench::run_peer(peer, surface_name, size, threads,
                                          "--isotropic --z-voxels " +
                                              std::to_string(grid.z_voxels) + depth_out);
          const auto depth = rep < 0 ? bench::read_peer_depth(depth_file, size) : std::nullopt;
          if (!ms || (rep < 0 && !depth)) {
            std::fprintf(stderr, "\naccuracy: the peer failed on %s at %d levels: %s\n",
                         title.c_str(), grid.z_voxels, peer.c_str());
            failure = 1;
            break;
          }
          if (rep >= 0)
            x.ms.push_back(*ms);
          else
            x.errors = bench::compare_peer(*depth, grid, reference, view.view.eye.z);
          continue;
        }
        render_options o = configs[x.line].applied_to(base);
        o.tolerance = x.setting;
        const frame f = examples::render_catalog(surface.name, o, view, rounding_mode::outward);
        if (rep >= 0) {
          x.ms.push_back(f.totals.seconds * 1e3);
          continue;
        }
        x.evals_per_pixel =
            double(f.totals.stats.inclusion_evaluations()) / double(f.totals.pixels);
        x.errors = bench::compare_frame(f, reference, box_height);
      }
    if (!depth_dir.empty()) std::filesystem::remove(depth_file);
    if (failure) return;

    const double reference_in_heights = reference_tolerance * view.bounds.diagonal() / box_height;
    for (const cell& x : cells) {
      const bench::comparison& e = x.errors;
      if (csv.is_open())
        csv << title << ',' << (is_peer(x) ? peer_label : "rangecast") << ',' << line_label(x.line)
            << ',' << format(is_peer(x) ? "%.0f" : "%.0e", x.setting) << ','
            << format("%.6g", median(x.ms)) << ','
            << (is_peer(x) ? std::string("none") : format("%.6g", x.evals_per_pixel)) << ','
            << e.both_hit << ',' << format("%.6e", e.mean_error) << ','
            << format("%.6e", e.max_error) << ',' << e.only_config << ',' << e.only_reference << ','
            << e.unproven_hits << ',' << reference_unverified << ',' << reference_config.label
            << ',' << format("%.0e", reference_tolerance) << ','
            << format("%.6e", reference_in_heights) << '\n';
    }
    if (csv.is_open()) csv.flush();
    results.push_back({title, long(reference_unverified), std::move(cells)});
    std::fprintf(
        stderr, " %.1f s\n",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - surface_started).count());
  });
  if (!depth_dir.empty()) std::filesystem::remove_all(depth_dir);
  if (failure) return failure;

  std::string out = setup + "  \nmachine: " + bench::cpu_model() +
                    "; compiler: " + bench::compiler() + "; flags: " + RANGECAST_BUILD_FLAGS +
                    "\n\n";

  // The errors reached: each tool's fastest cell per target.
  out += "Fastest setting of each tool reaching a mean depth error (in box heights, over the "
         "pixels both it and the reference hit, with no proven hit of the reference missed):\n\n"
         "| surface | tool |";
  for (const double e : target_errors)
    out += format(" %.0e |", e);
  out += "\n|---|---|";
  for (std::size_t k = 0; k < target_errors.size(); ++k)
    out += "---|";
  out += '\n';
  for (const surface_cells& r : results)
    for (const bool peer_tool : {false, true}) {
      const auto of_tool = peer_tool ? is_peer : is_ours;
      if (peer_tool && peer_levels.empty()) continue;
      out += "| " + r.title + " | " + (peer_tool ? peer_label : "rangecast") + " |";
      for (const double e : target_errors)
        out += " " + bench::reach_entry(r.cells, e, of_tool, name) + " |";
      out += '\n';
    }

  // The Pareto fronts, and across surfaces who holds them.
  const std::size_t lines = peer_line + 1;
  std::vector<std::size_t> front_points(lines), front_surfaces(lines);
  out += "\n| surface | reference unverified px | Pareto front, fastest first: configuration, "
         "setting (median ms, mean depth error) |\n|---|---:|---|\n";
  for (const surface_cells& r : results) {
    std::string front;
    std::vector<bool> on_front(lines);
    for (const cell* x : bench::pareto_front(r.cells)) {
      front += (front.empty() ? "" : "; ") + describe(*x);
      ++front_points[x->line];
      on_front[x->line] = true;
    }
    for (std::size_t l = 0; l < lines; ++l)
      front_surfaces[l] += on_front[l];
    out += "| " + r.title + " | " + std::to_string(r.reference_unverified) + " | " + front + " |\n";
  }

  // The findings, computed: who holds the fronts, and what no setting did.
  std::size_t proven_hits_missed = 0, grazing_cells = 0, tight_grazing_cells = 0, cells_run = 0;
  for (const surface_cells& r : results)
    for (const cell& x : r.cells) {
      if (is_peer(x)) continue;
      ++cells_run;
      proven_hits_missed += x.errors.only_reference;
      if (x.errors.only_config) {
        ++grazing_cells;
        tight_grazing_cells += x.setting <= 1e-6;
      }
    }
  std::vector<std::size_t> order;
  for (std::size_t l = 0; l < lines; ++l)
    if (l != peer_line || !peer_levels.empty()) order.push_back(l);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return front_points[a] > front_points[b]; });
  out += "\nPareto-front points per line (surfaces where it has one):";
  for (std::size_t k = 0; k < order.size(); ++k)
    out += std::string(k ? "," : "") + " " + line_label(order[k]) + " " +
           std::to_string(front_points[order[k]]) + " (" +
           std::to_string(front_surfaces[order[k]]) + ")";
  out += ".  \nProven hits of the reference missed, summed over every configuration of ours and "
         "tolerance: " +
         std::to_string(proven_hits_missed) + ". Images of ours with pixels hit only by the " +
         "configuration (unproven grazing hits where the reference proves a miss): " +
         std::to_string(grazing_cells) + " of " + std::to_string(cells_run) + ", " +
         std::to_string(tight_grazing_cells) + " of them at a tolerance of 1e-6 or less.\n";
  std::printf("%s", out.c_str());
  if (markdown.is_open()) markdown << out;
  std::fprintf(stderr, "accuracy: done in %.1f s\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if ((csv_path.size() && !csv) || (markdown_path.size() && !markdown)) {
    std::fprintf(stderr, "accuracy: writing the output failed\n");
    return 1;
  }
}

// bench/accuracy: what each tolerance costs and what it buys. For every
// Table 1 surface, arithmetic and method, the root tolerance sweeps from 1e-1
// to 1e-9 of the box diagonal; each cell records the median time per image
// and the depth error against a verified reference. bench/plot.py charts time
// against error.
//
// The reference is reduced AA with interval Newton at 1e-12, verification on,
// outward rounding. Its pixels whose hit is not proven (status tolerance,
// resolution or budget) are left out of every comparison and counted; its
// misses are proofs (every piece excluded) and stay in.
//
// All cells of one surface run interleaved, repetition by repetition, so
// machine noise spreads over all of them alike.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "catalog_render.hpp"
#include "machine.hpp"
#include "measure.hpp"

using namespace rangecast;

namespace {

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

constexpr double reference_tolerance = 1e-12;
const config reference_config{"RAA Newton", arithmetic::raa, root_method::hybrid_newton, true};

bool proven(pixel_status s) { return s == pixel_status::miss || s == pixel_status::verified; }

/// One configuration at one tolerance against the reference.
struct comparison {
  std::size_t both_hit = 0, only_config = 0, only_reference = 0;
  double mean_error = 0, max_error = 0; ///< |t - t_ref| / diagonal; 0 when nothing is hit by both
};

comparison compare(const frame& h, const frame& reference, double diagonal) {
  comparison c;
  double sum = 0;
  for (std::size_t k = 0; k < h.status.size(); ++k) {
    if (!proven(reference.status[k])) continue;
    const bool hit = h.status[k] != pixel_status::miss;
    const bool reference_hit = reference.status[k] != pixel_status::miss;
    if (hit && reference_hit) {
      const double error = std::abs(h.depth[k] - reference.depth[k]) / diagonal;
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

struct cell {
  std::size_t config;
  double tolerance;
  std::vector<double> ms;
  double evals_per_pixel = 0;
  comparison errors;
};

/// The error a cell is ranked by: a cell that hits nothing the reference
/// hits has measured nothing, and one that misses a proven hit is wrong.
double ranked_error(const cell& c) {
  if (c.errors.both_hit == 0 || c.errors.only_reference > 0)
    return std::numeric_limits<double>::infinity();
  return c.errors.mean_error;
}

/// Cells no other cell beats in both time and mean error, fastest first.
std::vector<const cell*> pareto_front(const std::vector<cell>& cells) {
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

/// "RAA Newton 1e-06 (3.2 ms, 4.1e-10)", and the mismatched pixels if any.
std::string describe(const cell& c) {
  std::string s = std::string(configs[c.config].label) + " " + format("%.0e", c.tolerance) + " (" +
                  format("%.3g", median(c.ms)) + " ms, " + format("%.1e", c.errors.mean_error);
  const std::size_t mismatched = c.errors.only_config + c.errors.only_reference;
  if (mismatched) s += ", " + std::to_string(mismatched) + " px mismatched";
  return s + ")";
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Time per image against depth error, as the root tolerance sweeps, for every "
               "Table 1 surface, arithmetic and method.",
               "accuracy"};
  int size = 128, reps = 3;
  unsigned threads = 2;
  bool smoke = false;
  std::string csv_path, markdown_path, only;
  std::vector<std::string> names;
  surfaces::for_each([&](auto s) { names.emplace_back(s.name); });
  app.add_option("--size", size, "Image side in pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--reps", reps, "Timed repetitions (after one warm-up)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("-j,--threads", threads, "Render threads")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_option("-s,--surface", only, "Only this surface")->check(CLI::IsMember(names));
  app.add_option("--csv", csv_path, "Write every cell as CSV (for bench/plot.py)");
  app.add_option("--markdown", markdown_path, "Write the Pareto fronts as a markdown table");
  app.add_flag("--smoke", smoke, "Tiny images, one repetition, two tolerances (for the tests)");
  CLI11_PARSE(app, argc, argv);

  std::vector<double> tolerances;
  if (smoke) {
    size = 8;
    reps = 1;
    tolerances = {1e-1, 1e-4};
  } else {
    for (int e = 1; e <= 9; ++e)
      tolerances.push_back(std::pow(10.0, -e));
  }

  char setup[512];
  std::snprintf(setup, sizeof setup,
                "accuracy: %dx%d, %u threads, median of %d after 1 warm-up; %zu tolerances "
                "%.0e..%.0e of the box diagonal, box domain, verification on, outward rounding; "
                "reference %s at %.0e",
                size, size, threads, reps, tolerances.size(), tolerances.front(), tolerances.back(),
                reference_config.label, reference_tolerance);
  bench::print_machine(threads);
  std::printf("%s\n\n", setup);
  std::ofstream csv, markdown;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::fprintf(stderr, "accuracy: cannot write %s\n", csv_path.c_str());
      return 1;
    }
    csv << "surface,configuration,tolerance,median_ms,evals_per_pixel,both_hit,mean_depth_error,"
           "max_depth_error,only_config,only_reference,reference_unverified,reference,"
           "reference_tolerance\n";
  }
  if (!markdown_path.empty()) {
    markdown.open(markdown_path);
    if (!markdown) {
      std::fprintf(stderr, "accuracy: cannot write %s\n", markdown_path.c_str());
      return 1;
    }
    markdown << setup << "  \nmachine: " << bench::cpu_model()
             << "; compiler: " << bench::compiler() << "; flags: " << RANGECAST_BUILD_FLAGS
             << "\n\n";
  }
  const std::string table_head =
      "| surface | reference unverified px | Pareto front, fastest first: configuration, "
      "tolerance (median ms, mean depth error) |\n|---|---:|---|\n";
  std::printf("%s", table_head.c_str());
  if (markdown) markdown << table_head;

  // Across surfaces, for the summary below the table.
  std::vector<std::size_t> front_points(configs.size()), front_surfaces(configs.size());
  std::size_t proven_hits_missed = 0, grazing_cells = 0, tight_grazing_cells = 0, cells_run = 0;
  const auto started = std::chrono::steady_clock::now();
  std::size_t surface_index = 0;
  surfaces::for_each([&](auto surface) {
    ++surface_index;
    if (!only.empty() && only != surface.name) return;
    const std::string title(surface.title);
    std::fprintf(stderr, "accuracy: %s (%zu/%zu)...", title.c_str(), surface_index, names.size());
    const auto surface_started = std::chrono::steady_clock::now();
    const scene view = surface.view();
    const double diagonal = view.bounds.diagonal();

    render_options base;
    base.width = base.height = size;
    base.threads = threads;
    render_options reference_options = reference_config.applied_to(base);
    reference_options.tolerance = reference_tolerance;
    const frame reference =
        examples::render_catalog(surface.name, reference_options, rounding_mode::outward);
    const auto reference_unverified =
        std::count_if(reference.status.begin(), reference.status.end(),
                      [](pixel_status s) { return !proven(s); });

    std::vector<cell> cells;
    for (std::size_t c = 0; c < configs.size(); ++c)
      for (double tolerance : tolerances)
        cells.push_back({c, tolerance, {}, 0, {}});
    for (int rep = -1; rep < reps; ++rep) // rep -1: the warm-up, and the errors
      for (cell& x : cells) {
        render_options o = configs[x.config].applied_to(base);
        o.tolerance = x.tolerance;
        const frame f = examples::render_catalog(surface.name, o, rounding_mode::outward);
        if (rep >= 0) {
          x.ms.push_back(f.totals.seconds * 1e3);
          continue;
        }
        x.evals_per_pixel =
            double(f.totals.stats.inclusion_evaluations()) / double(f.totals.pixels);
        x.errors = compare(f, reference, diagonal);
      }

    for (const cell& x : cells) {
      const comparison& e = x.errors;
      if (csv)
        csv << title << ',' << configs[x.config].label << ',' << format("%.0e", x.tolerance) << ','
            << format("%.6g", median(x.ms)) << ',' << format("%.6g", x.evals_per_pixel) << ','
            << e.both_hit << ',' << format("%.6e", e.mean_error) << ','
            << format("%.6e", e.max_error) << ',' << e.only_config << ',' << e.only_reference << ','
            << reference_unverified << ',' << reference_config.label << ','
            << format("%.0e", reference_tolerance) << '\n';
    }
    std::string front;
    std::vector<bool> on_front(configs.size());
    for (const cell* x : pareto_front(cells)) {
      front += (front.empty() ? "" : "; ") + describe(*x);
      ++front_points[x->config];
      on_front[x->config] = true;
    }
    for (std::size_t c = 0; c < configs.size(); ++c)
      front_surfaces[c] += on_front[c];
    for (const cell& x : cells) {
      ++cells_run;
      proven_hits_missed += x.errors.only_reference;
      if (x.errors.only_config) {
        ++grazing_cells;
        tight_grazing_cells += x.tolerance <= 1e-6;
      }
    }
    const std::string row =
        "| " + title + " | " + std::to_string(reference_unverified) + " | " + front + " |\n";
    std::printf("%s", row.c_str());
    std::fflush(stdout);
    if (csv) csv.flush();
    if (markdown) markdown << row;
    std::fprintf(
        stderr, " %.1f s\n",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - surface_started).count());
  });
  // The findings, computed: who holds the fronts, and what no setting did.
  std::string summary = "\nPareto-front points per configuration (surfaces where it has one):";
  std::vector<std::size_t> order(configs.size());
  for (std::size_t c = 0; c < order.size(); ++c)
    order[c] = c;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return front_points[a] > front_points[b]; });
  for (std::size_t k = 0; k < order.size(); ++k)
    summary += std::string(k ? "," : "") + " " + configs[order[k]].label + " " +
               std::to_string(front_points[order[k]]) + " (" +
               std::to_string(front_surfaces[order[k]]) + ")";
  summary += ".  \nProven hits of the reference missed, summed over every configuration and "
             "tolerance: " +
             std::to_string(proven_hits_missed) + ". Images with pixels hit only by the " +
             "configuration (unproven grazing hits where the reference proves a miss): " +
             std::to_string(grazing_cells) + " of " + std::to_string(cells_run) + ", " +
             std::to_string(tight_grazing_cells) + " of them at a tolerance of 1e-6 or less.\n";
  std::printf("%s", summary.c_str());
  if (markdown) markdown << summary;
  std::fprintf(stderr, "accuracy: done in %.1f s\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if ((csv_path.size() && !csv) || (markdown_path.size() && !markdown)) {
    std::fprintf(stderr, "accuracy: writing the output failed\n");
    return 1;
  }
}

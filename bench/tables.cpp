// bench/tables: the paper's Table 2 (time per image) and Table 3 (interval
// evaluations), measured here for the nine Table 1 surfaces and printed beside
// the paper's figures, with the paper's marks, ratios, and a verdict on each
// of its findings computed from both sets of numbers.
//
// Columns: IA, AA and AA' (AA without the parallelogram narrowing), each pure,
// hybrid bisection and hybrid Brent, as in the paper; then reduced AA (one
// noise symbol, ours). Every configuration of a surface runs in one process,
// interleaved repetition by repetition, so that machine noise spreads over
// all of them alike and ratios are taken inside one run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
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

// The paper's nine columns, in its order, then reduced AA.
constexpr int paper_columns = 9;
const std::vector<config> configs = {
    {"IA pure", arithmetic::ia, root_method::pure, false},
    {"IA bisection", arithmetic::ia, root_method::hybrid_bisection, false},
    {"IA Brent", arithmetic::ia, root_method::hybrid_brent, false},
    {"AA pure", arithmetic::aa, root_method::pure, true},
    {"AA bisection", arithmetic::aa, root_method::hybrid_bisection, true},
    {"AA Brent", arithmetic::aa, root_method::hybrid_brent, true},
    {"AA' pure", arithmetic::aa, root_method::pure, false},
    {"AA' bisection", arithmetic::aa, root_method::hybrid_bisection, false},
    {"AA' Brent", arithmetic::aa, root_method::hybrid_brent, false},
    {"RAA pure", arithmetic::raa, root_method::pure, true},
    {"RAA bisection", arithmetic::raa, root_method::hybrid_bisection, true},
    {"RAA Brent", arithmetic::raa, root_method::hybrid_brent, true},
    // Beyond the paper: a tile pass (beams) in front of each pure search.
    {"IA beams", arithmetic::ia, root_method::pure, true, true},
    {"AA beams", arithmetic::aa, root_method::pure, true, true},
    {"RAA beams", arithmetic::raa, root_method::pure, true, true},
};
enum column {
  ia_pure,
  ia_bisection,
  ia_brent,
  aa_pure,
  aa_bisection,
  aa_brent,
  aa1_pure,
  raa_pure = paper_columns,
  ia_beams = paper_columns + 3,
};

constexpr int rows = 9; // Table 1 order, as surfaces::for_each visits them
constexpr double none = -1;

// Table 2: centiseconds for a 64x64 image on a 166 MHz Pentium; none = "—".
constexpr double paper_time[rows][paper_columns] = {
    {115, 98, 98, 77, 83, 82, 154, 116, 116},              // Sphere
    {143, 150, 148, 226, 304, 305, 297, 340, 340},         // Drop
    {269, none, none, 165, none, none, 275, none, none},   // Drop+
    {390, 247, 246, 115, 203, 203, 302, 387, 385},         // Torus
    {192, 193, 193, 300, 574, 572, 478, 1060, 1050},       // Double torus
    {2885, none, none, 730, none, none, 1130, none, none}, // Double torus+
    {1164, 550, 542, 285, 519, 520, 642, 1134, 1130},      // Mitchell
    {340, 395, 396, 260, 705, 703, 560, 1270, 1260},       // Six-peak
    {330, 422, 422, 460, 1052, 1040, 554, 1376, 1380},     // Steiner
};
// The paper's diamonds, as printed: not on Torus, although its AA' pure (302)
// is below its IA pure (390) there.
constexpr bool paper_diamond[rows] = {false, false, false, false, false, true, true, false, false};
// Table 3: thousands of interval evaluations for the image; pure, hybrid per arithmetic.
constexpr double paper_kevals[rows][6] = {
    {95, 42, 28, 16, 82, 33},     {89, 54, 74, 68, 110, 77},     {130, none, 48, none, 97, none},
    {317, 89, 43, 41, 148, 75},   {123, 61, 109, 104, 210, 165}, {57, none, 153, none, 244, none},
    {470, 157, 71, 57, 187, 148}, {242, 131, 87, 81, 203, 158},  {176, 131, 124, 118, 167, 160},
};
constexpr double paper_pixels = 64 * 64;

/// Three significant digits, no exponent for the sizes seen here.
std::string figure(double v) {
  if (v == none) return "—";
  return format(v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : v >= 1 ? "%.2f" : "%.3f", v);
}

struct measured {
  std::string title;
  std::vector<double> ms;           ///< median per configuration
  std::vector<double> evals_per_px; ///< F + G per pixel
  std::vector<std::size_t> points;  ///< point evaluations, whole image
  std::vector<std::size_t> hits;    ///< pixels hit
};

/// A figure per row and column, ours and the paper's, for the verdicts.
struct grid {
  std::vector<std::vector<double>> ours, paper;
};

int argmin(const std::vector<double>& v, int n) {
  int best = -1;
  for (int c = 0; c < n; ++c)
    if (v[c] != none && (best < 0 || v[c] < v[best])) best = c;
  return best;
}

std::string list_titles(const std::vector<std::string>& titles) {
  if (titles.empty()) return "none";
  std::string out;
  for (std::size_t k = 0; k < titles.size(); ++k)
    out += (k ? ", " : "") + titles[k];
  return out;
}

class report {
public:
  report(std::vector<measured> rows_, int size) : m_(std::move(rows_)), size_(size) {
    for (const auto& r : m_) {
      time_.ours.push_back(r.ms);
      std::vector<double> paper(std::begin(paper_time[time_.paper.size()]),
                                std::end(paper_time[time_.paper.size()]));
      time_.paper.push_back(paper);
    }
  }

  void print(std::ostream& out) const {
    out << "#### Table 2: time per " << size_ << "x" << size_ << " image\n\n"
        << "Each cell: ours in milliseconds, then the paper's in centiseconds (64x64, 166 MHz "
           "Pentium). ★ marks the fastest of the paper's nine columns in its row, ◊ an AA' pure "
           "time below IA pure's, + a time of ours beyond the paper (reduced AA, beams) below "
           "the ★ one. — : the paper did not measure.\n\n";
    table2(out);
    out << "\n#### Table 3: interval evaluations per pixel, " << size_ << "x" << size_ << "\n\n"
        << "Each cell: ours, then the paper's (its thousands per 64x64 image, times 1000 / 4096). "
           "Hybrid bisection and Brent isolate roots identically, so they share one count.\n\n";
    table3(out);
    out << "\n#### Beams beside Table 3: evaluations per pixel, " << size_ << "x" << size_ << "\n\n"
        << "Pure search with a tile pass in front (ours, beyond the paper): the tiles' "
           "inclusions shared out over their pixels, plus each ray's own, against the per-ray "
           "figure of Table 3.\n\n";
    beams(out);
    out << "\n#### Ratios, ours (paper's), " << size_ << "x" << size_ << "\n\n";
    ratios(out);
    out << "\n#### Verdicts on the paper's findings, " << size_ << "x" << size_ << "\n\n";
    verdicts(out);
  }

private:
  bool star(int row, int c) const { return c == argmin(m_[row].ms, paper_columns); }

  void table2(std::ostream& out) const {
    out << "| surface |";
    for (const auto& c : configs)
      out << ' ' << c.label << " |";
    out << "\n|---|";
    for (std::size_t c = 0; c < configs.size(); ++c)
      out << "---:|";
    out << '\n';
    for (int r = 0; r < int(m_.size()); ++r) {
      const auto& ms = m_[r].ms;
      const int paper_best = argmin(time_.paper[r], paper_columns);
      out << "| " << m_[r].title << " |";
      for (int c = 0; c < int(configs.size()); ++c) {
        std::string mark;
        if (star(r, c)) mark = " ★";
        if (c == aa1_pure && ms[c] < ms[ia_pure]) mark += " ◊";
        if (c >= paper_columns && ms[c] < ms[argmin(ms, paper_columns)]) mark += " +";
        out << ' ' << figure(ms[c]) << mark;
        if (c < paper_columns) {
          const double p = time_.paper[r][c];
          std::string paper_mark;
          if (c == paper_best) paper_mark = " ★";
          if (c == aa1_pure && paper_diamond[r]) paper_mark += " ◊";
          out << " (" << (p == none ? "—" : format("%g", p)) << paper_mark << ')';
        }
        out << " |";
      }
      out << '\n';
    }
  }

  void table3(std::ostream& out) const {
    // Ours: pure and hybrid per arithmetic; the paper's IA, AA, AA' map to columns 0, 3, 6.
    const int groups[4] = {0, 3, 6, 9};
    const char* names[4] = {"IA", "AA", "AA'", "RAA"};
    out << "| surface |";
    for (const char* n : names)
      out << ' ' << n << " pure | " << n << " hybrid |";
    out << "\n|---|";
    for (int k = 0; k < 8; ++k)
      out << "---:|";
    out << '\n';
    for (int r = 0; r < int(m_.size()); ++r) {
      out << "| " << m_[r].title << " |";
      for (int g = 0; g < 4; ++g)
        for (int hybrid = 0; hybrid < 2; ++hybrid) {
          out << ' ' << format("%.2f", m_[r].evals_per_px[groups[g] + hybrid]);
          if (g < 3) {
            const double p = paper_kevals[r][2 * g + hybrid];
            out << " (" << (p == none ? "—" : format("%.2f", p * 1000 / paper_pixels)) << ')';
          }
          out << " |";
        }
      out << '\n';
    }
  }

  void beams(std::ostream& out) const {
    const char* names[3] = {"IA", "AA", "RAA"};
    const int per_ray[3] = {ia_pure, aa_pure, raa_pure};
    out << "| surface |";
    for (const char* n : names)
      out << ' ' << n << " per-ray | " << n << " beams | " << n << " ratio |";
    out << "\n|---|";
    for (int k = 0; k < 9; ++k)
      out << "---:|";
    out << '\n';
    for (int r = 0; r < int(m_.size()); ++r) {
      const auto& e = m_[r].evals_per_px;
      out << "| " << m_[r].title << " |";
      for (int g = 0; g < 3; ++g)
        out << ' ' << format("%.2f", e[per_ray[g]]) << " | " << format("%.2f", e[ia_beams + g])
            << " | " << format("%.1fx", e[per_ray[g]] / e[ia_beams + g]) << " |";
      out << '\n';
    }
  }

  struct ratio {
    const char* label;
    std::function<double(const std::vector<double>&)> of;
  };

  static double best_hybrid(const std::vector<double>& v, int pure) {
    if (v[pure + 1] == none) return none;
    return std::min(v[pure + 1], v[pure + 2]);
  }

  void ratios(std::ostream& out) const {
    const auto quotient = [](double a, double b) { return a == none || b == none ? none : a / b; };
    const std::vector<ratio> time_ratios = {
        {"time AA / IA", [&](const auto& v) { return quotient(v[aa_pure], v[ia_pure]); }},
        {"time AA' / IA", [&](const auto& v) { return quotient(v[aa1_pure], v[ia_pure]); }},
        {"time AA / AA'", [&](const auto& v) { return quotient(v[aa_pure], v[aa1_pure]); }},
        {"time IA hybrid / pure",
         [&](const auto& v) { return quotient(best_hybrid(v, ia_pure), v[ia_pure]); }},
        {"time AA hybrid / pure",
         [&](const auto& v) { return quotient(best_hybrid(v, aa_pure), v[aa_pure]); }},
    };
    out << "| surface |";
    for (const auto& q : time_ratios)
      out << ' ' << q.label << " |";
    out << " evaluations AA / IA | time RAA / AA |\n|---|";
    for (std::size_t k = 0; k < time_ratios.size() + 2; ++k)
      out << "---:|";
    out << '\n';
    for (int r = 0; r < int(m_.size()); ++r) {
      out << "| " << m_[r].title << " |";
      for (const auto& q : time_ratios) {
        const double p = q.of(time_.paper[r]);
        out << ' ' << format("%.2f", q.of(m_[r].ms)) << " ("
            << (p == none ? "—" : format("%.2f", p)) << ") |";
      }
      const auto& e = m_[r].evals_per_px;
      out << ' ' << format("%.2f", e[aa_pure] / e[ia_pure]) << " ("
          << format("%.2f", paper_kevals[r][2] / paper_kevals[r][0]) << ") | "
          << format("%.2f", m_[r].ms[raa_pure] / m_[r].ms[aa_pure]) << " |\n";
    }
  }

  /// Rows where pick(figures of the row) holds, by title.
  std::vector<std::string>
  where(const std::vector<std::vector<double>>& g,
        const std::function<bool(const std::vector<double>&)>& pick) const {
    std::vector<std::string> titles;
    for (int r = 0; r < int(m_.size()); ++r)
      if (pick(g[r])) titles.push_back(m_[r].title);
    return titles;
  }

  enum class outcome { holds, partly, fails };

  void verdict(std::ostream& out, const std::string& finding, const std::string& paper,
               const std::string& ours, outcome o) const {
    const char* word[] = {"**holds**", "**holds in part**", "**does not hold**"};
    out << "- **" << finding << "** Paper: " << paper << ". Ours: " << ours << ". → "
        << word[int(o)] << " here.\n";
  }
  void verdict(std::ostream& out, const std::string& finding, const std::string& paper,
               const std::string& ours, bool holds) const {
    verdict(out, finding, paper, ours, holds ? outcome::holds : outcome::fails);
  }

  void verdicts(std::ostream& out) const {
    const auto best_is = [](int c) {
      return [c](const std::vector<double>& v) { return argmin(v, paper_columns) == c; };
    };
    const auto n = [](const std::vector<std::string>& v) { return std::to_string(v.size()); };
    const std::string of_rows = "/" + std::to_string(m_.size());

    // 1. AA pure is the fastest on most surfaces.
    const auto paper_aa = where(time_.paper, best_is(aa_pure));
    const auto ours_aa = where(time_.ours, best_is(aa_pure));
    const auto raa_faster = where(time_.ours, [](const std::vector<double>& v) {
      return v[raa_pure] < v[argmin(v, paper_columns)];
    });
    verdict(out, "AA pure is the best method on most surfaces.",
            "AA pure fastest on " + n(paper_aa) + of_rows + " (" + list_titles(paper_aa) + ")",
            n(ours_aa) + of_rows + " (" + list_titles(ours_aa) +
                "); reduced AA pure, not in the paper, is faster still on " + n(raa_faster) +
                of_rows,
            2 * ours_aa.size() > m_.size());

    // 2. Hybrids are not faster than pure: count (surface, arithmetic) pairs
    // where a hybrid beat pure, over the pairs the paper measured.
    int paper_pairs = 0, paper_wins = 0, ours_pairs = 0, ours_wins = 0;
    for (int r = 0; r < int(m_.size()); ++r)
      for (int pure : {ia_pure, aa_pure, aa1_pure}) {
        const double p = best_hybrid(time_.paper[r], pure);
        if (p == none) continue;
        ++paper_pairs, ++ours_pairs;
        paper_wins += p < time_.paper[r][pure];
        ours_wins += best_hybrid(time_.ours[r], pure) < time_.ours[r][pure];
      }
    verdict(out, "The hybrid methods are not faster than pure.",
            "a hybrid beat pure in " + std::to_string(paper_wins) + "/" +
                std::to_string(paper_pairs) + " (surface, arithmetic) pairs",
            std::to_string(ours_wins) + "/" + std::to_string(ours_pairs),
            2 * ours_wins < ours_pairs);

    // 3. IA wins where there are many square terms: the rows the paper's IA
    // pure won (Drop, Double torus, Steiner).
    const auto paper_ia = where(time_.paper, best_is(ia_pure));
    std::vector<std::string> ia_still;
    for (int r = 0; r < int(m_.size()); ++r)
      if (argmin(time_.paper[r], paper_columns) == ia_pure &&
          argmin(time_.ours[r], paper_columns) <= ia_brent)
        ia_still.push_back(m_[r].title);
    verdict(out, "IA wins on the surfaces with many square terms.",
            "IA pure fastest on " + list_titles(paper_ia),
            "an IA column fastest on " + n(ia_still) + "/" + n(paper_ia) + " of those (" +
                list_titles(ia_still) + ")",
            2 * ia_still.size() > paper_ia.size());

    // 4. Expanding the equation helps AA: AA/IA falls from Drop to Drop+ and
    // from Double torus to Double torus+. Rows 1, 2 and 4, 5 in Table 1 order.
    const auto expanded_gain = [&](const std::vector<std::vector<double>>& g) {
      const auto q = [&](int r) { return g[r][aa_pure] / g[r][ia_pure]; };
      return std::pair{q(2) / q(1), q(5) / q(4)};
    };
    if (m_.size() == rows) {
      const auto [pd, pt] = expanded_gain(time_.paper);
      const auto [od, ot] = expanded_gain(time_.ours);
      verdict(out, "The expanded equations favour AA.",
              "(AA/IA on Drop+) / (AA/IA on Drop) = " + format("%.2f", pd) +
                  ", Double torus+ over Double torus = " + format("%.2f", pt),
              format("%.2f", od) + " and " + format("%.2f", ot),
              od < 1 && ot < 1   ? outcome::holds
              : od < 1 || ot < 1 ? outcome::partly
                                 : outcome::fails);
    }

    // 5. AA' alone beats pure IA on complicated functions.
    // The finding is about the rows the paper marks with ◊.
    const auto aa1_beats = [](const std::vector<double>& v) { return v[aa1_pure] < v[ia_pure]; };
    const auto paper_d = where(time_.paper, aa1_beats), ours_d = where(time_.ours, aa1_beats);
    std::vector<std::string> marked;
    std::size_t marked_ours = 0;
    for (int r = 0; r < int(m_.size()); ++r)
      if (paper_diamond[r]) {
        marked.push_back(m_[r].title);
        marked_ours += std::find(ours_d.begin(), ours_d.end(), m_[r].title) != ours_d.end();
      }
    verdict(out, "Even AA' (no narrowing) beats pure IA on complicated functions.",
            "AA' pure below IA pure on " + list_titles(paper_d) +
                " by its figures (it marks ◊ on " + list_titles(marked) + ")",
            list_titles(ours_d),
            marked_ours == marked.size() ? outcome::holds
            : marked_ours > 0            ? outcome::partly
                                         : outcome::fails);

    // 7. Table 3: AA needs fewer evaluations than IA (deterministic, no timing noise).
    std::vector<std::string> paper_fewer, ours_fewer;
    for (int r = 0; r < int(m_.size()); ++r) {
      if (paper_kevals[r][2] < paper_kevals[r][0]) paper_fewer.push_back(m_[r].title);
      if (m_[r].evals_per_px[aa_pure] < m_[r].evals_per_px[ia_pure])
        ours_fewer.push_back(m_[r].title);
    }
    verdict(out, "AA needs fewer interval evaluations than IA (Table 3).",
            "AA pure below IA pure on " + n(paper_fewer) + of_rows, n(ours_fewer) + of_rows,
            2 * ours_fewer.size() > m_.size());

    // 6. Narrowing pays: AA faster than AA' (Section 5's parallelogram).
    const auto narrowing_pays = [](const std::vector<double>& v) {
      return v[aa_pure] < v[aa1_pure];
    };
    const auto paper_n = where(time_.paper, narrowing_pays),
               ours_n = where(time_.ours, narrowing_pays);
    verdict(out, "Narrowing to the parallelogram pays.",
            "AA pure faster than AA' pure on " + n(paper_n) + of_rows, n(ours_n) + of_rows,
            2 * ours_n.size() > m_.size());
  }

  std::vector<measured> m_;
  int size_;
  grid time_;
};

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reproduces the paper's Tables 2 (time) and 3 (interval evaluations) on every "
               "Table 1 surface, beside the paper's figures, with verdicts on its findings.",
               "tables"};
  std::vector<int> sizes = {64, 512};
  int reps = 3;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  bool smoke = false, box_domain = false;
  std::string csv_path, markdown_path;
  app.add_option("--sizes", sizes, "Image sides in pixels, one pair of tables each")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--reps", reps, "Timed repetitions (after one warm-up); the median is kept")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("-j,--threads", threads, "Render threads (the paper had one; ratios hold for any)")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_flag("--box", box_domain,
               "Search the ray's overlap with the box instead of the paper's [0, T]");
  app.add_option("--csv", csv_path, "Also write every cell as CSV");
  app.add_option("--markdown", markdown_path, "Also write the tables as a markdown file");
  app.add_flag("--smoke", smoke, "A tiny run for the tests: 8x8, one repetition");
  CLI11_PARSE(app, argc, argv);
  if (smoke) sizes = {8}, reps = 1;

  std::ostringstream md;
  {
    // Everything the paper leaves open, as chosen here.
    const render_options defaults;
    md << "Setup: the paper's algorithms (Sections 2, 5 and 6) with verification off, as in the "
          "paper; roots searched on "
       << (box_domain ? "the ray's overlap with the surface's box"
                      : "[0, T], T the distance from the eye to the farthest corner of the "
                        "surface's box (the paper: \"some large value\")")
       << "; tolerance " << defaults.tolerance
       << " of the box diagonal (the paper gives none); the cameras and boxes of "
          "`surfaces.hpp`, as in the README's pictures (the paper gives none); outward rounding "
          "(the paper used none); full AA has 16 noise symbols, reduced AA (RAA) one. "
          "An interval evaluation is one call of the inclusion function on a piece: F on a "
          "number, or F and G together on a dual number, which counts one for G; AA's IA second "
          "opinion on an overflowed range counts one more F. Point evaluations (classical "
          "bisection, Brent) are not counted, as in the paper. Times: median of "
       << reps << " renders after one warm-up, " << threads << " thread" << (threads > 1 ? "s" : "")
       << ", configurations interleaved.\n\n";
  }

  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::cerr << "tables: cannot write '" << csv_path << "'\n";
      return 1;
    }
    csv << "size,surface,configuration,median_ms,evals_per_pixel,point_evaluations,hits,"
           "paper_cs,paper_evals_per_pixel\n";
  }

  bench::print_machine(threads);
  for (const int size : sizes) {
    std::vector<measured> results;
    surfaces::for_each([&](auto surface) {
      std::cerr << "tables: " << size << "x" << size << ' ' << surface.title << "...\n";
      measured m;
      m.title = std::string(surface.title);
      std::vector<std::vector<double>> times(configs.size());
      m.evals_per_px.resize(configs.size());
      m.points.resize(configs.size());
      m.hits.resize(configs.size());
      for (int rep = -1; rep < reps; ++rep) // rep -1: the warm-up
        for (std::size_t c = 0; c < configs.size(); ++c) {
          render_options o;
          o.width = o.height = size;
          o.threads = threads;
          o.verify = false;
          o.domain = box_domain ? ray_domain::box : ray_domain::far_plane;
          const frame f = examples::render_catalog(surface.name, configs[c].applied_to(o),
                                                   rounding_mode::outward);
          if (rep >= 0) times[c].push_back(f.totals.seconds * 1e3);
          m.evals_per_px[c] = double(f.totals.inclusion_evaluations()) / double(f.totals.pixels);
          m.points[c] = f.totals.stats.point_evaluations;
          m.hits[c] = f.totals.hits;
        }
      for (const auto& t : times)
        m.ms.push_back(median(t));
      results.push_back(std::move(m));
    });

    if (csv) {
      for (std::size_t r = 0; r < results.size(); ++r)
        for (std::size_t c = 0; c < configs.size(); ++c) {
          const auto& m = results[r];
          const bool paper = c < paper_columns;
          const double cs = paper ? paper_time[r][c] : none;
          const double kevals = paper ? paper_kevals[r][2 * (c / 3) + (c % 3 != 0)] : none;
          csv << size << ',' << m.title << ',' << configs[c].label << ',' << m.ms[c] << ','
              << m.evals_per_px[c] << ',' << m.points[c] << ',' << m.hits[c] << ','
              << (cs == none ? "none" : format("%g", cs)) << ','
              << (kevals == none ? "none" : format("%.4f", kevals * 1000 / paper_pixels)) << '\n';
        }
    }
    report(std::move(results), size).print(md);
    md << '\n';
  }

  std::ostringstream machine;
  machine << "machine: " << bench::cpu_model() << "; compiler: " << bench::compiler()
          << "; flags: " << RANGECAST_BUILD_FLAGS << "; threads: " << threads << '\n';
  const std::string text = md.str() + machine.str();
  std::cout << '\n' << text;
  if (!markdown_path.empty()) {
    std::ofstream out(markdown_path);
    out << text;
    if (!out) {
      std::cerr << "tables: cannot write '" << markdown_path << "'\n";
      return 1;
    }
  }
}

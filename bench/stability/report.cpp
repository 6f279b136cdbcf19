// bench/stability: where root finders fail, ours and the point methods they
// replace (issue 7). Every case of cases.hpp (the table the stability tests
// assert) runs its headline problem through every method, judged against
// its known roots (rows.cpp); then every Table 1 surface is pictured
// (pictures.cpp) and the cancellation case's views are compared under both
// roundings (roundings.cpp). Writes <out>/stability.md, <out>/stability.csv
// and <out>/stability/*.png; every number in the doc comes from this run, and
// every sentence saying what a method did is chosen by what it did.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "../machine.hpp"
#include "format.hpp"
#include "methods.hpp"
#include "pictures.hpp"
#include "roundings.hpp"
#include "rows.hpp"

using namespace stability;
namespace fs = std::filesystem;

namespace {

std::string csv_number(const std::optional<double>& x) {
  return x && std::isfinite(*x) ? bench::format("%.17g", *x) : "none";
}

void write_csv(const fs::path& path, const std::vector<case_row>& rows) {
  std::ofstream csv(path);
  csv << "case,method,outcome,t,true_t,evaluations\n";
  for (const case_row& r : rows)
    for (const attempt& a : r.attempts)
      csv << r.id << ',' << a.method << ',' << to_string(a.result) << ',' << csv_number(a.t) << ','
          << csv_number(r.p.first_root()) << ',' << a.evaluations << '\n';
  if (!csv) throw std::runtime_error("cannot write " + path.string());
}

std::string picture(const std::string& alt, const std::string& file) {
  return "![" + alt + "](stability/" + file + ")";
}

struct run_info {
  std::string command;
  int size;
  unsigned threads;
  double seconds;
};

/// The case table, with our wrong answers listed, and why ours behaves as
/// it does.
void write_cases(std::ostream& md, const std::vector<case_row>& rows) {
  md << "## The cases\n\n";
  md << "Each case is a 1-D problem f(t) on [a, b] with its roots known (or none), one of "
        "those defined in [bench/stability/cases.hpp](../bench/stability/cases.hpp), the table "
        "that the stability tests assert too. A point method's t is taken for the known root "
        "nearest to it when it lies within the tolerance of it (or "
     << found_ulps
     << " units in the last place, where that is wider); one of ours, within the same reach "
        "but never more than halfway to the next root, or when its enclosure holds the first "
        "root. Outcomes:\n\n"
        "| outcome | meaning |\n|---|---|\n"
        "| found | the first root (ours: verified) |\n"
        "| no root | no root reported, and there is none: the right answer |\n"
        "| wrong root | a later root reported: the first was skipped |\n"
        "| missed | no root reported, but there is one; or ours ran out of budget with the first "
        "root already excluded |\n"
        "| false hit | a root reported where there is none |\n"
        "| unverified | ours: a piece that could not be excluded nor proven to hold a root "
        "(status tolerance or resolution), not past the first root |\n"
        "| budget | the evaluation budget (ours; the first root not excluded yet) or the iteration "
        "limit (Newton) ran out |\n"
        "| error | NaN met, an exception, or a loop that would never end |\n\n";
  md << "Cells give the outcome and the evaluations of f it took (inclusions, point "
        "enclosures and plain values alike; one dual evaluation gives f and f'). Ours run "
        "with outward rounding, verification on and the case's tolerance and budget (by "
        "default "
     << root_options{}.max_evaluations
     << " inclusions); the point methods use the same tolerance, Newton at most "
     << bench::baselines::newton_iterations
     << " iterations. The last column names the Catch2 test case, tag `[stability]`, that "
        "asserts what each of ours must report on this problem and on the case's others, "
        "and links the file that holds it.\n\n";
  std::vector<column> case_columns = {{"case"}, {"first root", true}};
  for (const attempt& a : rows.front().attempts)
    case_columns.push_back({a.method});
  case_columns.push_back({"test"});
  md << table_head(case_columns);
  std::vector<std::string> alarms;
  for (const case_row& r : rows) {
    md << "| " << r.id << " | " << (r.p.first_root() ? num(*r.p.first_root()) : "none") << " |";
    for (std::size_t k = 0; k < r.attempts.size(); ++k) {
      const attempt& a = r.attempts[k];
      const bool alarm = k < our_methods.size() && alarming(a.result);
      if (alarm) alarms.push_back(r.id + " / " + a.method + ": " + told(a));
      md << ' ' << (alarm ? "**" : "") << to_string(a.result) << (alarm ? "**" : "") << " ("
         << a.evaluations << ") |";
    }
    md << " [`" << r.id << "`](../" << r.test_file << ") |\n";
  }
  md << '\n';
  if (alarms.empty())
    md << "None of ours gives a wrong root, a lost root, a false hit or an error on any case.\n\n";
  else {
    md << "**Wrong answers of ours** (in bold above):\n\n";
    for (const std::string& a : alarms)
      md << "- " << a << '\n';
    md << '\n';
  }

  md << "### Why ours behaves as it does\n\n";
  for (const case_row& r : rows)
    md << "- **" << r.id << "** (" << r.shows << "): " << r.p.statement << ", tolerance "
       << num(r.p.tolerance) << ". " << r.why << "\n";
  md << '\n';
}

/// The per-surface pictures: root status and cost near the silhouette.
void write_surfaces(std::ostream& md, const run_info& info,
                    const std::vector<surface_report>& surfaces) {
  md << "## Per surface: root status and cost near the silhouette\n\n";
  const std::string ia_label = our_methods[ia_pure].label, aa_label = our_methods[aa_pure].label;
  md << "Each Table 1 surface rendered with " << aa_label << " and the default options ("
     << info.size << " px, tolerance " << render_options{}.tolerance
     << " of the box diagonal, box domain). The root-status picture colours each pixel by "
        "what the search knew, shaded by the render's brightness:\n\n"
        "| colour | status |\n|---|---|\n"
        "| ⬜ grey | miss: every piece of the ray excluded |\n"
        "| 🟩 green | verified: a sign change or an interval Newton step proves the root |\n"
        "| 🟧 amber | tolerance: a piece narrower than the tolerance, not excluded, not proven "
        "|\n"
        "| 🟪 purple | resolution: a piece that cannot be split in doubles, not proven |\n"
        "| 🟥 red | budget: the evaluation budget ran out |\n"
        "| 🟦 blue | singular normal: the gradient vanished at the hit (neighbours half blue) "
        "|\n\n";
  md << "The cost heatmaps zoom on the silhouette: the " << surfaces.front().win.side << " x "
     << surfaces.front().win.side
     << " px window of the render (outlined in blue) with the most silhouette pixels (a hit "
        "beside a miss), rendered again at "
     << info.size << " px through a camera narrowed to that window (the zoomed view, " << aa_label
     << "'s render), with " << ia_label << " and with " << aa_label
     << ". Both heatmaps of a surface share one log scale, black (0) to yellow (the larger "
        "maximum of the two, given below), so they compare directly.\n\n";
  md << table_head({{"surface"},
                    {"render"},
                    {"root status"},
                    {"zoomed view"},
                    {ia_label + " cost"},
                    {aa_label + " cost"}});
  for (const surface_report& s : surfaces)
    md << "| " << s.title << " | " << picture(s.title + " render", s.name + "-render.png") << " | "
       << picture(s.title + " status", s.name + "-status.png") << " | "
       << picture(s.title + " zoomed", s.name + "-zoom.png") << " | "
       << picture(s.title + " IA cost", s.name + "-cost-ia.png") << " | "
       << picture(s.title + " AA cost", s.name + "-cost-aa.png") << " |\n";
  md << '\n'
     << table_head({{"surface"},
                    {"hits", true},
                    {"verified", true},
                    {"tolerance", true},
                    {"resolution", true},
                    {"budget", true},
                    {"singular normals", true},
                    {"scale max", true},
                    {ia_label + " evals/px", true},
                    {aa_label + " evals/px", true}});
  for (const surface_report& s : surfaces) {
    const auto& c = s.totals.status_counts;
    md << "| " << s.title << " | " << s.totals.hits << " | " << c[int(pixel_status::verified)]
       << " | " << c[int(pixel_status::tolerance)] << " | " << c[int(pixel_status::resolution)]
       << " | " << c[int(pixel_status::budget)] << " | " << s.totals.singular_normals << " | "
       << s.cost_scale << " | " << bench::format("%.1f", s.ia_mean) << " | "
       << bench::format("%.1f", s.aa_mean) << " |\n";
  }
  std::size_t hits = 0, verified = 0, aa_cheaper = 0;
  for (const surface_report& s : surfaces) {
    hits += s.totals.hits;
    verified += s.totals.status_counts[int(pixel_status::verified)];
    aa_cheaper += s.aa_mean < s.ia_mean;
  }
  md << "\nOver all surfaces " << verified << " of " << hits << " hits are verified ("
     << percent(verified, hits, "%.3f%%")
     << "); the zoomed views cost fewer evaluations per pixel with " << aa_label << " than with "
     << ia_label << " on " << aa_cheaper << " of " << surfaces.size() << " surfaces.\n\n";
}

/// The point methods on every pixel of the same views.
void write_point_methods(std::ostream& md, const std::vector<surface_report>& surfaces) {
  md << "## Point methods on the Table 1 views\n\n";
  md << "The same views, every pixel's ray searched on its box span by each point method with "
        "the same absolute tolerance, and compared with our first hit where ours is verified "
        "(the reference) or where ours excluded the whole ray. Counted per method: **missed** "
        "(no root where ours proves one), **later** (a root more than twice the tolerance "
        "beyond ours: a farther sheet), **false** (a root before our proven first hit, or on a "
        "ray ours proved empty). Pixels where ours is unverified are not counted.\n\n";
  std::vector<column> count_columns = {{"surface"}, {"reference px", true}};
  for (const baseline_method& m : baseline_methods)
    count_columns.push_back({std::string(m.label) + " missed / later / false", true});
  md << table_head(count_columns);
  std::array<baseline_counts, baseline_methods.size()> total{};
  std::size_t reference = 0;
  for (const surface_report& s : surfaces) {
    md << "| " << s.title << " | " << s.reference << " |";
    reference += s.reference;
    for (std::size_t m = 0; m < baseline_methods.size(); ++m) {
      const baseline_counts& c = s.baselines[m];
      md << ' ' << c.missed << " / " << c.later << " / " << c.false_hits << " |";
      total[m].missed += c.missed;
      total[m].later += c.later;
      total[m].false_hits += c.false_hits;
    }
    md << '\n';
  }
  md << "| all | " << reference << " |";
  for (const baseline_counts& c : total)
    md << ' ' << c.missed << " / " << c.later << " / " << c.false_hits << " |";
  md << "\n\n";
  for (std::size_t m = 0; m < baseline_methods.size(); ++m)
    md << "- " << baseline_methods[m].label << " misses " << percent(total[m].missed, reference)
       << " of the reference pixels and takes a later root on "
       << percent(total[m].later, reference) << ".\n";
  md << "\nIn the pictures the render is grey; 🟥 red: missed, 🟧 orange: later root, "
        "🟪 magenta: false hit.\n\n";
  std::vector<column> picture_columns = {{"surface"}};
  for (const baseline_method& m : baseline_methods)
    picture_columns.push_back({m.label});
  md << table_head(picture_columns);
  for (const surface_report& s : surfaces) {
    md << "| " << s.title << " |";
    for (const baseline_method& m : baseline_methods)
      md << ' ' << picture(s.title + " " + m.label, s.name + "-" + m.slug + ".png") << " |";
    md << '\n';
  }
  md << '\n';
}

/// The cancellation case's views under both roundings.
void write_roundings(std::ostream& md, const run_info& info,
                     const std::vector<rounding_study>& roundings) {
  md << "## Cancellation: rounding none against outward\n\n";
  std::vector<std::string> tolerance_labels;
  for (const double tolerance : rounding_tolerances())
    tolerance_labels.push_back(num(tolerance));
  const std::size_t configs_per_surface = rounding_methods().size() * rounding_tolerances().size();
  md << "The expanded surfaces Drop+ and Double torus+ sum terms that cancel near their "
        "roots; the factored Drop and Double torus are the control. Rendered at "
     << info.size << " px with each rounding (" << listing(rounding_methods()) << ", at tolerances "
     << listing(tolerance_labels) << " of the box diagonal, those of the `" << cancellation::id
     << "` case), pixels that differ, taking outward rounding as the reference "
        "(its misses are proofs, its verified hits are proven sign changes): **lost**, a hit "
        "only under outward, so rounding none excluded a root; **gained**, a hit only under "
        "none; **deeper**, a hit under none more than the tolerance behind outward's verified "
        "one; **nearer**, a hit under none more than the tolerance nearer than outward's; "
        "**status**, hits under both whose status differs; **differing**, the pixels with any "
        "of these (or a hit under none farther behind an unverified one), each once.\n\n"
     << table_head({{"surface"},
                    {"method"},
                    {"tolerance", true},
                    {"hits (outward)", true},
                    {"lost", true},
                    {"gained", true},
                    {"deeper", true},
                    {"nearer", true},
                    {"status", true},
                    {"differing", true},
                    {"unverified outward", true},
                    {"unverified none", true}});
  std::size_t differing_configs = 0, configs = 0;
  std::string per_surface;
  for (const rounding_study& study : roundings) {
    std::size_t lost = 0, deeper = 0;
    for (const rounding_comparison& c : study.comparisons) {
      md << "| " << c.title << " | " << c.config << " | " << num(c.tolerance) << " | " << c.hits
         << " | " << c.lost << " | " << c.gained << " | " << c.deeper << " | " << c.nearer << " | "
         << c.status << " | " << c.differing << " | " << c.unverified_outward << " | "
         << c.unverified_none << " |\n";
      lost += c.lost;
      deeper += c.deeper;
      differing_configs += c.differing > 0;
      ++configs;
    }
    per_surface +=
        (per_surface.empty() ? "" : "; ") + study.title + strf(" %zu and %zu", lost, deeper);
  }
  md << "\nRounding changes pixels in " << differing_configs << " of " << configs
     << " configurations. First hits lost outright and hits pushed farther than the tolerance "
        "behind the proven first hit, over the "
     << configs_per_surface << " configurations of each surface: " << per_surface << ".\n";
  md << "\nFor each surface, the configuration with the most differing pixels (red: lost or "
        "gained, orange: deeper or nearer, magenta: status only):\n\n| surface | configuration | "
        "pixels that differ |\n|---|---|---|\n";
  for (const rounding_study& study : roundings)
    md << "| " << study.title << " | " << study.image_config << " | "
       << picture(study.title + " rounding differences", study.image) << " |\n";
  md << '\n';
}

void write_doc(const fs::path& path, const run_info& info, const std::vector<case_row>& rows,
               const std::vector<surface_report>& surfaces,
               const std::vector<rounding_study>& roundings) {
  std::ostringstream md;
  md << "*Generated by `bench/stability` (`" << info.command
     << "`); never edit by hand: rerun the command.*\n\n";
  md << "# Where methods fail: a stability study\n\n";
  md << "Interval methods exist because point methods fail: a sign test cannot see two roots "
        "closer than its step, Newton goes where its basin leads, classical bisection needs a "
        "sign change at the ends. Interval methods have failure modes of their own: a root "
        "without a sign change cannot be proven, rounding can hide a zero, overflow and "
        "functions outside their domain make values meaningless. This study puts "
     << rows.size() << " such cases to " << our_methods.size() << " of our methods and "
     << baseline_methods.size()
     << " point methods, then shows every Table 1 surface: what the root search knew at "
        "each pixel, what it cost near a silhouette, and where the point methods go wrong.\n\n";
  write_cases(md, rows);
  write_surfaces(md, info, surfaces);
  write_point_methods(md, surfaces);
  write_roundings(md, info, roundings);

  md << "## Setup\n\n";
  md << "- machine: " << bench::cpu_model() << ", " << std::thread::hardware_concurrency()
     << " hardware threads; " << info.threads << " threads used\n";
  md << "- compiler: " << bench::compiler() << '\n';
  md << "- flags: " << RANGECAST_BUILD_FLAGS << '\n';
  md << "- images " << info.size << " px; the whole run took "
     << bench::format("%.1f", info.seconds) << " s\n";
  std::ofstream file(path);
  file << md.str();
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Where root finders fail: the stability cases for our methods and point "
               "methods, and per-surface status, cost and miss pictures.",
               "stability"};
  std::string out = "docs";
  int size = 160;
  bool smoke = false;
  unsigned threads = 2;
  app.add_option("--out", out, "Directory for stability.md, stability.csv and stability/*.png")
      ->capture_default_str();
  app.add_option("--size", size, "Image side in pixels")
      ->check(CLI::Range(8, 2048))
      ->capture_default_str();
  app.add_flag("--smoke", smoke, "Tiny images (16 px), everything still produced");
  app.add_option("-j,--threads", threads, "Render threads")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (smoke) size = 16;

  const auto start = std::chrono::steady_clock::now();
  bench::print_machine(threads);
  std::string command = "bench/stability";
  for (int k = 1; k < argc; ++k)
    command += std::string(" ") + argv[k];

  try {
    const fs::path dir = fs::path(out) / "stability";
    fs::create_directories(dir);

    const std::vector<case_row> rows = run_cases();
    std::printf("\n%-22s", "case");
    for (const attempt& a : rows.front().attempts)
      std::printf(" %-16s", a.method.c_str());
    std::printf("\n");
    for (const case_row& r : rows) {
      std::printf("%-22s", r.id.c_str());
      for (const attempt& a : r.attempts)
        std::printf(" %-16s", to_string(a.result));
      std::printf("\n");
    }
    std::fflush(stdout);
    write_csv(fs::path(out) / "stability.csv", rows);

    const std::vector<surface_report> reports = picture_surfaces(dir, size, threads);
    const std::vector<rounding_study> roundings = compare_roundings(dir, size, threads);

    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_doc(fs::path(out) / "stability.md", {command, size, threads, seconds}, rows, reports,
              roundings);
    std::printf("wrote %s/stability.md, stability.csv and stability/*.png in %.1f s\n", out.c_str(),
                seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stability: %s\n", e.what());
    return 1;
  }
}

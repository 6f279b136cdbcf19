// rangecast-render: ray casts the paper's Table 1 surfaces (or one of them,
// or an equation of your own) into image files. With no arguments it
// renders all nine at 512x512 into out/, with cost heatmaps and a labelled
// contact sheet.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <rangecast/expression.hpp>
#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "catalog_render.hpp"
#include "equation_render.hpp"
#include "images.hpp"

namespace fs = std::filesystem;
namespace oiio = OIIO;
using namespace rangecast;
using namespace rangecast::images;

namespace {

/// A bad input: reported in one line, exit status 2, nothing written.
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct settings {
  std::string surface = "all";
  std::string size = "512";
  render_options render;
  std::string out_dir = "out";
  bool out_dir_given = false;
  std::string output, depth, heatmap, levels; // single-surface outputs
  bool quiet = false, dry_run = false;
  std::string equation, box, eye, target; // --equation (or --model as @FILE) and its view
  bool model = false;                     // the equation came from --model
  bool custom = false;                    // --equation or --model, not a Table 1 surface
  bool auto_arithmetic = true;            // -a auto: the equation's arithmetic by its tape
  cost_measure heatmap_of = cost_measure::evaluations;
  double fov = examples::default_fov;
  double ortho = 0; ///< --ortho: an orthographic view this tall; 0: the pinhole
};

std::vector<std::string> surface_names() {
  std::vector<std::string> names;
  surfaces::for_each([&](auto s) { names.emplace_back(s.name); });
  return names;
}

/// The contact sheets of --surface all: three surfaces a row.
constexpr int sheet_columns = 3;

/// "512" or "640x480", each side 1..max_image_side.
std::pair<int, int> parse_size(const std::string& text) {
  const auto bad = [&] {
    return usage_error("--size must be N or WxH with positive integers up to " +
                       std::to_string(max_image_side) + ", got '" + text + "'");
  };
  const auto side = [&](const std::string& s) {
    if (s.empty() || s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos)
      throw bad();
    const int v = std::stoi(s);
    if (v < 1 || v > max_image_side) throw bad();
    return v;
  };
  const auto x = text.find('x');
  if (x == std::string::npos) return {side(text), side(text)};
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

/// The most memory a run holds at once, beyond what any run holds, in
/// bytes: the frame, which the render fills in place, and the largest of
/// the images made from it, one at a time, each written and dropped before
/// the next; with --surface all, also its contact sheets, filled as the
/// surfaces are done.
double peak_bytes(const settings& s, bool all) {
  std::size_t image = color_image_bytes;
  if (all || !s.heatmap.empty()) image = std::max(image, cost_image_bytes);
  if (!s.depth.empty()) image = std::max(image, depth_image_bytes);
  if ((all && s.render.beams) || !s.levels.empty()) image = std::max(image, levels_image_bytes);
  double bytes =
      double(s.render.width) * double(s.render.height) * double(frame::bytes_per_pixel + image);
  if (all)
    bytes +=
        (s.render.beams ? 3 : 2) * contact_sheet::bytes(s.render.width, s.render.height,
                                                        int(surface_names().size()), sheet_columns);
  // 5% for what this leaves out: the allocator's and OpenImageIO's own
  // buffers, the render's per-thread tile buffers.
  return 1.05 * bytes;
}

/// Refuses, before any work, a run that would not fit in this machine's
/// memory (peak_bytes).
void check_memory(const settings& s, bool all, double bytes) {
  const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (memory > 0 && bytes > 0.8 * memory) {
    char text[240];
    std::snprintf(text, sizeof text,
                  "--size %dx%d needs about %.1f GiB for the frame and its images%s; this "
                  "machine has %.1f GiB",
                  s.render.width, s.render.height, bytes / double(1 << 30),
                  all ? " and the contact sheets of --surface all" : "", memory / double(1 << 30));
    throw usage_error(text);
  }
}

/// "a,b,...": finite numbers separated by commas (spaces around them are
/// fine); a bad one is named with its 1-based column in text.
std::vector<double> parse_numbers(const char* option, const std::string& text) {
  std::vector<double> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    std::size_t a = begin, b = end;
    while (a < b && text[a] == ' ')
      ++a;
    while (b > a && text[b - 1] == ' ')
      --b;
    if (a < b && text[a] == '+') ++a;
    double v = 0;
    const auto [stop, ec] = std::from_chars(text.data() + a, text.data() + b, v);
    if (a == b || ec != std::errc{} || stop != text.data() + b || !(std::abs(v) <= 1e300))
      throw usage_error(std::string(option) + " '" + text +
                        "': expected a number between -1e300 and 1e300 at column " +
                        std::to_string(a + 1));
    out.push_back(v);
    if (end == text.size()) return out;
    begin = end + 1;
  }
}

/// The column at which the n-th number (from 0) of a comma-separated list
/// starts, or just past the text if there are fewer.
std::size_t column_of_number(const std::string& text, std::size_t n) {
  std::size_t at = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t comma = text.find(',', at);
    if (comma == std::string::npos) return text.size() + 1;
    at = comma + 1;
  }
  return at + 1;
}

std::string numbers_text(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " number" : " numbers");
}

/// --box: lo,hi (the cube [lo, hi]^3) or x0,y0,z0,x1,y1,z1.
box parse_box(const std::string& text) {
  const std::vector<double> v = parse_numbers("--box", text);
  if (v.size() != 2 && v.size() != 6)
    throw usage_error("--box '" + text + "': expected lo,hi or x0,y0,z0,x1,y1,z1, not " +
                      numbers_text(v.size()) + ", at column " +
                      std::to_string(column_of_number(text, std::min<std::size_t>(v.size(), 6))));
  const box b = v.size() == 2 ? box{glm::dvec3(v[0]), glm::dvec3(v[1])}
                              : box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  for (int axis = 0; axis < 3; ++axis) {
    if (b.lo[axis] < b.hi[axis]) continue;
    const char* names[] = {"x", "y", "z"};
    const std::string lo = v.size() == 2 ? "lo" : names[axis] + std::string("0");
    const std::string hi = v.size() == 2 ? "hi" : names[axis] + std::string("1");
    char text_lo[32], text_hi[32];
    std::snprintf(text_lo, sizeof text_lo, "%g", b.lo[axis]);
    std::snprintf(text_hi, sizeof text_hi, "%g", b.hi[axis]);
    throw usage_error(
        "--box '" + text + "': " + lo + " = " + text_lo + " is not below " + hi + " = " + text_hi +
        " at column " +
        std::to_string(column_of_number(text, v.size() == 2 ? 0 : std::size_t(axis))));
  }
  return b;
}

/// --eye, --target: x,y,z.
glm::dvec3 parse_point(const char* option, const std::string& text) {
  const std::vector<double> v = parse_numbers(option, text);
  if (v.size() != 3)
    throw usage_error(std::string(option) + " '" + text + "': expected x,y,z, not " +
                      numbers_text(v.size()) + ", at column " +
                      std::to_string(column_of_number(text, std::min<std::size_t>(v.size(), 3))));
  return {v[0], v[1], v[2]};
}

/// Fails now, before any work, if path cannot be written: a known image
/// extension, and an existing writable directory.
void check_writable(const std::string& path, const char* what) {
  const fs::path p(path);
  if (fs::is_directory(p)) throw usage_error(std::string(what) + " '" + path + "' is a directory");
  auto out = oiio::ImageOutput::create(p.string());
  if (!out)
    throw usage_error(std::string(what) + " '" + path +
                      "': unknown image format; use an extension such as .png, .exr, .tif, .jpg");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw usage_error(std::string(what) + " '" + path + "': directory '" + dir.string() +
                      "' does not exist");
  if (access(dir.c_str(), W_OK) != 0)
    throw usage_error(std::string(what) + " '" + path + "': directory '" + dir.string() +
                      "' is not writable");
}

/// Progress on stderr, one line rewritten in place, only on a terminal.
rangecast::detail::progress_callback progress_for(const std::string& name, bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return {};
  return [name, last = -1](std::size_t done, std::size_t total) mutable {
    // In double, which no count overflows; 100% at the end only (with at most
    // 2^32 tiles, done < total stays below 99.99999998%), and never 0 / 0.
    const int percent = done >= total ? 100 : int(100 * double(done) / double(total));
    if (percent == last) return;
    last = percent;
    std::fprintf(stderr, "\r  %-18s %3d%%%s", name.c_str(), percent,
                 done == total ? "\r\033[K" : "");
    std::fflush(stderr);
  };
}

// The partial file being written, for the signal handler: its path in one
// of two buffers, used in turn, so that the handler, on whichever thread
// the signal lands, reads a path that the main thread is not rewriting.
char partial_paths[2][PATH_MAX];
std::atomic<int> partial_in_flight{-1}; // the buffer of the file being written, or -1
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads it");

/// Removes the partial file in flight, then dies of the signal: its default
/// action, restored on entry (SA_RESETHAND), so that the exit status says
/// which signal it was. Async-signal-safe calls only.
extern "C" void remove_partial_and_die(int sig) {
  const int k = partial_in_flight.load();
  if (k >= 0) unlink(partial_paths[k]);
  raise(sig); // delivered now: SA_NODEFER leaves it unblocked in the handler
}

/// Ctrl-C, kill and a closed terminal remove the partial file in flight. A
/// signal ignored on entry (nohup, a script's background job) stays ignored.
void remove_partial_file_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_partial_and_die;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler != SIG_IGN)
      sigaction(sig, &action, nullptr);
  }
}

/// write_image, with its partial file known to the signal handler.
void write_file(oiio::ImageBuf& buf, const std::string& path, oiio::TypeDesc format) {
  const std::string partial = partial_path(path).string();
  if (partial.size() >= PATH_MAX)
    throw std::runtime_error("cannot write '" + path + "': the path is too long");
  static int next = 0; // the buffer not read last
  const int k = next;
  next = 1 - k;
  std::memcpy(partial_paths[k], partial.c_str(), partial.size() + 1);
  partial_in_flight.store(k); // before the file exists
  struct written {
    ~written() { partial_in_flight.store(-1); }
  } after;
  write_image(buf, path, format);
}

oiio::TypeDesc format_for(const std::string& path) {
  return is_float_format(path) ? oiio::TypeDesc::FLOAT : oiio::TypeDesc::UINT8;
}

/// The image, and the heatmap, depth and levels images if asked for, of one
/// frame: each made, written and dropped before the next (peak_bytes).
void write_outputs(const frame& f, const settings& s) {
  {
    oiio::ImageBuf color = color_image(f, is_float_format(s.output));
    write_file(color, s.output, format_for(s.output));
  }
  if (!s.heatmap.empty()) {
    oiio::ImageBuf cost = cost_image(f, s.heatmap_of);
    write_file(cost, s.heatmap, format_for(s.heatmap));
  }
  if (!s.depth.empty()) {
    oiio::ImageBuf depth = depth_image(f);
    write_file(depth, s.depth, oiio::TypeDesc::FLOAT);
  }
  if (!s.levels.empty()) {
    oiio::ImageBuf levels = levels_image(f);
    write_file(levels, s.levels, format_for(s.levels));
  }
}

/// One line of what a render did.
void print_summary(const std::string& name, const render_options& o, const frame& f) {
  const auto& t = f.totals;
  // A tape's instructions per pixel, where there is a tape.
  char instructions[48] = "";
  if (t.instructions > 0)
    std::snprintf(instructions, sizeof instructions, " %9.0f instr/px",
                  double(t.instructions) / double(t.pixels));
  std::printf("%-18s %-3s %-15s %-8s %4dx%-4d %8.1f ms %7.2f Mrays/s %7.2f evals/px%s  hits %6zu "
              "(%.1f%% verified)\n",
              name.c_str(), to_string(o.arith), to_string(o.method), o.beams ? "beams" : "per-ray",
              f.width, f.height, t.seconds * 1e3, double(t.pixels) / t.seconds / 1e6,
              double(t.inclusion_evaluations()) / double(t.pixels), instructions, t.hits,
              t.hits ? 100.0 * double(t.status_counts[int(pixel_status::verified)]) / double(t.hits)
                     : 0.0);
  std::fflush(stdout);
}

std::string point_text(const glm::dvec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "%g,%g,%g", p.x, p.y, p.z);
  return text;
}

/// --dry-run's one line: what would have been rendered, and its peak_bytes.
int report_dry_run(const settings& s, const std::string& what, double bytes) {
  std::printf("%s at %dx%d: about %.1f MiB at the peak; nothing rendered (--dry-run)\n",
              what.c_str(), s.render.width, s.render.height, bytes / double(1 << 20));
  return 0;
}

/// --equation's expression: the equation given, or with @FILE the model in
/// FILE, Fidget's .vm format if its name ends in .vm, else the equation
/// syntax. A mistake is named with the file, line and column.
expression read_equation(const std::string& equation, bool from_model) {
  if (equation.empty() || equation[0] != '@') {
    try {
      return parse(equation);
    } catch (const parse_error& e) {
      throw usage_error(std::string("--equation: ") + e.what());
    }
  }
  const std::string file = equation.substr(1),
                    what = (from_model ? "--model " + file : "--equation " + equation) + ": ";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw usage_error(what + (fs::exists(file, ec) ? "not a regular file" : "no such file"));
  // One byte over the parsers' 16 MiB is enough for them to refuse the rest.
  std::string text(std::size_t(std::min<std::uintmax_t>(fs::file_size(file, ec), (1 << 24) + 1)),
                   '\0');
  std::ifstream in(file, std::ios::binary);
  if (ec || !in.read(text.data(), std::streamsize(text.size())))
    throw usage_error(what + "cannot read the file");
  try {
    return fs::path(file).extension() == ".vm" ? parse_vm(text) : parse(text);
  } catch (const parse_error& e) {
    throw usage_error(what + e.what());
  }
}

/// --equation: the scene from --box, --eye, --target and --fov (or their
/// defaults), one render, its files and summary; with --dry-run, only the
/// checks. bytes: its peak_bytes.
int run_equation(settings& s, double bytes) {
  const expression h = read_equation(s.equation, s.model);
  if (!(s.fov > 0 && s.fov < 180)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", s.fov);
    throw usage_error(std::string("--fov must be in (0, 180) degrees, got ") + text);
  }
  std::optional<glm::dvec3> eye, target;
  if (!s.eye.empty()) eye = parse_point("--eye", s.eye);
  if (!s.target.empty()) target = parse_point("--target", s.target);
  // Every input checked: now the search, if there is no box.
  const bool searched = s.box.empty();
  const box b = searched ? examples::plausible_box(h) : parse_box(s.box);
  scene view = examples::framing(b, double(s.render.width) / s.render.height, s.fov, eye, target);
  view.view.ortho_height = s.ortho;
  const glm::dvec3 sight = view.view.target - view.view.eye;
  if (!(glm::length(sight) > 0)) throw usage_error("--eye and --target must be different points");
  if (!(glm::length(glm::cross(sight, view.view.up)) > 1e-9 * glm::length(sight)))
    throw usage_error("--eye straight above or below --target: the camera keeps z up, so look "
                      "from a little to the side");
  if (s.dry_run) return report_dry_run(s, "--equation", bytes);

  render_options o = s.render;
  if (s.auto_arithmetic) o.arith = suited_arithmetic(h.as_tape());
  o.progress = progress_for("equation", s.quiet);
  const frame f = examples::render_equation(h, view, o);
  write_outputs(f, s);
  if (!s.quiet) {
    print_summary("equation", o, f);
    std::printf("  box %s,%s%s, eye %s, target %s, %s %g\n", point_text(b.lo).c_str(),
                point_text(b.hi).c_str(), searched ? " (searched; --box sets it)" : "",
                point_text(view.view.eye).c_str(), point_text(view.view.target).c_str(),
                s.ortho > 0 ? "ortho" : "fov", s.ortho > 0 ? s.ortho : s.fov);
  }
  return 0;
}

/// The command line's help after the options: the equation syntax, the
/// defaults chosen, examples.
const char* const help_footer =
    "Equations: x, y, z, numbers (2, .5, 1e-3), pi, e, + - * / and ^ with a constant integer\n"
    "exponent, parentheses, sqr sqrt exp log sin cos abs min max pow(a, n); 4x^2, 2(x + y),\n"
    "(x + 1)(x - 1) and xyz multiply. Statements name shared parts before h, ended by ; or a\n"
    "line break: \"r = x^2 + y^2; max(r + z^2 - 1, 0.25 - r)\"; # starts a comment. Without\n"
    "--box, a search along rays from the origin picks a cube around the sign changes of the\n"
    "equation it finds (out to 100), or takes [-2, 2]^3. Without --eye, the camera looks from\n"
    "the Table 1 views' direction (from +x, -y, +z) at --target (default: the box's centre),\n"
    "just far enough to see the whole box.\n"
    "\n"
    "Examples:\n"
    "  rangecast-render                        all nine surfaces, 512x512, into out/\n"
    "  rangecast-render --list                 the catalog with its equations\n"
    "  rangecast-render -s torus -a ia -o torus.png --heatmap torus-cost.png\n"
    "  rangecast-render -s mitchell -a aa --method hybrid-brent --size 1024 -o m.exr --depth "
    "m-depth.exr\n"
    "  rangecast-render -a aa --no-narrowing --no-beams   the paper's AA' for every surface\n"
    "  rangecast-render --equation \"x^4 + y^4 + z^4 - (x^2 + y^2 + z^2) + 0.3\" -o quartic.png\n"
    "  rangecast-render --equation \"sin(x)cos(y) + sin(y)cos(z) + sin(z)cos(x)\" --box -3,3\n"
    "  rangecast-render --model models/colonnade.vm --box -1,1   a model file\n"
    "\n"
    "The defaults are the fastest configuration that proves its hits: reduced\n"
    "affine arithmetic (interval arithmetic for an equation or model with sin or\n"
    "cos or many min and max: see -a), beams (a tile pass clears empty space for\n"
    "whole tiles of rays, then each pixel's search starts where its tile\n"
    "stopped), pure bisection with the parallelogram narrowing, verification\n"
    "and outward rounding on.";

/// The options as typed, before apply() turns them into settings.
struct command_line {
  std::map<std::string, arithmetic> arithmetics{
      {"ia", arithmetic::ia}, {"aa", arithmetic::aa}, {"raa", arithmetic::raa}};
  std::map<std::string, root_method> methods;
  std::map<std::string, rounding_mode> roundings{{"outward", rounding_mode::outward},
                                                 {"none", rounding_mode::none}};
  std::map<std::string, ray_domain> domains{{"box", ray_domain::box},
                                            {"far", ray_domain::far_plane}};
  bool list = false, no_narrowing = false, no_beams = false, no_shrink = false, no_packets = false;
  std::string arith, method = "pure", rounding = "outward", domain = "box", model;
  std::string heatmap_of = "evaluations";
  double tolerance = 0;
  CLI::Option *surface = nullptr, *equation = nullptr, *model_file = nullptr, *out_dir = nullptr;
  /// --box, --eye, --target, --fov and --ortho: for --equation or --model.
  std::vector<CLI::Option*> view;

  command_line() {
    for (const root_method m : {root_method::pure, root_method::hybrid_bisection,
                                root_method::hybrid_brent, root_method::hybrid_newton})
      methods.emplace(to_string(m), m);
  }
};

/// What is rendered: a Table 1 surface, an equation or a model, and its view.
void add_subject_options(CLI::App& app, settings& s, command_line& c) {
  std::vector<std::string> surface_choices = surface_names();
  surface_choices.push_back("all");
  app.add_flag("--list", c.list,
               "Print the surfaces and their equations (each one an --equation), then exit");
  c.surface = app.add_option("-s,--surface", s.surface, "Surface name, or all")
                  ->check(CLI::IsMember(surface_choices))
                  ->capture_default_str();
  c.equation =
      app.add_option("--equation", s.equation,
                     "Render h(x, y, z) = 0 for this equation (syntax below), or @FILE for the "
                     "model in FILE (Fidget's .vm format if it ends in .vm), instead of a Table "
                     "1 surface")
          ->excludes(c.surface);
  c.model_file =
      app.add_option("--model", c.model,
                     "Render the model in FILE: Fidget's .vm format if its name ends in .vm, "
                     "else the equation syntax (the same as --equation @FILE)")
          ->excludes(c.surface)
          ->excludes(c.equation);
  // --box, --eye, --target, --fov and --ortho go with --equation or --model: checked
  // after parsing, since CLI11's needs() takes one option, not either.
  c.view.push_back(
      app.add_option("--box", s.box,
                     "The box for --equation: lo,hi (the cube [lo, hi]^3) or x0,y0,z0,x1,y1,z1 "
                     "(default below)"));
  c.view.push_back(app.add_option("--eye", s.eye,
                                  "The camera's position for --equation: x,y,z (default below)"));
  c.view.push_back(app.add_option(
      "--target", s.target,
      "The point the camera looks at for --equation: x,y,z (default: the box's centre)"));
  CLI::Option* fov_option =
      app.add_option("--fov", s.fov, "The vertical field of view for --equation, in degrees")
          ->capture_default_str();
  c.view.push_back(fov_option);
  c.view.push_back(
      app.add_option("--ortho", s.ortho,
                     "An orthographic view for --equation, this tall in scene units (the width "
                     "follows the image), instead of the pinhole: parallel rays from the plane "
                     "through the eye")
          ->check(CLI::Validator(
              [](const std::string& text) {
                double height = 0;
                return CLI::detail::lexical_cast(text, height) && height > 0 && height < 1e300
                           ? std::string()
                           : "must be a height > 0 in scene units, got " + text;
              },
              "HEIGHT > 0"))
          ->excludes(fov_option));
}

/// How it is rendered: arithmetic, method, switches, size, tolerance.
void add_search_options(CLI::App& app, settings& s, command_line& c) {
  app.add_option("-a,--arithmetic", c.arith,
                 "ia (interval), aa (affine), raa (reduced affine), or auto: raa, but ia for an "
                 "equation or model with sin or cos or at least " +
                     std::to_string(ia_from_choices) +
                     " min and max, where it is faster (suited_arithmetic in raycast.hpp)")
      ->check(CLI::IsMember({"auto", "ia", "aa", "raa"}))
      ->capture_default_str();
  app.add_option("-m,--method", c.method,
                 "pure (interval bisection), or a hybrid: derivative test, then classical "
                 "bisection, Brent's method or interval Newton")
      ->check(CLI::IsMember(c.methods))
      ->capture_default_str();
  app.add_flag("--no-narrowing", c.no_narrowing,
               "AA without the parallelogram narrowing (the paper's AA')");
  app.add_flag("--no-beams", c.no_beams,
               "No tile pass: every ray searched from its box entry, as in the paper");
  app.add_flag("--no-shrink", c.no_shrink,
               "Equations and models: run the whole tape everywhere, not the tape shrunk to "
               "each tile and piece of a search (the same roots; for comparison)");
  app.add_flag(
      "--no-packets", c.no_packets,
      "One pixel at a time: no rays of a tile row, or normals and shading of hits, computed "
      "together (the same image, bit for bit; for comparison)");
  app.add_option("--size", s.size, "Image size: N or WxH")->capture_default_str();
  app.add_option("-t,--tolerance", c.tolerance,
                 "Root tolerance, relative to the surface's box diagonal")
      ->capture_default_str();
  app.add_option("--rounding", c.rounding,
                 "outward (enclosures hold) or none (the paper's setting)")
      ->check(CLI::IsMember(c.roundings))
      ->capture_default_str();
  app.add_option("--domain", c.domain,
                 "box (the ray inside the surface's box) or far (the paper's [0, T])")
      ->check(CLI::IsMember(c.domains))
      ->capture_default_str();
  app.add_option("-j,--threads", s.render.threads, "Threads (0: one per core)")
      ->capture_default_str();
}

/// What is written: the files, the directory, the messages.
void add_output_options(CLI::App& app, settings& s, command_line& c) {
  app.add_option("-o,--output", s.output, "Image file for one surface (format from the extension)");
  app.add_option("--depth", s.depth, "Depth image for one surface (float, e.g. .exr)");
  auto* heatmap_option = app.add_option(
      "--heatmap", s.heatmap,
      "Cost heatmap for one surface (inclusion evaluations per pixel, or see --heatmap-of)");
  app.add_option("--heatmap-of", c.heatmap_of,
                 "What --heatmap shows: evaluations (inclusions per pixel) or instructions (an "
                 "equation's or model's tape instructions per pixel)")
      ->check(CLI::IsMember({"evaluations", "instructions"}))
      ->needs(heatmap_option)
      ->capture_default_str();
  app.add_option("--levels", s.levels,
                 "Beam picture for one surface: the tile level each pixel's search started from");
  c.out_dir = app.add_option("--out-dir", s.out_dir, "Directory for --surface all")
                  ->capture_default_str()
                  ->excludes(c.equation)
                  ->excludes(c.model_file);
  app.add_flag("-q,--quiet", s.quiet, "No progress, no summary lines");
  app.add_flag("--dry-run", s.dry_run,
               "Check the inputs and print the memory the run would need at its peak, then exit "
               "without rendering or writing anything");
}

/// The options given turned into settings, their combinations checked:
/// throws usage_error for a bad one. `all`: every surface into --out-dir.
bool apply(const command_line& c, settings& s) {
  s.out_dir_given = c.out_dir->count() > 0;
  s.auto_arithmetic = c.arith == "auto";
  s.render.arith = s.auto_arithmetic ? arithmetic::raa : c.arithmetics.at(c.arith);
  s.render.method = c.methods.at(c.method);
  s.render.rounding = c.roundings.at(c.rounding);
  s.render.domain = c.domains.at(c.domain);
  s.render.narrowing = !c.no_narrowing;
  s.render.beams = !c.no_beams;
  s.render.shrink_tapes = !c.no_shrink;
  s.render.packets = !c.no_packets;
  std::tie(s.render.width, s.render.height) = parse_size(s.size);
  if (!(c.tolerance > 0 && c.tolerance < 1))
    throw usage_error("--tolerance must be in (0, 1), relative to the box diagonal, got " +
                      std::to_string(c.tolerance));
  s.render.tolerance = c.tolerance;

  if (c.heatmap_of == "instructions") s.heatmap_of = cost_measure::instructions;
  if (c.model_file->count() > 0) {
    s.equation = "@" + c.model;
    s.model = true;
  }
  s.custom = c.equation->count() > 0 || c.model_file->count() > 0;
  const bool custom = s.custom;
  for (const CLI::Option* o : c.view)
    if (o->count() > 0 && !custom)
      throw usage_error(o->get_name() + " needs --equation or --model");
  if (custom && s.output.empty()) s.output = "equation.png";
  if (s.heatmap_of == cost_measure::instructions && !custom)
    throw usage_error("--heatmap-of instructions needs --equation or --model: the Table 1 "
                      "surfaces are compiled, with no tape to count");
  const bool all = s.surface == "all" && !custom;
  if (all && !(s.output.empty() && s.depth.empty() && s.heatmap.empty() && s.levels.empty()))
    throw usage_error(
        "--output, --depth, --heatmap and --levels name files for one surface; with --surface "
        "all use --out-dir");
  // Refused rather than honoured: a directory that applied to -o as well
  // would move files the user named.
  if (!all && s.out_dir_given)
    throw usage_error("--out-dir is for --surface all; name the files of one surface with "
                      "--output, --depth, --heatmap and --levels");
  if (!all) {
    if (s.output.empty()) s.output = s.surface + ".png";
    check_writable(s.output, "--output");
    if (!s.depth.empty()) check_writable(s.depth, "--depth");
    if (!s.heatmap.empty()) check_writable(s.heatmap, "--heatmap");
    if (!s.levels.empty()) check_writable(s.levels, "--levels");
    if (!s.levels.empty() && !s.render.beams)
      throw usage_error("--levels pictures the tile pass, which --no-beams turns off");
    const auto same = [](const std::string& a, const std::string& b) {
      const auto normal = [](const std::string& p) {
        return fs::weakly_canonical(fs::absolute(p)).lexically_normal();
      };
      return !a.empty() && !b.empty() && normal(a) == normal(b);
    };
    const std::string files[] = {s.output, s.depth, s.heatmap, s.levels};
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = a + 1; b < 4; ++b)
        if (same(files[a], files[b]))
          throw usage_error("--output, --depth, --heatmap and --levels must name different files");
  }
  return all;
}

/// --out-dir for --surface all: made (unless a dry run), checked writable.
void prepare_out_dir(const settings& s) {
  // The default directory is made for the run; a dry run only looks.
  const bool made_later = s.dry_run && !s.out_dir_given && !fs::exists(s.out_dir);
  if (!s.out_dir_given && !s.dry_run) fs::create_directories(s.out_dir);
  if (!made_later && !fs::is_directory(s.out_dir))
    throw usage_error("--out-dir '" + s.out_dir + "' does not exist");
  if (!made_later && access(s.out_dir.c_str(), W_OK) != 0)
    throw usage_error("--out-dir '" + s.out_dir + "' is not writable");
}

/// The Table 1 surfaces: one into its files, or all into --out-dir with
/// their contact sheets.
int run_catalog(const settings& s, bool all) {
  const int tiles = int(surface_names().size());
  std::optional<contact_sheet> sheet, costs, levels;
  if (all) {
    sheet.emplace(s.render.width, s.render.height, tiles, sheet_columns);
    costs.emplace(s.render.width, s.render.height, tiles, sheet_columns);
    if (s.render.beams) levels.emplace(s.render.width, s.render.height, tiles, sheet_columns);
  }
  int k = 0;
  surfaces::for_each([&](auto surface) {
    const std::string name(surface.name);
    if (!all && name != s.surface) return;
    render_options o = s.render;
    o.progress = progress_for(name, s.quiet);
    const frame f = examples::render_catalog(name, o);

    if (all) {
      const auto path = [&](const char* suffix) {
        return (fs::path(s.out_dir) / (name + suffix)).string();
      };
      const std::string title(surface.title);
      // One image at a time, each into its contact sheet once written (peak_bytes).
      {
        oiio::ImageBuf color = color_image(f, false);
        write_file(color, path(".png"), oiio::TypeDesc::UINT8);
        sheet->place(k, title, color);
      }
      {
        oiio::ImageBuf cost = cost_image(f);
        write_file(cost, path("-cost.png"), oiio::TypeDesc::UINT8);
        costs->place(k, title, cost);
      }
      if (levels) {
        oiio::ImageBuf picture = levels_image(f);
        write_file(picture, path("-levels.png"), oiio::TypeDesc::UINT8);
        levels->place(k, title, picture);
      }
      ++k;
    } else {
      write_outputs(f, s);
    }
    if (!s.quiet) print_summary(name, o, f);
  });

  if (all) {
    write_file(sheet->image(), (fs::path(s.out_dir) / "contact-sheet.png").string(),
               oiio::TypeDesc::UINT8);
    write_file(costs->image(), (fs::path(s.out_dir) / "contact-sheet-cost.png").string(),
               oiio::TypeDesc::UINT8);
    if (levels)
      write_file(levels->image(), (fs::path(s.out_dir) / "contact-sheet-levels.png").string(),
                 oiio::TypeDesc::UINT8);
    if (!s.quiet)
      std::printf("wrote %d images, heatmaps and contact sheets to %s/\n", k, s.out_dir.c_str());
  }
  return 0;
}

int run(int argc, char** argv) {
  settings s;
  command_line c;
  c.arith = "auto";
  c.tolerance = s.render.tolerance;
  CLI::App app{"Ray casts implicit surfaces h(x,y,z) = 0 with interval and affine arithmetic\n"
               "(the surfaces of de Cusatis, de Figueiredo and Gattass, Table 1).",
               "rangecast-render"};
  app.footer(help_footer);
  add_subject_options(app, s, c);
  add_search_options(app, s, c);
  add_output_options(app, s, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rangecast-render: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  if (c.list) {
    surfaces::for_each([](auto surface) {
      std::printf("%-18s %-14s %s\n", std::string(surface.name).c_str(),
                  std::string(surface.title).c_str(), std::string(surface.equation).c_str());
    });
    return 0;
  }
  const bool all = apply(c, s);
  const double bytes = peak_bytes(s, all);
  check_memory(s, all, bytes);
  if (all) prepare_out_dir(s);
  remove_partial_file_on_signals();
  if (s.custom) return run_equation(s, bytes);
  if (s.dry_run) return report_dry_run(s, all ? "--surface all" : "--surface " + s.surface, bytes);
  return run_catalog(s, all);
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const usage_error& e) {
    std::cerr << "rangecast-render: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rangecast-render: error: " << e.what() << '\n';
    return 1;
  }
}

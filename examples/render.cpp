// rangecast-render: ray casts the paper's Table 1 surfaces (or one of them)
// into image files. With no arguments it renders all nine at 512x512 into
// out/, with cost heatmaps and a labelled contact sheet.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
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

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include "catalog_render.hpp"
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
  bool quiet = false;
};

std::vector<std::string> surface_names() {
  std::vector<std::string> names;
  surfaces::for_each([&](auto s) { names.emplace_back(s.name); });
  return names;
}

/// The largest side render() accepts.
constexpr int max_side = 1 << 20;

/// "512" or "640x480", each side 1..max_side.
std::pair<int, int> parse_size(const std::string& text) {
  const auto bad = [&] {
    return usage_error("--size must be N or WxH with positive integers up to " +
                       std::to_string(max_side) + ", got '" + text + "'");
  };
  const auto side = [&](const std::string& s) {
    if (s.empty() || s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos)
      throw bad();
    const int v = std::stoi(s);
    if (v < 1 || v > max_side) throw bad();
    return v;
  };
  const auto x = text.find('x');
  if (x == std::string::npos) return {side(text), side(text)};
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

/// Refuses, before any work, a size whose frame and images would not fit in
/// this machine's memory: the frame's buffers, and the colour, cost and
/// depth images made from it (about 3 x 4 floats a pixel, with one spare
/// conversion buffer).
void check_memory(int width, int height) {
  const double pixels = double(width) * double(height);
  const double bytes = pixels * double(frame::bytes_per_pixel + 4 * 3 * sizeof(float));
  const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (memory > 0 && bytes > 0.8 * memory) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "--size %dx%d needs about %.1f GiB for the frame and its images; this machine "
                  "has %.1f GiB",
                  width, height, bytes / double(1 << 30), memory / double(1 << 30));
    throw usage_error(text);
  }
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
std::function<void(int, int)> progress_for(const std::string& name, bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return {};
  return [name, last = -1](int done, int total) mutable {
    const int percent = 100 * done / total;
    if (percent == last) return;
    last = percent;
    std::fprintf(stderr, "\r  %-18s %3d%%%s", name.c_str(), percent,
                 done == total ? "\r\033[K" : "");
    std::fflush(stderr);
  };
}

int run(int argc, char** argv) {
  settings s;
  const auto names = surface_names();
  std::vector<std::string> surface_choices = names;
  surface_choices.push_back("all");
  const std::map<std::string, arithmetic> arithmetics{
      {"ia", arithmetic::ia}, {"aa", arithmetic::aa}, {"raa", arithmetic::raa}};
  std::map<std::string, root_method> methods;
  for (const root_method m : {root_method::pure, root_method::hybrid_bisection,
                              root_method::hybrid_brent, root_method::hybrid_newton})
    methods.emplace(to_string(m), m);
  const std::map<std::string, rounding_mode> roundings{{"outward", rounding_mode::outward},
                                                       {"none", rounding_mode::none}};
  const std::map<std::string, ray_domain> domains{{"box", ray_domain::box},
                                                  {"far", ray_domain::far_plane}};

  CLI::App app{"Ray casts implicit surfaces h(x,y,z) = 0 with interval and affine arithmetic\n"
               "(the surfaces of de Cusatis, de Figueiredo and Gattass, Table 1).",
               "rangecast-render"};
  app.footer(
      "Examples:\n"
      "  rangecast-render                        all nine surfaces, 512x512, into out/\n"
      "  rangecast-render --list                 the catalog with its equations\n"
      "  rangecast-render -s torus -a ia -o torus.png --heatmap torus-cost.png\n"
      "  rangecast-render -s mitchell -a aa --method hybrid-brent --size 1024 -o m.exr --depth "
      "m-depth.exr\n"
      "  rangecast-render -a aa --no-narrowing --no-beams   the paper's AA' for every surface\n"
      "\n"
      "The defaults are the fastest configuration that proves its hits: reduced\n"
      "affine arithmetic, beams (a tile pass clears empty space for whole tiles of\n"
      "rays, then each pixel's search starts where its tile stopped), pure\n"
      "bisection with the parallelogram narrowing, verification and outward\n"
      "rounding on.");
  bool list = false, no_narrowing = false, no_beams = false;
  std::string arith = to_string(s.render.arith), method = "pure", rounding = "outward",
              domain = "box";
  double tolerance = s.render.tolerance;
  app.add_flag("--list", list, "Print the surfaces and their equations, then exit");
  app.add_option("-s,--surface", s.surface, "Surface name, or all")
      ->check(CLI::IsMember(surface_choices))
      ->capture_default_str();
  app.add_option("-a,--arithmetic", arith, "ia (interval), aa (affine), raa (reduced affine)")
      ->check(CLI::IsMember(arithmetics))
      ->capture_default_str();
  app.add_option("-m,--method", method,
                 "pure (interval bisection), or a hybrid: derivative test, then classical "
                 "bisection, Brent's method or interval Newton")
      ->check(CLI::IsMember(methods))
      ->capture_default_str();
  app.add_flag("--no-narrowing", no_narrowing,
               "AA without the parallelogram narrowing (the paper's AA')");
  app.add_flag("--no-beams", no_beams,
               "No tile pass: every ray searched from its box entry, as in the paper");
  app.add_option("--size", s.size, "Image size: N or WxH")->capture_default_str();
  app.add_option("-t,--tolerance", tolerance,
                 "Root tolerance, relative to the surface's box diagonal")
      ->capture_default_str();
  app.add_option("--rounding", rounding, "outward (enclosures hold) or none (the paper's setting)")
      ->check(CLI::IsMember(roundings))
      ->capture_default_str();
  app.add_option("--domain", domain,
                 "box (the ray inside the surface's box) or far (the paper's [0, T])")
      ->check(CLI::IsMember(domains))
      ->capture_default_str();
  app.add_option("-j,--threads", s.render.threads, "Threads (0: one per core)")
      ->capture_default_str();
  app.add_option("-o,--output", s.output, "Image file for one surface (format from the extension)");
  app.add_option("--depth", s.depth, "Depth image for one surface (float, e.g. .exr)");
  app.add_option("--heatmap", s.heatmap,
                 "Cost heatmap for one surface (inclusion evaluations per pixel)");
  app.add_option("--levels", s.levels,
                 "Beam picture for one surface: the tile level each pixel's search started from");
  auto* dir_option =
      app.add_option("--out-dir", s.out_dir, "Directory for --surface all")->capture_default_str();
  app.add_flag("-q,--quiet", s.quiet, "No progress, no summary lines");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rangecast-render: error: " << e.what() << " (see --help)\n";
    return 2;
  }

  if (list) {
    surfaces::for_each([](auto surface) {
      std::printf("%-18s %-14s %s\n", std::string(surface.name).c_str(),
                  std::string(surface.title).c_str(), std::string(surface.equation).c_str());
    });
    return 0;
  }

  s.out_dir_given = dir_option->count() > 0;
  s.render.arith = arithmetics.at(arith);
  s.render.method = methods.at(method);
  s.render.rounding = roundings.at(rounding);
  s.render.domain = domains.at(domain);
  s.render.narrowing = !no_narrowing;
  s.render.beams = !no_beams;
  std::tie(s.render.width, s.render.height) = parse_size(s.size);
  check_memory(s.render.width, s.render.height);
  if (!(tolerance > 0 && tolerance < 1))
    throw usage_error("--tolerance must be in (0, 1), relative to the box diagonal, got " +
                      std::to_string(tolerance));
  s.render.tolerance = tolerance;

  const bool all = s.surface == "all";
  if (all && !(s.output.empty() && s.depth.empty() && s.heatmap.empty() && s.levels.empty()))
    throw usage_error(
        "--output, --depth, --heatmap and --levels name files for one surface; with --surface "
        "all use --out-dir");
  if (all) {
    if (!s.out_dir_given) fs::create_directories(s.out_dir);
    if (!fs::is_directory(s.out_dir))
      throw usage_error("--out-dir '" + s.out_dir + "' does not exist");
    if (access(s.out_dir.c_str(), W_OK) != 0)
      throw usage_error("--out-dir '" + s.out_dir + "' is not writable");
  } else {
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

  std::vector<std::pair<std::string, oiio::ImageBuf>> tiles, cost_tiles, level_tiles;
  surfaces::for_each([&](auto surface) {
    const std::string name(surface.name);
    if (!all && name != s.surface) return;
    render_options o = s.render;
    o.progress = progress_for(name, s.quiet);
    const frame f = examples::render_catalog(name, o);

    const std::string image = all ? (fs::path(s.out_dir) / (name + ".png")).string() : s.output;
    oiio::ImageBuf color = color_image(f, is_float_format(image));
    write_image(color, image,
                is_float_format(image) ? oiio::TypeDesc::FLOAT : oiio::TypeDesc::UINT8);
    oiio::ImageBuf cost = cost_image(f);
    if (all || !s.heatmap.empty()) {
      const std::string path =
          all ? (fs::path(s.out_dir) / (name + "-cost.png")).string() : s.heatmap;
      write_image(cost, path,
                  is_float_format(path) ? oiio::TypeDesc::FLOAT : oiio::TypeDesc::UINT8);
    }
    if (!s.depth.empty()) {
      oiio::ImageBuf depth = depth_image(f);
      write_image(depth, s.depth, oiio::TypeDesc::FLOAT);
    }
    if (o.beams && (all || !s.levels.empty())) {
      oiio::ImageBuf levels = levels_image(f);
      const std::string path =
          all ? (fs::path(s.out_dir) / (name + "-levels.png")).string() : s.levels;
      write_image(levels, path,
                  is_float_format(path) ? oiio::TypeDesc::FLOAT : oiio::TypeDesc::UINT8);
      if (all) level_tiles.emplace_back(std::string(surface.title), levels);
    }
    if (all) {
      tiles.emplace_back(std::string(surface.title),
                         is_float_format(image) ? color_image(f, false) : color);
      cost_tiles.emplace_back(std::string(surface.title), cost);
    }

    if (!s.quiet) {
      const auto& t = f.totals;
      std::printf(
          "%-18s %-3s %-15s %-8s %4dx%-4d %8.1f ms %7.2f Mrays/s %7.2f evals/px  hits %6zu "
          "(%.1f%% verified)\n",
          name.c_str(), to_string(o.arith), to_string(o.method), o.beams ? "beams" : "per-ray",
          f.width, f.height, t.seconds * 1e3, double(t.pixels) / t.seconds / 1e6,
          double(t.inclusion_evaluations()) / double(t.pixels), t.hits,
          t.hits ? 100.0 * double(t.status_counts[int(pixel_status::verified)]) / double(t.hits)
                 : 0.0);
      std::fflush(stdout);
    }
  });

  if (all) {
    oiio::ImageBuf sheet = contact_sheet(tiles, 3), costs = contact_sheet(cost_tiles, 3);
    write_image(sheet, (fs::path(s.out_dir) / "contact-sheet.png").string(), oiio::TypeDesc::UINT8);
    write_image(costs, (fs::path(s.out_dir) / "contact-sheet-cost.png").string(),
                oiio::TypeDesc::UINT8);
    if (!level_tiles.empty()) {
      oiio::ImageBuf levels = contact_sheet(level_tiles, 3);
      write_image(levels, (fs::path(s.out_dir) / "contact-sheet-levels.png").string(),
                  oiio::TypeDesc::UINT8);
    }
    if (!s.quiet)
      std::printf("wrote %zu images, heatmaps and contact sheets to %s/\n", tiles.size(),
                  s.out_dir.c_str());
  }
  return 0;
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

// bench/stability/pictures.cpp: see pictures.hpp. Renders with IA pure and
// AA pure only (render_as), so two ray casters per surface are compiled.
#include "pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <OpenImageIO/imagebufalgo.h>

#include <rangecast/detail/parallel.hpp>
#include <rangecast/surfaces.hpp>

#include "images.hpp"
#include "marks.hpp"

namespace stability {

namespace {

/// The side x side window holding the most silhouette pixels: hits with a
/// miss among their four neighbours, or misses with a hit.
window silhouette_window(const frame& f, int side) {
  const int w = f.width, h = f.height;
  const auto hit = [&](int i, int j) {
    return f.status[std::size_t(j) * std::size_t(w) + std::size_t(i)] != pixel_status::miss;
  };
  // A summed-area table of silhouette pixels makes every window's count O(1).
  std::vector<int> sum(std::size_t(w + 1) * std::size_t(h + 1), 0);
  const auto at = [&](int i, int j) -> int& { return sum[std::size_t(j) * (w + 1) + i]; };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      bool edge = false;
      const int neighbours[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& [x, y] : neighbours)
        if (x >= 0 && x < w && y >= 0 && y < h && hit(x, y) != hit(i, j)) edge = true;
      at(i + 1, j + 1) = int(edge) + at(i, j + 1) + at(i + 1, j) - at(i, j);
    }
  window best{(w - side) / 2, (h - side) / 2, side};
  int most = -1;
  for (int y = 0; y + side <= h; ++y)
    for (int x = 0; x + side <= w; ++x) {
      const int n = at(x + side, y + side) - at(x, y + side) - at(x + side, y) + at(x, y);
      if (n > most) most = n, best = {x, y, side};
    }
  return best;
}

/// The scene seen through a window of its size x size image: the same eye,
/// aimed at the window's centre, with the field of view narrowed to it.
scene zoomed(const scene& s, int size, const window& win) {
  const image_plane plane(s.view, size, size);
  const double cx = win.x + win.side / 2.0, cy = win.y + win.side / 2.0;
  const double u = (2 * cx / size - 1) * plane.half, v = (1 - 2 * cy / size) * plane.half;
  scene z = s;
  z.view.target = s.view.eye + glm::normalize(plane.forward + u * plane.right + v * plane.up);
  z.view.fov_degrees = 2 * glm::degrees(std::atan(plane.half * win.side / size));
  return z;
}

/// A point method's pixel, against our verified first hit; the values are
/// its mark (no_reference is drawn unmarked).
enum class verdict : std::uint8_t { agree, missed, later, false_hit, no_reference };

/// size x size on `threads` threads, the defaults otherwise.
render_options options(int size, unsigned threads) {
  render_options o;
  o.width = o.height = size;
  o.threads = threads;
  return o;
}

double mean_cost(const frame& f) {
  double total = 0;
  for (const float c : f.cost)
    total += c;
  return total / double(f.cost.size());
}

template <class S>
surface_report picture_surface(const S& surface, const std::filesystem::path& dir, int size,
                               unsigned threads) {
  namespace images = rangecast::images;
  surface_report rep;
  rep.name = surface.name;
  rep.title = surface.title;
  const scene view = surface.view();
  const config &ia_config = our_methods[ia_pure], &aa_config = our_methods[aa_pure];
  const frame base = render_as<rounding::outward>(aa_config, surface, view, options(size, threads));
  rep.totals = base.totals;

  // The render with the zoom window outlined, and the status picture.
  rep.win = silhouette_window(base, std::max(4, size / 4));
  OIIO::ImageBuf color = images::color_image(base, false);
  const float outline[3] = {0.1f, 0.35f, 1.0f};
  OIIO::ImageBufAlgo::render_box(color, rep.win.x, rep.win.y, rep.win.x + rep.win.side - 1,
                                 rep.win.y + rep.win.side - 1, outline);
  write_png(color, dir / (rep.name + "-render.png"));
  OIIO::ImageBuf status = images::status_image(base);
  write_png(status, dir / (rep.name + "-status.png"));

  // Cost near the silhouette, IA and AA on one scale.
  const scene zoom = zoomed(view, size, rep.win);
  const frame ia = render_as<rounding::outward>(ia_config, surface, zoom, options(size, threads));
  const frame aa = render_as<rounding::outward>(aa_config, surface, zoom, options(size, threads));
  rep.cost_scale = std::max(*std::max_element(ia.cost.begin(), ia.cost.end()),
                            *std::max_element(aa.cost.begin(), aa.cost.end()));
  rep.ia_mean = mean_cost(ia);
  rep.aa_mean = mean_cost(aa);
  OIIO::ImageBuf ia_cost = images::cost_image(ia, rep.cost_scale);
  OIIO::ImageBuf aa_cost = images::cost_image(aa, rep.cost_scale);
  write_png(ia_cost, dir / (rep.name + "-cost-ia.png"));
  write_png(aa_cost, dir / (rep.name + "-cost-aa.png"));
  OIIO::ImageBuf zoomed_color = images::color_image(aa, false);
  write_png(zoomed_color, dir / (rep.name + "-zoom.png"));

  // Every point method on every pixel's box span, against our verified hits.
  const double tolerance = render_options{}.tolerance * view.bounds.diagonal();
  const image_plane plane(view.view, size, size);
  const std::size_t n = base.status.size();
  std::vector<std::vector<std::uint8_t>> verdicts(baseline_methods.size(),
                                                  std::vector<std::uint8_t>(n));
  rangecast::detail::parallel_for(std::size_t(size), threads, [&](std::size_t row, unsigned) {
    const int j = int(row);
    for (int i = 0; i < size; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(size) + std::size_t(i);
      const pixel_status ours = base.status[k];
      const glm::dvec3 d = plane.direction(i, j);
      const auto span = clip(view.bounds, view.view.eye, d);
      const along_ray<S> f{surface, view.view.eye, d};
      for (std::size_t m = 0; m < baseline_methods.size(); ++m) {
        std::optional<double> t;
        if (span) {
          const auto r = run_baseline(baseline_methods[m], f, span->first, span->second, tolerance);
          if (r.end == bench::baselines::ending::root) t = r.t;
        }
        verdict v = verdict::agree;
        if (ours == pixel_status::verified) {
          const double reference = base.depth[k];
          const double close = 2 * tolerance;
          if (!t)
            v = verdict::missed;
          else if (*t > reference + close)
            v = verdict::later;
          else if (*t < reference - close)
            v = verdict::false_hit;
        } else if (ours == pixel_status::miss) {
          if (t) v = verdict::false_hit;
        } else {
          v = verdict::no_reference;
        }
        verdicts[m][k] = std::uint8_t(v);
      }
    }
  });
  rep.reference = base.totals.status_counts[int(pixel_status::verified)];
  for (std::size_t m = 0; m < baseline_methods.size(); ++m) {
    for (std::uint8_t& v : verdicts[m]) {
      rep.baselines[m].missed += v == std::uint8_t(verdict::missed);
      rep.baselines[m].later += v == std::uint8_t(verdict::later);
      rep.baselines[m].false_hits += v == std::uint8_t(verdict::false_hit);
      if (v == std::uint8_t(verdict::no_reference)) v = std::uint8_t(verdict::agree);
    }
    OIIO::ImageBuf mask = marked(base, verdicts[m]);
    write_png(mask, dir / (rep.name + "-" + baseline_methods[m].slug + ".png"));
  }
  return rep;
}

} // namespace

std::vector<surface_report> picture_surfaces(const std::filesystem::path& dir, int size,
                                             unsigned threads) {
  std::vector<surface_report> reports;
  surfaces::for_each([&](const auto& surface) {
    reports.push_back(picture_surface(surface, dir, size, threads));
    std::printf("pictures: %s\n", reports.back().title.c_str());
    std::fflush(stdout);
  });
  return reports;
}

} // namespace stability

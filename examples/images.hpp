// examples/images.hpp: a rendered frame as image files (OpenImageIO), shared
// by rangecast-render and the benchmarks that draw pictures.
#pragma once

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <rangecast/raycast.hpp>

namespace rangecast::images {

namespace oiio = OIIO;
namespace fs = std::filesystem;

/// The hidden name write_image writes path's image under before renaming it
/// into place: ".NAME.partial.EXT" in the same directory.
inline fs::path partial_path(const fs::path& path) {
  return path.parent_path() / ("." + path.stem().string() + ".partial" + path.extension().string());
}

/// Writes buf to path through partial_path(path) and a rename, so an
/// interrupted run never leaves half an image.
inline void write_image(oiio::ImageBuf& buf, const std::string& path, oiio::TypeDesc format) {
  const fs::path p(path);
  const fs::path tmp = partial_path(p);
  if (!buf.write(tmp.string(), format)) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write '" + path + "': " + buf.geterror());
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot write '" + path + "': " + ec.message());
  }
}

inline bool is_float_format(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  // std::tolower is undefined for negative chars: go through unsigned char.
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".exr" || ext == ".hdr";
}

inline float to_srgb(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
}

/// The Rec. 709 luminance of a linear colour.
inline float luma(const glm::vec3& linear) {
  return glm::dot(linear, glm::vec3(0.2126f, 0.7152f, 0.0722f));
}

// The bytes a pixel each image function below holds at its peak (the image
// and the arrays it is made from), for estimates before a render. Writing
// one holds less than color_image_bytes: the image, and for an 8-bit file
// its 8-bit copy.
inline constexpr std::size_t color_image_bytes = 2 * 3 * sizeof(float);
inline constexpr std::size_t cost_image_bytes = (1 + 1 + 3) * sizeof(float);
inline constexpr std::size_t levels_image_bytes = (1 + 1 + 3 + 3 + 3) * sizeof(float);
inline constexpr std::size_t depth_image_bytes = sizeof(float);

/// The colour image: linear floats for EXR, sRGB for 8-bit formats.
inline oiio::ImageBuf color_image(const frame& f, bool linear) {
  oiio::ImageBuf buf(oiio::ImageSpec(f.width, f.height, 3, oiio::TypeDesc::FLOAT));
  std::vector<float> pixels(f.color.size() * 3);
  for (std::size_t k = 0; k < f.color.size(); ++k)
    for (int c = 0; c < 3; ++c)
      pixels[3 * k + c] = linear ? f.color[k][c] : to_srgb(f.color[k][c]);
  buf.set_pixels(buf.roi(), oiio::TypeDesc::FLOAT, pixels.data());
  return buf;
}

/// What a heatmap shows per pixel: inclusion evaluations, or (a surface
/// with a tape) the tape instructions they ran.
enum class cost_measure { evaluations, instructions };

inline const std::vector<float>& cost_of(const frame& f, cost_measure m) {
  return m == cost_measure::instructions ? f.instructions : f.cost;
}

/// A cost per pixel on a log scale from 0 to most (higher costs saturate),
/// through the inferno map: one scale for several frames.
inline oiio::ImageBuf cost_image(const frame& f, double most,
                                 cost_measure m = cost_measure::evaluations) {
  const std::vector<float>& cost = cost_of(f, m);
  most = std::max(1.0, most);
  oiio::ImageBuf gray(oiio::ImageSpec(f.width, f.height, 1, oiio::TypeDesc::FLOAT));
  std::vector<float> v(cost.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = float(std::min(1.0, std::log1p(double(cost[k])) / std::log1p(most)));
  gray.set_pixels(gray.roi(), oiio::TypeDesc::FLOAT, v.data());
  return oiio::ImageBufAlgo::color_map(gray, 0, "inferno");
}

/// A cost per pixel on a log scale, through the inferno map.
inline oiio::ImageBuf cost_image(const frame& f, cost_measure m = cost_measure::evaluations) {
  const std::vector<float>& cost = cost_of(f, m);
  return cost_image(f, *std::max_element(cost.begin(), cost.end()), m);
}

/// The colour status_image gives a pixel status, in sRGB: a miss is the
/// background, a proven hit green, a hit at tolerance amber, at resolution
/// purple, a spent budget red.
inline glm::vec3 status_color(pixel_status s) noexcept {
  switch (s) {
  case pixel_status::miss:
    return {0.93f, 0.93f, 0.93f};
  case pixel_status::verified:
    return {0.30f, 0.72f, 0.32f};
  case pixel_status::tolerance:
    return {1.00f, 0.70f, 0.05f};
  case pixel_status::resolution:
    return {0.58f, 0.25f, 0.80f};
  case pixel_status::budget:
    return {0.90f, 0.10f, 0.10f};
  }
  return {0, 0, 0};
}

/// Hits whose normal fell back because the gradient vanished, in sRGB.
inline constexpr glm::vec3 singular_color{0.10f, 0.35f, 1.00f};

/// What the root search knew at each pixel (status_color), shaded by the
/// render's brightness so the shape stays readable. Singular normals are
/// blue, and their neighbours half blue, so that a single pixel still shows.
inline oiio::ImageBuf status_image(const frame& f) {
  const int w = f.width, h = f.height;
  std::vector<float> pixels(std::size_t(w) * std::size_t(h) * 3);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(w) + std::size_t(i);
      glm::vec3 c = status_color(f.status[k]);
      if (f.status[k] != pixel_status::miss) {
        c *= 0.55f + 0.45f * to_srgb(luma(f.color[k]));
      }
      bool near_singular = false;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int x = i + di, y = j + dj;
          if (x >= 0 && x < w && y >= 0 && y < h &&
              f.singular[std::size_t(y) * std::size_t(w) + std::size_t(x)])
            near_singular = true;
        }
      if (f.singular[k])
        c = singular_color;
      else if (near_singular)
        c = 0.5f * (c + singular_color);
      for (int ch = 0; ch < 3; ++ch)
        pixels[3 * k + ch] = c[ch];
    }
  oiio::ImageBuf buf(oiio::ImageSpec(w, h, 3, oiio::TypeDesc::FLOAT));
  buf.set_pixels(buf.roi(), oiio::TypeDesc::FLOAT, pixels.data());
  return buf;
}

/// Where the tile pass handed each pixel over: the level of the tile whose
/// front the pixel's own search started from (light: the top tile, dark:
/// the smallest), over the render in grey; black where no tile worked (the
/// ray misses the box, or a render without beams).
inline oiio::ImageBuf levels_image(const frame& f) {
  const int deepest = std::max<int>(1, *std::max_element(f.beam_level.begin(), f.beam_level.end()));
  std::vector<float> v(f.beam_level.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = f.beam_level[k] == 0 ? 0.0f : 1.0f - float(f.beam_level[k] - 1) / float(deepest);
  oiio::ImageBuf gray(oiio::ImageSpec(f.width, f.height, 1, oiio::TypeDesc::FLOAT));
  gray.set_pixels(gray.roi(), oiio::TypeDesc::FLOAT, v.data());
  oiio::ImageBuf mapped = oiio::ImageBufAlgo::color_map(gray, 0, "viridis");
  std::vector<float> pixels(v.size() * 3);
  mapped.get_pixels(mapped.roi(), oiio::TypeDesc::FLOAT, pixels.data());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const float shade = 0.6f + 0.4f * to_srgb(luma(f.color[k]));
    for (int c = 0; c < 3; ++c)
      pixels[3 * k + std::size_t(c)] = f.beam_level[k] == 0 ? 0.0f : pixels[3 * k + c] * shade;
  }
  oiio::ImageBuf buf(oiio::ImageSpec(f.width, f.height, 3, oiio::TypeDesc::FLOAT));
  buf.set_pixels(buf.roi(), oiio::TypeDesc::FLOAT, pixels.data());
  return buf;
}

inline oiio::ImageBuf depth_image(const frame& f) {
  oiio::ImageSpec spec(f.width, f.height, 1, oiio::TypeDesc::FLOAT);
  spec.channelnames = {"Z"};
  oiio::ImageBuf buf(spec);
  buf.set_pixels(buf.roi(), oiio::TypeDesc::DOUBLE, f.depth.data()); // stored as float
  return buf;
}

/// Tiles in a grid, each with its label below, filled as the tiles are made
/// so that none need be kept. 8-bit, as the sheets are written: a quarter of
/// the memory of a float sheet, with the same tiles (their floats rounded to
/// 8 bits once, here instead of in the write; a label's antialiased edge
/// may differ by a level). Labels need the DejaVu font (scripts/setup
/// installs it) and are left out, with a warning, without it.
class contact_sheet {
public:
  contact_sheet(int tile_width, int tile_height, int tiles, int columns)
      : columns_(columns), w_(tile_width), h_(tile_height), label_(label_height(tile_height)),
        sheet_(oiio::ImageSpec(columns * tile_width, rows(tiles, columns) * (h_ + label_), 3,
                               oiio::TypeDesc::UINT8)) {
    const float white[3] = {1, 1, 1};
    oiio::ImageBufAlgo::fill(sheet_, white);
  }

  /// The memory the sheet takes, for estimates before a render.
  static double bytes(int tile_width, int tile_height, int tiles, int columns) {
    return 3.0 * columns * tile_width * rows(tiles, columns) *
           (tile_height + label_height(tile_height));
  }

  /// Tile k (from 0, row by row) and its label.
  void place(int k, const std::string& label, const oiio::ImageBuf& tile) {
    const int x = k % columns_ * w_, y = k / columns_ * (h_ + label_);
    oiio::ImageBufAlgo::paste(sheet_, x, y, 0, 0, tile);
    const float ink[3] = {0.1f, 0.1f, 0.1f};
    if (!oiio::ImageBufAlgo::render_text(sheet_, x + w_ / 2, y + h_ + label_ * 3 / 4, label,
                                         label_ * 3 / 5, "DejaVuSans", ink,
                                         oiio::ImageBufAlgo::TextAlignX::Center) &&
        !warned_) {
      std::cerr << "warning: no font for labels (" << sheet_.geterror() << ")\n";
      warned_ = true;
    }
  }

  oiio::ImageBuf& image() { return sheet_; }

private:
  static int label_height(int tile_height) { return std::max(18, tile_height / 10); }
  static int rows(int tiles, int columns) { return (tiles + columns - 1) / columns; }

  int columns_, w_, h_, label_;
  oiio::ImageBuf sheet_;
  bool warned_ = false;
};

} // namespace rangecast::images

// bench/stability/marks.cpp: see marks.hpp.
#include "marks.hpp"

// GCC 12 at -O3 takes images::write_image's "." + stem for an overlapping
// copy (its bug 105329): a false warning, in a header that is not ours.
// Clang has no -Wrestrict, and would warn of the unknown group.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "images.hpp"

namespace stability {

OIIO::ImageBuf marked(const rangecast::frame& f, const std::vector<std::uint8_t>& marks) {
  namespace images = rangecast::images;
  std::vector<float> pixels(f.color.size() * 3);
  for (std::size_t k = 0; k < f.color.size(); ++k) {
    const float grey = 0.45f + 0.5f * images::to_srgb(images::luma(f.color[k]));
    const glm::vec3 c = marks[k] ? mark_palette[marks[k]] : glm::vec3(grey);
    for (int ch = 0; ch < 3; ++ch)
      pixels[3 * k + ch] = c[ch];
  }
  OIIO::ImageBuf buf(OIIO::ImageSpec(f.width, f.height, 3, OIIO::TypeDesc::FLOAT));
  buf.set_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
  return buf;
}

void write_png(OIIO::ImageBuf& buf, const std::filesystem::path& path) {
  rangecast::images::write_image(buf, path.string(), OIIO::TypeDesc::UINT8);
}

} // namespace stability

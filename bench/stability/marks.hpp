// bench/stability/marks.hpp: pictures of where pixels differ: the render,
// greyed, with marked pixels in colour, written as PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include <rangecast/raycast.hpp>

namespace stability {

/// Mark colours by mark: 0 unmarked, 1 red, 2 orange, 3 magenta.
inline const std::vector<glm::vec3> mark_palette = {
    {0, 0, 0}, {0.92f, 0.08f, 0.08f}, {1.0f, 0.62f, 0.0f}, {0.85f, 0.15f, 0.9f}};

/// The render f, greyed, with pixel k in mark_palette[marks[k]] where marks[k] != 0.
OIIO::ImageBuf marked(const rangecast::frame& f, const std::vector<std::uint8_t>& marks);

/// buf as an 8-bit PNG at path.
void write_png(OIIO::ImageBuf& buf, const std::filesystem::path& path);

} // namespace stability

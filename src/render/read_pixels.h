// read_pixels.h: the bound framebuffer's colour as RGBA8, rows top to bottom (GL returns them bottom up).
#pragma once

#include <cstdint>
#include <vector>

namespace qv {

// out is resized to width * height * 4. A non-positive size leaves it empty.
void read_framebuffer_rgba(int width, int height, std::vector<std::uint8_t>& out);

// One pixel of the bound framebuffer, RGBA8 packed as R | G << 8 | B << 16 | A << 24; GL's origin.
std::uint32_t read_pixel_rgba(int x, int y);

}  // namespace qv

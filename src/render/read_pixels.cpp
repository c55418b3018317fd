#include "render/read_pixels.h"

#include <algorithm>

#include <glad/gl.h>

namespace qv {

void read_framebuffer_rgba(int width, int height, std::vector<std::uint8_t>& out) {
  if (width <= 0 || height <= 0) {
    out.clear();
    return;
  }
  std::size_t row = static_cast<std::size_t>(width) * 4;
  out.resize(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(out.begin() + static_cast<std::ptrdiff_t>(y * row),
                     out.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     out.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
}

std::uint32_t read_pixel_rgba(int x, int y) {
  std::uint8_t rgba[4] = {0, 0, 0, 0};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  return std::uint32_t(rgba[0]) | std::uint32_t(rgba[1]) << 8 | std::uint32_t(rgba[2]) << 16 |
         std::uint32_t(rgba[3]) << 24;
}

}  // namespace qv

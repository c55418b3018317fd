// image.cpp: pixel access and row flipping for the RGBA8 Image.
#include "image/image.h"

#include <algorithm>
#include <cassert>
#include <cstddef>

namespace qv {

namespace {

std::size_t byte_offset(const Image& image, int x, int y) {
  assert(x >= 0 && x < image.width && y >= 0 && y < image.height);
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4;
}

}  // namespace

Rgba8 Image::pixel(int x, int y) const {
  const std::uint8_t* p = rgba.data() + byte_offset(*this, x, y);
  return {p[0], p[1], p[2], p[3]};
}

void Image::set_pixel(int x, int y, Rgba8 color) {
  std::uint8_t* p = rgba.data() + byte_offset(*this, x, y);
  p[0] = color.r;
  p[1] = color.g;
  p[2] = color.b;
  p[3] = color.a;
}

Image make_image(int width, int height, Rgba8 fill) {
  Image image;
  if (width <= 0 || height <= 0) return image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i + 0] = fill.r;
    image.rgba[i + 1] = fill.g;
    image.rgba[i + 2] = fill.b;
    image.rgba[i + 3] = fill.a;
  }
  return image;
}

bool is_valid(const Image& image) {
  return image.width > 0 && image.height > 0 &&
         image.rgba.size() == static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
}

void flip_rows(Image& image) {
  if (!is_valid(image)) return;
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
  auto top = image.rgba.begin();
  auto bottom = image.rgba.begin() + static_cast<std::ptrdiff_t>(row_bytes * (image.height - 1));
  for (int i = 0; i < image.height / 2; ++i) {
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(row_bytes), bottom);
    top += static_cast<std::ptrdiff_t>(row_bytes);
    bottom -= static_cast<std::ptrdiff_t>(row_bytes);
  }
}

}  // namespace qv

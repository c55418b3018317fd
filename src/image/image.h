// image.h: an 8-bit RGBA image in memory, the unit that png_io reads and writes and image_compare
// compares. Pixels are 4 bytes (r, g, b, a), rows run top to bottom (row 0 is the top of the picture, as
// PNG stores it), with no padding between rows. glReadPixels returns rows bottom to top: call flip_rows
// once, right after the readback.
#pragma once

#include <cstdint>
#include <vector>

namespace qv {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

inline bool operator==(Rgba8 p, Rgba8 q) { return p.r == q.r && p.g == q.g && p.b == q.b && p.a == q.a; }
inline bool operator!=(Rgba8 p, Rgba8 q) { return !(p == q); }

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row-major, top row first

  // Precondition: 0 <= x < width, 0 <= y < height (y counts down from the top row); asserted.
  Rgba8 pixel(int x, int y) const;
  void set_pixel(int x, int y, Rgba8 color);
};

// A width x height image filled with one colour. A non-positive size gives an empty (invalid) image.
Image make_image(int width, int height, Rgba8 fill = {});

// True when the size is positive and rgba holds exactly width * height * 4 bytes.
bool is_valid(const Image& image);

// Reverses the row order in place: converts between GL's bottom-up readback and top-down rows.
void flip_rows(Image& image);

}  // namespace qv

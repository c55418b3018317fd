// image_test.cpp: Image layout (RGBA8, top row first, no padding), validity and flip_rows.
#include "image/image.h"

#include <gtest/gtest.h>

namespace qv {
namespace {

TEST(Image, MakeImageFillsEveryPixel) {
  const Image image = make_image(3, 2, {10, 20, 30, 40});
  ASSERT_TRUE(is_valid(image));
  ASSERT_EQ(image.rgba.size(), 3u * 2u * 4u);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(image.pixel(x, y), (Rgba8{10, 20, 30, 40}));
}

TEST(Image, DefaultFillIsOpaqueBlack) { EXPECT_EQ(make_image(1, 1).pixel(0, 0), (Rgba8{0, 0, 0, 255})); }

TEST(Image, PixelIsRowMajorTopRowFirst) {
  Image image = make_image(4, 3);
  image.set_pixel(2, 1, {1, 2, 3, 4});
  const std::size_t offset = (1 * 4 + 2) * 4;  // row 1, column 2, 4 bytes per pixel
  EXPECT_EQ(image.rgba[offset + 0], 1);
  EXPECT_EQ(image.rgba[offset + 1], 2);
  EXPECT_EQ(image.rgba[offset + 2], 3);
  EXPECT_EQ(image.rgba[offset + 3], 4);
  EXPECT_EQ(image.pixel(2, 1), (Rgba8{1, 2, 3, 4}));
}

TEST(Image, ValidityNeedsPositiveSizeAndExactByteCount) {
  EXPECT_FALSE(is_valid(Image{}));
  EXPECT_FALSE(is_valid(make_image(0, 5)));
  EXPECT_FALSE(is_valid(make_image(5, -1)));
  Image short_buffer = make_image(2, 2);
  short_buffer.rgba.pop_back();
  EXPECT_FALSE(is_valid(short_buffer));
}

Image rows_numbered(int width, int height) {
  Image image = make_image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.set_pixel(x, y, {std::uint8_t(y), std::uint8_t(x), 0, 255});
  return image;
}

TEST(Image, FlipRowsReversesRowOrder) {
  for (int height : {1, 4, 5}) {
    Image image = rows_numbered(3, height);
    flip_rows(image);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < 3; ++x)
        EXPECT_EQ(image.pixel(x, y), (Rgba8{std::uint8_t(height - 1 - y), std::uint8_t(x), 0, 255}))
            << "height " << height << " at " << x << "," << y;
  }
}

TEST(Image, FlipRowsTwiceIsIdentity) {
  const Image original = rows_numbered(7, 6);
  Image image = original;
  flip_rows(image);
  flip_rows(image);
  EXPECT_EQ(image.rgba, original.rgba);
}

TEST(Image, FlipRowsOfInvalidImageIsNoOp) {
  Image image;
  image.width = 3;
  image.height = 3;  // no bytes: must not touch memory
  flip_rows(image);
  EXPECT_TRUE(image.rgba.empty());
}

}  // namespace
}  // namespace qv

// image_compare_test.cpp: the screenshot tolerance (8/255 per pixel with a 3x3 neighbourhood; at most
// 0.1 % failing pixels, mean <= 1/255, max <= 64/255). Expected counts are derived by hand from the
// constructed images; each of the three criteria is shown failing on its own.
#include "image/image_compare.h"

#include <gtest/gtest.h>

namespace qv {
namespace {

constexpr int kSizePx = 256;  // 65536 pixels: 0.1 % is 65.5 pixels
const Rgba8 kBackground{40, 60, 80, 255};
const Rgba8 kObject{200, 180, 160, 255};

Image with_rect(Image image, int x0, int y0, int w, int h, Rgba8 color) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) image.set_pixel(x, y, color);
  return image;
}

// Left part kBackground, columns x >= edge_x kObject colour.
Image vertical_edge(int edge_x) {
  return with_rect(make_image(kSizePx, kSizePx, kBackground), edge_x, 0, kSizePx - edge_x, kSizePx, kObject);
}

Image offset_all(Image image, int levels) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      Rgba8 p = image.pixel(x, y);
      p.r = std::uint8_t(p.r + levels);
      p.g = std::uint8_t(p.g + levels);
      p.b = std::uint8_t(p.b + levels);
      image.set_pixel(x, y, p);
    }
  return image;
}

TEST(ImageCompare, IdenticalImagesPassWithZeroDifference) {
  const Image image = vertical_edge(100);
  const CompareResult result = compare_images(image, image);
  EXPECT_TRUE(result.pass) << result.summary;
  EXPECT_EQ(result.failing_pixels, 0);
  EXPECT_EQ(result.mean_diff, 0.0);
  EXPECT_EQ(result.max_diff, 0.0);
  EXPECT_EQ(result.summary.rfind("PASS", 0), 0u) << result.summary;
}

TEST(ImageCompare, EdgeShiftedByOnePixelPasses) {
  // actual column 128 is kBackground where the golden has kObject, but the golden's column 127 matches
  for (int shift : {-1, 1}) {
    const CompareResult result = compare_images(vertical_edge(128 + shift), vertical_edge(128));
    EXPECT_TRUE(result.pass) << result.summary;
    EXPECT_EQ(result.failing_pixels, 0);
    EXPECT_EQ(result.max_diff, 0.0);
  }
}

TEST(ImageCompare, DiagonalEdgeShiftedByOnePixelPasses) {
  Image golden = make_image(kSizePx, kSizePx, kBackground), actual = golden;
  for (int y = 0; y < kSizePx; ++y)
    for (int x = 0; x < kSizePx; ++x) {
      if (x > y) golden.set_pixel(x, y, kObject);
      if (x > y + 1) actual.set_pixel(x, y, kObject);
    }
  const CompareResult result = compare_images(actual, golden);
  EXPECT_TRUE(result.pass) << result.summary;
}

TEST(ImageCompare, EdgeShiftedByThreePixelsFails) {
  // actual columns 128..130 are kBackground; golden neighbourhoods of 129 and 130 hold only kObject colour,
  // so 2 columns x 256 rows = 512 pixels fail (0.78 %)
  const CompareResult result = compare_images(vertical_edge(131), vertical_edge(128));
  EXPECT_FALSE(result.pass);
  EXPECT_EQ(result.failing_pixels, 2 * kSizePx);
}

TEST(ImageCompare, IsolatedPixelOffByNineFailsButImagePasses) {
  const Image golden = make_image(kSizePx, kSizePx, kBackground);
  Image actual = golden;
  actual.set_pixel(50, 70, {kBackground.r, std::uint8_t(kBackground.g + 9), kBackground.b, 255});
  const CompareResult result = compare_images(actual, golden);
  EXPECT_EQ(result.failing_pixels, 1);  // 9 > 8 and every golden neighbour has the same colour
  EXPECT_DOUBLE_EQ(result.max_diff, 9.0);
  EXPECT_DOUBLE_EQ(result.mean_diff, 9.0 / (kSizePx * kSizePx));
  EXPECT_TRUE(result.pass) << result.summary;
  EXPECT_EQ(result.diff.pixel(50, 70), (Rgba8{255, 0, 0, 255}));
}

TEST(ImageCompare, PixelOffByEightIsWithinTolerance) {
  const Image golden = make_image(kSizePx, kSizePx, kBackground);
  const Image actual =
      with_rect(golden, 10, 10, 1, 1, {kBackground.r, kBackground.g, std::uint8_t(kBackground.b - 8), 255});
  EXPECT_EQ(compare_images(actual, golden).failing_pixels, 0);
}

TEST(ImageCompare, WrongFortyPixelSquareFails) {
  const Image golden = make_image(kSizePx, kSizePx, kBackground);
  const Image actual = with_rect(golden, 100, 100, 40, 40, kObject);
  const CompareResult result = compare_images(actual, golden);
  EXPECT_FALSE(result.pass);
  EXPECT_EQ(result.failing_pixels, 40 * 40);        // no golden neighbour has the kObject colour
  EXPECT_DOUBLE_EQ(result.max_diff, 200.0 - 40.0);  // largest channel difference: red
  EXPECT_GT(result.max_diff, 64.0);
  EXPECT_NE(result.summary.find("max diff 160/255 (limit 64, EXCEEDED)"), std::string::npos) << result.summary;
  // the diff image marks the square red and nothing outside it
  EXPECT_EQ(result.diff.pixel(100, 100), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(result.diff.pixel(139, 139), (Rgba8{255, 0, 0, 255}));
  EXPECT_NE(result.diff.pixel(99, 100), (Rgba8{255, 0, 0, 255}));
  EXPECT_NE(result.diff.pixel(140, 139), (Rgba8{255, 0, 0, 255}));
}

TEST(ImageCompare, SmallMissingPatchFailsOnMaximumAlone) {
  // 5x5 = 25 pixels = 0.038 % failing, mean 25 * 160 / 65536 = 0.06: only the maximum catches it
  const Image golden = with_rect(make_image(kSizePx, kSizePx, kBackground), 60, 60, 5, 5, kObject);
  const Image actual = make_image(kSizePx, kSizePx, kBackground);
  const CompareResult result = compare_images(actual, golden);
  EXPECT_FALSE(result.pass);
  EXPECT_EQ(result.failing_pixels, 9);  // only the 3x3 core: the ring's golden neighbourhoods hold kBackground
  EXPECT_LE(result.failing_fraction, 0.001);
  EXPECT_LE(result.mean_diff, 1.0);
  EXPECT_DOUBLE_EQ(result.max_diff, 160.0);
}

TEST(ImageCompare, ScatteredSmallErrorsFailOnFractionAlone) {
  // one pixel off by 20 every 16 px in both directions: 16 * 16 = 256 pixels = 0.39 %,
  // mean 256 * 20 / 65536 = 0.078, max 20 <= 64
  Image golden = make_image(kSizePx, kSizePx, kBackground), actual = golden;
  for (int y = 0; y < kSizePx; y += 16)
    for (int x = 0; x < kSizePx; x += 16)
      actual.set_pixel(x, y, {std::uint8_t(kBackground.r + 20), kBackground.g, kBackground.b, 255});
  const CompareResult result = compare_images(actual, golden);
  EXPECT_FALSE(result.pass);
  EXPECT_EQ(result.failing_pixels, 256);
  EXPECT_DOUBLE_EQ(result.failing_fraction, 256.0 / 65536.0);
  EXPECT_LE(result.mean_diff, 1.0);
  EXPECT_DOUBLE_EQ(result.max_diff, 20.0);
}

TEST(ImageCompare, UniformOffsetOfTwoFailsOnMeanAlone) {
  const Image golden = vertical_edge(90);
  const CompareResult result = compare_images(offset_all(golden, 2), golden);
  EXPECT_FALSE(result.pass);
  EXPECT_EQ(result.failing_pixels, 0);
  EXPECT_DOUBLE_EQ(result.mean_diff, 2.0);
  EXPECT_DOUBLE_EQ(result.max_diff, 2.0);
  EXPECT_NE(result.summary.find("mean diff 2.000/255 (limit 1.000, EXCEEDED)"), std::string::npos) << result.summary;
}

TEST(ImageCompare, UniformOffsetOfOnePasses) {
  const Image golden = vertical_edge(90);
  const CompareResult result = compare_images(offset_all(golden, 1), golden);
  EXPECT_TRUE(result.pass) << result.summary;  // mean exactly 1/255 is on the limit, which is allowed
  EXPECT_DOUBLE_EQ(result.mean_diff, 1.0);
}

TEST(ImageCompare, AlphaCounts) {
  const Image golden = make_image(8, 8, kBackground);
  const CompareResult result =
      compare_images(make_image(8, 8, {kBackground.r, kBackground.g, kBackground.b, 0}), golden);
  EXPECT_FALSE(result.pass);
  EXPECT_EQ(result.failing_pixels, 64);
}

TEST(ImageCompare, SizeMismatchFailsWithBothSizes) {
  const CompareResult result = compare_images(make_image(100, 80), make_image(100, 81));
  EXPECT_FALSE(result.pass);
  EXPECT_NE(result.summary.find("size mismatch: actual 100x80, golden 100x81"), std::string::npos) << result.summary;
  EXPECT_FALSE(is_valid(result.diff));
}

TEST(ImageCompare, InvalidImagesFailWithMessage) {
  Image broken = make_image(4, 4);
  broken.rgba.resize(3);
  const CompareResult result = compare_images(broken, make_image(4, 4));
  EXPECT_FALSE(result.pass);
  EXPECT_NE(result.summary.find("invalid image"), std::string::npos) << result.summary;
  EXPECT_FALSE(compare_images(Image{}, Image{}).pass);
}

TEST(ImageCompare, ToleranceFieldsAreHonoured) {
  const Image golden = make_image(kSizePx, kSizePx, kBackground);
  Image actual = golden;
  actual.set_pixel(3, 3, {kBackground.r, std::uint8_t(kBackground.g + 9), kBackground.b, 255});
  CompareTolerance loose;
  loose.pixel_tolerance = 9;
  EXPECT_EQ(compare_images(actual, golden, loose).failing_pixels, 0);
  CompareTolerance strict;
  strict.max_max_diff = 8.0;
  EXPECT_FALSE(compare_images(actual, golden, strict).pass);
}

TEST(ImageCompare, DefaultsAreTheReferenceTolerance) {
  const CompareTolerance tolerance;
  EXPECT_EQ(tolerance.pixel_tolerance, 8);
  EXPECT_DOUBLE_EQ(tolerance.max_failing_fraction, 0.001);
  EXPECT_DOUBLE_EQ(tolerance.max_mean_diff, 1.0);
  EXPECT_DOUBLE_EQ(tolerance.max_max_diff, 64.0);
}

}  // namespace
}  // namespace qv

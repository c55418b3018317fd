// png_io_test.cpp: PNG round trips, decoding a file from an independent encoder, and clear errors for
// missing, foreign, truncated and unwritable files.
#include "image/png_io.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "temp_folder.h"

namespace qv {
namespace {

std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

Image random_image(int width, int height, unsigned seed) {
  Image image = make_image(width, height);
  std::mt19937 rng(seed);
  for (auto& byte : image.rgba) byte = static_cast<std::uint8_t>(rng() & 0xff);
  return image;
}

TEST(PngIo, RoundTripKeepsEveryByte) {
  TempFolder folder;
  // odd, non-square size and random alpha: catches row stride, row order and premultiplication mistakes
  const Image original = random_image(37, 23, 1);
  const Expected<void> written = write_png(folder.file("round.png"), original);
  ASSERT_TRUE(written.has_value()) << written.error().message;
  const Expected<Image> back = read_png(folder.file("round.png"));
  ASSERT_TRUE(back.has_value()) << back.error().message;
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 23);
  EXPECT_EQ(back->rgba, original.rgba);
}

TEST(PngIo, OnePixelRoundTrip) {
  TempFolder folder;
  const Image original = make_image(1, 1, {255, 0, 128, 7});
  ASSERT_TRUE(write_png(folder.file("one.png"), original).has_value());
  const Expected<Image> back = read_png(folder.file("one.png"));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->rgba, original.rgba);
}

// A 2x2 RGBA PNG built by hand with Python's zlib and CRC (not by stb): top row red, half-transparent
// green; bottom row blue, white.
const std::vector<unsigned char> kIndependentPng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d,
    0x24, 0x00, 0x00, 0x00, 0x14, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0,
    0x1f, 0x08, 0x1b, 0x18, 0x80, 0x34, 0x18, 0x00, 0x00, 0x44, 0xd2, 0x09, 0x78, 0xb6, 0x87, 0x23,
    0x4b, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

TEST(PngIo, DecodesIndependentlyEncodedPngTopRowFirst) {
  TempFolder folder;
  write_bytes(folder.file("hand.png"), kIndependentPng);
  const Expected<Image> image = read_png(folder.file("hand.png"));
  ASSERT_TRUE(image.has_value()) << image.error().message;
  ASSERT_EQ(image->width, 2);
  ASSERT_EQ(image->height, 2);
  EXPECT_EQ(image->pixel(0, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(image->pixel(1, 0), (Rgba8{0, 255, 0, 128}));
  EXPECT_EQ(image->pixel(0, 1), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(image->pixel(1, 1), (Rgba8{255, 255, 255, 255}));
}

TEST(PngIo, MissingFileIsAnError) {
  TempFolder folder;
  const Expected<Image> result = read_png(folder.file("nothing.png"));
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().kind, ErrorKind::bad_input);
  EXPECT_NE(result.error().message.find("nothing.png"), std::string::npos) << result.error().message;
  EXPECT_NE(result.error().message.find("does not exist"), std::string::npos) << result.error().message;
}

TEST(PngIo, FolderIsNotAPng) {
  TempFolder folder;
  const Expected<Image> result = read_png(folder.path().string());
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message.find("not a regular file"), std::string::npos) << result.error().message;
}

TEST(PngIo, ForeignFilesAreNotPngs) {
  TempFolder folder;
  // stb_image would happily decode a JPEG or BMP from read_png; a golden must be a PNG.
  const std::vector<std::vector<unsigned char>> foreign = {
      {},
      {'h', 'e', 'l', 'l', 'o', '\n'},
      {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0x00},
      {'B', 'M', 0x3a, 0, 0, 0, 0, 0, 0, 0, 0x36, 0, 0, 0}};
  for (const auto& bytes : foreign) {
    write_bytes(folder.file("foreign.png"), bytes);
    const Expected<Image> result = read_png(folder.file("foreign.png"));
    ASSERT_FALSE(result.has_value()) << bytes.size() << " bytes";
    EXPECT_NE(result.error().message.find("is not a PNG file"), std::string::npos) << result.error().message;
  }
}

TEST(PngIo, EveryTruncationIsAnError) {
  TempFolder folder;
  ASSERT_TRUE(write_png(folder.file("full.png"), random_image(16, 9, 2)).has_value());
  const std::vector<unsigned char> full = read_bytes(folder.file("full.png"));
  ASSERT_GT(full.size(), 60u);
  for (std::size_t length = 0; length < full.size(); ++length) {
    write_bytes(folder.file("cut.png"), std::vector<unsigned char>(full.begin(), full.begin() + length));
    const Expected<Image> result = read_png(folder.file("cut.png"));
    ASSERT_FALSE(result.has_value()) << "accepted a PNG cut to " << length << " bytes";
    EXPECT_FALSE(result.error().message.empty()) << length;
  }
}

TEST(PngIo, CorruptedBytesNeverCrashOrGiveInvalidImage) {
  TempFolder folder;
  ASSERT_TRUE(write_png(folder.file("full.png"), random_image(8, 8, 3)).has_value());
  const std::vector<unsigned char> full = read_bytes(folder.file("full.png"));
  int rejected = 0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    std::vector<unsigned char> bytes = full;
    bytes[i] ^= 0x5a;
    write_bytes(folder.file("bad.png"), bytes);
    const Expected<Image> image = read_png(folder.file("bad.png"));
    if (image) {
      EXPECT_TRUE(is_valid(*image)) << "byte " << i;
    } else {
      EXPECT_FALSE(image.error().message.empty()) << "byte " << i;
      ++rejected;
    }
  }
  // signature and IEND bytes alone are 20 that must always be rejected
  EXPECT_GE(rejected, 20);
}

TEST(PngIo, HugeDeclaredSizeIsRejectedBeforeDecoding) {
  TempFolder folder;
  std::vector<unsigned char> bytes = kIndependentPng;
  // IHDR width (bytes 16..19, was 2) becomes 0x00100002 = 1048578 px; the CRC no longer matches, which stb ignores,
  // so the size check must be what rejects it
  bytes[17] = 0x10;
  write_bytes(folder.file("huge.png"), bytes);
  const Expected<Image> result = read_png(folder.file("huge.png"));
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message.find("unsupported size 1048578x2"), std::string::npos) << result.error().message;
}

TEST(PngIo, WriteIntoMissingFolderIsAnError) {
  TempFolder folder;
  const Expected<void> result = write_png(folder.file("no/such/folder/out.png"), make_image(2, 2));
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().kind, ErrorKind::cannot_write);
  EXPECT_NE(result.error().message.find("does not exist"), std::string::npos) << result.error().message;
  EXPECT_NE(result.error().message.find("out.png"), std::string::npos) << result.error().message;
}

TEST(PngIo, WriteOntoAFolderIsAnError) {
  TempFolder folder;
  const Expected<void> result = write_png(folder.path().string(), make_image(2, 2));
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message.find("cannot write PNG"), std::string::npos) << result.error().message;
}

TEST(PngIo, WriteInvalidImageIsAnErrorAndLeavesNoFile) {
  TempFolder folder;
  Image broken = make_image(4, 4);
  broken.rgba.resize(10);
  const Expected<void> result = write_png(folder.file("broken.png"), broken);
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message.find("invalid image"), std::string::npos) << result.error().message;
  EXPECT_FALSE(std::filesystem::exists(folder.file("broken.png")));
  EXPECT_FALSE(write_png(folder.file("empty.png"), Image{}).has_value());
}

}  // namespace
}  // namespace qv

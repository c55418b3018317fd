// `quatview compare A.png B.png`: the comparison of `render --reference` on two files. Exit 0 match, 4
// differ (the difference image written only then), 2 a missing, non-PNG or other-size file.
#include <filesystem>

#include <gtest/gtest.h>

#include "image/image.h"
#include "image/png_io.h"
#include "json/json_parse.h"
#include "model_testing.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

// Hand-made pictures: a grey 40x30 one, the same with a 6x6 red patch (36 of 1200 pixels = 3 %, far over
// the 0.1 % allowed), and a 30x40 one.
struct Pictures : TempFolder {
  Pictures() {
    const Image grey = make_image(40, 30, {128, 128, 128, 255});
    Image patched = grey;
    for (int y = 10; y < 16; ++y)
      for (int x = 10; x < 16; ++x) patched.set_pixel(x, y, {255, 0, 0, 255});
    Image tall = make_image(30, 40);
    EXPECT_TRUE(write_png(file("grey.png"), grey));
    EXPECT_TRUE(write_png(file("patched.png"), patched));
    EXPECT_TRUE(write_png(file("tall.png"), tall));
    write_text(file("text.png"), "hello\n");
  }
};

TEST(CompareCommand, EqualPicturesExitZeroAndWriteNoDifference) {
  Pictures f;
  const ProcessRun r = quatview(f, "compare grey.png grey.png --diff d.png");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("PASS: failing pixels 0 = 0.0000%", 0), 0u) << r.output;
  EXPECT_EQ(count_lines(r.output), 1);
  EXPECT_FALSE(fs::exists(f.file("d.png")));
}

TEST(CompareCommand, APatchExitsFourWithItsNumbersAndTheDifferenceImage) {
  Pictures f;
  const ProcessRun r = quatview(f, "compare patched.png grey.png --diff d.png --json");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  const Expected<JsonValue> json = parse_json(r.output);
  ASSERT_TRUE(json) << r.output;
  EXPECT_FALSE(json->find("match")->boolean);
  // Hand-worked: red (255, 0, 0) against grey (128, 128, 128) differs by 128 levels in green and blue, and
  // every golden neighbour is the same grey, so each of the 36 pixels has d = 128.
  EXPECT_EQ(json->find("failing_pixels")->number, 36);
  EXPECT_EQ(json->find("max_diff")->number, 128);
  EXPECT_NEAR(json->find("mean_diff")->number, 36 * 128 / 1200.0, 1e-9);
  const Expected<Image> diff = read_png(f.file("d.png"));
  ASSERT_TRUE(diff);
  EXPECT_EQ(diff->pixel(12, 12).r, 255);  // failing pixels red
  EXPECT_EQ(diff->pixel(12, 12).g, 0);
}

TEST(CompareCommand, MissingNonPngOrOtherSizeFilesExitTwo) {
  Pictures f;
  for (const char* args : {"grey.png missing.png", "missing.png grey.png", "grey.png text.png", "grey.png tall.png",
                           "grey.png", "grey.png patched.png --diff grey.png", "grey.png grey.png --threshold x=1"}) {
    const ProcessRun r = quatview(f, std::string("compare ") + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_LE(count_lines(r.output), 2) << r.output;
  }
  EXPECT_TRUE(read_png(f.file("grey.png")));  // --diff that is an input was refused, not written
}

}  // namespace
}  // namespace qv

// The real window: quatview under Xvfb, driven by xdotool. Without a drag the bundled aircraft faces the
// camera nose-on (the red nose cone at the centre); dragging right from the centre turns the front of the
// object to the right (REFERENCE: positive rotation about the view's +y), so the nose's red moves right.
// Also: with no display at all the window fails cleanly, naming `quatview render`.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "support/golden_image.h"

namespace qv {
namespace {

std::string output_path(const std::string& name) {
  std::filesystem::create_directories(test_output_dir());
  return test_output_dir() + "/" + name;
}

struct RedBlob {
  int pixels = 0;
  double mean_x = 0.0;
};

// The nose cone and the port wing are the only saturated red in the picture.
RedBlob red_pixels(const Image& image) {
  RedBlob blob;
  double sum_x = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      Rgba8 p = image.pixel(x, y);
      if (p.r > 150 && p.g < 90 && p.b < 90) {
        ++blob.pixels;
        sum_x += x;
      }
    }
  if (blob.pixels) blob.mean_x = sum_x / blob.pixels;
  return blob;
}

Image run_window(const std::string& name, int dx, int dy) {
  std::string out = output_path(name);
  std::remove(out.c_str());
  std::string command = std::string(QUATVIEW_WINDOW_SCRIPT) + " " + QUATVIEW_BINARY + " " + QUATVIEW_BUNDLED_MODEL +
                        " " + out + " " + std::to_string(dx) + " " + std::to_string(dy);
  int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  std::string error;
  auto image = read_png(out, &error);
  EXPECT_TRUE(image) << error;
  return image ? *image : Image{};
}

TEST(Window, OpensShowsTheModelAndADragRightTurnsTheNoseRight) {
  Image still = run_window("window_still.png", 0, 0);
  Image dragged = run_window("window_dragged.png", 200, 0);
  ASSERT_EQ(still.width, 1280);
  ASSERT_EQ(dragged.width, 1280);
  RedBlob before = red_pixels(still), after = red_pixels(dragged);
  ASSERT_GT(before.pixels, 500) << "the model is not visible in the window";
  ASSERT_GT(after.pixels, 500);
  // Nose-on, the red is centred (the red port wing on the right balances the nose).
  EXPECT_GT(after.mean_x, before.mean_x + 20.0)
      << "red centroid moved from x=" << before.mean_x << " to x=" << after.mean_x;
}

TEST(Window, NoDisplayFailsWithOneLineNamingTheHeadlessCommand) {
  std::string out = output_path("no_display.txt");
  std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(QUATVIEW_BINARY) + " " +
                        QUATVIEW_BUNDLED_MODEL + " > " + out + " 2>&1";
  int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  FILE* f = std::fopen(out.c_str(), "r");
  ASSERT_TRUE(f);
  char buf[1024] = {};
  size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  std::string text(buf, n);
  EXPECT_NE(text.find("DISPLAY"), std::string::npos) << text;
  EXPECT_NE(text.find("quatview render"), std::string::npos) << text;
}

}  // namespace
}  // namespace qv

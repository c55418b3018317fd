// The Orientation panel in the real window: a refused entry shows its reason in the panel's message line
// without moving a widget below it, and the refused field does not stay frozen red: after a drag it
// shows the live orientation again; after S the fields show the snapped orientation, as a headless
// render of the window's final state does; closing the Interpolation panel ends its comparison.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "image/png_io.h"

#include "window_run.h"

namespace qv {
namespace {

// The refused field's red background (orientation_panel.cpp: 0.45, 0.12, 0.12) in the left column.
int refused_red_pixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < 360 && x < image.width; ++x) {
      const Rgba8 p = image.pixel(x, y);
      if (p.r > 100 && p.r < 130 && p.g > 20 && p.g < 45 && p.b > 20 && p.b < 45) ++n;
    }
  return n;
}

// The rows in [y0, y1) of the left column that differ between the two pictures, as "y:pixels ".
std::string differing_rows(const Image& a, const Image& b, int y0, int y1) {
  std::string rows;
  for (int y = y0; y < y1; ++y) {
    int n = 0;
    for (int x = 0; x < 360; ++x) {
      const Rgba8 p = a.pixel(x, y), q = b.pixel(x, y);
      n += p.r != q.r || p.g != q.g || p.b != q.b;
    }
    if (n) rows += std::to_string(y) + ":" + std::to_string(n) + " ";
  }
  return rows;
}

TEST(WindowFields, ARefusalMovesNoWidgetAndTheRefusedFieldFollowsTheNextDrag) {
  // At 1280x960 the quaternion field is at (135, 605) and the Copy SPEC / Identity row and the Quaternion algebra
  // header at y 830-874.
  const WindowRun run = run_window("fields_refuse_then_drag", "refuse_then_drag", 135, 605, "--size 1280x960");
  ASSERT_EQ(run.held.height, 960);
  ASSERT_EQ(run.rest.height, 960);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_GT(refused_red_pixels(run.held), 2000) << "the refused field is not shown red";
  EXPECT_LT(refused_red_pixels(run.rest), 50) << "the refused field stayed red through the drag";
  EXPECT_GT(degrees_between(run.orientation, glm::dquat(1, 0, 0, 0)), 5.0) << "the drag did not turn the model";
  EXPECT_EQ(differing_rows(run.held, run.rest, 830, 874), "")
      << "the buttons below the fields moved between the refusal and the drag";
}

// The quaternion field (1280x800: x 16-326, y 552-572) of the window after a drag and S, and of
// `quatview render --ui` at the orientation the window ended at (STATE.json): the same text.
TEST(WindowFields, AfterSnapTheFieldsShowTheSnappedOrientation) {
  const WindowRun run = run_window("fields_snap", "snap", 300, 40);
  ASSERT_EQ(run.picture.width, 1280);
  const glm::dquat& q = run.orientation;
  EXPECT_LT(degrees_between(q, glm::dquat(std::sqrt(0.5), 0, std::sqrt(0.5), 0)), 1e-6)
      << "a 300 px drag right snaps to the quarter turn about y";
  char spec[160];
  std::snprintf(spec, sizeof spec, "quat:%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
  const std::string headless = run.dir + "/headless.png";
  const std::string command = std::string(QUATVIEW_BINARY) + " render " + QUATVIEW_BUNDLED_MODEL +
                              " --ui --size 1280x800 --orientation " + spec + " -o " + headless;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Expected<Image> expected = read_png(headless);
  ASSERT_TRUE(expected.has_value());
  int differ = 0;
  for (int y = 552; y < 572; ++y)
    for (int x = 16; x < 326; ++x) {
      const Rgba8 a = run.picture.pixel(x, y), b = expected->pixel(x, y);
      differ += a.r != b.r || a.g != b.g || a.b != b.b;
    }
  EXPECT_EQ(differ, 0) << "the quaternion field does not show the state's orientation " << spec;
}

// The window opens with the Interpolation panel open on strips over t (a prepared imgui.ini): the model
// is hidden behind the strips. A click on the panel's title closes it: the comparison ends, the model is
// back at the view's centre (seen straight on: nose-on) and the settings file keeps the comparison off.
TEST(WindowFields, ClosingTheInterpolationPanelEndsItsComparison) {
  const PreparedConfig config("fields_close_interpolation");
  std::ofstream(config.settings_file()) << "[Window][Interpolation]\nCollapsed=0\n\n[quatview][Panels]\ncompare=2\n";
  // 1280x800: the right column's second title, under Euler gimbals.
  const WindowRun run = run_window("fields_close_interpolation", "click", 1000, 40, "--camera-angle straight-on");
  ASSERT_EQ(run.picture.width, 1280);
  const std::string ini = read_text(config.settings_file());
  EXPECT_NE(ini.find("\ncompare=0"), std::string::npos) << ini;
  EXPECT_NE(ini.find("[Window][Interpolation]\nPos="), std::string::npos);
  // The nose cone (saturated magenta) nose-on below the view's centre (the view lies between x 356 and 924).
  const auto nose_magenta = [](const Image& picture) {
    int magenta = 0;
    for (int y = 430; y < 470; ++y)
      for (int x = 620; x < 660; ++x) {
        const Rgba8 p = picture.pixel(x, y);
        magenta += p.r > 150 && p.g < 90 && p.b > 100;
      }
    return magenta;
  };
  ASSERT_EQ(run.held.width, 1280);
  EXPECT_LT(nose_magenta(run.held), 100) << "the strips did not hide the model before the click";
  const int magenta = nose_magenta(run.picture);
  EXPECT_GT(magenta, 800) << "the model is not back at the view's centre";
}

}  // namespace
}  // namespace qv

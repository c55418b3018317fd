// The turntable (fixed up axis) and the upright action: hand-worked angles, the no-roll property over random
// drags, the elevation clamp, the nearest upright orientation against a brute-force search, and the flick
// threshold.
#include "trackball/turntable.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "rotation_test_util.h"
#include "trackball/trackball.h"

namespace qv {
namespace {

using test::deg;
using test::rotation_angle;

// 800x800 window, ball radius 0.8 * 400 = 320 px, centred at (400, 400).
constexpr float kRadiusPx = 320.0f;

TrackballSettings turntable(UpAxis up = UpAxis::y, bool clamp = true) {
  TrackballSettings s;
  s.mode = DragMode::turntable;
  s.up_axis = up;
  s.clamp_elevation = clamp;
  s.spin = false;
  s.snap_duration_s = 0.0f;
  return s;
}

Trackball make(const TrackballSettings& s) {
  Trackball tb(s);
  tb.set_viewport({800, 800});
  return tb;
}

void drag(Trackball& tb, glm::vec2 from, glm::vec2 to, int steps = 20, double t0 = 0.0) {
  tb.press(from, {}, t0);
  for (int i = 1; i <= steps; ++i) tb.move(from + (to - from) * (float(i) / steps), t0 + 0.01 * i);
  tb.release(to, t0 + 0.01 * steps);
}

glm::vec3 up_on_screen(const glm::quat& q, UpAxis up) { return q * up_vector(up); }  // camera = world here

TEST(Turntable, ARadiusToTheRightIsAQuarterTurnAboutTheUpAxis) {
  Trackball tb = make(turntable());
  drag(tb, {400, 400}, {400 + kRadiusPx, 400});
  const glm::quat expected = glm::angleAxis(float(test::rad(90.0)), glm::vec3(0, 1, 0));
  EXPECT_LT(deg(rotation_angle(tb.orientation(), expected)), 1e-3);
}

TEST(Turntable, DraggingDownTipsTheTopTowardsTheViewer) {
  Trackball tb = make(turntable());
  drag(tb, {400, 400}, {400, 400 + kRadiusPx / 3});  // 30 degrees
  const glm::vec3 u = up_on_screen(tb.orientation(), UpAxis::y);
  EXPECT_NEAR(u.z, std::sin(test::rad(30.0)), 1e-5);
  EXPECT_NEAR(u.y, std::cos(test::rad(30.0)), 1e-5);
}

TEST(Turntable, TheElevationStopsAtTheViewDirectionWhenClamped) {
  Trackball clamped = make(turntable(UpAxis::y, true));
  drag(clamped, {400, 100}, {400, 700});  // 600 px = 168.75 degrees down
  EXPECT_NEAR(up_on_screen(clamped.orientation(), UpAxis::y).z, 1.0f, 1e-5f);
  // Back up by 30 degrees from the stop moves at once (the clamp keeps no debt).
  drag(clamped, {400, 400}, {400, 400 - kRadiusPx / 3});
  EXPECT_NEAR(up_on_screen(clamped.orientation(), UpAxis::y).z, std::cos(test::rad(30.0)), 1e-5);

  Trackball free = make(turntable(UpAxis::y, false));
  drag(free, {400, 80}, {400, 720});  // 640 px = 180 degrees: upside down
  EXPECT_NEAR(up_on_screen(free.orientation(), UpAxis::y).y, -1.0f, 1e-5f);
}

// The property: whatever the drags, the up axis's image stays in the camera's y-z plane.
TEST(Turntable, RandomDragsNeverRoll) {
  std::mt19937 rng(24);
  std::uniform_real_distribution<float> px(0.0f, 800.0f);
  for (UpAxis up : {UpAxis::y, UpAxis::z}) {
    for (bool clamp : {true, false}) {
      Trackball tb = make(turntable(up, clamp));
      tb.turn_upright(0.0);  // +Z up starts lying towards the viewer; upright stands it up
      for (int d = 0; d < 200; ++d) {
        glm::vec2 p(px(rng), px(rng));
        tb.press(p, {}, d);
        for (int k = 0; k < 8; ++k) tb.move(p = glm::vec2(px(rng), px(rng)), d + 0.01 * (k + 1));
        tb.release(p, d + 0.09);
        const glm::vec3 u = up_on_screen(tb.orientation(), up);
        ASSERT_LT(std::fabs(u.x), 1e-4f) << "drag " << d << (clamp ? " clamped" : " free");
        if (clamp) {
          ASSERT_GT(u.y, -1e-4f);
        }
      }
    }
  }
}

TEST(Turntable, WithoutTheClampAClosedPathReturnsToTheStart) {
  Trackball tb = make(turntable(UpAxis::y, false));
  tb.press({300, 300}, {}, 0.0);
  for (glm::vec2 p : {glm::vec2(600, 320), glm::vec2(500, 650), glm::vec2(150, 500), glm::vec2(300, 300)})
    tb.move(p, 0.1);
  EXPECT_LT(deg(rotation_angle(tb.orientation())), 1e-3);
}

TEST(Turntable, AFlickSpinsAboutTheUpAxisOnly) {
  TrackballSettings s = turntable();
  s.spin = true;
  Trackball tb = make(s);
  drag(tb, {300, 300}, {500, 400}, 10);  // diagonal flick: yaw and pitch
  ASSERT_TRUE(tb.spinning());
  EXPECT_EQ(tb.spin_frame(), RotationFrame::object);
  EXPECT_NEAR(std::fabs(tb.spin_axis().y), 1.0f, 1e-6f);
  for (double t = 0.2; t < 3.0; t += 0.3) {
    tb.update(t);
    EXPECT_LT(std::fabs(up_on_screen(tb.orientation(), UpAxis::y).x), 1e-4f);
  }
}

// --- Upright ---

// Brute force over the no-roll orientations R_x(a) * R_y(b) (camera = world, up = +Y): none is nearer.
TEST(Upright, IsTheNearestOrientationWithoutRoll) {
  std::mt19937 rng(7);
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    const glm::quat q = glm::normalize(glm::quat(n(rng), n(rng), n(rng), n(rng)));
    const glm::quat up = upright_orientation(q, glm::quat(1, 0, 0, 0), UpAxis::y);
    EXPECT_LT(std::fabs((up * glm::vec3(0, 1, 0)).x), 1e-5f);
    // The turn is the angle between the up axis and the y-z plane: asin |u.x|.
    const double ux = std::fabs((q * glm::vec3(0, 1, 0)).x);
    EXPECT_NEAR(rotation_angle(q, up), std::asin(std::min(1.0, ux)), 1e-4);
    double best = 10.0;
    for (int i = 0; i < 360; ++i) {
      for (int j = 0; j < 360; ++j) {
        const glm::quat c = glm::angleAxis(float(test::rad(i)), glm::vec3(1, 0, 0)) *
                            glm::angleAxis(float(test::rad(j)), glm::vec3(0, 1, 0));
        best = std::min(best, rotation_angle(q, c));
      }
    }
    EXPECT_LE(rotation_angle(q, up), best + 1e-4);
  }
}

TEST(Upright, IsOneUndoStepAndUsesTheUpAxisSetting) {
  Trackball tb = make(turntable(UpAxis::z));
  const glm::quat rolled = glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f)));
  tb.set_orientation(rolled);
  const glm::quat start = tb.orientation();  // as the trackball keeps it (renormalised)
  tb.turn_upright(0.0);
  EXPECT_LT(std::fabs((tb.orientation() * glm::vec3(0, 0, 1)).x), 1e-5f);
  EXPECT_EQ(tb.undo_depth(), 1u);
  ASSERT_TRUE(tb.undo());
  EXPECT_EQ(tb.orientation(), start);
}

TEST(Upright, AnUprightOrientationStays) {
  Trackball tb = make(turntable());
  const glm::quat q = glm::angleAxis(0.4f, glm::vec3(1, 0, 0)) * glm::angleAxis(1.1f, glm::vec3(0, 1, 0));
  tb.set_orientation(q);
  tb.turn_upright(0.0);
  EXPECT_LT(deg(rotation_angle(tb.orientation(), q)), 1e-3);
}

// --- The flick threshold (every variant) ---

TEST(Flick, AReleaseSlowerThanTheThresholdDoesNotSpin) {
  TrackballSettings s;
  s.surface = ProjectionSurface::sphere;
  // 32 px over 0.1 s at the centre: 0.1 radius, asin(0.1) = 5.74 degrees in 0.1 s = 57.4 deg/s.
  for (float threshold : {0.0f, 50.0f, 65.0f}) {
    s.flick_min_deg_s = threshold;
    Trackball tb = make(s);
    drag(tb, {400, 400}, {432, 400}, 10);
    EXPECT_EQ(tb.spinning(), threshold < 57.0f) << threshold;
  }
}

}  // namespace
}  // namespace qv

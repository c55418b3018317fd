// The Trackball's spin: frame-rate independent, its release speed measured over time, the damped total in
// closed form, and a spin only from a flick (the pointer moved in the last 50 ms, faster than the threshold).
#include "trackball/trackball.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "rotation_test_util.h"
#include "trackball_drag_util.h"

namespace qv {
namespace {

using test::drag;
using test::make;
using test::rotation_angle;

constexpr double kPi = 3.14159265358979323846;

// --- Spin ---

glm::quat spin_then_sample(double hz, float half_life_s, double t_end) {
  TrackballSettings s;
  s.spin_half_life_s = half_life_s;
  Trackball tb = make({800, 600}, s);
  const double t_release = drag(tb, {{400, 300}, {410, 300}, {420, 302}, {430, 304}});
  for (int i = 1; t_release + i / hz < t_end; ++i) tb.update(t_release + i / hz);
  tb.update(t_end);
  return tb.orientation();
}

TEST(Trackball, SpinIsTheSameAt30_60And144Hz) {
  for (float h : {0.0f, 0.5f}) {
    const glm::quat a = spin_then_sample(30, h, 2.0), b = spin_then_sample(60, h, 2.0),
                    c = spin_then_sample(144, h, 2.0);
    EXPECT_LT(rotation_angle(a, b), 1e-6) << h;
    EXPECT_LT(rotation_angle(a, c), 1e-6) << h;
  }
}

// A flick whose angular velocity is known by construction: single-rule sphere, absolute, horizontal drag
// through the centre; the angle from the centre is asin(x / r), so x_k = r sin(k * step) turns `step` per
// event. Returns the release time.
double flick(Trackball& tb, double step_rad, double dt_s, int events) {
  const float r = tb.ball().radius_px.x;
  const glm::vec2 c = tb.ball().center_px;
  double t = 0.0;
  tb.press(c, {}, t);
  for (int k = 1; k <= events; ++k) tb.move({c.x + r * float(std::sin(k * step_rad)), c.y}, t += dt_s);
  tb.release({c.x + r * float(std::sin(events * step_rad)), c.y}, t);
  return t;
}

TEST(Trackball, ReleaseSpeedIsMeasuredOverTimeAndUndampedSpinIsOmegaT) {
  TrackballSettings s;
  s.surface = ProjectionSurface::sphere;
  s.spin_half_life_s = 0.0f;
  Trackball tb = make({800, 600}, s);
  const double t_release = flick(tb, 0.02, 0.01, 10);  // 2 rad/s
  ASSERT_TRUE(tb.spinning());
  tb.update(t_release);
  EXPECT_NEAR(tb.spin_speed_rad_s(), 2.0, 2e-3);
  EXPECT_NEAR(tb.spin_axis().y, 1.0f, 1e-5f);
  const glm::quat at_release = tb.orientation();
  tb.update(t_release + 0.75);
  EXPECT_NEAR(rotation_angle(at_release, tb.orientation()), 2.0 * 0.75, 3e-3);
}

TEST(Trackball, DampedSpinTurnsItsClosedFormTotal) {
  TrackballSettings s;
  s.surface = ProjectionSurface::sphere;
  s.spin_half_life_s = 0.25f;
  Trackball tb = make({800, 600}, s);
  const double t_release = flick(tb, 0.02, 0.01, 10);  // 2 rad/s: total 2 * 0.25 / ln 2 = 0.7213 rad
  tb.update(t_release);
  const glm::quat at_release = tb.orientation();
  const double omega0 = tb.spin_speed_rad_s();
  tb.update(t_release + 0.25);
  EXPECT_NEAR(tb.spin_speed_rad_s(), omega0 / 2, 1e-6);
  const double first_half_life = rotation_angle(at_release, tb.orientation());
  for (int i = 1; i <= 600; ++i) tb.update(t_release + i / 60.0);
  EXPECT_FALSE(tb.spinning());
  const double total = rotation_angle(at_release, tb.orientation());
  // The spin ends when the rim (radius 0.8 * 300 = 240 px) moves slower than 60 px/s, at 0.25 rad/s: the
  // coast from 2 rad/s down to 0.25 rad/s is (2 - 0.25) * 0.25 / ln 2 = 0.6312 rad.
  EXPECT_NEAR(total, (2.0 - 0.25) * 0.25 / std::log(2.0), 2e-3);
  // Half the whole coast (2 * 0.25 / ln 2) happens in the first half-life; the tail left out is
  // 0.25 * 0.25 / ln 2 = 0.0902 rad.
  EXPECT_NEAR(total, 2 * first_half_life - 0.25 * 0.25 / std::log(2.0), 2e-6);
}

// A person's slow drag: 100 px in 1 s, events at 60 Hz, released where the pointer is. At 1280x800 the
// ball's radius is 320 px, so the drag turns about 18 deg/s, far below the default flick threshold.
TEST(Trackball, ASlowDragReleasedNormallyStartsNoSpin) {
  Trackball tb = make({1280, 800});
  double t = 0.0;
  tb.press({640, 400}, {}, t);
  for (int k = 1; k <= 60; ++k) tb.move({640.0f + 100.0f * k / 60.0f, 400}, t += 1.0 / 60.0);
  tb.release({740, 400}, t + 0.008);
  EXPECT_FALSE(tb.spinning());
  EXPECT_DOUBLE_EQ(tb.spin_speed_rad_s(), 0.0);
}

// A flick: 100 px in 50 ms (about 360 deg/s on the same ball) spins; the same flick held still for 60 ms
// before release (longer than flick_recent_s) does not.
TEST(Trackball, AFlickSpinsUnlessThePointerStoppedBeforeRelease) {
  for (double pause_s : {0.0, 0.06}) {
    Trackball tb = make({1280, 800});
    double t = 0.0;
    tb.press({640, 400}, {}, t);
    for (int k = 1; k <= 5; ++k) tb.move({640.0f + 20.0f * k, 400}, t += 0.01);
    tb.release({740, 400}, t + pause_s);
    EXPECT_EQ(tb.spinning(), pause_s == 0.0) << pause_s;
  }
}

// Moves that a slow frame delivered together carry one time: the speed is measured from the sample before
// them, not over microseconds. A slow drag (100 px in 1 s) whose last 20 px arrive at once does not spin;
// a flick whose 150 px all arrive at once, 50 ms after the press, does (150 px in 50 ms, about 500 deg/s).
TEST(Trackball, MovesDeliveredTogetherAreTimedFromTheSampleBefore) {
  Trackball slow = make({1280, 800});
  double t = 0.0;
  slow.press({640, 400}, {}, t);
  for (int k = 1; k <= 40; ++k) slow.move({640.0f + 2.0f * k, 400}, t += 0.02);  // 80 px in 0.8 s
  t += 0.2;  // one slow frame: the last 20 px arrive together
  for (int k = 1; k <= 10; ++k) slow.move({720.0f + 2.0f * k, 400}, t + 1e-6 * k);
  slow.release({740, 400}, t + 2e-5);
  EXPECT_FALSE(slow.spinning());

  Trackball flick = make({1280, 800});
  flick.press({640, 400}, {}, 0.0);
  for (int k = 1; k <= 5; ++k) flick.move({640.0f + 30.0f * k, 400}, 0.05 + 1e-6 * k);
  flick.release({790, 400}, 0.05 + 1e-5);
  EXPECT_TRUE(flick.spinning());
}

// With no flick threshold, a release whose rim speed is below a pixel a frame at 60 Hz starts no spin
// either: 10 px/s at the rim of a 240 px ball.
TEST(Trackball, NoSpinSlowerThanAPixelAFrameEvenWithoutAThreshold) {
  TrackballSettings s;
  s.flick_min_deg_s = 0.0f;
  s.surface = ProjectionSurface::sphere;
  Trackball tb = make({800, 600}, s);
  flick(tb, 10.0 / 240.0 * 0.01, 0.01, 10);  // 10/240 rad/s
  EXPECT_FALSE(tb.spinning());
  Trackball fast = make({800, 600}, s);
  const double t = flick(fast, 0.5 * 0.01, 0.01, 10);  // 0.5 rad/s = 120 px/s at the rim
  EXPECT_TRUE(fast.spinning());
  // While it spins its rim moves at least 60 px/s: the panel's whole-degree speed (0.25 rad/s = 14 deg/s
  // here) never reads "0°/s"; after one half-life (0.5 s) it has ended.
  for (int frame = 1; frame <= 60; ++frame) {
    fast.update(t + frame / 60.0);
    if (!fast.spinning()) break;
    EXPECT_GE(fast.spin_speed_rad_s() * 240.0, 60.0) << frame;
  }
  EXPECT_FALSE(fast.spinning());
}

TEST(Trackball, NoSpinAfterAPauseAndAPressStopsIt) {
  Trackball tb = make({800, 600});
  tb.press({400, 300}, {}, 0.0);
  tb.move({450, 300}, 0.01);
  tb.release({450, 300}, 0.5);  // held still 490 ms
  EXPECT_FALSE(tb.spinning());

  drag(tb, {{400, 300}, {420, 300}, {440, 300}}, 1.0);
  ASSERT_TRUE(tb.spinning());
  tb.update(1.5);
  tb.press({100, 100}, {}, 1.5);
  EXPECT_FALSE(tb.spinning());
  const glm::quat held = tb.orientation();
  EXPECT_FALSE(tb.update(2.0));
  EXPECT_EQ(tb.orientation(), held);
}

TEST(Trackball, SpinSpeedIsClamped) {
  TrackballSettings s;
  s.max_spin_deg_s = 90.0f;
  Trackball tb = make({800, 600}, s);
  drag(tb, {{200, 300}, {600, 300}});  // ~ 100 degrees in 10 ms
  ASSERT_TRUE(tb.spinning());
  tb.update(0.01);
  EXPECT_NEAR(tb.spin_speed_rad_s(), kPi / 2, 1e-6);
}

}  // namespace
}  // namespace qv

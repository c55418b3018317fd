// The public quatview::trackball API (include/quatview/trackball.h) as a program sees it: the window
// convention (y down), the literature's drag angles (Shoemake: centre to rim is 180 degrees on the
// arcball, 90 on the sphere), the ball's centre, the camera frame, frame-rate independent spin, cancel, undo, copies,
// bad settings, and that no input makes a NaN.
#include <quatview/trackball.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
const glm::vec2 kWindow(800.0f, 600.0f);  // the default ball: radius 0.8 * 300 = 240, centred

qv::VirtualTrackball make(qv::VirtualTrackball::Settings settings = {}) {
  qv::VirtualTrackball trackball;
  EXPECT_TRUE(trackball.set_settings(settings));
  trackball.set_viewport(kWindow);
  return trackball;
}

void drag(qv::VirtualTrackball& trackball, glm::vec2 from, glm::vec2 to, int steps = 10) {
  trackball.press(from, 0.0);
  for (int i = 1; i <= steps; ++i) trackball.move(from + (to - from) * (float(i) / steps), 0.01 * i);
  trackball.release(to, 1.0);  // after a pause: no spin
}

double angle_of(const glm::quat& q) { return qv::Rotation::from_quat(glm::dquat(q)).axis_angle().angle_rad; }

TEST(TrackballApi, DraggingDownTurnsTheFrontDown) {
  qv::VirtualTrackball trackball = make();
  EXPECT_TRUE(trackball.settings().spin);
  drag(trackball, {400, 300}, {400, 360});  // y down in window units
  const qv::Rotation r = trackball.rotation();
  const qv::Rotation::AxisAngle a = r.axis_angle();
  EXPECT_NEAR(a.axis.x, 1.0, 1e-6);  // (0, 0, 1) x (0, -d, z): about +x
  EXPECT_LT(r.apply({0, 0, 1}).y, 0.0);
  EXPECT_FALSE(trackball.spinning());
  EXPECT_FALSE(trackball.dragging());
}

TEST(TrackballApi, ShoemakesCentreToRimAngles) {
  qv::VirtualTrackball::Settings arcball;
  arcball.surface = qv::VirtualTrackball::Surface::arcball;
  qv::VirtualTrackball doubled = make(arcball);
  drag(doubled, {400, 300}, {400 + 240, 300});
  EXPECT_NEAR(angle_of(doubled.orientation()), kPi, 1e-3);
  qv::VirtualTrackball::Settings sphere;
  sphere.surface = qv::VirtualTrackball::Surface::sphere;
  qv::VirtualTrackball single = make(sphere);
  drag(single, {400, 300}, {400 + 240, 300});
  EXPECT_NEAR(angle_of(single.orientation()), kPi / 2, 1e-3);
  EXPECT_EQ(single.ball().radius_px, glm::vec2(240.0f));
  EXPECT_EQ(single.ball().center_px, glm::vec2(400.0f, 300.0f));
}

TEST(TrackballApi, TheBallCentreFollowsAPointUntilTheWindowCentreIsAskedBack) {
  qv::VirtualTrackball trackball = make();
  trackball.set_ball_center({100.0f, 120.0f});  // e.g. the projected model centre
  EXPECT_EQ(trackball.ball().center_px, glm::vec2(100.0f, 120.0f));
  trackball.set_viewport({1000.0f, 700.0f});  // a resize keeps the chosen centre
  EXPECT_EQ(trackball.ball().center_px, glm::vec2(100.0f, 120.0f));
  trackball.use_window_center();
  EXPECT_EQ(trackball.ball().center_px, glm::vec2(500.0f, 350.0f));
}

TEST(TrackballApi, TheCameraRotationTurnsTheDragAxisIntoTheWorld) {
  // A sideways drag turns about the camera's y; with the camera turned 90 degrees about x that is world z.
  qv::VirtualTrackball trackball = make();
  trackball.set_camera_rotation(glm::angleAxis(float(kPi / 2), glm::vec3(1, 0, 0)));
  drag(trackball, {400, 300}, {460, 300});
  EXPECT_NEAR(std::abs(trackball.rotation().axis_angle().axis.z), 1.0, 1e-6);
}

// Releases a flick at t = 0.1 s, then updates at `hz` up to 1.5 s.
glm::quat flick_then_spin(double hz) {
  qv::VirtualTrackball trackball = make();
  trackball.press({400, 300}, 0.0);
  for (int i = 1; i <= 10; ++i) trackball.move({400.0f + 8.0f * i, 300.0f}, 0.01 * i);
  trackball.release({480, 300}, 0.1);
  EXPECT_TRUE(trackball.spinning());
  for (double t = 0.1; t < 1.5; t += 1.0 / hz) trackball.update(t);
  trackball.update(1.5);
  return trackball.orientation();
}

TEST(TrackballApi, SpinIsTheSameAtEveryFrameRate) {
  const glm::quat at30 = flick_then_spin(30.0), at144 = flick_then_spin(144.0);
  EXPECT_LT(angle_of(glm::conjugate(at30) * at144), 1e-5);
  EXPECT_GT(angle_of(at30), 0.3);  // it did spin on after the drag's 80 px (about 0.34 rad)
}

TEST(TrackballApi, CancelRestoresThePressOrientationUndoAndRedo) {
  qv::VirtualTrackball trackball = make();
  drag(trackball, {400, 300}, {500, 250});
  const glm::quat after_drag = trackball.orientation();
  trackball.press({300, 300}, 2.0);
  trackball.move({350, 380}, 2.1);
  EXPECT_TRUE(trackball.cancel());
  EXPECT_EQ(trackball.orientation(), after_drag);  // bit for bit
  EXPECT_EQ(trackball.undo_depth(), 1u);
  EXPECT_TRUE(trackball.undo());
  EXPECT_EQ(trackball.orientation(), glm::quat(1, 0, 0, 0));
  EXPECT_TRUE(trackball.redo());
  EXPECT_EQ(trackball.orientation(), after_drag);
}

TEST(TrackballApi, SnapEndsExactlyOnAnAxisAlignedOrientation) {
  qv::VirtualTrackball trackball = make();
  trackball.set_orientation(glm::angleAxis(0.2f, glm::normalize(glm::vec3(1, 2, 0))));
  trackball.snap_to_nearest_canonical(0.0);
  EXPECT_TRUE(trackball.snapping());
  trackball.update(1.0);  // past snap_duration_s
  EXPECT_FALSE(trackball.snapping());
  EXPECT_EQ(std::abs(trackball.orientation().w), 1.0f);
}

// The turntable never rolls: after drags in every direction the model's up axis (y), seen on screen
// (camera = world here), has no sideways part; a quarter of the ball's radius sideways turns about y only.
TEST(TrackballApi, TheTurntableNeverRollsAndUprightRemovesARoll) {
  qv::VirtualTrackball::Settings turntable;
  turntable.mode = qv::VirtualTrackball::Mode::turntable;
  qv::VirtualTrackball trackball = make(turntable);
  const glm::vec2 moves[] = {{530, 410}, {250, 180}, {610, 220}, {300, 470}};
  glm::vec2 from(400, 300);
  for (const glm::vec2& to : moves) {
    drag(trackball, from, to);
    from = to;
    const glm::vec3 up_on_screen = trackball.orientation() * glm::vec3(0, 1, 0);
    EXPECT_NEAR(up_on_screen.x, 0.0f, 1e-5f);  // no part along the screen's horizontal: no roll
  }
  trackball.set_orientation(glm::angleAxis(0.4f, glm::vec3(0, 0, 1)));  // rolled about the view axis
  trackball.turn_upright(0.0);
  trackball.update(1.0);  // past snap_duration_s
  EXPECT_NEAR((trackball.orientation() * glm::vec3(0, 1, 0)).x, 0.0f, 1e-6f);
  EXPECT_TRUE(trackball.undo());
  EXPECT_NEAR(angle_of(trackball.orientation()), 0.4, 1e-6);
}

TEST(TrackballApi, CopiesAreIndependentAMovedFromOneStillWorks) {
  qv::VirtualTrackball a = make();
  drag(a, {400, 300}, {450, 300});
  qv::VirtualTrackball b = a;
  drag(b, {400, 300}, {400, 350});
  EXPECT_NE(a.orientation(), b.orientation());
  qv::VirtualTrackball c = std::move(a);
  EXPECT_NE(c.orientation(), glm::quat(1, 0, 0, 0));
  a.set_viewport(kWindow);  // a moved-from trackball is a default one
  drag(a, {400, 300}, {450, 300});
  EXPECT_GT(angle_of(a.orientation()), 0.1);
}

TEST(TrackballApi, BadSettingsAreRefusedAndKeepTheOldOnes) {
  qv::VirtualTrackball trackball;
  qv::VirtualTrackball::Settings bad;
  bad.gain = 0.0f;
  const qv::Status status = trackball.set_settings(bad);
  EXPECT_FALSE(status);
  EXPECT_NE(status.error().find("gain"), std::string::npos) << status.error();
  EXPECT_EQ(trackball.settings().gain, 1.0f);
  bad.gain = 1.0f;
  bad.radius_fraction = kNan;
  EXPECT_FALSE(trackball.set_settings(bad));
}

TEST(TrackballApi, NoInputMakesANaN) {
  qv::VirtualTrackball trackball;
  EXPECT_FALSE(trackball.press({400, 300}, 0.0));  // no viewport yet: ignored
  EXPECT_FALSE(trackball.dragging());
  trackball.set_viewport(kWindow);
  trackball.press({kNan, 300}, 0.0);
  trackball.move({400, kNan}, 0.01);
  trackball.move({1e30f, -1e30f}, 0.02);
  trackball.release({kNan, kNan}, 0.03);
  trackball.update(kNan);
  trackball.update(10.0);
  trackball.set_orientation(glm::quat(2, 0, 0, 0));  // renormalised
  const glm::quat q = trackball.orientation();
  EXPECT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
  EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
  trackball.set_viewport({0.0f, 0.0f});
  trackball.set_orientation(glm::quat(0, 0, 0, 0));
  EXPECT_NEAR(glm::length(trackball.orientation()), 1.0f, 1e-6f);
}

}  // namespace

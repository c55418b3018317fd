// Viewer::handle, the one entry for the window's input and a replayed script: what a user expects of each
// key in the key table, of a drag's end, of Esc, of undo, of typed orientations, of redraws and of the
// status line. No GL and no window: the viewer's logic runs on its own (the window test drives the rest).
#include "viewer/viewer.h"

#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "math/rotation_spec.h"

#include "lab/trackball_lab.h"
#include "math/quaternion.h"
#include "mesh/shapes.h"
#include "viewer/key_bindings.h"
#include "viewer/typing_filter.h"

namespace qv {
namespace {

using T = InputEvent::Type;

InputEvent pointer(T type, double t, float x, float y, MouseButton button = MouseButton::left) {
  InputEvent e;
  e.type = type;
  e.time_s = t;
  e.x = x;
  e.y = y;
  e.button = button;
  return e;
}

InputEvent key(const std::string& name, double t, Modifiers mods = {}) {
  InputEvent e;
  e.type = T::key;
  e.key = name;
  e.mods = mods;
  e.time_s = t;
  return e;
}

// A typed orientation as the Orientation panel asks for it: a command of its exact quaternion.
ViewerCommand orient(const std::string& spec, bool undo_step = true) {
  const Expected<ParsedRotation> parsed = parse_rotation_spec(spec);
  EXPECT_TRUE(parsed.has_value()) << spec;
  return SetOrientation{parsed ? glm::quat(parsed->rotation) : glm::quat(1, 0, 0, 0), undo_step};
}

const Modifiers kCtrl{false, true, false};

// A viewer with the bundled aircraft's geometry (no GL: only its bounds matter) in an 800x600 window.
struct ViewerTest : ::testing::Test {
  Viewer viewer;
  double t = 0.0;
  void SetUp() override {
    viewer.set_model(make_aircraft(), "aircraft.glb");
    viewer.set_window_size({800, 600});
    viewer.advance(0.0);
    TrackballSettings s = viewer.trackball().settings();
    s.spin = false;
    viewer.trackball().set_settings(s);
  }
  // A letter key acts once TypingFilter::kMaxGapS passed without another (typing_filter.h).
  bool handle(const InputEvent& e) {
    viewer.advance(e.time_s);
    const bool changed = viewer.handle(e);
    if (e.type == T::key) viewer.advance(e.time_s + TypingFilter::kMaxGapS);
    return changed;
  }
  // A drag from the ball's centre by (dx, dy) window units over 0.2 s, released where it last moved.
  void drag(float dx, float dy, int steps = 10) {
    const glm::vec2 c = viewer.trackball().ball().center_px;
    handle(pointer(T::press, t, c.x, c.y));
    for (int i = 1; i <= steps; ++i) handle(pointer(T::move, t += 0.02, c.x + dx * i / steps, c.y + dy * i / steps));
    handle(pointer(T::release, t, c.x + dx, c.y + dy));
    t += 0.5;
  }
  glm::quat q() const { return viewer.trackball().orientation(); }
};

float degrees_between(const glm::quat& a, const glm::quat& b) { return glm::degrees(angle_between(a, b)); }

TEST_F(ViewerTest, MovingAfterTheReleaseChangesNothing) {
  drag(60, 0);
  const glm::quat released = q();
  EXPECT_GT(degrees_between(released, glm::quat(1, 0, 0, 0)), 1.0f);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(handle(pointer(T::move, t += 0.01, 790.0f - 30.0f * i, 590.0f)));
  viewer.advance(t += 1.0);
  EXPECT_EQ(q(), released);
  EXPECT_FALSE(viewer.trackball().spinning());
}

// A damped spin ends once its ball's rim moves less than a pixel a frame at 60 Hz (60 px/s): the still
// frame then comes at once instead of after seconds of invisible turning.
TEST_F(ViewerTest, ADampedSpinEndsWhenItsRimMovesUnderAPixelAFrame) {
  TrackballSettings s = viewer.trackball().settings();
  s.spin = true;
  s.spin_half_life_s = 0.5f;
  viewer.trackball().set_settings(s);
  const glm::vec2 c = viewer.trackball().ball().center_px;
  handle(pointer(T::press, 0.0, c.x - 90, c.y));
  for (int i = 1; i <= 30; ++i) handle(pointer(T::move, 0.01 * i, c.x - 90 + 6.0f * i, c.y));
  handle(pointer(T::release, 0.30, c.x + 90, c.y));
  ASSERT_TRUE(viewer.trackball().spinning());
  const double rim_px = std::max(viewer.trackball().ball().radius_px.x, viewer.trackball().ball().radius_px.y);
  auto rim_px_s = [&] { return viewer.trackball().spin_speed_rad_s() * rim_px; };
  double t_s = 0.30, last_rim_px_s = rim_px_s();
  while (viewer.trackball().spinning() && t_s < 30.0) {
    last_rim_px_s = rim_px_s();
    viewer.advance(t_s += 0.01);
  }
  EXPECT_FALSE(viewer.trackball().spinning());
  EXPECT_GE(last_rim_px_s, 60.0);         // it was still visible a frame before it stopped
  EXPECT_LT(last_rim_px_s, 60.0 * 1.02);  // and no later than needed (0.01 s of decay is 1.4 %)
  EXPECT_FALSE(viewer.in_motion(t_s + Viewer::kStillDelayS));
}

// Play in a comparison (the copies replace the model) keeps the still picture, whatever a slow machine's
// interactive step; the same animation with the model shown draws interactive frames.
TEST_F(ViewerTest, APlayingComparisonKeepsTheStillPicture) {
  viewer.set_automatic_quality(true);
  viewer.interactive_quality().report_still(1000.0);  // slow: interactive frames from the first
  t = 5.0;
  viewer.request_animation_frame();
  viewer.advance(t);
  viewer.draw({0, 0});  // a frame's quality is chosen as it is drawn
  EXPECT_TRUE(viewer.frame_quality().interactive);
  viewer.set_hide_model(true);
  viewer.request_animation_frame();
  viewer.advance(t += 0.02);
  viewer.draw({0, 0});
  EXPECT_FALSE(viewer.frame_quality().interactive);
  EXPECT_EQ(viewer.frame_quality().scale, 1.0f);
}

TEST_F(ViewerTest, AFlicksSpinSpeedIsThePointersAngularSpeedOverItsLast100ms) {
  TrackballSettings s = viewer.trackball().settings();
  s.spin = true;
  s.spin_half_life_s = 0.0f;
  s.max_spin_deg_s = 100000.0f;
  viewer.trackball().set_settings(s);
  // A steady drag for 0.3 s; the orientation 0.1 s before the release and at it give the speed.
  const glm::vec2 c = viewer.trackball().ball().center_px;
  handle(pointer(T::press, 0.0, c.x - 90, c.y));
  glm::quat at_minus_100ms{1, 0, 0, 0};
  for (int i = 1; i <= 30; ++i) {
    handle(pointer(T::move, 0.01 * i, c.x - 90 + 6.0f * i, c.y));
    if (i == 20) at_minus_100ms = q();
  }
  const float expected_rad_s = angle_between(q(), at_minus_100ms) / 0.1f;
  handle(pointer(T::release, 0.30, c.x - 90 + 180, c.y));
  ASSERT_TRUE(viewer.trackball().spinning());
  viewer.advance(0.31);
  EXPECT_NEAR(viewer.trackball().spin_speed_rad_s(), expected_rad_s, 0.02 * expected_rad_s);
}

TEST_F(ViewerTest, HoldingTheButtonStillDrawsNothing) {
  const glm::vec2 c = viewer.trackball().ball().center_px;
  handle(pointer(T::press, 0.0, c.x, c.y));
  EXPECT_TRUE(handle(pointer(T::move, 0.1, c.x + 40, c.y)));
  viewer.draw({0, 0});  // the host drew the change
  EXPECT_FALSE(viewer.needs_redraw()) << "a drag alone must not keep the host drawing";
  EXPECT_FALSE(viewer.animating());
  EXPECT_FALSE(handle(pointer(T::move, 0.5, c.x + 40, c.y)));  // the same place again
  viewer.advance(2.0);
  EXPECT_FALSE(viewer.needs_redraw());
}

TEST_F(ViewerTest, EscCancelsADragElseClosesTheHelpAndNeverQuits) {
  drag(50, 20);
  const glm::quat before = q();
  const glm::vec2 c = viewer.trackball().ball().center_px;
  handle(pointer(T::press, t, c.x, c.y));
  handle(pointer(T::move, t += 0.05, c.x + 100, c.y + 100));
  ASSERT_GT(degrees_between(q(), before), 1.0f);
  handle(key("escape", t));
  EXPECT_EQ(q(), before);  // bit for bit
  EXPECT_FALSE(viewer.trackball().dragging());
  viewer.settings().show_help = true;
  handle(key("escape", t += 0.1));
  EXPECT_FALSE(viewer.settings().show_help);
  for (int i = 0; i < 3; ++i) handle(key("escape", t += 0.1));
  EXPECT_FALSE(viewer.take_requests().quit);
  handle(key("q", t, kCtrl));
  EXPECT_TRUE(viewer.take_requests().quit);
}

TEST_F(ViewerTest, OneUndoHistoryForEveryOrientationChange) {
  handle(key("r", t));
  drag(80, 0);
  const glm::quat a = q();
  drag(0, 60);
  const glm::quat b = q();
  handle(key("5", t));  // the top view
  const glm::quat top = q();
  ASSERT_GT(degrees_between(top, b), 1.0f);
  handle(key("z", t, kCtrl));
  EXPECT_EQ(q(), b) << "undo after a view key returns to the last drag's result";
  handle(key("z", t, kCtrl));
  EXPECT_EQ(q(), a);
  handle(key("y", t, kCtrl));
  EXPECT_EQ(q(), b);
  handle(key("y", t, kCtrl));
  EXPECT_EQ(q(), top);
  // A new change after an undo drops the redo branch, and only it.
  handle(key("z", t, kCtrl));
  viewer.run(orient("axis:1,0,0:30"), t);
  const glm::quat typed = q();
  EXPECT_LT(degrees_between(typed, glm::angleAxis(glm::radians(30.0f), glm::vec3(1, 0, 0))), 1e-4f);
  EXPECT_EQ(viewer.trackball().redo_depth(), 0u);
  handle(key("z", t, kCtrl));
  EXPECT_EQ(q(), b);
  handle(key("z", t, kCtrl));
  EXPECT_EQ(q(), a);
  handle(key("z", t, kCtrl));
  EXPECT_EQ(q(), glm::quat(1, 0, 0, 0));
  // A slider's live value is no step of its own.
  const std::size_t depth = viewer.trackball().undo_depth();
  viewer.run(orient("axis:0,1,0:10", false), t);
  viewer.run(orient("axis:0,1,0:20", false), t);
  EXPECT_EQ(viewer.trackball().undo_depth(), depth);
}

// R returns to the start view of everything that turns the model: the trackball and the arbitrary-axis turn.
TEST_F(ViewerTest, ResetAlsoUndoesTheArbitraryAxisTurn) {
  AxisDemoSettings& demo = viewer.settings().axis_demo;
  demo.enabled = true;
  demo.animate = true;
  demo.angle_deg = 75.0f;
  drag(60, 20);
  handle(key("r", t));
  EXPECT_EQ(q(), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(demo.angle_deg, 0.0f);
  EXPECT_FALSE(demo.animate) << "an animated turn would carry on from the start view at once";
  EXPECT_EQ(viewer.axis_demo_rotation(), glm::quat(1, 0, 0, 0));
}

TEST_F(ViewerTest, StatusMessagesExpireOrGoWhenTheirFactChanges) {
  viewer.set_status("rotation centre at (1, 2, 3)");
  handle(key("r", 0.1));
  EXPECT_EQ(viewer.status(), "") << "R moves the rotation centre back: the notice is stale";
  viewer.advance(10.0);
  viewer.set_status("saved /tmp/quatview-1.png");
  viewer.advance(10.0 + Viewer::kStatusLifetimeS * 0.5);
  EXPECT_EQ(viewer.status(), "saved /tmp/quatview-1.png");
  viewer.advance(10.0 + Viewer::kStatusLifetimeS + 0.1);
  EXPECT_EQ(viewer.status(), "");
}

// Every key in the key table does what its description says.
TEST_F(ViewerTest, EveryKeyInTheTableActs) {
  std::set<ViewerAction> checked;
  for (const KeyBinding& b : key_bindings()) {
    Viewer v;
    v.set_model(make_aircraft(), "aircraft.glb");
    v.set_window_size({800, 600});
    v.advance(0.0);
    const Modifiers mods{b.shift, b.ctrl, false};
    const TrackballSettings before = v.trackball().settings();
    const ViewerSettings view_before = v.settings();
    const float zoom_before = v.camera_state().zoom;
    // Give undo something to undo, and redo something to redo.
    v.run(orient("axis:0,0,1:40"), 0.0);
    if (b.action == ViewerAction::redo) v.handle(key("z", 0.0, kCtrl));
    const glm::quat start = v.trackball().orientation();
    v.handle(key(b.key, 1.0, mods));
    v.advance(5.0);  // animations (snap) finish
    const HostRequests requests = v.take_requests();
    const TrackballSettings& after = v.trackball().settings();
    const glm::quat now = v.trackball().orientation();
    using A = ViewerAction;
    SCOPED_TRACE(b.label);
    switch (b.action) {
      case A::cancel:
        EXPECT_EQ(now, start);
        EXPECT_FALSE(requests.quit);
        break;
      case A::quit: EXPECT_TRUE(requests.quit); break;
      case A::reset: EXPECT_EQ(now, glm::quat(1, 0, 0, 0)); break;
      case A::undo: EXPECT_EQ(now, glm::quat(1, 0, 0, 0)); break;
      case A::redo:
        EXPECT_LT(degrees_between(now, glm::angleAxis(glm::radians(40.0f), glm::vec3(0, 0, 1))), 1e-4f);
        break;
      case A::snap_canonical: EXPECT_EQ(now, glm::quat(1, 0, 0, 0)); break;  // 40 deg about z snaps back
      case A::upright: {
        // The roll undone as the camera sees it: the model's up in the camera's vertical plane (no screen-x).
        const glm::vec3 up_seen = v.view_tilt() * (now * glm::vec3(0, 1, 0));
        EXPECT_NEAR(up_seen.x, 0.0f, 1e-5f);
        EXPECT_GT(up_seen.y, 0.9f);
        break;
      }
      case A::view_front: EXPECT_EQ(now, glm::quat(1, 0, 0, 0)); break;
      case A::view_back: EXPECT_NEAR(degrees_between(now, glm::quat(1, 0, 0, 0)), 180.0f, 1e-3f); break;
      case A::view_right:
        // The model's +x faces the viewer (+z).
        EXPECT_LT(glm::length(now * glm::vec3(1, 0, 0) - glm::vec3(0, 0, 1)), 1e-5f);
        break;
      case A::view_left: EXPECT_LT(glm::length(now * glm::vec3(-1, 0, 0) - glm::vec3(0, 0, 1)), 1e-5f); break;
      case A::view_top: EXPECT_LT(glm::length(now * glm::vec3(0, 1, 0) - glm::vec3(0, 0, 1)), 1e-5f); break;
      case A::view_bottom: EXPECT_LT(glm::length(now * glm::vec3(0, -1, 0) - glm::vec3(0, 0, 1)), 1e-5f); break;
      case A::cycle_mode: EXPECT_NE(after.mode, before.mode); break;
      case A::cycle_angle_rule: EXPECT_NE(after.angle, before.angle); break;
      case A::cycle_surface: EXPECT_NE(after.surface, before.surface); break;
      case A::toggle_ellipse: EXPECT_NE(after.ball, before.ball); break;
      case A::toggle_spin: EXPECT_NE(after.spin, before.spin); break;
      case A::cycle_frame: EXPECT_NE(after.frame, before.frame); break;
      case A::toggle_axis_snap: EXPECT_NE(after.snap_deg, before.snap_deg); break;
      case A::toggle_overlay: EXPECT_NE(v.settings().show_overlay, view_before.show_overlay); break;
      case A::cycle_camera: EXPECT_EQ(v.camera_state().file_camera, -1); break;  // the aircraft has none
      case A::toggle_shading: EXPECT_NE(v.settings().shading, view_before.shading); break;
      case A::toggle_camera_angle:
        EXPECT_NE(v.settings().camera_angle, view_before.camera_angle);
        EXPECT_EQ(now, start);  // the camera turns, not the model
        break;
      case A::toggle_panels: EXPECT_NE(v.settings().show_panels, view_before.show_panels); break;
      case A::toggle_help: EXPECT_NE(v.settings().show_help, view_before.show_help); break;
      case A::screenshot: EXPECT_TRUE(requests.screenshot && requests.screenshot_with_panels); break;
      case A::screenshot_no_panels: EXPECT_TRUE(requests.screenshot && !requests.screenshot_with_panels); break;
      case A::toggle_recording: EXPECT_TRUE(requests.toggle_recording); break;
      case A::reload: EXPECT_TRUE(v.loading() || v.status().find("aircraft.glb") != std::string::npos); break;
      case A::zoom_in: EXPECT_GT(v.camera_state().zoom, zoom_before); break;
      case A::zoom_out: EXPECT_LT(v.camera_state().zoom, zoom_before); break;
    }
    checked.insert(b.action);
  }
  EXPECT_EQ(checked.size(), static_cast<std::size_t>(ViewerAction::zoom_out) + 1) << "an action without a key";
}

TEST(ViewerCameraAngle, TheViewerStartsAtTheSettingsTablesDefaultAngle) {
  // Two places hold the viewer's defaults (the settings table's values and ViewerSettings): they agree.
  EXPECT_EQ(SettingValues{}.camera_angle, ViewerSettings{}.camera_angle);
  EXPECT_EQ(SettingValues{}.interactive_frames, ViewerSettings{}.interactive_frames);
  Viewer v;
  EXPECT_EQ(v.settings().camera_angle, CameraAngle::three_quarter);
  EXPECT_EQ(v.view_tilt(), camera_angle_tilt(CameraAngle::three_quarter));
  EXPECT_EQ(v.trackball().orientation(), glm::quat(1, 0, 0, 0));  // the identity stays the identity
}

TEST_F(ViewerTest, VAndTheSettingTurnTheCameraAndTheTrackballsAxesWithIt) {
  handle(key("v", 0.1));
  EXPECT_EQ(viewer.settings().camera_angle, CameraAngle::straight_on);
  EXPECT_EQ(viewer.view_tilt(), glm::quat(1, 0, 0, 0));
  viewer.advance(0.2);
  EXPECT_EQ(viewer.trackball().camera_rotation(), glm::quat(1, 0, 0, 0));
  EXPECT_NE(viewer.flash().find("view: straight-on"), std::string::npos) << viewer.flash();
  // The same through a "set" line's command.
  SettingsChange change;
  change.values.camera_angle = CameraAngle::three_quarter;
  change.fields = setting_bit("camera_angle");
  viewer.run(ChangeSettings{change}, 0.3);
  viewer.advance(0.4);
  EXPECT_EQ(viewer.view_tilt(), camera_angle_tilt(CameraAngle::three_quarter));
  EXPECT_EQ(viewer.trackball().camera_rotation(), glm::conjugate(camera_angle_tilt(CameraAngle::three_quarter)));
  EXPECT_EQ(q(), glm::quat(1, 0, 0, 0));
}

TEST_F(ViewerTest, TheWheelZoomsAndARightDragPans) {
  const float zoom = viewer.camera_state().zoom;
  InputEvent wheel = pointer(T::scroll, 0.1, 400, 300);
  wheel.scroll_y = 2.0;
  handle(wheel);
  EXPECT_NEAR(viewer.camera_state().zoom, zoom * 1.21f, 1e-5f);
  handle(pointer(T::press, 0.2, 400, 300, MouseButton::right));
  handle(pointer(T::move, 0.3, 450, 300));
  handle(pointer(T::release, 0.3, 450, 300, MouseButton::right));
  EXPECT_LT(viewer.camera_state().pan.x, 0.0f);  // the model follows the pointer to the right
  EXPECT_EQ(q(), glm::quat(1, 0, 0, 0));         // a pan is no rotation
}

}  // namespace
}  // namespace qv

namespace qv {
namespace {

// C steps from the framing through each camera the drawn scene places (skipping one it does not) and
// back; the view is then the camera's: its eye at the node's position, looking down the node's -Z.
TEST(ViewerCameras, CStepsThroughTheFilesPlacedCamerasAndBack) {
  Viewer viewer;
  ModelSummary summary;
  CameraSummary front;
  front.type = "perspective";
  front.yfov_deg = 40.0;
  front.znear = 0.1;
  front.placed = true;
  front.position = {0.0, 0.0, 30.0};
  CameraSummary unplaced = front;
  unplaced.placed = false;
  CameraSummary top;  // looking straight down: its -Z is world -Y
  top.type = "orthographic";
  top.ymag = 5.0;
  top.znear = 0.1;
  top.zfar = 100.0;
  top.placed = true;
  top.position = {0.0, 40.0, 0.0};
  top.rotation = glm::angleAxis(glm::radians(-90.0), glm::dvec3(1, 0, 0));
  summary.cameras = {front, unplaced, top};
  viewer.set_model(make_aircraft(), "aircraft.glb", {}, summary);
  viewer.set_window_size({800, 600});
  viewer.advance(0.0);
  const glm::vec3 framing_eye = viewer.camera_view().eye;

  auto press_c = [&](double t) {
    InputEvent e;
    e.type = InputEvent::Type::key;
    e.key = "c";
    e.time_s = t;
    viewer.handle(e);
    viewer.advance(t + TypingFilter::kMaxGapS);
  };
  press_c(1.0);
  EXPECT_EQ(viewer.camera_state().file_camera, 0);
  EXPECT_EQ(viewer.camera_view().eye, glm::vec3(0, 0, 30));
  press_c(2.0);
  EXPECT_EQ(viewer.camera_state().file_camera, 2);  // camera 1 is not in the drawn scene
  // The world origin is 40 below the top camera: straight ahead, 40 units in (view z = -40).
  const glm::vec4 origin = viewer.camera_view().view * glm::vec4(0, 0, 0, 1);
  EXPECT_LT(glm::distance(glm::vec3(origin), glm::vec3(0, 0, -40)), 1e-4f);
  EXPECT_EQ(viewer.action_state(ViewerAction::cycle_camera), "camera 2 (orthographic)");
  // The trackball's camera-space axes are that camera's: its up, world −Z for a camera looking down, is
  // what a horizontal drag turns about.
  const glm::quat camera = viewer.trackball().camera_rotation();
  EXPECT_LT(glm::length(camera * glm::vec3(0, 1, 0) - glm::vec3(0, 0, -1)), 1e-5f);
  EXPECT_LT(glm::length(camera * glm::vec3(0, 0, 1) - glm::vec3(0, 1, 0)), 1e-5f);  // towards the eye
  press_c(3.0);
  EXPECT_EQ(viewer.trackball().camera_rotation(), glm::conjugate(viewer.view_tilt()));  // the framing's again
  EXPECT_EQ(viewer.camera_state().file_camera, -1);
  EXPECT_EQ(viewer.camera_view().eye, framing_eye);
  // The trackball still turns the model in front of the file's camera.
  press_c(4.0);
  viewer.run(orient("axis:0,1,0:90"), 5.0);
  EXPECT_LT(glm::length(viewer.trackball().orientation() * glm::vec3(1, 0, 0) - glm::vec3(0, 0, -1)), 1e-5f);
  EXPECT_EQ(viewer.camera_state().file_camera, 0);
}

}  // namespace
}  // namespace qv

namespace qv {
namespace {

// The lab replays the last drag as it was made: every event, the ball centred, its radius and the
// orientation at the press kept; replayed through the lab's variant of the current settings it ends where
// the viewer ended.
TEST_F(ViewerTest, TheLastDragIsKeptForTheLab) {
  EXPECT_FALSE(viewer.last_drag().has_value());
  drag(60, -40, 12);
  const glm::quat after_first = q();
  drag(-30, 25, 8);
  ASSERT_TRUE(viewer.last_drag().has_value());
  const LabDrag& d = *viewer.last_drag();
  EXPECT_EQ(d.path.points.size(), 8u + 2u);  // press, 8 moves, release
  EXPECT_LT(degrees_between(d.start, after_first), 1e-5f);
  drag(0, 0, 0);  // a click is no drag: the record stays
  EXPECT_EQ(viewer.last_drag()->path.points.size(), 10u);
  EXPECT_EQ(d.camera_rotation, glm::conjugate(camera_angle_tilt(CameraAngle::three_quarter)));
  const LabResult r = run_trackball_lab(d.path, d.radius_fraction, d.start, d.camera_rotation);
  const TrackballSettings& s = viewer.trackball().settings();
  for (const LabMeasures& m : r.variants) {
    if (m.variant.settings.surface == s.surface && m.variant.settings.angle == s.angle &&
        m.variant.settings.mode == s.mode) {
      EXPECT_LT(degrees_between(m.end, q()), 1e-3f) << m.variant.name;
    }
  }
}

}  // namespace
}  // namespace qv

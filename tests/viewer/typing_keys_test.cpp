// Keys act on what is under the pointer, and typing that missed its field flips no mode
// (viewer/typing_filter.h): through Viewer::handle, the window's and a replay's one entry for input.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mesh/shapes.h"
#include "viewer/typing_filter.h"
#include "viewer/viewer.h"

namespace qv {
namespace {

InputEvent key(const std::string& name, double t, Modifiers mods = {}) { return key_event(name, t, mods); }

struct TypingKeysTest : ::testing::Test {
  Viewer viewer;
  void SetUp() override {
    viewer.set_model(make_aircraft(), "aircraft.glb");
    viewer.set_window_size({800, 600});
    viewer.advance(0.0);
  }
  const TrackballSettings& settings() const { return viewer.trackball().settings(); }
};

TEST(TextKeys, LettersDigitsAndPunctuationTypeCtrlFKeysAndEscDoNot) {
  for (const char* k : {"a", "m", "z", "0", "9", "kp5", "space", "minus", "equal", "period", "slash"})
    EXPECT_TRUE(is_text_key(key(k, 0.0))) << k;
  EXPECT_TRUE(is_text_key(key("a", 0.0, {true, false, false}))) << "Shift+A types a capital";
  for (const char* k : {"escape", "f1", "f12", "tab", "enter", "left", "backspace"})
    EXPECT_FALSE(is_text_key(key(k, 0.0))) << k;
  EXPECT_FALSE(is_text_key(key("z", 0.0, {false, true, false})));
  EXPECT_FALSE(is_text_key(key("a", 0.0, {false, false, true})));
}

TEST_F(TypingKeysTest, OverAPanelALetterNeverReachesTheViewButCtrlFKeysAndEscDo) {
  const DragMode mode = settings().mode;
  viewer.handle(key("m", 1.0), /*ui_captured_mouse=*/true);
  viewer.advance(2.0);
  EXPECT_EQ(settings().mode, mode);
  viewer.handle(key("f1", 2.0), true);
  EXPECT_TRUE(viewer.settings().show_help);
  viewer.handle(key("escape", 2.5), true);
  EXPECT_FALSE(viewer.settings().show_help);
  viewer.handle(key("5", 3.0));  // over the view: the top view
  viewer.advance(3.5);
  ASSERT_GT(viewer.trackball().undo_depth(), 0u);
  viewer.handle(key("z", 4.0, {false, true, false}), true);  // Ctrl+Z over a panel undoes it
  EXPECT_EQ(viewer.trackball().orientation(), glm::quat(1, 0, 0, 0));
  viewer.handle(key("q", 5.0, {false, true, false}), true, /*ui_captured_keyboard=*/true);
  EXPECT_TRUE(viewer.take_requests().quit) << "a text field never keeps Ctrl+Q";
}

TEST_F(TypingKeysTest, OverTheViewALetterActsOnceNoOtherFollowsWithinTheGap) {
  const DragMode mode = settings().mode;
  viewer.handle(key("m", 1.0));
  viewer.advance(1.0 + TypingFilter::kMaxGapS * 0.5);
  EXPECT_EQ(settings().mode, mode) << "held: it may be the start of typing";
  viewer.advance(1.0 + TypingFilter::kMaxGapS);
  EXPECT_NE(settings().mode, mode);
}

// Two or three quick mode keys (M then A, 50 ms apart) are still mode keys: a burst is four.
TEST_F(TypingKeysTest, AFewQuickModeKeysAllAct) {
  const TrackballSettings before = settings();
  viewer.handle(key("m", 1.0));
  viewer.handle(key("a", 1.05));
  viewer.handle(key("b", 1.10));
  viewer.advance(2.0);
  EXPECT_NE(settings().mode, before.mode);
  EXPECT_NE(settings().angle, before.angle);
  EXPECT_NE(settings().surface, before.surface);
}

// A path typed after a click that missed its field: 12 ms a key, as xdotool types.
TEST_F(TypingKeysTest, ABurstOfTypingFlipsNoModeAndTheStatusLineSaysSo) {
  const TrackballSettings before = settings();
  const ViewerSettings view_before = viewer.settings();
  const std::string typed = "mabepfxolcsu123h";
  double t = 1.0;
  for (char c : typed) {
    viewer.handle(key(std::string(1, c), t));
    viewer.advance(t += 0.012);
  }
  viewer.advance(t + 1.0);
  EXPECT_EQ(settings().mode, before.mode);
  EXPECT_EQ(settings().angle, before.angle);
  EXPECT_EQ(settings().surface, before.surface);
  EXPECT_EQ(settings().spin, before.spin);
  EXPECT_EQ(settings().snap_deg, before.snap_deg);
  EXPECT_EQ(viewer.settings().show_help, view_before.show_help);
  EXPECT_EQ(viewer.settings().show_overlay, view_before.show_overlay);
  EXPECT_EQ(viewer.trackball().orientation(), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(viewer.trackball().undo_depth(), 0u);
  EXPECT_NE(viewer.status().find("typing ignored: " + std::to_string(typed.size()) + " keys"), std::string::npos)
      << viewer.status();
  // After a pause a key is a mode key again.
  viewer.handle(key("m", t + 2.0));
  viewer.advance(t + 3.0);
  EXPECT_NE(settings().mode, before.mode);
}

// Holding + repeats it (X: after 660 ms, 25 a second): each repeat zooms, while the key is held.
TEST_F(TypingKeysTest, AnAutoRepeatIsNoBurst) {
  const float zoom = viewer.camera_state().zoom;
  viewer.handle(key("equal", 1.0));
  double t = 1.66;
  for (int i = 0; i < 6; ++i, t += 0.04) {
    viewer.advance(t);
    viewer.handle(key("equal", t));
  }
  viewer.advance(t);
  EXPECT_NEAR(viewer.camera_state().zoom, zoom * std::pow(1.25f, 7.0f), 1e-3f * zoom)
      << "the first press and six repeats, the repeats acting before the key is let go";
  EXPECT_EQ(viewer.status(), "");
}

// A recorded script replays what the window did: the decision depends on the events' times only, not
// on how often frames come between them.
TEST(TypingKeysReplay, FramesBetweenTheEventsChangeNothing) {
  std::vector<InputEvent> keys;
  double t = 0.5;
  const auto add = [&](std::initializer_list<const char*> names, double pause_s, double apart_s) {
    t += pause_s - apart_s;
    for (const char* k : names) keys.push_back(key(k, t += apart_s));
  };
  add({"m", "a", "b"}, 0.3, 0.3);             // slow: mode keys
  add({"e", "p", "x", "o", "l"}, 0.3, 0.03);  // a burst
  add({"f", "5"}, 0.3, 0.3);                  // slow again
  add({"x", "m"}, 0.3, 0.06);                 // two quick ones
  const auto run = [&](double frame_s) {
    Viewer v;
    v.set_model(make_aircraft(), "aircraft.glb");
    v.set_window_size({800, 600});
    v.advance(0.0);
    double now = 0.0;
    for (const InputEvent& e : keys) {
      if (frame_s > 0.0)
        for (; now + frame_s < e.time_s; now += frame_s) v.advance(now + frame_s);
      v.handle(e);
    }
    v.advance(t + 1.0);
    return std::make_pair(v.trackball().settings(), v.trackball().orientation());
  };
  const auto without_frames = run(0.0), at_60_hz = run(1.0 / 60.0), at_7_hz = run(1.0 / 7.0);
  for (const auto& other : {at_60_hz, at_7_hz}) {
    EXPECT_EQ(other.first.mode, without_frames.first.mode);
    EXPECT_EQ(other.first.angle, without_frames.first.angle);
    EXPECT_EQ(other.first.surface, without_frames.first.surface);
    EXPECT_EQ(other.first.frame, without_frames.first.frame);
    EXPECT_EQ(other.first.snap_deg, without_frames.first.snap_deg);
    EXPECT_EQ(other.second, without_frames.second);
  }
  // What the keys did, worked out by hand: M, A, B, F, 5 and the quick X, M acted; E P X O L did not.
  const TrackballSettings defaults;
  EXPECT_EQ(without_frames.first.mode, DragMode::turntable) << "M twice: absolute, incremental, turntable";
  EXPECT_NE(without_frames.first.angle, defaults.angle);
  EXPECT_NE(without_frames.first.surface, defaults.surface);
  EXPECT_NE(without_frames.first.frame, defaults.frame);
  EXPECT_NE(without_frames.first.snap_deg, defaults.snap_deg);
}

}  // namespace
}  // namespace qv

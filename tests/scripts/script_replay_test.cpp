// A script replayed through Viewer::handle gives the same state as calling the Trackball directly,
// survives a record/parse round trip and the recorder's own output, and STATE.json reports that state
// under its documented keys. The viewer runs without GL and without a model: the ball is the window's.
#include "scripts/script_replay.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "json/json_writer.h"
#include "math/quaternion.h"
#include "scripts/script_recorder.h"
#include "scripts/state_json.h"

namespace qv {
namespace {

EventScript parse(const std::string& text) {
  Expected<EventScript> r = parse_event_script(text);
  EXPECT_TRUE(r.has_value()) << r.error().message;
  return r.has_value() ? *r : EventScript{};
}

const char* kFlick =
    "{\"t\":0,\"event\":\"size\",\"width\":800,\"height\":600}\n"
    "{\"t\":0,\"event\":\"set\",\"variant\":\"incremental\",\"surface\":\"bell\",\"half_life_s\":0}\n"
    "{\"t\":0,\"event\":\"press\",\"x\":400,\"y\":300}\n"
    "{\"t\":0.016,\"event\":\"move\",\"x\":410,\"y\":300}\n"
    "{\"t\":0.032,\"event\":\"move\",\"x\":420,\"y\":300}\n"
    "{\"t\":0.032,\"event\":\"release\",\"x\":420,\"y\":300}\n"
    "{\"t\":2.0,\"event\":\"frame\"}\n";

struct Replayed {
  std::unique_ptr<Viewer> viewer = std::make_unique<Viewer>();
  double end_time_s = 0.0;
  const Trackball& trackball() const { return viewer->trackball(); }
};

Replayed replay(const EventScript& script) {
  Replayed r;
  r.viewer->set_window_size({800, 600});
  r.end_time_s = replay_event_script(script, *r.viewer, {0, 0});
  return r;
}
Replayed replay(const std::string& text) { return replay(parse(text)); }

TEST(ScriptReplay, EqualsCallingTheTrackballDirectly) {
  const Replayed r = replay(kFlick);
  Trackball direct;
  TrackballSettings s;
  s.mode = DragMode::incremental;
  s.spin_half_life_s = 0.0f;
  direct.set_settings(s);
  direct.set_viewport({800, 600});
  // The viewer's camera looks from its default angle: the trackball's axes are that camera's.
  direct.set_camera_rotation(glm::conjugate(camera_angle_tilt(SettingValues{}.camera_angle)));
  direct.press({400, 300}, {}, 0.0);
  direct.move({410, 300}, 0.016);
  direct.move({420, 300}, 0.032);
  direct.release({420, 300}, 0.032);
  direct.update(2.0);
  EXPECT_EQ(r.end_time_s, 2.0);
  EXPECT_TRUE(r.trackball().spinning());
  EXPECT_EQ(r.trackball().orientation(), direct.orientation());
  // It kept spinning from the release (t = 0.032) to t = 2 at constant speed (half_life_s 0).
  std::string until_release(kFlick);
  until_release.resize(until_release.find("{\"t\":2.0"));
  const glm::quat at_release = replay(until_release).trackball().orientation();
  const glm::dquat d = glm::dquat(r.trackball().orientation()) * glm::conjugate(glm::dquat(at_release));
  const double turned = 2 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::fabs(d.w));
  const double expected = std::fmod(r.trackball().spin_speed_rad_s() * (2.0 - 0.032), 2 * M_PI);
  EXPECT_NEAR(turned, expected > M_PI ? 2 * M_PI - expected : expected, 1e-4);
  EXPECT_GT(r.trackball().spin_speed_rad_s(), 1.0);
}

TEST(ScriptReplay, FormattingAndParsingAgainGivesTheSameState) {
  const EventScript original = parse(kFlick);
  const EventScript again = parse(format_event_script(original));
  EXPECT_EQ(replay(original).trackball().orientation(), replay(again).trackball().orientation());
}

TEST(ScriptReplay, EscapeDuringADragRestoresThePressOrientation) {
  const Replayed before = replay(
      "{\"t\":0,\"event\":\"set\",\"spin\":false}\n"
      "{\"t\":0,\"event\":\"press\",\"x\":400,\"y\":300}\n"
      "{\"t\":0.1,\"event\":\"release\",\"x\":300,\"y\":200}\n");
  const Replayed after = replay(
      "{\"t\":0,\"event\":\"set\",\"spin\":false}\n"
      "{\"t\":0,\"event\":\"press\",\"x\":400,\"y\":300}\n"
      "{\"t\":0.1,\"event\":\"release\",\"x\":300,\"y\":200}\n"
      "{\"t\":0.2,\"event\":\"press\",\"x\":100,\"y\":100}\n"
      "{\"t\":0.3,\"event\":\"move\",\"x\":700,\"y\":500}\n"
      "{\"t\":0.4,\"event\":\"key\",\"key\":\"escape\"}\n");
  EXPECT_NE(before.trackball().orientation(), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(after.trackball().orientation(), before.trackball().orientation());
  EXPECT_FALSE(after.trackball().dragging());
  EXPECT_FALSE(after.viewer->take_requests().quit);
}

TEST(ScriptReplay, KeysUndoRedoResetAndSnapAreTheWindowsKeys) {
  const std::string drag =
      "{\"t\":0,\"event\":\"set\",\"spin\":false,\"snap_duration_s\":0.5}\n"
      "{\"t\":0,\"event\":\"press\",\"x\":400,\"y\":300}\n"
      "{\"t\":0.1,\"event\":\"release\",\"x\":430,\"y\":290}\n";
  const std::string ctrl_z = "{\"t\":1,\"event\":\"key\",\"key\":\"z\",\"mods\":[\"ctrl\"]}\n";
  const glm::quat dragged = replay(drag).trackball().orientation();
  EXPECT_EQ(replay(drag + ctrl_z).trackball().orientation(), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(replay(drag + "{\"t\":1,\"event\":\"key\",\"key\":\"u\"}\n").trackball().orientation(),
            glm::quat(1, 0, 0, 0));
  EXPECT_EQ(replay(drag + ctrl_z + "{\"t\":1,\"event\":\"key\",\"key\":\"y\",\"mods\":[\"ctrl\"]}\n")
                .trackball()
                .orientation(),
            dragged);
  EXPECT_EQ(replay(drag + ctrl_z + "{\"t\":1,\"event\":\"key\",\"key\":\"z\",\"mods\":[\"ctrl\",\"shift\"]}\n")
                .trackball()
                .orientation(),
            dragged);
  EXPECT_EQ(replay(drag + "{\"t\":1,\"event\":\"key\",\"key\":\"r\"}\n").trackball().orientation(),
            glm::quat(1, 0, 0, 0));
  // S acts 0.1 s after its line (a letter key waits to see it is no typing: viewer/typing_filter.h) and
  // the snap animation takes 0.5 s: half way at t = 1.35, exactly canonical (here the identity) by 1.6.
  const std::string snap = drag + "{\"t\":1,\"event\":\"key\",\"key\":\"s\"}\n";
  EXPECT_TRUE(replay(snap + "{\"t\":1.35,\"event\":\"frame\"}\n").trackball().snapping());
  const Replayed done = replay(snap + "{\"t\":1.6,\"event\":\"frame\"}\n");
  EXPECT_FALSE(done.trackball().snapping());
  EXPECT_EQ(done.trackball().orientation(), glm::quat(1, 0, 0, 0));
}

TEST(ScriptReplay, ASetLineWithARadiusStopsTheBallFollowingTheModel) {
  const Replayed r = replay("{\"t\":0,\"event\":\"set\",\"radius_fraction\":0.5}\n");
  EXPECT_FALSE(r.viewer->settings().ball_follows_model);
  EXPECT_NEAR(r.trackball().ball().radius_px.x, 0.5f * 300.0f, 1e-3f);
}

// The recorder keeps what the viewer acted on, and its script replays to the viewer's own state.
TEST(ScriptRecorder, ARecordingReplaysToTheStateTheViewerHad) {
  Viewer live;
  live.set_window_size({800, 600});
  ScriptRecorder recorder;
  const double t0 = 100.0;  // a host clock that did not start at 0
  recorder.start({800, 600}, {live.trackball().settings(), live.settings().interactive_frames},
                 live.settings().ball_follows_model, t0);
  auto feed = [&](InputEvent e, bool captured = false) {
    e.time_s += t0;
    live.advance(e.time_s);
    recorder.record(e, captured);
    live.handle(e, captured, captured);
  };
  auto pointer = [](InputEvent::Type type, double t, float x, float y, MouseButton b = MouseButton::left) {
    InputEvent e;
    e.type = type;
    e.time_s = t;
    e.x = x;
    e.y = y;
    e.button = b;
    return e;
  };
  using T = InputEvent::Type;
  feed(pointer(T::move, 0.00, 380, 290));  // a hover: dropped
  feed(pointer(T::press, 0.05, 400, 300));
  for (int i = 1; i <= 20; ++i) feed(pointer(T::move, 0.05 + 0.01 * i, 400.0f + 6.0f * i, 300.0f - 2.0f * i));
  feed(pointer(T::release, 0.30, 520, 260));
  feed(pointer(T::press, 0.5, 10, 10), true);  // on a panel: the viewer ignored it
  feed(pointer(T::release, 0.6, 10, 10), true);
  InputEvent key;
  key.type = T::key;
  key.key = "3";
  key.time_s = 0.7;
  feed(key);
  InputEvent f9 = key;
  f9.key = "f9";  // the host's own key: not in the script
  feed(f9);
  // The Trackball panel's change, as the window runs it: recorded, then run.
  SettingsChange arcball;
  arcball.values.trackball.surface = ProjectionSurface::arcball;
  arcball.fields = setting_bit("surface");
  recorder.record(ChangeSettings{arcball}, t0 + 0.8);
  live.run(ChangeSettings{arcball}, t0 + 0.8);
  feed(pointer(T::press, 0.9, 300, 300));
  feed(pointer(T::move, 1.0, 350, 320));
  feed(pointer(T::release, 1.0, 350, 320));
  live.advance(t0 + 2.0);
  const EventScript script = recorder.stop(t0 + 2.0);

  // Nothing of the hover, the panel click or F9; times start at 0.
  for (const ScriptEvent& e : script.events) {
    if (e.kind != ScriptEvent::Kind::input) continue;
    EXPECT_FALSE(e.input.type == T::move && e.t_s < 0.05 - 1e-9);
    EXPECT_FALSE(e.input.type == T::press && e.input.x == 10.0);
    EXPECT_NE(e.input.key, "f9");
  }
  EXPECT_EQ(script.events.front().kind, ScriptEvent::Kind::size);
  EXPECT_NEAR(script.end_time_s(), 2.0, 1e-9);
  const Replayed back = replay(parse(format_event_script(script)));
  EXPECT_LT(angle_between(back.trackball().orientation(), live.trackball().orientation()), glm::radians(0.01f));
  EXPECT_EQ(back.trackball().settings().surface, ProjectionSurface::arcball);
  EXPECT_EQ(back.trackball().undo_depth(), live.trackball().undo_depth());
}

// --- STATE.json ---

const JsonValue& member(const JsonValue& v, const char* key) {
  const JsonValue* m = v.find(key);
  EXPECT_NE(m, nullptr) << key;
  static const JsonValue null_value;
  return m ? *m : null_value;
}

TEST(TrackballStateJson, ReportsTheReplayedState) {
  const Replayed r = replay(kFlick);
  const std::string text = trackball_state_json(r.trackball(), r.end_time_s);
  const Expected<JsonValue> json = parse_json(text);
  ASSERT_TRUE(json.has_value()) << json.error().message << "\n" << text;
  const JsonValue& state = *json;
  EXPECT_EQ(member(state, "time_s").number, 2.0);
  // The orientation in the rotation report's keys: the quaternion, up to sign, is the trackball's.
  const JsonValue& quat = member(member(state, "orientation"), "quat_wxyz");
  ASSERT_EQ(quat.array.size(), 4u);
  const glm::quat q = r.trackball().orientation();
  const double dot =
      quat.array[0].number * q.w + quat.array[1].number * q.x + quat.array[2].number * q.y + quat.array[3].number * q.z;
  EXPECT_NEAR(std::fabs(dot), 1.0, 1e-7);
  const JsonValue& ball = member(state, "ball");
  ASSERT_EQ(member(ball, "center_px").array.size(), 2u);
  EXPECT_EQ(member(ball, "center_px").array[0].number, 400.0);
  EXPECT_EQ(member(ball, "center_px").array[1].number, 300.0);
  EXPECT_NEAR(member(ball, "radius_px").array[0].number, 0.8 * 300.0, 1e-4);  // 0.8 of half the short side
  EXPECT_EQ(member(member(state, "settings"), "variant").string, "incremental");
  EXPECT_EQ(member(member(state, "settings"), "surface").string, "bell");
  EXPECT_TRUE(member(state, "spinning").boolean);
  EXPECT_FALSE(member(state, "dragging").boolean);
  const JsonValue& spin = member(state, "spin");
  EXPECT_GT(member(spin, "speed_rad_s").number, 0.1);
  EXPECT_NEAR(member(spin, "speed_deg_s").number, member(spin, "speed_rad_s").number * 180 / M_PI, 1e-9);
  // A rightward flick spins about the camera's up: +y of camera_rotation, the three-quarter camera's by hand
  // (R_y(30°) R_x(−20°) (0, 1, 0)).
  const std::vector<JsonValue>& c = member(state, "camera_rotation").array;
  ASSERT_EQ(c.size(), 4u);
  const glm::dvec3 camera_up = glm::dquat(c[0].number, c[1].number, c[2].number, c[3].number) * glm::dvec3(0, 1, 0);
  const double d20 = 20 * M_PI / 180, d30 = 30 * M_PI / 180;
  EXPECT_LT(glm::length(camera_up -
                        glm::dvec3(-std::sin(d20) * std::sin(d30), std::cos(d20), -std::sin(d20) * std::cos(d30))),
            1e-6);
  const std::vector<JsonValue>& axis = member(spin, "axis").array;
  EXPECT_LT(glm::length(glm::dvec3(axis[0].number, axis[1].number, axis[2].number) - camera_up), 1e-5);
  EXPECT_EQ(member(state, "undo_depth").number, 1.0);
}

TEST(TrackballStateJson, TheSettingsObjectIsAValidSetLine) {
  TrackballSettings s;
  s.surface = ProjectionSurface::arcball;
  s.frame = RotationFrame::object;
  s.gain = 1.7f;
  s.snap_deg = 12.5f;
  Trackball tb(s);
  const Expected<JsonValue> json = parse_json(trackball_state_json(tb, 0.0));
  ASSERT_TRUE(json.has_value());
  JsonValue settings = member(*json, "settings");
  JsonWriter line(false);
  line.begin_object().key("t").value(0.0).key("event").value("set");
  for (const auto& [key, value] : settings.object) {
    line.key(key);
    if (value.is_string())
      line.value(value.string);
    else if (value.is_bool())
      line.value(value.boolean);
    else
      line.value(value.number);
  }
  line.end_object();
  const Expected<EventScript> r = parse_event_script(line.str());
  ASSERT_TRUE(r.has_value()) << r.error().message << "\n" << line.str();
  SettingValues back_values;
  apply(std::get<ChangeSettings>(r->events[0].command).change, back_values);
  const TrackballSettings& back = back_values.trackball;
  EXPECT_EQ(back.surface, s.surface);
  EXPECT_EQ(back.frame, s.frame);
  EXPECT_EQ(back.gain, s.gain);
  EXPECT_EQ(back.snap_deg, s.snap_deg);
  EXPECT_EQ(std::get<ChangeSettings>(r->events[0].command).change.fields, trackball_setting_bits());
}

TEST(TrackballStateJson, WritesAFileOrSaysWhyNot) {
  Trackball tb;
  const std::string path = ::testing::TempDir() + "trackball_state_test.json";
  const Expected<void> written = write_trackball_state_file(path, tb, 0.0);
  ASSERT_TRUE(written.has_value()) << written.error().message;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), trackball_state_json(tb, 0.0));
  std::remove(path.c_str());
  const Expected<void> refused = write_trackball_state_file("/nonexistent/dir/STATE.json", tb, 0.0);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().kind, ErrorKind::cannot_write);
  const std::string& error = refused.error().message;
  EXPECT_EQ(
      error.rfind("cannot write STATE.json '/nonexistent/dir/STATE.json': folder '/nonexistent/dir' does not exist", 0),
      0u)
      << error;
}

// --- The work a replay may do ---

// A left press line at t, x, y.
std::string press_line(double t, int x, int y) {
  return "{\"t\":" + std::to_string(t) + ",\"event\":\"press\",\"x\":" + std::to_string(x) +
         ",\"y\":" + std::to_string(y) + "}\n{\"t\":" + std::to_string(t) +
         ",\"event\":\"release\",\"x\":" + std::to_string(x) + ",\"y\":" + std::to_string(y) + "}\n";
}

TEST(ReplayWork, PicksAreCountedByTheDoubleClickRule) {
  // Hand-worked: a pair within 0.3 s and 4 units is one pick; a third press opens a new pair; 0.3 s apart,
  // 4 units apart or a right press is none.
  EXPECT_EQ(count_picks(parse(press_line(0, 10, 10) + press_line(0.2, 12, 12))), 1u);
  EXPECT_EQ(count_picks(parse(press_line(0, 10, 10) + press_line(0.1, 10, 10) + press_line(0.2, 10, 10))), 1u);
  EXPECT_EQ(count_picks(parse(press_line(0, 10, 10) + press_line(0.1, 10, 10) + press_line(0.2, 10, 10) +
                              press_line(0.25, 10, 10))),
            2u);
  EXPECT_EQ(count_picks(parse(press_line(0, 10, 10) + press_line(0.3, 10, 10))), 0u);
  EXPECT_EQ(count_picks(parse(press_line(0, 10, 10) + press_line(0.1, 14, 10))), 0u);
  EXPECT_EQ(count_picks(parse("{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1,\"button\":\"right\"}\n"
                              "{\"t\":0,\"event\":\"release\",\"x\":1,\"y\":1,\"button\":\"right\"}\n" +
                              press_line(0.1, 1, 1))),
            0u);
}

TEST(ReplayWork, TwentyDoubleClicksAtTheLargestPictureAreRefusedAndOneFits) {
  std::string script;
  for (int i = 0; i < 20; ++i) script += press_line(i, 400, 300) + press_line(i + 0.1, 400, 300);
  const EventScript clicks = parse(script);
  ASSERT_EQ(count_picks(clicks), 20u);
  const Expected<void> refused = check_replay_work(clicks, {8192, 8192}, 1);
  ASSERT_FALSE(refused.has_value());
  // 21 frames of 8192 x 8192 = 21 * 67108864.
  EXPECT_NE(refused.error().message.find("the script's 20 double-clicks and the pictures draw 21 frames of 8192x8192, "
                                         "1409286144 pixels in all, over the 268435456"),
            std::string::npos)
      << refused.error().message;
  EXPECT_TRUE(check_replay_work(clicks, {800, 600}, 4).has_value());  // 24 frames of 480000 pixels
  // The picture alone always fits: four frames (with the panels) of the largest, 2^26 pixels.
  EXPECT_TRUE(check_replay_work(parse(press_line(0, 1, 1)), {8192, 8192}, 4).has_value());
  EXPECT_FALSE(check_replay_work(parse(press_line(0, 1, 1) + press_line(0.1, 1, 1)), {8192, 8192}, 4).has_value());
}

}  // namespace
}  // namespace qv

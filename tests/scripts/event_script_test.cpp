// Event scripts: the documented lines parse to the events they say, recording round-trips exactly, and
// every kind of bad input is one sentence naming its line.
#include "scripts/event_script.h"
#include "scripts/settings_lines.h"

#include "input/key_names.h"
#include "viewer/key_bindings.h"

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace qv {
namespace {

const char* kExample =
    "{\"t\":0,\"event\":\"size\",\"width\":800,\"height\":600}\n"
    "{\"t\":0,\"event\":\"set\",\"variant\":\"incremental\",\"surface\":\"bell\",\"angle\":\"single\",\"gain\":1,"
    "\"spin\":true,\"half_life_s\":0.5,\"snap_deg\":10,\"frame\":\"world\"}\n"
    "{\"t\":0,\"event\":\"press\",\"x\":400,\"y\":300,\"mods\":[\"shift\"]}\n"
    "{\"t\":0.016,\"event\":\"move\",\"x\":410,\"y\":300}\n"
    "\n"
    "{\"t\":0.032,\"event\":\"release\",\"x\":410,\"y\":300}\n"
    "{\"t\":2.0,\"event\":\"frame\"}\n"
    "{\"t\":2.1,\"event\":\"key\",\"key\":\"z\",\"mods\":[\"ctrl\"]}\n"
    "{\"t\":2.2,\"event\":\"press\",\"x\":10,\"y\":20,\"button\":\"right\"}\n"
    "{\"t\":2.3,\"event\":\"release\",\"x\":11,\"y\":21,\"button\":\"right\"}\n"
    "{\"t\":2.4,\"event\":\"scroll\",\"x\":400,\"y\":300,\"dy\":-2}\n"
    "{\"t\":2.5,\"event\":\"orient\",\"spec\":\"euler:ZXY:10,20,30\"}\n"
    "{\"t\":2.6,\"event\":\"orient\",\"spec\":\"axis:0,1,0:5\",\"undo\":false}\n"
    "{\"t\":2.7,\"event\":\"drop\",\"path\":\"other.glb\"}\n"
    "{\"t\":2.8,\"event\":\"resize\",\"width\":640,\"height\":480}\n";

std::string error_of(const std::string& text) {
  const Expected<EventScript> r = parse_event_script(text);
  EXPECT_FALSE(r.has_value()) << text;
  return r ? std::string() : r.error().message;
}

using Kind = ScriptEvent::Kind;
using Type = InputEvent::Type;

const SettingsChange& settings_of(const ScriptEvent& e) { return std::get<ChangeSettings>(e.command).change; }

TEST(EventScript, TheDocumentedExampleParses) {
  const Expected<EventScript> r = parse_event_script(kExample);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const auto& ev = r->events;
  ASSERT_EQ(ev.size(), 14u);
  EXPECT_EQ(ev[0].kind, Kind::size);
  EXPECT_EQ(ev[0].size, glm::ivec2(800, 600));
  EXPECT_EQ(ev[1].kind, Kind::command);
  SettingValues values;
  apply(settings_of(ev[1]), values);
  const TrackballSettings& s = values.trackball;
  EXPECT_EQ(s.mode, DragMode::incremental);
  EXPECT_EQ(s.surface, ProjectionSurface::bell);
  EXPECT_EQ(s.snap_deg, 10.0f);
  EXPECT_EQ(s.spin_half_life_s, 0.5f);
  EXPECT_EQ(ev[2].kind, Kind::input);
  EXPECT_EQ(ev[2].input.type, Type::press);
  EXPECT_EQ(ev[2].input.button, MouseButton::left);
  EXPECT_TRUE(ev[2].input.mods.shift);
  EXPECT_FALSE(ev[2].input.mods.ctrl);
  EXPECT_EQ(ev[3].input.type, Type::move);
  EXPECT_EQ(ev[3].input.position(), glm::vec2(410, 300));
  EXPECT_EQ(ev[3].t_s, 0.016);
  EXPECT_EQ(ev[3].input.time_s, 0.016);  // an input event carries the line's time
  EXPECT_EQ(ev[4].input.type, Type::release);
  EXPECT_EQ(ev[4].line, 6);  // the blank line counts
  EXPECT_EQ(ev[5].kind, Kind::frame);
  EXPECT_EQ(ev[6].input.type, Type::key);
  EXPECT_EQ(ev[6].input.key, "z");
  EXPECT_TRUE(ev[6].input.mods.ctrl);
  EXPECT_EQ(ev[7].input.button, MouseButton::right);
  EXPECT_EQ(ev[8].input.button, MouseButton::right);
  EXPECT_EQ(ev[9].input.type, Type::scroll);
  EXPECT_EQ(ev[9].input.scroll_y, -2.0);
  EXPECT_EQ(ev[10].kind, Kind::command);
  const SetOrientation& typed = std::get<SetOrientation>(ev[10].command);
  // euler:ZXY:10,20,30 is Rz(10°) Rx(20°) Ry(30°)
  const glm::quat expected = glm::angleAxis(glm::radians(10.0f), glm::vec3(0, 0, 1)) *
                             glm::angleAxis(glm::radians(20.0f), glm::vec3(1, 0, 0)) *
                             glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0));
  EXPECT_GT(std::fabs(glm::dot(typed.orientation, expected)), 1.0f - 1e-6f);
  EXPECT_TRUE(typed.undo_step);
  EXPECT_FALSE(std::get<SetOrientation>(ev[11].command).undo_step);
  EXPECT_EQ(ev[12].input.type, Type::drop);
  EXPECT_EQ(ev[12].input.text, "other.glb");
  EXPECT_EQ(ev[13].input.type, Type::resize);
  EXPECT_EQ(ev[13].input.width, 640);
  EXPECT_EQ(ev[13].input.height, 480);
  EXPECT_EQ(r->end_time_s(), 2.8);
}

TEST(EventScript, ASetLineChangesOnlyTheFieldsItNames) {
  const Expected<EventScript> r = parse_event_script("{\"t\":0,\"event\":\"set\",\"gain\":2.5}");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  SettingValues values;
  TrackballSettings& s = values.trackball;
  s.surface = ProjectionSurface::arcball;
  s.snap_deg = 7.0f;
  apply(settings_of(r->events[0]), values);
  EXPECT_EQ(s.gain, 2.5f);
  EXPECT_EQ(s.surface, ProjectionSurface::arcball);
  EXPECT_EQ(s.snap_deg, 7.0f);
}

TEST(EventScript, TheInteractiveFramesSettingIsTheViewersAndRoundTrips) {
  const Expected<EventScript> r = parse_event_script("{\"t\":0,\"event\":\"set\",\"interactive_frames\":false}");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const SettingsChange& change = settings_of(r->events[0]);
  EXPECT_EQ(changed_names(change), std::vector<std::string>{"interactive_frames"});
  EXPECT_FALSE(change.values.interactive_frames);
  // It names no trackball setting: applying it leaves the trackball's as they were, and sets the viewer's.
  SettingValues values, before;
  apply(change, values);
  EXPECT_EQ(format_settings_object(values.trackball), format_settings_object(before.trackball));
  EXPECT_FALSE(values.interactive_frames);
  EXPECT_EQ(format_script_event(r->events[0]), "{\"t\":0,\"event\":\"set\",\"interactive_frames\":false}");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"interactive_frames\":\"off\"}"),
            "line 1: \"interactive_frames\" must be true or false, not string");
}

TEST(EventScript, ChangeBetweenNamesExactlyTheChangedFields) {
  SettingValues a, b;
  EXPECT_EQ(change_between(a, b).fields, 0u);
  b.trackball.gain = 2.0f;
  b.trackball.frame = RotationFrame::object;
  EXPECT_EQ(changed_names(change_between(a, b)), (std::vector<std::string>{"gain", "frame"}));
  SettingValues c = a;
  apply(change_between(a, b), c);
  EXPECT_EQ(c.trackball.gain, 2.0f);
  EXPECT_EQ(c.trackball.frame, RotationFrame::object);
}

// An event of any type at (x, y): the fields the type does not use are set below where it needs them.
InputEvent input(Type type, double t, float x = 0, float y = 0) { return pointer_event(type, t, x, y); }

TEST(EventScript, EveryInputEventRoundTripsExactlyWithShortNumbers) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> px(-50.0f, 2000.0f);
  EventScript script;
  ScriptEvent size;
  size.kind = Kind::size;
  size.size = {1920, 1080};
  script.events.push_back(size);
  SettingValues values;
  values.trackball.surface = ProjectionSurface::arcball;
  values.trackball.frame = RotationFrame::object;
  values.trackball.spin = false;
  values.trackball.radius_fraction = 0.7f;
  script.events.push_back(script_event(ChangeSettings{change_all(values, false)}, 0.0));
  double t = 0.0;
  InputEvent press = input(Type::press, t, px(rng), px(rng));
  press.mods = {true, false, true};
  script.events.push_back(script_event(press));
  for (int i = 0; i < 100; ++i)
    script.events.push_back(script_event(input(Type::move, t += 1.0 / 60.0, px(rng), px(rng))));
  InputEvent release = script.events.back().input;
  release.type = Type::release;
  script.events.push_back(script_event(release));
  InputEvent right = input(Type::press, t += 0.1, 5.25f, 6.5f);
  right.button = MouseButton::middle;
  script.events.push_back(script_event(right));
  right.type = Type::release;
  script.events.push_back(script_event(right));
  InputEvent wheel = input(Type::scroll, t += 0.1, 100, 200);
  wheel.scroll_y = 0.5;
  script.events.push_back(script_event(wheel));
  InputEvent key = input(Type::key, t += 1.0);
  key.key = "z";
  key.mods = {true, true, false};
  script.events.push_back(script_event(key));
  // A float quaternion that %g would round: the line keeps every bit.
  const glm::quat typed = glm::normalize(glm::quat(0.123456789f, -0.7071067f, 0.333333343f, 0.6f));
  script.events.push_back(script_event(SetOrientation{typed, false}, t += 0.1));
  InputEvent drop = input(Type::drop, t += 0.1);
  drop.text = "a \"quoted\" name.glb";
  script.events.push_back(script_event(drop));
  InputEvent resize = input(Type::resize, t += 0.1);
  resize.width = 333;
  resize.height = 222;
  script.events.push_back(script_event(resize));

  const std::string text = format_event_script(script);
  const Expected<EventScript> r = parse_event_script(text);
  ASSERT_TRUE(r.has_value()) << r.error().message << "\n" << text;
  ASSERT_EQ(r->events.size(), script.events.size());
  for (size_t i = 0; i < script.events.size(); ++i) {
    const ScriptEvent &a = script.events[i], &b = r->events[i];
    EXPECT_EQ(a.kind, b.kind) << i;
    EXPECT_EQ(a.t_s, b.t_s) << i;
    EXPECT_EQ(a.size, b.size) << i;
    EXPECT_EQ(b.line, static_cast<int>(i) + 1);
    if (a.kind == Kind::command) {
      EXPECT_EQ(a.command.index(), b.command.index()) << i;
      if (const auto* orient = std::get_if<SetOrientation>(&a.command)) {
        const SetOrientation& back = std::get<SetOrientation>(b.command);
        EXPECT_EQ(std::memcmp(&orient->orientation, &back.orientation, sizeof(glm::quat)), 0) << i;
        EXPECT_EQ(orient->undo_step, back.undo_step) << i;
      }
    }
    if (a.kind != Kind::input) continue;
    EXPECT_EQ(a.input.type, b.input.type) << i;
    EXPECT_EQ(a.input.time_s, b.input.time_s) << i;
    EXPECT_EQ(a.input.position(), b.input.position()) << i;
    EXPECT_EQ(a.input.button, b.input.button) << i;
    EXPECT_TRUE(a.input.mods == b.input.mods) << i;
    EXPECT_EQ(a.input.scroll_y, b.input.scroll_y) << i;
    EXPECT_EQ(a.input.key, b.input.key) << i;
    EXPECT_EQ(a.input.text, b.input.text) << i;
    EXPECT_EQ(a.input.width, b.input.width) << i;
    EXPECT_EQ(a.input.height, b.input.height) << i;
  }
  SettingValues back_values;
  apply(settings_of(r->events[1]), back_values);
  const TrackballSettings& back = back_values.trackball;
  EXPECT_EQ(back.surface, ProjectionSurface::arcball);
  EXPECT_EQ(back.frame, RotationFrame::object);
  EXPECT_FALSE(back.spin);
  EXPECT_EQ(back.radius_fraction, 0.7f);

  EXPECT_EQ(format_script_event(script_event(input(Type::move, 0.016, 410, 300.5f))),
            "{\"t\":0.016,\"event\":\"move\",\"x\":410,\"y\":300.5}");
  InputEvent undo_key = input(Type::key, 1.5);
  undo_key.key = "z";
  undo_key.mods = {true, true, false};
  EXPECT_EQ(format_script_event(script_event(undo_key)),
            "{\"t\":1.5,\"event\":\"key\",\"key\":\"z\",\"mods\":[\"shift\",\"ctrl\"]}");
}

TEST(EventScript, BadInputNamesTheLine) {
  const std::string ok = "{\"t\":0,\"event\":\"frame\"}\n";
  EXPECT_EQ(error_of(ok + "{\"t\":1,\"event\":\"jump\"}"),
            "line 2: unknown event \"jump\" (one of press, move, release, scroll, key, drop, resize, orient, camera, "
            "open, action, set, size, view, frame)");
  EXPECT_EQ(error_of(ok + "{\"t\":1,\"event\":\"move\",\"x\":1,\"y\":2,\"z\":3}"),
            "line 2: unknown field \"z\" in a move event");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"variant\":\"relative\"}"),
            "line 1: bad variant \"relative\" (one of absolute, incremental, turntable)");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"gain\":1000}"), "line 1: gain must be in [0.01, 100]");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"spin\":1}"), "line 1: \"spin\" must be true or false, not number");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"speed\":1}"), "line 1: unknown setting \"speed\" in a set event");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":\"400\",\"y\":300}"),
            "line 1: \"x\" must be a number, not string");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":1}"), "line 1: missing field \"y\"");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1,\"mods\":[\"super\"]}"),
            "line 1: unknown modifier \"super\" (one of shift, ctrl, alt)");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1,\"button\":\"fourth\"}"),
            "line 1: unknown button \"fourth\" (one of left, right, middle)");
  EXPECT_EQ(error_of("{\"t\":1,\"event\":\"frame\"}\n{\"t\":0.5,\"event\":\"frame\"}"),
            "line 2: t = 0.5 is earlier than the previous line's 1");
  EXPECT_EQ(error_of("{\"t\":-1,\"event\":\"frame\"}"), "line 1: \"t\" must not be negative");
  EXPECT_EQ(error_of("{\"event\":\"frame\"}"), "line 1: missing field \"t\"");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"release\",\"x\":1,\"y\":1}"),
            "line 1: release of the left button without a press");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1}\n{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1}"),
            "line 2: press of the left button while it is down (since line 1)");
  // Two buttons down at once are two drags' worth of input, as a window can deliver.
  EXPECT_TRUE(parse_event_script("{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1}\n"
                                 "{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1,\"button\":\"right\"}")
                  .has_value());
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"size\",\"width\":800.5,\"height\":600}"),
            "line 1: width and height must be whole numbers in [1, 16384]");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"resize\",\"width\":0,\"height\":600}"),
            "line 1: width and height must be whole numbers in [1, 16384]");
  const std::string key_error = error_of("{\"t\":0,\"event\":\"key\",\"key\":\"f13\"}");
  EXPECT_EQ(key_error.rfind("line 1: unknown key \"f13\" (", 0), 0u) << key_error;
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"key\",\"key\":\"undo\"}").rfind("line 1: unknown key \"undo\"", 0), 0u);
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"key\",\"key\":\"z\",\"mods\":[\"hyper\"]}"),
            "line 1: unknown modifier \"hyper\" (one of shift, ctrl, alt)");
  const std::string spec_error = error_of("{\"t\":0,\"event\":\"orient\",\"spec\":\"quat:0,0,0,0\"}");
  EXPECT_EQ(spec_error.rfind("line 1: orient: ", 0), 0u) << spec_error;
  EXPECT_NE(spec_error.find("zero"), std::string::npos) << spec_error;
  EXPECT_EQ(
      error_of("{\"t\":0,\"event\":\"orient\",\"spec\":\"matrix:1,0,0,0,2,0,0,0,1\"}").rfind("line 1: orient: ", 0),
      0u);
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"drop\",\"path\":\"\"}"), "line 1: a drop event needs a non-empty \"path\"");
  EXPECT_EQ(error_of("[1,2]"), "line 1: expected an object like {\"t\":0,\"event\":\"frame\"}, not array");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\"}"), "line 1: a set event names no setting");
  const std::string json_error = error_of(ok + ok + "{\"t\":0 \"event\":\"frame\"}");
  EXPECT_EQ(json_error.rfind("line 3, column ", 0), 0u) << json_error;
}

TEST(EventScript, EveryKeyNameIsAcceptedAndTheBindingsUseOnlyThem) {
  for (std::string_view name : key_names()) {
    const std::string line = "{\"t\":0,\"event\":\"key\",\"key\":\"" + std::string(name) + "\"}";
    EXPECT_TRUE(parse_event_script(line).has_value()) << line;
  }
  for (const KeyBinding& b : key_bindings()) EXPECT_TRUE(is_key_name(b.key)) << b.key;
}

TEST(EventScript, EmptyAndBlankTextIsAnEmptyScript) {
  for (const char* text : {"", "\n", "  \n\t\r\n"}) {
    const Expected<EventScript> r = parse_event_script(text);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_TRUE(r->events.empty());
  }
}

TEST(EventScript, AMissingFileNamesThePath) {
  const Expected<EventScript> r = read_event_script_file("/nonexistent/script.jsonl");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().kind, ErrorKind::bad_input);
  EXPECT_EQ(r.error().message, "/nonexistent/script.jsonl: cannot open: No such file or directory");
}

}  // namespace
}  // namespace qv

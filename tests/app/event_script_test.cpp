// Event scripts: the documented lines parse to the events they say, recording round-trips exactly, and
// every kind of bad input is one sentence naming its line.
#include "app/event_script.h"

#include <random>

#include <gtest/gtest.h>

namespace qv {
namespace {

const char* k_example =
    "{\"t\":0,\"event\":\"size\",\"width\":800,\"height\":600}\n"
    "{\"t\":0,\"event\":\"set\",\"variant\":\"incremental\",\"surface\":\"bell\",\"angle\":\"single\",\"gain\":1,"
    "\"spin\":true,\"half_life_s\":0.5,\"snap_deg\":10,\"frame\":\"world\"}\n"
    "{\"t\":0,\"event\":\"press\",\"x\":400,\"y\":300,\"mods\":[\"shift\"]}\n"
    "{\"t\":0.016,\"event\":\"move\",\"x\":410,\"y\":300}\n"
    "\n"
    "{\"t\":0.032,\"event\":\"release\",\"x\":410,\"y\":300}\n"
    "{\"t\":2.0,\"event\":\"frame\"}\n"
    "{\"t\":2.1,\"event\":\"key\",\"key\":\"escape\"}\n";

std::string error_of(const std::string& text) {
  const EventScriptParseResult r = parse_event_script(text);
  EXPECT_FALSE(r.script.has_value()) << text;
  return r.error;
}

TEST(EventScript, TheDocumentedExampleParses) {
  const EventScriptParseResult r = parse_event_script(k_example);
  ASSERT_TRUE(r.script) << r.error;
  const auto& ev = r.script->events;
  ASSERT_EQ(ev.size(), 7u);
  EXPECT_EQ(ev[0].type, ScriptEventType::size);
  EXPECT_EQ(ev[0].size, glm::ivec2(800, 600));
  EXPECT_EQ(ev[1].type, ScriptEventType::set);
  TrackballSettings s;
  apply(ev[1].settings, s);
  EXPECT_EQ(s.mode, DragMode::incremental);
  EXPECT_EQ(s.surface, ProjectionSurface::bell);
  EXPECT_EQ(s.snap_deg, 10.0f);
  EXPECT_EQ(s.spin_half_life_s, 0.5f);
  EXPECT_EQ(ev[2].type, ScriptEventType::press);
  EXPECT_TRUE(ev[2].mods.shift);
  EXPECT_FALSE(ev[2].mods.ctrl);
  EXPECT_EQ(ev[3].position_px, glm::vec2(410, 300));
  EXPECT_EQ(ev[3].t_s, 0.016);
  EXPECT_EQ(ev[4].type, ScriptEventType::release);
  EXPECT_EQ(ev[4].line, 6);  // the blank line counts
  EXPECT_EQ(ev[5].type, ScriptEventType::frame);
  EXPECT_EQ(ev[6].key, ScriptKey::escape);
  EXPECT_EQ(r.script->end_time_s(), 2.1);
}

TEST(EventScript, ASetLineChangesOnlyTheFieldsItNames) {
  const EventScriptParseResult r = parse_event_script("{\"t\":0,\"event\":\"set\",\"gain\":2.5}");
  ASSERT_TRUE(r.script) << r.error;
  TrackballSettings s;
  s.surface = ProjectionSurface::arcball;
  s.snap_deg = 7.0f;
  apply(r.script->events[0].settings, s);
  EXPECT_EQ(s.gain, 2.5f);
  EXPECT_EQ(s.surface, ProjectionSurface::arcball);
  EXPECT_EQ(s.snap_deg, 7.0f);
}

TEST(EventScript, RecordingRoundTripsExactlyWithShortNumbers) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> px(-50.0f, 2000.0f);
  EventScript script;
  ScriptEvent size;
  size.type = ScriptEventType::size;
  size.size = {1920, 1080};
  script.events.push_back(size);
  ScriptEvent set;
  set.type = ScriptEventType::set;
  set.settings.values.surface = ProjectionSurface::arcball;
  set.settings.values.frame = RotationFrame::object;
  set.settings.values.spin = false;
  set.settings.values.radius_fraction = 0.7f;
  set.settings.fields = setting_all;
  script.events.push_back(set);
  double t = 0.0;
  ScriptEvent press;
  press.type = ScriptEventType::press;
  press.position_px = {px(rng), px(rng)};
  press.mods = {true, false, true};
  script.events.push_back(press);
  for (int i = 0; i < 100; ++i) {
    ScriptEvent move;
    move.type = ScriptEventType::move;
    move.t_s = t += 1.0 / 60.0;
    move.position_px = {px(rng), px(rng)};
    script.events.push_back(move);
  }
  ScriptEvent release = script.events.back();
  release.type = ScriptEventType::release;
  script.events.push_back(release);
  ScriptEvent key;
  key.type = ScriptEventType::key;
  key.key = ScriptKey::snap;
  key.t_s = t + 1.0;
  script.events.push_back(key);

  const std::string text = format_event_script(script);
  const EventScriptParseResult r = parse_event_script(text);
  ASSERT_TRUE(r.script) << r.error;
  ASSERT_EQ(r.script->events.size(), script.events.size());
  for (size_t i = 0; i < script.events.size(); ++i) {
    const ScriptEvent &a = script.events[i], &b = r.script->events[i];
    EXPECT_EQ(a.type, b.type) << i;
    EXPECT_EQ(a.t_s, b.t_s) << i;
    EXPECT_EQ(a.position_px, b.position_px) << i;
    EXPECT_EQ(a.size, b.size) << i;
    EXPECT_EQ(a.key, b.key) << i;
    EXPECT_EQ(a.mods.shift, b.mods.shift) << i;
    EXPECT_EQ(a.mods.alt, b.mods.alt) << i;
    EXPECT_EQ(b.line, static_cast<int>(i) + 1);
  }
  TrackballSettings back;
  apply(r.script->events[1].settings, back);
  EXPECT_EQ(back.surface, ProjectionSurface::arcball);
  EXPECT_EQ(back.frame, RotationFrame::object);
  EXPECT_FALSE(back.spin);
  EXPECT_EQ(back.radius_fraction, 0.7f);

  ScriptEvent m;
  m.type = ScriptEventType::move;
  m.t_s = 0.016;
  m.position_px = {410, 300.5f};
  EXPECT_EQ(format_script_event(m), "{\"t\":0.016,\"event\":\"move\",\"x\":410,\"y\":300.5}");
}

TEST(EventScript, BadInputNamesTheLine) {
  const std::string ok = "{\"t\":0,\"event\":\"frame\"}\n";
  EXPECT_EQ(error_of(ok + "{\"t\":1,\"event\":\"jump\"}"),
            "line 2: unknown event \"jump\" (one of size, set, press, move, release, frame, key)");
  EXPECT_EQ(error_of(ok + "{\"t\":1,\"event\":\"move\",\"x\":1,\"y\":2,\"z\":3}"),
            "line 2: unknown field \"z\" in a move event");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"variant\":\"relative\"}"),
            "line 1: bad variant \"relative\" (one of absolute, incremental)");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"gain\":1000}"), "line 1: gain must be in [0.01, 100]");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"spin\":1}"), "line 1: \"spin\" must be true or false, not number");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\",\"speed\":1}"), "line 1: unknown field \"speed\" in a set event");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":\"400\",\"y\":300}"),
            "line 1: \"x\" must be a number, not string");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":1}"), "line 1: missing field \"y\"");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1,\"mods\":[\"super\"]}"),
            "line 1: unknown modifier \"super\" (one of shift, ctrl, alt)");
  EXPECT_EQ(error_of("{\"t\":1,\"event\":\"frame\"}\n{\"t\":0.5,\"event\":\"frame\"}"),
            "line 2: t = 0.5 is earlier than the previous line's 1");
  EXPECT_EQ(error_of("{\"t\":-1,\"event\":\"frame\"}"), "line 1: \"t\" must not be negative");
  EXPECT_EQ(error_of("{\"event\":\"frame\"}"), "line 1: missing field \"t\"");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"release\",\"x\":1,\"y\":1}"), "line 1: release without a press");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1}\n{\"t\":0,\"event\":\"press\",\"x\":1,\"y\":1}"),
            "line 2: press while already pressed (since line 1)");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"size\",\"width\":800.5,\"height\":600}"),
            "line 1: width and height must be whole numbers in [1, 65536]");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"key\",\"key\":\"f13\"}"),
            "line 1: unknown key \"f13\" (one of escape, undo, redo, reset, snap)");
  EXPECT_EQ(error_of("[1,2]"), "line 1: expected an object like {\"t\":0,\"event\":\"frame\"}, not array");
  EXPECT_EQ(error_of("{\"t\":0,\"event\":\"set\"}"), "line 1: a set event names no setting");
  const std::string json_error = error_of(ok + ok + "{\"t\":0 \"event\":\"frame\"}");
  EXPECT_EQ(json_error.rfind("line 3, column ", 0), 0u) << json_error;
}

TEST(EventScript, EmptyAndBlankTextIsAnEmptyScript) {
  for (const char* text : {"", "\n", "  \n\t\r\n"}) {
    const EventScriptParseResult r = parse_event_script(text);
    ASSERT_TRUE(r.script) << r.error;
    EXPECT_TRUE(r.script->events.empty());
  }
}

TEST(EventScript, AMissingFileNamesThePath) {
  const EventScriptParseResult r = read_event_script_file("/nonexistent/script.jsonl");
  EXPECT_FALSE(r.script);
  EXPECT_EQ(r.error, "/nonexistent/script.jsonl: cannot open the event script");
}

}  // namespace
}  // namespace qv

// The turntable, the upright key and the inertia settings in event scripts: set lines parse and print
// back, a replay through Viewer::handle turns without roll, and the variant reads the same in a set line,
// STATE.json and the status line.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "scripts/event_script.h"
#include "scripts/script_replay.h"
#include "scripts/state_json.h"
#include "viewer/viewer.h"

namespace qv {
namespace {

EventScript parse(const std::string& text) {
  Expected<EventScript> r = parse_event_script(text);
  EXPECT_TRUE(r.has_value()) << r.error().message;
  return r.has_value() ? *r : EventScript{};
}

JsonValue settings_in_state(const Viewer& viewer) {
  const Expected<JsonValue> json = parse_json(trackball_state_json(viewer.trackball(), 0.0));
  EXPECT_TRUE(json.has_value());
  const JsonValue* s = json.has_value() ? json->find("settings") : nullptr;
  return s ? *s : JsonValue{};
}

TEST(TurntableScript, SetLinesParseAndPrintBack) {
  const EventScript script = parse(
      "{\"t\":0,\"event\":\"set\",\"variant\":\"turntable\",\"up_axis\":\"z\",\"clamp_elevation\":false,"
      "\"flick_min_deg_s\":30}\n");
  ASSERT_EQ(script.events.size(), 1u);
  const SettingsChange& c = std::get<ChangeSettings>(script.events[0].command).change;
  EXPECT_EQ(c.values.trackball.mode, DragMode::turntable);
  EXPECT_EQ(c.values.trackball.up_axis, UpAxis::z);
  EXPECT_FALSE(c.values.trackball.clamp_elevation);
  EXPECT_FLOAT_EQ(c.values.trackball.flick_min_deg_s, 30.0f);
  EXPECT_EQ(format_script_event(script.events[0]),
            "{\"t\":0,\"event\":\"set\",\"variant\":\"turntable\",\"up_axis\":\"z\",\"clamp_elevation\":false,"
            "\"flick_min_deg_s\":30}");
  for (const char* bad :
       {"{\"t\":0,\"event\":\"set\",\"up_axis\":\"x\"}", "{\"t\":0,\"event\":\"set\",\"variant\":\"orbit\"}"})
    EXPECT_FALSE(parse_event_script(bad).has_value()) << bad;
}

TEST(TurntableScript, TheVariantReadsTheSameInASetLineStateJsonAndTheStatusLine) {
  for (const char* variant : {"absolute", "incremental", "turntable"}) {
    Viewer viewer;
    viewer.set_window_size({800, 600});
    replay_event_script(parse(std::string("{\"t\":0,\"event\":\"set\",\"variant\":\"") + variant + "\"}\n"), viewer,
                        {0, 0});
    EXPECT_EQ(settings_in_state(viewer).find("variant")->string, variant);
    EXPECT_EQ(viewer.mode_line().rfind(variant, 0), 0u) << viewer.mode_line();
  }
}

// A replayed turntable drag, then a drag in absolute mode that rolls, then T: upright again, each one
// undo step, all through Viewer::handle.
TEST(TurntableScript, AReplayedDragNeverRollsAndTStandsTheModelUp) {
  Viewer viewer;
  viewer.set_window_size({800, 600});
  replay_event_script(parse("{\"t\":0,\"event\":\"size\",\"width\":800,\"height\":600}\n"
                            "{\"t\":0,\"event\":\"set\",\"variant\":\"turntable\",\"spin\":false}\n"
                            "{\"t\":0,\"event\":\"press\",\"x\":300,\"y\":200}\n"
                            "{\"t\":0.1,\"event\":\"move\",\"x\":520,\"y\":420}\n"
                            "{\"t\":0.2,\"event\":\"release\",\"x\":520,\"y\":420}\n"),
                      viewer, {0, 0});
  // No roll as the camera sees it: the model's up has no screen-x (camera coordinates: the tilt applied).
  glm::vec3 up = viewer.view_tilt() * (viewer.trackball().orientation() * glm::vec3(0, 1, 0));
  EXPECT_LT(std::fabs(up.x), 1e-5f);
  EXPECT_GT(up.z, std::sin(glm::radians(20.0f)) + 0.2f);  // it tipped towards the viewer, beyond the camera's 20°
  replay_event_script(parse("{\"t\":0,\"event\":\"set\",\"variant\":\"absolute\",\"snap_duration_s\":0}\n"
                            "{\"t\":0,\"event\":\"press\",\"x\":600,\"y\":300}\n"
                            "{\"t\":0.1,\"event\":\"move\",\"x\":600,\"y\":150}\n"
                            "{\"t\":0.2,\"event\":\"release\",\"x\":600,\"y\":150}\n"
                            "{\"t\":0.3,\"event\":\"key\",\"key\":\"t\"}\n"
                            "{\"t\":1,\"event\":\"frame\"}\n"),
                      viewer, {0, 0});
  up = viewer.view_tilt() * (viewer.trackball().orientation() * glm::vec3(0, 1, 0));
  EXPECT_LT(std::fabs(up.x), 1e-5f);
  EXPECT_EQ(viewer.trackball().undo_depth(), 3u);
}

}  // namespace
}  // namespace qv

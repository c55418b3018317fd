// One value, shown the same way everywhere: the angle rule in STATE.json, the status line and the
// Trackball panel's label; the lecture's roll/pitch/yaw triple as the command line reads it, as the Euler
// gimbals panel builds it and as an event script's "orient" line leaves it in STATE.json. The reference
// for the triple is the slide's product Rz(yaw) Rx(pitch) Ry(roll) written out here, whose rotation
// angle for yaw 136, pitch 19.8, roll 12.8 is 139.1526408082067 degrees (acos((trace - 1) / 2) in plain
// Python math).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "lessons/euler_demo.h"
#include "lessons/gimbal_presets.h"
#include "math/quaternion.h"
#include "math/rotation_spec.h"
#include "scripts/event_script.h"
#include "scripts/script_replay.h"
#include "scripts/state_json.h"
#include "viewer/viewer.h"

namespace qv {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const JsonValue& member(const JsonValue& v, const char* key) {
  const JsonValue* m = v.find(key);
  EXPECT_NE(m, nullptr) << key;
  static const JsonValue null_value;
  return m ? *m : null_value;
}

JsonValue state_of(const Viewer& viewer) {
  const Expected<JsonValue> json = parse_json(trackball_state_json(viewer.trackball(), 0.0));
  EXPECT_TRUE(json.has_value());
  return json.has_value() ? *json : JsonValue{};
}

glm::dquat state_quat(const JsonValue& state) {
  const JsonValue& q = member(member(state, "orientation"), "quat_wxyz");
  if (q.array.size() != 4) return {};
  return {q.array[0].number, q.array[1].number, q.array[2].number, q.array[3].number};
}

std::string replay_line(Viewer& viewer, const std::string& text) {
  Expected<EventScript> script = parse_event_script(text);
  if (!script) return script.error().message;
  replay_event_script(*script, viewer, {0, 0});
  return "";
}

TEST(OneTruth, TheAngleRuleReadsTheSameInStateJsonTheStatusLineAndThePanel) {
  for (const char* surface : {"sphere", "bell", "arcball"}) {
    for (const char* angle : {"single", "doubled"}) {
      Viewer viewer;
      viewer.set_window_size({800, 600});
      const std::string set =
          std::string("{\"t\":0,\"event\":\"set\",\"surface\":\"") + surface + "\",\"angle\":\"" + angle + "\"}\n";
      ASSERT_EQ(replay_line(viewer, set), "");
      const std::string used = std::string(surface) == "arcball" ? "doubled" : angle;
      const JsonValue state = state_of(viewer);
      EXPECT_EQ(member(member(state, "settings"), "angle").string, used) << surface << " " << angle;
      // The status line names the rule between its other words.
      EXPECT_NE(viewer.mode_line().find(std::string("\xC2\xB7 ") + used + " \xC2\xB7"), std::string::npos)
          << viewer.mode_line();
      EXPECT_EQ(viewer.mode_line().find(std::string(used) == "doubled" ? "single" : "doubled"), std::string::npos);
      // The panel's combo shows the settings' angle and its note the label.
      EXPECT_STREQ(name_of(viewer.trackball().settings().angle), used.c_str());
      EXPECT_EQ(std::string(angle_rule_label(viewer.trackball().settings())).rfind(used, 0), 0u);
    }
  }
}

TEST(OneTruth, TheLecturesRollPitchYawIsOneRotationInTheCliThePanelAndStateJson) {
  // The slide's product, by hand.
  const glm::dquat slide = glm::angleAxis(136.0 * kDeg, glm::dvec3(0, 0, 1)) *
                           glm::angleAxis(19.8 * kDeg, glm::dvec3(1, 0, 0)) *
                           glm::angleAxis(12.8 * kDeg, glm::dvec3(0, 1, 0));
  EXPECT_NEAR(angle_between(slide, glm::dquat(1, 0, 0, 0)) / kDeg, 139.1526408082067, 1e-9);

  // The command line: `quatview rotation convert rpy:12.8,19.8,136`.
  const Expected<ParsedRotation> cli = parse_rotation_spec("rpy:12.8,19.8,136");
  ASSERT_TRUE(cli.has_value());
  EXPECT_LT(angle_between(cli->rotation, slide), 1e-12);

  // The Euler gimbals panel: the aircraft preset with the sliders at the slide's values.
  const GimbalPreset aircraft = gimbal_preset(GimbalPresetKind::aircraft, *parse_euler_convention("XYZ"));
  const glm::dquat panel = euler_degrees_to_quat(
      letters_from_named(aircraft, {kLectureSliderYawDeg, kLectureSliderPitchDeg, kLectureSliderRollDeg}),
      aircraft.convention);
  EXPECT_LT(angle_between(panel, slide), 1e-12);

  // An event script's orient line, then STATE.json (the trackball keeps a float quaternion).
  Viewer viewer;
  viewer.set_window_size({800, 600});
  ASSERT_EQ(replay_line(viewer, "{\"t\":0,\"event\":\"orient\",\"spec\":\"rpy:12.8,19.8,136\"}\n"), "");
  EXPECT_LT(angle_between(state_quat(state_of(viewer)), slide), 1e-6);
  // ... and the panel's own request goes through the same line: the quaternion it sends, as the host
  // formats it, parses back to the slide's rotation.
  const Expected<ParsedRotation> sent = parse_rotation_spec(format_quat_spec(glm::dquat(glm::quat(panel))));
  ASSERT_TRUE(sent.has_value());
  EXPECT_LT(angle_between(sent->rotation, slide), 1e-6);
}

TEST(OneTruth, SkippingTheBackTransformIsASettingLikeTheOthers) {
  // A set line turns it on, STATE.json reports it under the same key, and a recording of the change
  // names it again.
  Viewer viewer;
  viewer.set_window_size({800, 600});
  ASSERT_EQ(replay_line(viewer, "{\"t\":0,\"event\":\"set\",\"skip_back_transform\":true,\"frame\":\"object\"}\n"), "");
  EXPECT_TRUE(viewer.trackball().settings().skip_back_transform);
  EXPECT_TRUE(member(member(state_of(viewer), "settings"), "skip_back_transform").boolean);
  const SettingsChange change = change_between(SettingValues{}, SettingValues{viewer.trackball().settings()});
  EXPECT_EQ(changed_names(change), (std::vector<std::string>{"frame", "skip_back_transform"}));
  const ScriptEvent e = script_event(ChangeSettings{change}, 0.0);
  EXPECT_NE(format_script_event(e).find("\"skip_back_transform\":true"), std::string::npos);
  EXPECT_EQ(replay_line(viewer, "{\"t\":0,\"event\":\"set\",\"skip_back_transform\":1}\n").find("line 1"), 0u);
}

}  // namespace
}  // namespace qv

// Tests of ui/panel_settings_ini.h and ui/recent_files.h: the panel choices survive a write and read
// through imgui.ini, bad lines are skipped without touching the state, and the recent list stays
// newest first without duplicates.
#include "ui/panel_settings_ini.h"

#include <sstream>

#include <gtest/gtest.h>

#include "math/quaternion.h"
#include "ui/recent_files.h"

namespace qv {
namespace {

PanelState read_all(const std::string& text, AxisDemoSettings* axis_demo = nullptr) {
  PanelState s;
  AxisDemoSettings unused;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) read_panel_setting_line(s, axis_demo ? *axis_demo : unused, line);
  return s;
}

TEST(PanelSettings, ChoicesRoundTripThroughTheIniText) {
  PanelState s;
  s.convention_index = 17;
  s.interpolation.method = InterpolationMethod::bezier;
  s.interpolation.setup.from = glm::normalize(glm::dquat(0.3, -0.1, 0.8, 0.2));
  s.interpolation.setup.to = glm::normalize(glm::dquat(0.1, 0.9, 0.1, -0.4));
  s.interpolation.compare = CompareMode::strips;
  s.gimbal.show_rings = true;
  s.drift.settings.steps = 12345;
  s.drift.settings.max_step_deg = 0.25f;
  s.drift.settings.correct_every = 10;
  s.model.recent = {"/c.glb", "/b.gltf", "/a.glb"};
  s.interpolation.setup.controls_set = true;
  s.interpolation.setup.control1 = glm::normalize(glm::dquat(0.5, 0.5, -0.5, 0.5));
  s.interpolation.setup.control2 = glm::normalize(glm::dquat(0.2, -0.3, 0.4, 0.8));
  s.gimbal.preset = GimbalPresetKind::apollo11;
  s.gimbal.four_gimbals = true;
  s.gimbal.demo.from_deg = {270, 101, 45};
  s.gimbal.demo.to_deg = {-0.1, 1e-7, 720};
  s.gimbal.demo.speed_per_s = 0.3;

  s.panel_layout.narrow_open = 5;
  AxisDemoSettings a;
  a.enabled = true;
  a.point = {1.5f, -0.25f, 3e-8f};
  a.direction = {0.0f, 0.6f, -0.8f};
  a.angle_deg = 60.0f;
  a.animate = true;
  a.speed_deg_s = -90.5f;
  a.draw_axis = false;
  a.shader_form = AxisShaderForm::matrix;

  AxisDemoSettings a_back;
  PanelState back = read_all(format_panel_settings(s, a), &a_back);
  EXPECT_EQ(back.panel_layout.narrow_open, 5);
  EXPECT_TRUE(a_back.enabled);
  EXPECT_EQ(a_back.point, a.point);  // floats through %.17g: exact
  EXPECT_EQ(a_back.direction, a.direction);
  EXPECT_EQ(a_back.angle_deg, 60.0f);
  EXPECT_TRUE(a_back.animate);
  EXPECT_EQ(a_back.speed_deg_s, -90.5f);
  EXPECT_FALSE(a_back.draw_axis);
  EXPECT_EQ(a_back.shader_form, AxisShaderForm::matrix);
  EXPECT_TRUE(back.interpolation.setup.controls_set);
  EXPECT_EQ(back.interpolation.setup.control1, s.interpolation.setup.control1);
  EXPECT_EQ(back.interpolation.setup.control2, s.interpolation.setup.control2);
  EXPECT_EQ(back.gimbal.preset, GimbalPresetKind::apollo11);
  EXPECT_TRUE(back.gimbal.four_gimbals);
  EXPECT_EQ(back.gimbal.demo.from_deg, s.gimbal.demo.from_deg);  // %.17g: exact
  EXPECT_EQ(back.gimbal.demo.to_deg, s.gimbal.demo.to_deg);
  EXPECT_EQ(back.gimbal.demo.speed_per_s, 0.3);
  EXPECT_EQ(back.convention_index, 17);
  EXPECT_EQ(back.interpolation.method, InterpolationMethod::bezier);
  EXPECT_EQ(angle_between(back.interpolation.setup.from, s.interpolation.setup.from), 0.0);
  EXPECT_EQ(angle_between(back.interpolation.setup.to, s.interpolation.setup.to), 0.0);
  EXPECT_EQ(back.interpolation.compare, CompareMode::strips);
  EXPECT_TRUE(back.gimbal.show_rings);
  EXPECT_EQ(back.drift.settings.steps, 12345);
  EXPECT_EQ(back.drift.settings.max_step_deg, 0.25f);
  EXPECT_EQ(back.drift.settings.correct_every, 10);
  EXPECT_EQ(back.model.recent, s.model.recent);
}

TEST(PanelSettings, BadLinesAreSkippedAndChangeNothing) {
  PanelState s;
  PanelState before = s;
  AxisDemoSettings a;
  const AxisDemoSettings a_before = a;
  for (const char* line : {"narrow_tab=9",
                           "narrow_tab=-2",
                           "axis_demo=2",
                           "axis_point=1,nan,0",
                           "axis_point=1,1e39,0",
                           "axis_direction=0,0,0",
                           "axis_angle_deg=181",
                           "axis_speed_deg_s=inf",
                           "axis_shader_form=2",
                           "convention=XXY",
                           "method=9",
                           "method=1.5",
                           "method=1.77778e+45",  // past long long: refused, not converted (UB)
                           "narrow_tab=-1e300",
                           "from=nan,0,0,0",
                           "to=0,0,0,0",
                           "compare=-1",
                           "drift_steps=0",
                           "drift_max_step_deg=500",
                           "no_equals_sign",
                           "unknown=1",
                           "recent=",
                           "gimbal_preset=3",
                           "four_gimbals=2",
                           "demo_from_deg=1,2",
                           "demo_to_deg=1,2,nan",
                           "demo_to_deg=1,2,3,4",
                           "demo_from_deg=1e7,0,0",
                           "demo_speed_per_s=0",
                           "control1=0,0,0,0"}) {
    EXPECT_FALSE(read_panel_setting_line(s, a, line)) << line;
  }
  EXPECT_EQ(s.panel_layout.narrow_open, -1);
  EXPECT_FALSE(a.enabled);
  EXPECT_EQ(a.point, a_before.point);
  EXPECT_EQ(a.direction, a_before.direction);
  EXPECT_EQ(a.angle_deg, a_before.angle_deg);
  EXPECT_EQ(a.shader_form, a_before.shader_form);
  EXPECT_EQ(s.convention_index, before.convention_index);
  EXPECT_EQ(s.interpolation.method, before.interpolation.method);
  EXPECT_EQ(s.interpolation.setup.from, before.interpolation.setup.from);
  EXPECT_EQ(s.interpolation.setup.to, before.interpolation.setup.to);
  EXPECT_EQ(s.drift.settings.steps, before.drift.settings.steps);
  EXPECT_TRUE(s.model.recent.empty());
}

TEST(RecentFiles, NewestFirstNoDuplicatesCapped) {
  std::vector<std::string> r;
  add_recent_file(r, "a");
  add_recent_file(r, "b");
  add_recent_file(r, "a");
  EXPECT_EQ(r, (std::vector<std::string>{"a", "b"}));
  add_recent_file(r, "");
  EXPECT_EQ(r.size(), 2u);
  for (int i = 0; i < 20; ++i) add_recent_file(r, std::to_string(i), 5);
  EXPECT_EQ(r.size(), 5u);
  EXPECT_EQ(r.front(), "19");
}

}  // namespace
}  // namespace qv

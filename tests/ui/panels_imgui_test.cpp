// ImGui frames without a renderer: every panel draws (open and collapsed, in every comparison mode, at
// gimbal lock) without ImGui's assertions, idle panels change nothing, the docked layout keeps the
// middle of the window clear, and the panel choices pass through ImGui's own ini reader and writer.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "lessons/interpolation_player.h"
#include "ui/gimbal_panel.h"
#include "ui/panel_settings_ini.h"
#include "ui/panels.h"
#include "ui/plot.h"

namespace qv {
namespace {

class PanelsFrame : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280.0f, 800.0f);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas; NewFrame asserts without it
    context_.viewer = &viewer_settings_;
    context_.model.path = "model.glb";
    context_.model.radius = 2.0f;
    context_.model.triangle_count = 12;
    context_.model.warnings = {"a warning"};
    context_.dt_s = 1.0f / 60.0f;
  }
  void TearDown() override { ImGui::DestroyContext(); }

  PanelOutput frame() {
    ImGui::NewFrame();
    PanelOutput out;
    draw_panels(context_, state_, out);
    ImGui::Render();
    return out;
  }
  void open_all() {
    for (const char* title : kPanelTitles) ImGui::SetWindowCollapsed(title, false);
  }

  ViewerSettings viewer_settings_;
  PanelContext context_;
  PanelState state_;
  PanelSettingsBinding settings_binding_{&state_, &viewer_settings_.axis_demo};  // as long as the context
};

TEST_F(PanelsFrame, DefaultLayoutOpensTrackballAndOrientationAndKeepsTheCentreClear) {
  for (int i = 0; i < 3; ++i) frame();
  ImGuiContext* ctx = ImGui::GetCurrentContext();
  (void)ctx;
  int open = 0;
  for (const char* title : kPanelTitles) {
    ImGui::NewFrame();
    PanelOutput out;
    draw_panels(context_, state_, out);
    ImGui::Begin(title);  // appends to the existing window: its position and state
    ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    bool collapsed = ImGui::IsWindowCollapsed();
    ImGui::End();
    ImGui::Render();
    bool should_be_open = std::strcmp(title, "Trackball") == 0 || std::strcmp(title, "Orientation") == 0;
    EXPECT_EQ(!collapsed, should_be_open) << title;
    open += !collapsed;
    // At an edge, and clear of the middle third of the width, where the model is.
    EXPECT_TRUE(pos.x <= 10.0f || pos.x + size.x >= 1270.0f) << title << " at x " << pos.x;
    EXPECT_TRUE(pos.x + size.x < 1280.0f / 3.0f || pos.x > 2.0f * 1280.0f / 3.0f) << title;
    EXPECT_LE(pos.y + size.y, 800.0f) << title;
  }
  EXPECT_EQ(open, 2);
}

TEST_F(PanelsFrame, IdlePanelsChangeNothing) {
  open_all();
  for (int i = 0; i < 4; ++i) {
    PanelOutput out = frame();
    if (i == 0) open_all();
    EXPECT_FALSE(out.orientation.has_value()) << "frame " << i;
    EXPECT_FALSE(out.trackball_changed);
    EXPECT_FALSE(out.open_path.has_value());
    EXPECT_FALSE(out.undo || out.redo || out.reset || out.snap || out.reload);
    EXPECT_FALSE(out.animating);
  }
}

// A message that comes or goes (a refusal, a status notice, the gimbal-lock warning, the -q note) moves no
// widget: with every panel open, each is exactly as tall with its messages as without.
TEST_F(PanelsFrame, AMessageComingOrGoingMovesNoWidget) {
  ImGui::GetIO().DisplaySize = ImVec2(1280.0f, 8000.0f);  // room for every panel at its own height
  state_.interpolation.method = InterpolationMethod::bezier;
  const auto heights = [&] {
    for (int i = 0; i < 4; ++i) {
      frame();
      if (i == 0) open_all();
    }
    return state_.panel_layout.wanted_h;
  };
  const auto quiet = heights();
  const std::string long_reason(400, 'x');
  state_.orientation.error[0] = "a quaternion needs four numbers " + long_reason;
  state_.axis.error = "the direction is zero " + long_reason;
  state_.drift.error = "steps must be 1 to 10000000 " + long_reason;
  state_.interpolation.control_error = "not a rotation " + long_reason;
  context_.model.status = "could not open x.glb: " + long_reason;
  state_.gimbal.angles_deg = {10.0, 89.5, 20.0};  // the middle gimbal at lock
  const auto with_messages = heights();
  state_.orientation.error[0].clear();
  state_.axis.error.clear();
  state_.drift.error.clear();
  state_.interpolation.control_error.clear();
  context_.model.status.clear();
  const auto quiet_again = heights();
  for (std::size_t i = 0; i < std::size(kPanelTitles); ++i) {
    ASSERT_GT(quiet[i], 0.0f) << kPanelTitles[i] << " was not drawn open";
    EXPECT_EQ(with_messages[i], quiet[i]) << kPanelTitles[i];
    EXPECT_EQ(quiet_again[i], quiet[i]) << kPanelTitles[i];
  }
}

// Closing a panel ends the modes it started: the Interpolation panel's comparison (which hides the model)
// and playback, the Arbitrary axis panel's turn and pick. Hiding every panel with Tab ends nothing.
TEST_F(PanelsFrame, ClosingAPanelEndsItsModesButTabDoesNot) {
  frame();
  open_all();
  frame();
  state_.interpolation.compare = CompareMode::strips;
  play(state_.interpolation.player);
  AxisDemoSettings& demo = viewer_settings_.axis_demo;
  demo.enabled = demo.animate = demo.pick_point = true;
  EXPECT_TRUE(frame().hide_model) << "open, the comparison shows";
  viewer_settings_.show_panels = false;  // Tab
  EXPECT_TRUE(frame().hide_model);
  EXPECT_TRUE(demo.enabled && demo.animate && demo.pick_point);
  viewer_settings_.show_panels = true;
  frame();
  ImGui::SetWindowCollapsed("Interpolation", true);
  ImGui::SetWindowCollapsed("Arbitrary axis", true);
  PanelOutput out;
  for (int i = 0; i < 3; ++i) out = frame();
  EXPECT_FALSE(out.hide_model) << "the closed panel's comparison still hides the model";
  EXPECT_EQ(state_.interpolation.compare, CompareMode::off);
  EXPECT_FALSE(state_.interpolation.player.playing);
  EXPECT_FALSE(demo.enabled || demo.animate || demo.pick_point);
}

TEST_F(PanelsFrame, EveryPanelDrawsOpenInEveryMode) {
  frame();
  open_all();
  for (int compare = 0; compare < 3; ++compare) {
    state_.interpolation.compare = static_cast<CompareMode>(compare);
    for (int method = 0; method < kInterpolationMethodCount; ++method) {
      state_.interpolation.method = static_cast<InterpolationMethod>(method);
      PanelOutput out = frame();
      if (compare == 0) {
        EXPECT_TRUE(out.ghosts.empty());
        EXPECT_FALSE(out.hide_model);
      } else {
        // Side by side: one copy per method; strips: strip_samples per method.
        std::size_t per = compare == 1 ? 1u : static_cast<std::size_t>(state_.interpolation.strip_samples);
        EXPECT_EQ(out.ghosts.size(), per * kInterpolationMethodCount);
        EXPECT_TRUE(out.hide_model);
        // Every copy (radius scale * r, r = 2) stays inside what the camera shows of the plane through
        // the centre: the sphere fits the narrower field of view (35 deg vertical, the viewport's aspect)
        // with a margin of 1.08, so that field shows 1.08 r / cos(half angle) each way.
        const ScreenRect view = state_.panel_layout.layout.viewport;
        const float aspect = view.w / view.h;
        const float half_y = 0.5f * 35.0f * 3.14159265f / 180.0f;
        const float half_x = std::atan(std::tan(half_y) * aspect);
        const float narrow = std::min(half_x, half_y);
        const float half_w = 1.08f * 2.0f / std::cos(narrow) * std::tan(half_x) / std::tan(narrow);
        const float half_h = 1.08f * 2.0f / std::cos(narrow) * std::tan(half_y) / std::tan(narrow);
        float used_w = 0.0f, used_h = 0.0f;
        for (const GhostCopy& g : out.ghosts) {
          EXPECT_LE(std::abs(g.offset.x) + g.scale * 2.0f, half_w) << "compare " << compare;
          EXPECT_LE(std::abs(g.offset.y) + g.scale * 2.0f, half_h) << "compare " << compare;
          used_w = std::max(used_w, std::abs(g.offset.x) + g.scale * 2.0f);
          used_h = std::max(used_h, std::abs(g.offset.y) + g.scale * 2.0f);
        }
        // ... and the comparison uses the viewport: it reaches at least 3/4 of its longer side.
        EXPECT_GT(std::max(used_w / half_w, used_h / half_h), 0.75f) << "compare " << compare;
      }
    }
  }
  // Gimbal lock on: the rings are drawn and the panels still draw.
  state_.gimbal.show_rings = true;
  context_.orientation = glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0));  // XYZ pitch 90
  PanelOutput out = frame();
  EXPECT_FALSE(out.lines.empty());
  // Playing animates and drives the orientation.
  play(state_.interpolation.player);
  state_.interpolation.compare = CompareMode::off;
  out = frame();
  EXPECT_TRUE(out.animating);
  EXPECT_TRUE(out.orientation.has_value());
  // A drag takes over from playback.
  context_.trackball_status.dragging = true;
  out = frame();
  EXPECT_FALSE(state_.interpolation.player.playing);
}

TEST_F(PanelsFrame, EveryGimbalPresetDrawsAndTheFourGimbalModeShowsTwoCopiesOfOneOrientation) {
  frame();
  open_all();
  context_.orientation = glm::angleAxis(1.2f, glm::normalize(glm::vec3(1, 2, 3)));
  for (int preset = 0; preset < kGimbalPresetCount; ++preset) {
    state_.gimbal.preset = static_cast<GimbalPresetKind>(preset);
    state_.gimbal.four_gimbals = false;
    state_.gimbal.show_rings = true;
    PanelOutput out = frame();
    EXPECT_FALSE(out.lines.empty());
    EXPECT_TRUE(out.ghosts.empty());
    state_.gimbal.four_gimbals = true;
    out = frame();
    ASSERT_EQ(out.ghosts.size(), 2u);
    EXPECT_TRUE(out.hide_model);
    EXPECT_EQ(out.ghosts[0].orientation, out.ghosts[1].orientation);  // the same path, side by side
    EXPECT_GT(out.ghosts[0].offset.y, out.ghosts[1].offset.y);        // three above, four below
    EXPECT_FALSE(out.orientation.has_value());                        // showing changes nothing
  }
}

TEST_F(PanelsFrame, TheEulerDemoDrivesTheOrientationWithTheTypedLerp) {
  frame();
  state_.gimbal.preset = GimbalPresetKind::aircraft;
  state_.gimbal.demo.from_deg = {0, 0, 0};
  state_.gimbal.demo.to_deg = {360, 0, 0};  // one whole yaw turn, typed in the Yaw column
  state_.gimbal.demo.speed_per_s = 0.5;
  play(state_.gimbal.demo.player);
  context_.dt_s = 0.5f;  // a quarter of the way: yaw 90 about the lecture's up (+z)
  PanelOutput out = frame();
  ASSERT_TRUE(out.orientation.has_value());
  EXPECT_FALSE(out.orientation_step);  // live, like a slider
  EXPECT_TRUE(out.animating);
  EXPECT_LT(glm::length(*out.orientation * glm::vec3(1, 0, 0) - glm::vec3(0, 1, 0)), 1e-6f);
  EXPECT_NEAR(state_.gimbal.angles_deg[2], 90.0, 1e-9);  // the sliders follow (yaw is rpy's third letter)
}

TEST_F(PanelsFrame, TheBeltTrickDrivesTheOrientationToMinusQAt360Degrees) {
  frame();
  open_all();
  const glm::quat q0 = glm::angleAxis(0.7f, glm::vec3(1, 0, 0));
  context_.orientation = q0;
  QuaternionSpaceState& s = state_.quaternion_space;
  s.belt.start = glm::dquat(q0);
  s.belt.playing = true;
  context_.dt_s = 3.0f;  // 120 deg/s: 360 degrees
  PanelOutput out = frame();
  ASSERT_TRUE(out.orientation.has_value());
  EXPECT_TRUE(out.animating);
  EXPECT_FALSE(out.orientation_step);
  EXPECT_LT(glm::length(glm::vec4(out.orientation->w + q0.w, out.orientation->x + q0.x, out.orientation->y + q0.y,
                                  out.orientation->z + q0.z)),
            1e-5f);  // -q0, not q0: the sign a turn of 360 degrees gives
  // A drag takes over and leaves its trail.
  context_.dt_s = 1.0f / 60.0f;
  context_.trackball_status.dragging = true;
  for (int k = 0; k < 3; ++k) {
    context_.orientation = glm::angleAxis(0.1f * k, glm::vec3(0, 1, 0));
    frame();
  }
  EXPECT_FALSE(s.belt.playing);
  EXPECT_EQ(s.drag_trail.size(), 3u);
}

TEST_F(PanelsFrame, TheSpeedPlotsLegendFitsTheInterpolationPanelAt1280x800) {
  // The panel's width at this window size, and the legend's entries as ImGui measures them.
  for (int i = 0; i < 3; ++i) frame();
  const ScreenRect panel = state_.panel_layout.layout.panels[3].rect;  // Interpolation
  ImGui::NewFrame();
  const ImGuiStyle& style = ImGui::GetStyle();
  std::vector<float> widths;
  for (const char* name : {"Euler", "matrix", "nlerp", "slerp", "spline", "Bezier"})
    widths.push_back(14.0f + ImGui::CalcTextSize(name).x);
  ImGui::EndFrame();
  const float available = panel.w - 2.0f * style.WindowPadding.x - style.ScrollbarSize;
  const std::vector<int> rows = legend_rows(widths, available, style.ItemSpacing.x);
  float x = 0.0f;
  for (std::size_t i = 0; i < widths.size(); ++i) {
    if (i > 0 && rows[i] != rows[i - 1]) x = 0.0f;
    EXPECT_LE(x + widths[i], available) << i;
    x += widths[i] + style.ItemSpacing.x;
  }
}

TEST_F(PanelsFrame, TheEulerPanelShowsTheModelInTheLecturesFrameWithZUp) {
  frame();
  PanelOutput out = frame();
  EXPECT_EQ(out.model_frame, glm::quat(1, 0, 0, 0));  // collapsed: the model on its own axes
  open_all();
  frame();
  out = frame();
  EXPECT_EQ(out.model_frame, lecture_from_model());
  EXPECT_TRUE(out.lecture_view);
  EXPECT_GT((panel_view_tilt(out, CameraAngle::straight_on) * glm::vec3(0, 0, 1)).y, 0.9f);  // the lecture's up is up
  EXPECT_FALSE(out.orientation.has_value());  // showing changes no orientation
  state_.gimbal.lecture_frame = false;
  out = frame();
  EXPECT_EQ(out.model_frame, glm::quat(1, 0, 0, 0));
  state_.gimbal.lecture_frame = true;
  state_.gimbal.preset = GimbalPresetKind::apollo11;  // on the model's own axes
  out = frame();
  EXPECT_EQ(out.model_frame, glm::quat(1, 0, 0, 0));
}

TEST_F(PanelsFrame, SkippingTheBackTransformShowsTheWrongAndTheRightRotationSideBySide) {
  frame();
  open_all();
  context_.trackball.skip_back_transform = true;
  context_.trackball.frame = RotationFrame::object;
  context_.orientation = glm::angleAxis(0.9f, glm::vec3(0, 0, 1));
  PanelOutput out = frame();
  EXPECT_TRUE(out.ghosts.empty());  // no drag yet: nothing to compare
  const glm::quat right = glm::angleAxis(0.9f, glm::vec3(0, 1, 0));
  context_.trackball_status.reference = right;
  out = frame();
  ASSERT_EQ(out.ghosts.size(), 2u);
  EXPECT_TRUE(out.hide_model);
  EXPECT_EQ(out.ghosts[0].orientation, context_.orientation);  // the wrong one, in use
  EXPECT_EQ(out.ghosts[1].orientation, right);
  EXPECT_NE(out.ghosts[0].offset, out.ghosts[1].offset);
  EXPECT_FALSE(out.trackball_changed);
}

TEST_F(PanelsFrame, PanelChoicesGoThroughImGuisIniReaderAndWriter) {
  register_panel_settings_handler(&settings_binding_);
  register_panel_settings_handler(&settings_binding_);  // once only
  const char* ini =
      "[quatview][Panels]\nconvention=zxz\ncompare=1\nrecent=/m.glb\nnarrow_tab=2\naxis_demo=1\n"
      "axis_angle_deg=60\n\n";
  ImGui::LoadIniSettingsFromMemory(ini);
  EXPECT_EQ(state_.panel_layout.narrow_open, 2);
  EXPECT_TRUE(viewer_settings_.axis_demo.enabled);
  EXPECT_EQ(viewer_settings_.axis_demo.angle_deg, 60.0f);
  EXPECT_EQ(all_euler_conventions()[state_.convention_index].name(), "zxz");
  EXPECT_EQ(state_.interpolation.compare, CompareMode::side_by_side);
  ASSERT_EQ(state_.model.recent.size(), 1u);
  std::string saved = ImGui::SaveIniSettingsToMemory();
  EXPECT_NE(saved.find("[quatview][Panels]"), std::string::npos);
  EXPECT_NE(saved.find("convention=zxz"), std::string::npos);
  EXPECT_NE(saved.find("narrow_tab=2\n"), std::string::npos);
  EXPECT_NE(saved.find("axis_demo=1\n"), std::string::npos);
  EXPECT_NE(saved.find("axis_angle_deg=60\n"), std::string::npos);
  EXPECT_EQ(saved.find("[quatview][Panels]"), saved.rfind("[quatview][Panels]"));
}

// Tab hides the windows, not what they put in the scene: a comparison stays whole.
TEST_F(PanelsFrame, HiddenPanelsKeepTheComparisonAndTheStatusLine) {
  state_.interpolation.compare = CompareMode::strips;
  viewer_settings_.show_panels = false;
  PanelOutput out;
  for (int i = 0; i < 2; ++i) out = frame();
  EXPECT_TRUE(out.hide_model);
  EXPECT_EQ(out.ghosts.size(),
            static_cast<std::size_t>(state_.interpolation.strip_samples) * kInterpolationMethodCount);
  EXPECT_FALSE(out.labels.empty());
  const ViewLayout& layout = state_.panel_layout.layout;
  EXPECT_FLOAT_EQ(layout.viewport.w, 1280.0f);  // the view takes the panels' room
  EXPECT_FALSE(layout.status.empty());
}

// A click on a panel's title (not only its arrow) opens it, and another closes it.
TEST_F(PanelsFrame, ClickingATitleOpensAndClosesItsPanel) {
  for (int i = 0; i < 3; ++i) frame();
  auto collapsed = [] {
    ImGui::NewFrame();
    ImGui::Begin("Euler gimbals");
    bool c = ImGui::IsWindowCollapsed();
    ImGui::End();
    ImGui::EndFrame();
    return c;
  };
  ASSERT_TRUE(collapsed());
  const ScreenRect r = state_.panel_layout.layout.panels[2].rect;  // Euler gimbals, top of the right column
  ImGuiIO& io = ImGui::GetIO();
  auto click = [&] {
    io.MousePos = ImVec2(r.x + 0.5f * r.w, r.y + 0.5f * ImGui::GetFrameHeight());
    frame();  // the pointer arrives
    io.MouseDown[0] = true;
    frame();
    io.MouseDown[0] = false;
    frame();
    io.DeltaTime = 1.0f;  // the next click is no double-click
    frame();
    io.DeltaTime = 1.0f / 60.0f;
  };
  click();
  EXPECT_FALSE(collapsed());
  click();
  EXPECT_TRUE(collapsed());
}

// The Change of basis axes are drawn where the model is: with the Arbitrary axis turning it 180 degrees
// about the vertical line through (1, 0, 0), the model's centre at the origin is drawn at (2, 0, 0) and
// its x axis points along -x (hand-worked: a half turn about y maps (x, y, z) - p to -(x - px), y, -(z - pz)).
TEST_F(PanelsFrame, TheChangeOfBasisAxesFollowTheModelTurnedAboutAnArbitraryAxis) {
  frame();
  open_all();
  frame();  // the panels open (a closed Arbitrary axis panel ends its turn)
  viewer_settings_.axis_demo.enabled = true;
  viewer_settings_.axis_demo.point = glm::vec3(1.0f, 0.0f, 0.0f);
  viewer_settings_.axis_demo.direction = glm::vec3(0.0f, 1.0f, 0.0f);
  viewer_settings_.axis_demo.angle_deg = 180.0f;
  context_.pivot = glm::vec3(0.0f);
  state_.basis.draw_axes = true;
  frame();
  const PanelOutput out = frame();
  ASSERT_TRUE(viewer_settings_.axis_demo.enabled);    // both panels open: the turn stays
  const glm::vec4 x_colour(0.95f, 0.3f, 0.3f, 1.0f);  // the basis panel's u (x) colour
  const auto u =
      std::find_if(out.lines.begin(), out.lines.end(), [&](const WorldSegment& l) { return l.color == x_colour; });
  ASSERT_NE(u, out.lines.end());
  EXPECT_NEAR(glm::distance(u->a, glm::vec3(2.0f, 0.0f, 0.0f)), 0.0f, 1e-5f);
  const glm::vec3 x_axis = glm::normalize(u->b - u->a);
  EXPECT_NEAR(glm::distance(x_axis, glm::vec3(-1.0f, 0.0f, 0.0f)), 0.0f, 1e-5f);
}

// Every option of the Trackball panel explains itself: the pointer swept over the open panel (in a window
// tall enough that it does not scroll) finds no hovered widget without a tooltip.
TEST_F(PanelsFrame, EveryTrackballPanelOptionHasATooltip) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(1280.0f, 1600.0f);
  for (int i = 0; i < 3; ++i) frame();
  const ScreenRect r = state_.panel_layout.layout.panels[0].rect;  // Trackball, top of the left column
  ImGuiContext& g = *ImGui::GetCurrentContext();
  int hovered = 0;
  std::string missing;
  for (float y = r.y + ImGui::GetFrameHeight() + 2.0f; y < r.bottom() - 2.0f; y += 4.0f) {
    for (float x = r.x + 4.0f; x < r.right() - 4.0f; x += 10.0f) {
      io.MousePos = ImVec2(x, y);
      frame();
      if (g.HoveredId == 0) continue;  // text, a separator, empty room
      ++hovered;
      const ImGuiWindow* tooltip = ImGui::FindWindowByName("##Tooltip_00");
      if (!tooltip || !tooltip->Active) missing += " (" + std::to_string(int(x)) + ", " + std::to_string(int(y)) + ")";
    }
  }
  EXPECT_GT(hovered, 100);
  EXPECT_TRUE(missing.empty()) << "no tooltip at" << missing;
}

}  // namespace
}  // namespace qv

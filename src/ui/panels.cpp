#include "ui/panels.h"

#include <imgui.h>
#include <imgui_internal.h>  // MarkIniSettingsDirty: panel choices live in imgui.ini

#include "lessons/interpolation_player.h"
#include "ui/axis_panel.h"
#include "ui/basis_panel.h"
#include "ui/drift_panel.h"
#include "ui/gimbal_panel.h"
#include "ui/interpolation_panel.h"
#include "ui/lab_section.h"
#include "ui/model_panel.h"
#include "ui/orientation_panel.h"
#include "ui/panel_layout.h"
#include "ui/quaternion_space_panel.h"
#include "ui/recent_files.h"
#include "ui/trackball_panel.h"

namespace qv {
namespace {

enum Slot { trackball, orientation, gimbals, interpolation, quaternion_space, axis, basis, drift, model };

// The axis demo's fields imgui.ini keeps (not the pick's arming).
bool same_kept(const AxisDemoSettings& a, const AxisDemoSettings& b) {
  return a.enabled == b.enabled && a.point == b.point && a.direction == b.direction && a.angle_deg == b.angle_deg &&
         a.animate == b.animate && a.speed_deg_s == b.speed_deg_s && a.draw_axis == b.draw_axis &&
         a.shader_form == b.shader_form;
}

}  // namespace

const std::vector<PanelSlot>& panel_slots() {
  static const std::vector<PanelSlot> slots = {
      {kPanelTitles[0], PanelSide::left, true},   {kPanelTitles[1], PanelSide::left, true},
      {kPanelTitles[2], PanelSide::right, false}, {kPanelTitles[4], PanelSide::right, false},
      {kPanelTitles[8], PanelSide::right, false}, {kPanelTitles[5], PanelSide::right, false},
      {kPanelTitles[7], PanelSide::right, false}, {kPanelTitles[6], PanelSide::right, false},
      {kPanelTitles[3], PanelSide::right, false}};
  return slots;
}

void draw_panels(PanelContext& context, PanelState& state, PanelOutput& out) {
  if (!context.model.path.empty() && context.model.path != state.model.last_added) {
    add_recent_file(state.model.recent, absolute_file_path(context.model.path));
    state.model.last_added = context.model.path;
    state.settings_dirty = true;
  }
  const bool show = context.viewer->show_panels;
  PanelWindows windows(panel_slots(), state.panel_layout, context.content_scale, show, context.viewer->dock_panels);
  const ViewLayout& layout = state.panel_layout.layout;
  // What the panels put in the scene runs whether or not their windows show (Tab hides the windows, not a
  // comparison); the gimbal rings only while the Euler gimbals panel is open.
  const auto is_open = [&](Slot slot) {
    return layout.narrow ? state.panel_layout.narrow_open == slot : state.panel_layout.requests[slot].open;
  };
  context.gimbal_panel_open = is_open(gimbals) && !layout.view_alone;
  // Closing a panel ends the modes it started, so nothing it did outlives it unseen (Tab, which hides every
  // panel, and a window too small for panels end nothing).
  if (show && !layout.view_alone) {
    if (!is_open(interpolation)) {
      state.interpolation.compare = CompareMode::off;
      pause(state.interpolation.player);
    }
    if (!is_open(axis)) {
      AxisDemoSettings& demo = context.viewer->axis_demo;
      demo.enabled = demo.animate = demo.pick_point = false;
    }
    if (!is_open(basis)) context.viewer->basis_pick.pick_point = false;
  }
  context.viewport_aspect = layout.viewport.h > 0.0f ? layout.viewport.w / layout.viewport.h : 1.0f;
  update_interpolation(context, state, out);
  update_gimbal_panel(context, state, out);
  update_quaternion_space(context, state.quaternion_space, out);
  if (!show) return;

  windows.draw_tabs();
  auto panel = [&](int slot, auto&& contents) {
    if (!windows.begin(slot)) return;
    if (windows.open()) contents();
    windows.end();
  };
  panel(trackball, [&] {
    draw_trackball_panel(context, state.trackball_lessons, out);
    draw_lab_section(context, state.lab);
  });
  panel(orientation, [&] { draw_orientation_panel(context, state, out); });
  panel(gimbals, [&] { draw_gimbal_panel(context, state, out); });
  panel(interpolation, [&] { draw_interpolation_panel(context, state, out); });
  panel(quaternion_space, [&] { draw_quaternion_space_panel(context, state, out); });
  panel(axis, [&] { draw_axis_panel(context, state.axis, out); });
  panel(basis, [&] { draw_basis_panel(context, state, out); });
  panel(drift, [&] { draw_drift_panel(state.drift); });
  panel(model, [&] { draw_model_panel(context, state.model, out); });
  if (out.output_folder_changed) state.settings_dirty = true;

  const AxisDemoSettings& demo = context.viewer->axis_demo;
  if (!same_kept(demo, state.saved_axis_demo) || state.panel_layout.narrow_open != state.saved_narrow_open) {
    state.saved_axis_demo = demo;
    state.saved_narrow_open = state.panel_layout.narrow_open;
    state.settings_dirty = true;
  }
  if (state.settings_dirty) {
    ImGui::MarkIniSettingsDirty();
    state.settings_dirty = false;
  }
}

}  // namespace qv

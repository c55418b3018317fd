#include "ui/trackball_panel.h"

#include <imgui.h>

#include "ui/value_slider.h"

namespace qv {
namespace {

template <typename Enum>
bool enum_combo(const char* label, Enum& value, std::initializer_list<Enum> choices) {
  bool changed = false;
  if (ImGui::BeginCombo(label, name_of(value))) {
    for (Enum choice : choices) {
      if (ImGui::Selectable(name_of(choice), choice == value)) {
        changed = choice != value;
        value = choice;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

const char* axis_name(glm::vec3 a) {
  glm::vec3 m = glm::abs(a);
  if (m.x >= m.y && m.x >= m.z) return "x";
  return m.y >= m.z ? "y" : "z";
}

// The turntable's own settings, indented under the variant.
bool draw_turntable_settings(TrackballSettings& s) {
  ImGui::Indent();
  bool changed = enum_combo("up axis", s.up_axis, {UpAxis::y, UpAxis::z});
  changed |= ImGui::Checkbox("clamp elevation", &s.clamp_elevation);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the up axis stops at the view direction: no going over the top");
  ImGui::Unindent();
  return changed;
}

}  // namespace

void draw_trackball_panel(PanelContext& context, TrackballLessonState& lessons, PanelOutput& out) {
  TrackballSettings s = context.trackball;
  ViewerSettings& viewer = *context.viewer;
  bool changed = draw_lecture_trackball_button(s);

  changed |= enum_combo("variant", s.mode, {DragMode::absolute, DragMode::incremental, DragMode::turntable});
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "absolute: from the press point, path independent\nincremental: event by event, path dependent\n"
        "turntable: left-right about the up axis, up-down about the screen's horizontal; never rolls");
  if (s.mode == DragMode::turntable) changed |= draw_turntable_settings(s);
  ImGui::BeginDisabled(s.mode == DragMode::turntable);  // the turntable has no ball surface or angle rule
  changed |= enum_combo("surface", s.surface,
                        {ProjectionSurface::sphere, ProjectionSurface::bell, ProjectionSurface::arcball});
  ImGui::BeginDisabled(s.surface == ProjectionSurface::arcball);
  changed |= enum_combo("angle rule", s.angle, {ArcAngle::single, ArcAngle::doubled});
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  if (s.surface == ProjectionSurface::arcball && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("%s: the arcball is Shoemake's rule", angle_rule_label(s));
  changed |= enum_combo("ball", s.ball, {BallShape::circle, BallShape::ellipse});
  ImGui::Checkbox("ball = model silhouette", &viewer.ball_follows_model);
  ImGui::BeginDisabled(viewer.ball_follows_model);
  changed |= value_slider("radius", &s.radius_fraction, 0.1f, 2.0f, NumberKind::fraction, "");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the ball's radius over half the view's shorter side");
  ImGui::EndDisabled();
  changed |= value_slider("gain", &s.gain, 0.1f, 4.0f, NumberKind::fraction, "x");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the drag's angle is multiplied by this");

  ImGui::Separator();
  changed |= ImGui::Checkbox("spin after a flick", &s.spin);
  ImGui::BeginDisabled(!s.spin);
  changed |= value_slider("half-life", &s.spin_half_life_s, 0.0f, 5.0f, NumberKind::fraction, "s", "constant");
  changed |= value_slider("max spin", &s.max_spin_deg_s, 10.0f, 2000.0f, NumberKind::whole, "deg/s");
  changed |= value_slider("flick threshold", &s.flick_min_deg_s, 0.0f, 360.0f, NumberKind::whole, "deg/s", "any");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a release turning slower than this does not spin");
  ImGui::EndDisabled();

  ImGui::Separator();
  changed |= value_slider("axis snap", &s.snap_deg, 0.0f, 45.0f, NumberKind::degrees_short, "deg", "off");
  changed |= enum_combo("axis frame", s.frame, {RotationFrame::world, RotationFrame::object});
  changed |= value_slider("snap time", &s.snap_duration_s, 0.0f, 2.0f, NumberKind::fraction, "s");
  changed |= draw_back_transform_lesson(context, s, out);
  const TrackballStatus& st = context.trackball_status;
  if (st.axis_locked)
    ImGui::TextColored(ImVec4(0.3f, 1.0f, 0.5f, 1.0f), "constraint: %s axis (%s)", axis_name(st.axis_camera),
                       st.constrained ? "Shift" : "snapped");
  else
    ImGui::TextDisabled("constraint: none (hold Shift at the press)");

  ImGui::Separator();
  int orbit = viewer.orbit_camera ? 1 : 0;
  ImGui::RadioButton("rotate object", &orbit, 0);
  ImGui::SameLine();
  ImGui::RadioButton("orbit camera", &orbit, 1);
  viewer.orbit_camera = orbit == 1;
  ImGui::Checkbox("overlay (O)", &viewer.show_overlay);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the ball, Bell's seam, the drag arc and the constraint axis");
  ImGui::SameLine();
  ImGui::Checkbox("dock panels at the edges", &viewer.dock_panels);

  ImGui::BeginDisabled(st.undo_depth == 0);
  if (ImGui::Button("Undo")) out.undo = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(st.redo_depth == 0);
  if (ImGui::Button("Redo")) out.redo = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Reset")) out.reset = true;
  ImGui::SameLine();
  if (ImGui::Button("Snap")) out.snap = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("slerp to the nearest of the 24 axis-aligned orientations");
  ImGui::SameLine();
  if (ImGui::Button("Upright")) out.upright = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("T: the nearest orientation whose up axis is vertical (no roll)");
  if (st.spinning) {
    ImGui::SameLine();
    ImGui::Text("spin %s deg/s", format_number(st.spin_speed_deg_s, NumberKind::whole).c_str());
  }

  draw_closed_loop(s, lessons);

  if (changed) {
    if (const Expected<void> valid = validate(s)) {
      context.trackball = s;
      out.trackball_changed = true;
    } else {
      out.status = valid.error().message;  // the slider's value is refused; the trackball keeps its settings
    }
  }
}

}  // namespace qv

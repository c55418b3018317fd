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

// The hovered item's tooltip, also over a disabled item (it says why the option matters when it is off).
void tip(const char* text) {
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", text);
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
  tip("the model's axis that stays vertical on screen (also Upright's)");
  changed |= ImGui::Checkbox("clamp elevation", &s.clamp_elevation);
  tip("the up axis stops at the view direction: no going over the top");
  ImGui::Unindent();
  return changed;
}

}  // namespace

void draw_trackball_panel(PanelContext& context, TrackballLessonState& lessons, PanelOutput& out) {
  TrackballSettings s = context.trackball;
  ViewerSettings& viewer = *context.viewer;
  bool changed = draw_lecture_trackball_button(s);

  changed |= enum_combo("variant", s.mode, {DragMode::absolute, DragMode::incremental, DragMode::turntable});
  tip("absolute (the lecture's variant 1): p1 = the first click, p2 = the current mouse position;\n"
      "  path independent, every closed loop returns\n"
      "incremental (variant 2): p1 = the mouse position of the previous frame; intuitive, but a\n"
      "  rotation exactly about Z is impossible, and many small rotations accumulate (drift)\n"
      "turntable: left-right about the up axis, up-down about the screen's horizontal; never rolls");
  if (s.mode == DragMode::turntable) changed |= draw_turntable_settings(s);
  ImGui::BeginDisabled(s.mode == DragMode::turntable);  // the turntable has no ball surface or angle rule
  changed |= enum_combo("surface", s.surface,
                        {ProjectionSurface::sphere, ProjectionSurface::bell, ProjectionSurface::arcball});
  tip("how the mouse point (x, y) is lifted to a 3D point p on the imagined ball round the object:\n"
      "sphere: z = sqrt(1 - (x^2 + y^2)); outside the silhouette there is no sphere to pick\n"
      "bell: past r/sqrt(2) another surface, z = r^2/(2d), that joins the sphere continuously\n"
      "  at the silhouette, so p2 may leave the ellipse\n"
      "arcball: Shoemake's, always with the doubled angle");
  ImGui::BeginDisabled(s.surface == ProjectionSurface::arcball);
  changed |= enum_combo("angle rule", s.angle, {ArcAngle::single, ArcAngle::doubled});
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  tip(s.surface == ProjectionSurface::arcball
          ? "doubled (arcball): the arcball is Shoemake's rule"
          : "single: the rotation axis r = p1 x p2, the angle the one between p1 and p2\n"
            "doubled: twice that angle (Shoemake): incremental drags then compose exactly");
  changed |= enum_combo("ball", s.ball, {BallShape::circle, BallShape::ellipse});
  tip("circle: one radius, so equal drags give equal angles in every direction\n"
      "ellipse: x and y scaled by the view's width and height, the lecture's ellipse");
  ImGui::Checkbox("ball = model silhouette", &viewer.ball_follows_model);
  tip("the imagined ball laid round the object: its bounding sphere as seen on screen");
  ImGui::BeginDisabled(viewer.ball_follows_model);
  changed |= value_slider("radius", &s.radius_fraction, 0.1f, 2.0f, NumberKind::fraction, "");
  tip("the ball's radius over half the view's shorter side (off while the ball is the silhouette)");
  ImGui::EndDisabled();
  changed |= value_slider("gain", &s.gain, 0.1f, 4.0f, NumberKind::fraction, "x");
  tip("the drag's angle is multiplied by this");

  ImGui::Separator();
  changed |= ImGui::Checkbox("spin after a flick", &s.spin);
  tip("the lecture's spinning trackball: after a flick the model keeps turning, so you need not\n"
      "re-grasp it so often");
  ImGui::BeginDisabled(!s.spin);
  changed |= value_slider("half-life", &s.spin_half_life_s, 0.0f, 5.0f, NumberKind::fraction, "s", "constant");
  tip("the spin's speed halves every this many seconds; 0 keeps it constant");
  changed |= value_slider("max spin", &s.max_spin_deg_s, 10.0f, 2000.0f, NumberKind::whole, "deg/s");
  tip("the fastest spin a flick starts");
  changed |= value_slider("flick threshold", &s.flick_min_deg_s, 0.0f, 360.0f, NumberKind::whole, "deg/s", "any");
  tip("a release turning slower than this over its last 0.1 s does not spin; nor does one\n"
      "after the pointer stood still for 50 ms, or one moving the ball's rim under 60 px/s");
  ImGui::EndDisabled();

  ImGui::Separator();
  changed |= value_slider("axis snap", &s.snap_deg, 0.0f, 45.0f, NumberKind::degrees_short, "deg", "off");
  tip("the lecture's snapping, to rotate exactly about a coordinate axis: a drag axis within\n"
      "this angle of one of the frame's axes is locked to it");
  changed |= enum_combo("axis frame", s.frame, {RotationFrame::world, RotationFrame::object});
  tip("the rotation axis r is first defined in camera coordinates; it is turned back into\n"
      "world coordinates (the rotation applied last) or object coordinates (applied first);\n"
      "snapping and Shift use this frame's axes");
  changed |= value_slider("snap time", &s.snap_duration_s, 0.0f, 2.0f, NumberKind::fraction, "s");
  tip("how long Snap (S) and Upright (T) take to turn there; 0 = at once");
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
  tip("the drag turns the model in the scene");
  ImGui::SameLine();
  ImGui::RadioButton("orbit camera", &orbit, 1);
  tip("the drag moves the camera round the model instead (the inverse rotation)");
  viewer.orbit_camera = orbit == 1;
  ImGui::Checkbox("overlay (O)", &viewer.show_overlay);
  tip("the ball, Bell's seam, the drag arc and the constraint axis");
  ImGui::SameLine();
  ImGui::Checkbox("dock panels at the edges", &viewer.dock_panels);
  tip("the panels stay at the window's edges; unticked, drag them anywhere");

  ImGui::BeginDisabled(st.undo_depth == 0);
  if (ImGui::Button("Undo")) out.undo = true;
  ImGui::EndDisabled();
  tip("U, Ctrl+Z: undo the last orientation change (a drag, a view, a reset, a snap, a typed value)");
  ImGui::SameLine();
  ImGui::BeginDisabled(st.redo_depth == 0);
  if (ImGui::Button("Redo")) out.redo = true;
  ImGui::EndDisabled();
  tip("Ctrl+Y, Ctrl+Shift+Z: redo what Undo took back");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) out.reset = true;
  tip("R: back to the identity and the start camera (one undo step)");
  ImGui::SameLine();
  if (ImGui::Button("Snap")) out.snap = true;
  tip("S: slerp to the nearest of the 24 axis-aligned orientations");
  ImGui::SameLine();
  if (ImGui::Button("Upright")) out.upright = true;
  tip("T: the nearest orientation whose up axis is vertical (no roll)");
  if (st.spinning) {  // short, so that it fits the button row at the default width
    ImGui::SameLine();
    ImGui::Text("%s\xC2\xB0/s", format_number(st.spin_speed_deg_s, NumberKind::whole).c_str());
    tip("the spin's speed now; it ends when the ball's rim moves under 60 px/s");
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

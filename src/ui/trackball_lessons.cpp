#include "ui/trackball_lessons.h"

#include <cmath>

#include <imgui.h>

#include "math/quaternion.h"
#include "ui/gimbal_panel.h"
#include "ui/number_format.h"
#include "ui/value_slider.h"

namespace qv {
namespace {

constexpr double kRadToDeg = 57.29577951308232;
const ImVec4 kWrongColor(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kRightColor(0.45f, 0.9f, 0.5f, 1.0f);

bool same_settings(const TrackballSettings& a, const TrackballSettings& b) {
  return a.mode == b.mode && a.angle == b.angle && a.surface == b.surface && a.ball == b.ball &&
         a.radius_fraction == b.radius_fraction && a.gain == b.gain && a.spin == b.spin &&
         a.spin_half_life_s == b.spin_half_life_s && a.max_spin_deg_s == b.max_spin_deg_s && a.snap_deg == b.snap_deg &&
         a.frame == b.frame && a.snap_duration_s == b.snap_duration_s && a.skip_back_transform == b.skip_back_transform;
}

std::string quat_text(const glm::quat& q) {
  const double c[4] = {q.w, q.x, q.y, q.z};
  return format_tuple(c, 4, NumberKind::unit);
}

}  // namespace

bool is_lecture_trackball(const TrackballSettings& s) {
  const TrackballSettings l = lecture_trackball_settings();
  return s.surface == l.surface && s.angle == l.angle && s.mode == l.mode && s.spin == l.spin &&
         s.snap_deg == l.snap_deg && s.gain == l.gain && s.skip_back_transform == l.skip_back_transform;
}

double closed_loop_expected_deg(const TrackballSettings& s, double circle_radius) {
  if (effective_arc_angle(s) != ArcAngle::single || s.gain != 1.0f || !(circle_radius > 0.0)) return -1.0;
  const double limit = s.surface == ProjectionSurface::bell ? std::sqrt(0.5) : 1.0;
  if (circle_radius >= limit) return -1.0;
  return incremental_circle_closed_form_deg(circle_radius);
}

bool draw_lecture_trackball_button(TrackballSettings& s) {
  const bool in_use = is_lecture_trackball(s);
  ImGui::BeginDisabled(in_use);
  const bool clicked = ImGui::Button(in_use ? "lecture's trackball (in use)" : "lecture's trackball");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "the slide's trackball: the plain sphere z = sqrt(1 - x^2 - y^2), the single angle,\n"
        "absolute drags (p1 = the press), no spin, no snapping, gain 1");
  if (!clicked) return false;
  TrackballSettings l = lecture_trackball_settings();
  l.radius_fraction = s.radius_fraction;  // the ball stays where it is
  l.ball = s.ball;
  l.frame = s.frame;
  s = l;
  return true;
}

void draw_closed_loop(const TrackballSettings& s, TrackballLessonState& state) {
  const bool shown = ImGui::CollapsingHeader("Closed loop: absolute vs incremental");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the lecture's warning about variant 2: a closed pointer loop leaves the incremental\n"
        "trackball turned, the absolute one not");
  if (!shown) return;
  float rho = static_cast<float>(state.loop.circle_radius);
  if (value_slider("circle", &rho, 0.05f, 0.95f, NumberKind::fraction, "of r") && std::isfinite(rho))
    state.loop.circle_radius = rho;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the circle's radius rho over the ball's radius r");
  if (!state.computed || !same_settings(state.computed_for, s) || state.computed_radius != state.loop.circle_radius) {
    state.absolute_deg = closed_loop_net_rotation_deg(s, DragMode::absolute, state.loop);
    state.incremental_deg = closed_loop_net_rotation_deg(s, DragMode::incremental, state.loop);
    state.computed_for = s;
    state.computed_radius = state.loop.circle_radius;
    state.computed = true;
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("one circle round the ball's centre, released where it was pressed:");
  ImGui::Text("absolute: %s deg net", format_number(state.absolute_deg, NumberKind::degrees).c_str());
  ImGui::Text("incremental: %s deg net", format_number(state.incremental_deg, NumberKind::degrees).c_str());
  const double expected = closed_loop_expected_deg(s, state.loop.circle_radius);
  if (expected >= 0.0)
    ImGui::TextDisabled("closed form 2 pi (1 - sqrt(1 - rho^2/r^2)) = %s deg",
                        format_number(expected, NumberKind::degrees).c_str());
  else if (effective_arc_angle(s) == ArcAngle::doubled)
    ImGui::TextDisabled("doubled angle: incremental drags compose exactly, every loop returns");
  ImGui::PopTextWrapPos();
}

bool draw_back_transform_lesson(const PanelContext& context, TrackballSettings& s, PanelOutput& out) {
  ImGui::PushStyleColor(ImGuiCol_Text, kWrongColor);
  bool changed = ImGui::Checkbox("skip the back-transform (wrong on purpose)", &s.skip_back_transform);
  ImGui::PopStyleColor();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the drag axis is born in camera coordinates and must be turned back into world or\n"
        "object coordinates; ticked, it is used as it is: the model turns about the wrong axis");
  if (!s.skip_back_transform) return changed;
  ImGui::PushTextWrapPos(0.0f);
  if (s.frame == RotationFrame::world && context.trackball_status.camera_unturned)
    ImGui::TextDisabled("in the world frame with the camera unturned the two agree: choose axis frame object");
  const std::optional<glm::quat>& right = context.trackball_status.reference;
  if (!right) {
    ImGui::TextDisabled("drag the model: both results are shown side by side");
    ImGui::PopTextWrapPos();
    return changed;
  }
  const glm::quat wrong = context.orientation;
  ImGui::TextColored(kWrongColor, "wrong, in use (red): %s", quat_text(wrong).c_str());
  ImGui::TextColored(kRightColor, "right (green): %s", quat_text(*right).c_str());
  ImGui::Text(
      "between them: %s deg",
      format_number(angle_between(glm::dquat(wrong), glm::dquat(*right)) * kRadToDeg, NumberKind::degrees).c_str());
  ImGui::PopTextWrapPos();
  // The two results side by side, as the four-gimbal comparison places its pair.
  const float radius = context.model.radius > 0.0f ? context.model.radius : 1.0f;
  out.hide_model = true;
  for (bool right_side : {false, true}) {
    GhostCopy ghost;
    ghost.orientation = right_side ? *right : wrong;
    ghost.scale = kGimbalPairScale;
    ghost.offset = gimbal_pair_offset(right_side, radius, context.viewport_aspect);
    out.ghosts.push_back(ghost);
    SceneLabel label;
    label.text = right_side ? "right: axis turned back" : "wrong: axis left in camera space";
    label.at = context.pivot + ghost.offset - glm::vec3(0.0f, 0.5f * radius, 0.0f);
    const ImVec4 c = right_side ? kRightColor : kWrongColor;
    label.color = {c.x, c.y, c.z, c.w};
    out.labels.push_back(label);
  }
  return changed;
}

}  // namespace qv

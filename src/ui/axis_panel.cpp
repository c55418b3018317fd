#include "ui/axis_panel.h"

#include <cmath>

#include <imgui.h>

#include "math/rotation_about_line.h"

namespace qv {

std::string check_axis_point(const glm::vec3& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    return "the pivot point must be three finite numbers";
  return {};
}

std::string check_axis_direction(const glm::vec3& d) {
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
    return "the axis direction must be three finite numbers";
  if (!(glm::length(d) > 1e-6f)) return "the axis direction must not be zero";
  return {};
}

void draw_axis_panel(const PanelContext& context, AxisPanelState& state, PanelOutput& out) {
  AxisDemoSettings& demo = context.viewer->axis_demo;
  ImGui::Checkbox("rotate about this axis", &demo.enabled);
  ImGui::BeginDisabled(!demo.enabled);

  // Edit copies; the settings take a value only once it is a usable point or direction.
  if (!state.editing) {
    state.point_edit = demo.point;
    state.direction_edit = demo.direction;
  }
  bool point_entered = ImGui::InputFloat3("pivot point", &state.point_edit.x, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue);
  bool point_active = ImGui::IsItemActive();
  bool dir_entered = ImGui::InputFloat3("direction", &state.direction_edit.x, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue);
  bool dir_active = ImGui::IsItemActive();
  state.editing = point_active || dir_active;
  if (point_entered) {
    state.error = check_axis_point(state.point_edit);
    if (state.error.empty()) demo.point = state.point_edit;
  }
  if (dir_entered) {
    state.error = check_axis_direction(state.direction_edit);
    if (state.error.empty()) demo.direction = state.direction_edit;
  }
  if (!state.error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "refused: %s", state.error.c_str());
    ImGui::PopTextWrapPos();
  }
  if (ImGui::Button(demo.pick_point ? "Click the model..." : "Pick on model")) demo.pick_point = !demo.pick_point;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the next left click on the model's surface sets the pivot point");
  ImGui::SameLine();
  if (ImGui::Button("Model centre")) demo.point = context.model.center;
  ImGui::SameLine();
  if (ImGui::Button("X")) demo.direction = {1, 0, 0};
  ImGui::SameLine();
  if (ImGui::Button("Y")) demo.direction = {0, 1, 0};
  ImGui::SameLine();
  if (ImGui::Button("Z")) demo.direction = {0, 0, 1};

  ImGui::SliderFloat("angle", &demo.angle_deg, -180.0f, 180.0f, "%.1f deg");
  if (!std::isfinite(demo.angle_deg)) demo.angle_deg = 0.0f;
  ImGui::Checkbox("animate", &demo.animate);
  ImGui::SameLine();
  ImGui::Checkbox("draw axis", &demo.draw_axis);
  ImGui::SliderFloat("speed", &demo.speed_deg_s, -360.0f, 360.0f, "%.0f deg/s");
  if (demo.enabled && demo.animate) out.animating = true;

  // The composite the shader's second stage equals (math/rotation_about_line.h is its CPU reference).
  glm::dvec3 p(demo.point), d(demo.direction);
  double theta = static_cast<double>(demo.angle_deg) * 0.017453292519943295;
  LineRotationSteps steps = rotation_about_line_steps(p, d, theta);
  glm::dmat4 m = rotation_about_line_composite(p, d, theta);
  ImGui::Text("alpha %.1f deg, beta %.1f deg", steps.alpha_rad * 57.29577951308232, steps.beta_rad * 57.29577951308232);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("M = T2 Rz(alpha) Ry(-beta) Rx(theta) Ry(beta) Rz(-alpha) T1\n"
                      "alpha: azimuth of the axis, beta: its elevation");
  if (ImGui::BeginTable("composite", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
    for (int r = 0; r < 4; ++r) {
      ImGui::TableNextRow();
      for (int c = 0; c < 4; ++c) {
        ImGui::TableSetColumnIndex(c);
        ImGui::Text("%.3f", std::abs(m[c][r]) < 5e-4 ? 0.0 : m[c][r]);  // GLM: m[column][row]
      }
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("applied in shaders/mesh.vert after the trackball");
  ImGui::EndDisabled();
}

}  // namespace qv

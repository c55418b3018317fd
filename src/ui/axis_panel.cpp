#include "ui/axis_panel.h"

#include <cmath>

#include <imgui.h>

#include "ui/message_line.h"
#include "ui/number_format.h"
#include "ui/value_slider.h"

#include "math/rotation_about_line.h"

namespace qv {

namespace {

// A 4x4 (or a 3x3 widened to 4x4: only its top-left block is shown) with rows as the maths writes them.
// tree_depth: the tree nodes it sits in; the table takes the panel's whole width, as its columns need.
void draw_matrix_table(const char* id, const glm::dmat4& m, int size = 4, int tree_depth = 0) {
  for (int i = 0; i < tree_depth; ++i) ImGui::Unindent();
  const bool shown = ImGui::BeginTable(id, size, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame);
  for (int i = 0; i < tree_depth; ++i) ImGui::Indent();
  if (!shown) return;
  for (int r = 0; r < size; ++r) {
    ImGui::TableNextRow();
    for (int c = 0; c < size; ++c) {
      ImGui::TableSetColumnIndex(c);
      ImGui::TextUnformatted(format_number(m[c][r], NumberKind::matrix_cell).c_str());  // GLM: m[column][row]
    }
  }
  ImGui::EndTable();
}

}  // namespace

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
  bool point_entered =
      ImGui::InputFloat3("pivot point", &state.point_edit.x, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue);
  bool point_active = ImGui::IsItemActive();
  bool dir_entered =
      ImGui::InputFloat3("direction", &state.direction_edit.x, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue);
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
  refusal_line(state.error);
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

  value_slider("angle", &demo.angle_deg, -180.0f, 180.0f, NumberKind::degrees_short, "deg");
  if (!std::isfinite(demo.angle_deg)) demo.angle_deg = 0.0f;
  ImGui::Checkbox("animate", &demo.animate);
  ImGui::SameLine();
  ImGui::Checkbox("draw axis", &demo.draw_axis);
  value_slider("speed", &demo.speed_deg_s, -360.0f, 360.0f, NumberKind::whole, "deg/s");
  if (demo.enabled && demo.animate) out.animating = true;
  ImGui::EndDisabled();  // what follows shows the maths whether or not the model turns

  // The composite the shader's second stage equals (math/rotation_about_line.h is its CPU reference).
  glm::dvec3 p(demo.point), d(demo.direction);
  double theta = static_cast<double>(demo.angle_deg) * 0.017453292519943295;
  LineRotationSteps steps = rotation_about_line_steps(p, d, theta);
  glm::dmat4 m = rotation_about_line_composite(p, d, theta);
  int form = static_cast<int>(demo.shader_form);
  ImGui::TextUnformatted("shader gets");
  ImGui::SameLine();
  ImGui::RadioButton("quaternion", &form, static_cast<int>(AxisShaderForm::quaternion));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("u_axis_rotation and u_axis_pivot: p + q (v - p) q*");
  ImGui::SameLine();
  ImGui::RadioButton("mat4 M", &form, static_cast<int>(AxisShaderForm::matrix));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("u_axis_matrix: the seven steps below multiplied on the CPU, v' = M v");
  demo.shader_form = static_cast<AxisShaderForm>(form);
  ImGui::Text("alpha %s deg, beta %s deg",
              format_number(steps.alpha_rad * 57.29577951308232, NumberKind::degrees_short).c_str(),
              format_number(steps.beta_rad * 57.29577951308232, NumberKind::degrees_short).c_str());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "M = T2 Rz(alpha) Ry(-beta) Rx(theta) Ry(beta) Rz(-alpha) T1\n"
        "alpha: azimuth of the axis, beta: its elevation");
  ImGui::TextUnformatted("M =");
  draw_matrix_table("composite", m);
  if (ImGui::TreeNodeEx("the seven steps, in the order they act", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (int i = 0; i < 7; ++i) {
      if (ImGui::TreeNode(steps.names[i])) {
        draw_matrix_table(steps.names[i], steps.steps[i], 4, 2);
        ImGui::TreePop();
      }
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("through a basis: M = B Rx(theta) B^T", ImGuiTreeNodeFlags_DefaultOpen)) {
    AxisBasisForm basis = rotation_about_axis_basis_form(d, theta);
    ImGui::TextDisabled("B = (r, s, t), r the unit axis");
    draw_matrix_table("B", glm::dmat4(basis.basis), 3, 1);
    ImGui::TextDisabled("B Rx(theta) B^T, about r through 0");
    draw_matrix_table("BRB", glm::dmat4(basis.matrix), 3, 1);
    ImGui::TreePop();
  }
  ImGui::TextDisabled("applied in shaders/mesh.vert after the trackball");
}

}  // namespace qv

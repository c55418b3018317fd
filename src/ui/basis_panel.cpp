#include "ui/basis_panel.h"

#include <cmath>
#include <cstdarg>

#include <imgui.h>

#include "math/orthogonality.h"
#include "math/rotation_matrix.h"
#include "ui/axis_demo.h"
#include "ui/number_format.h"

namespace qv {
namespace {

const glm::vec4 kAxisColors[3] = {{0.95f, 0.3f, 0.3f, 1.0f}, {0.35f, 0.9f, 0.35f, 1.0f}, {0.4f, 0.55f, 1.0f, 1.0f}};

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// u, v, w from the rotation centre, and the point reached by walking p_u along u, p_v along v, p_w along w;
// all of it where the model is drawn, so moved with it by the Arbitrary axis turn (the shader's composite).
void add_basis_lines(const PanelContext& context, const glm::dmat3& r, const glm::dvec3& uvw, const glm::vec3& p,
                     PanelOutput& out) {
  float radius = context.model.radius > 0.0f ? context.model.radius : 1.0f;
  const glm::dmat4 placed = axis_demo_composite(context.viewer->axis_demo);  // the identity when it is off
  const glm::vec3 c(placed * glm::dvec4(glm::dvec3(context.pivot), 1.0));
  glm::vec3 at = c;
  for (int i = 0; i < 3; ++i) {
    glm::vec3 axis(glm::dmat3(placed) * r[i]);
    out.lines.push_back({c, c + 1.3f * radius * axis, kAxisColors[i]});
    glm::vec3 next = at + static_cast<float>(uvw[i]) * axis;
    out.lines.push_back({at, next, kAxisColors[i] * glm::vec4(0.7f, 0.7f, 0.7f, 1.0f)});
    at = next;
  }
  float s = 0.04f * radius;  // the point: a small cross
  const glm::vec4 white(1.0f);
  for (int i = 0; i < 3; ++i) {
    glm::vec3 e(0.0f);
    e[i] = s;
    const glm::vec3 q = c + glm::vec3(glm::dmat3(placed) * glm::dvec3(p));
    out.lines.push_back({q - e, q + e, white});
  }
}

void facts_line(bool ok, const char* text, ...) IM_FMTARGS(2);
void facts_line(bool ok, const char* text, ...) {
  va_list args;
  va_start(args, text);
  ImGui::TextColoredV(ok ? ImVec4(0.6f, 0.9f, 0.6f, 1.0f) : ImVec4(1.0f, 0.55f, 0.45f, 1.0f), text, args);
  va_end(args);
}

void draw_matrix_facts(const glm::dmat3& current, BasisPanelState& s) {
  if (!s.rows_set)
    for (int r = 0; r < 3; ++r) s.rows[r] = glm::vec3(current[0][r], current[1][r], current[2][r]);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("a typed matrix, row by row (acting on column vectors)");
  ImGui::PopTextWrapPos();
  for (int r = 0; r < 3; ++r) {
    ImGui::PushID(r);
    glm::vec3 row = s.rows[r];
    if (ImGui::InputFloat3(r == 0 ? "row 1" : r == 1 ? "row 2" : "row 3", &row.x, "%.4f") && finite3(row)) {
      s.rows[r] = row;
      s.rows_set = true;
    }
    ImGui::PopID();
  }
  if (ImGui::SmallButton("R now")) s.rows_set = false;
  ImGui::SameLine();
  if (ImGui::SmallButton("mirror z"))
    s.rows = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, -1)}, s.rows_set = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("shear"))
    s.rows = {glm::vec3(1, 0.5f, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}, s.rows_set = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("scale 2"))
    s.rows = {glm::vec3(2, 0, 0), glm::vec3(0, 2, 0), glm::vec3(0, 0, 2)}, s.rows_set = true;

  glm::dmat3 m(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = s.rows[r][c];
  OrthogonalityFacts f = orthogonality_facts(m);
  ImGui::TextUnformatted("R R^T =");
  if (ImGui::BeginTable("rrt", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
    for (int r = 0; r < 3; ++r) {
      ImGui::TableNextRow();
      for (int c = 0; c < 3; ++c) {
        ImGui::TableSetColumnIndex(c);
        ImGui::TextUnformatted(format_number(f.r_rt[c][r], NumberKind::matrix_cell).c_str());
      }
    }
    ImGui::EndTable();
  }
  // The checks' tolerance is 1e-6: the unit kind's 6 decimals show a failing value as not 1.
  facts_line(f.orthogonal, "R R^T = I: %s (max deviation %s)", f.orthogonal ? "yes" : "no",
             format_number(f.orthogonality_error, NumberKind::ratio).c_str());
  facts_line(std::abs(std::abs(f.det) - 1.0) < 1e-6, "det R = %s", format_number(f.det, NumberKind::unit).c_str());
  facts_line(std::abs(f.column_norms.x - 1) < 1e-6 && std::abs(f.column_norms.y - 1) < 1e-6 &&
                 std::abs(f.column_norms.z - 1) < 1e-6,
             "column lengths %s, %s, %s", format_number(f.column_norms.x, NumberKind::unit).c_str(),
             format_number(f.column_norms.y, NumberKind::unit).c_str(),
             format_number(f.column_norms.z, NumberKind::unit).c_str());
  facts_line(std::abs(f.length_after - f.length_before) < 1e-6, "|R a| = %s, |a| = %s (length kept?)",
             format_number(f.length_after, NumberKind::world).c_str(),
             format_number(f.length_before, NumberKind::world).c_str());
  facts_line(std::abs(f.dot_after - f.dot_before) < 1e-6, "(R a).(R b) = %s, a.b = %s (angle kept?)",
             format_number(f.dot_after, NumberKind::world).c_str(),
             format_number(f.dot_before, NumberKind::world).c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a = (1, 2, 2), b = (-2, 1, 0.5)");
  const char* verdict = f.rotation     ? "orthogonal, det +1: a rotation (in SO(3))"
                        : f.reflection ? "orthogonal, det -1: a reflection (times a rotation), not a rotation"
                                       : "not orthogonal: neither rotation nor reflection";
  facts_line(f.rotation, "%s", verdict);
}

}  // namespace

glm::vec3 default_basis_point(float radius) { return glm::vec3(0.6f, 0.3f, 0.45f) * radius; }

void draw_basis_panel(const PanelContext& context, PanelState& state, PanelOutput& out) {
  BasisPanelState& s = state.basis;
  BasisPickSettings& pick = context.viewer->basis_pick;
  float radius = context.model.radius > 0.0f ? context.model.radius : 1.0f;
  if (pick.picked_world) {  // a click on the model: the point, from the rotation centre
    s.point = *pick.picked_world - context.pivot;
    s.point_set = true;
    pick.picked_world.reset();
  }
  if (!s.point_set) s.point = default_basis_point(radius);

  glm::dmat3 r = quat_to_matrix(glm::dquat(context.orientation));
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled(
      "R, the orientation: its columns u, v, w are the model's x, y, z in world coordinates. "
      "p_uvw = R^T p_xyz is the same point in the model's basis.");
  ImGui::PopTextWrapPos();
  glm::vec3 p = s.point;
  if (ImGui::InputFloat3("p_xyz", &p.x, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue) && finite3(p)) {
    s.point = p;
    s.point_set = true;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("world units from the rotation centre; Enter");
  if (ImGui::Button(pick.pick_point ? "Click the model..." : "Pick on model")) pick.pick_point = !pick.pick_point;
  ImGui::SameLine();
  ImGui::Checkbox("draw u, v, w", &s.draw_axes);

  glm::dvec3 xyz(s.point);
  glm::dvec3 uvw = glm::transpose(r) * xyz, turned = r * xyz;
  if (ImGui::BeginTable("coordinates", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("");
    ImGui::TableSetupColumn("p_xyz");
    ImGui::TableSetupColumn("p_uvw");
    ImGui::TableSetupColumn("R p");
    ImGui::TableHeadersRow();
    for (int i = 0; i < 3; ++i) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextColored(ImVec4(kAxisColors[i].r, kAxisColors[i].g, kAxisColors[i].b, 1.0f), "%c / %c", "xyz"[i],
                         "uvw"[i]);
      const double values[3] = {xyz[i], uvw[i], turned[i]};
      for (int k = 0; k < 3; ++k) {
        ImGui::TableSetColumnIndex(k + 1);
        ImGui::TextUnformatted(format_number(values[k], NumberKind::world).c_str());
      }
    }
    ImGui::EndTable();
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("|p| = %s in both bases; R p is another point",
                      format_number(glm::length(xyz), NumberKind::world).c_str());
  ImGui::PopTextWrapPos();
  if (s.draw_axes) add_basis_lines(context, r, uvw, s.point, out);

  if (ImGui::CollapsingHeader("Orthogonal matrices", ImGuiTreeNodeFlags_DefaultOpen)) draw_matrix_facts(r, s);
}

}  // namespace qv

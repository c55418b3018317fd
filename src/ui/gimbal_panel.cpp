#include "ui/gimbal_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "math/quaternion.h"
#include "ui/gimbal_rings.h"
#include "ui/orientation_panel.h"

namespace qv {
namespace {

constexpr double kDegToRad = 0.017453292519943295;

// Keeps the sliders' triple while it still builds the live orientation; re-reads it from the orientation
// when something else (a drag, a typed value) moved the model. At gimbal lock many triples give the same
// orientation, and re-reading every frame would snap the user's split of the turn back to the canonical one.
void sync_angles(const PanelContext& context, PanelState& state) {
  GimbalPanelState& g = state.gimbal;
  const EulerConvention& convention = all_euler_conventions()[state.convention_index];
  glm::dquat built = euler_to_quat(g.angles_deg * kDegToRad, convention);
  if (g.synced && angle_between(built, glm::dquat(context.orientation)) < 1e-5) return;
  g.angles_deg = quat_to_euler(glm::dquat(context.orientation), convention).angles_rad / kDegToRad;
  g.synced = true;
}

}  // namespace

void add_gimbal_rings(const PanelContext& context, PanelState& state, PanelOutput& out) {
  if (!state.gimbal.show_rings) return;
  sync_angles(context, state);
  const EulerConvention& convention = all_euler_conventions()[state.convention_index];
  GimbalRings rings = gimbal_rings(state.gimbal.angles_deg * kDegToRad, convention);
  float r = context.model.radius > 0.0f ? context.model.radius : 1.0f;
  std::vector<WorldSegment> segments =
      gimbal_ring_segments(rings, context.pivot, {1.0f * r, 0.9f * r, 0.8f * r}, kGimbalWarningDeg * kDegToRad);
  out.lines.insert(out.lines.end(), segments.begin(), segments.end());
}

void draw_gimbal_panel(const PanelContext& context, PanelState& state, PanelOutput& out) {
  GimbalPanelState& g = state.gimbal;
  if (draw_convention_combo(state.convention_index)) {
    state.settings_dirty = true;
    g.synced = false;
  }
  const EulerConvention& convention = all_euler_conventions()[state.convention_index];
  sync_angles(context, state);
  if (ImGui::Checkbox("show rings", &g.show_rings)) state.settings_dirty = true;

  static const char* kNames[3] = {"yaw", "pitch", "roll"};
  const char* letters = "XYZ";
  bool changed = false;
  float middle_lo = convention.is_proper() ? 0.0f : -90.0f, middle_hi = convention.is_proper() ? 180.0f : 90.0f;
  for (int i = 0; i < 3; ++i) {
    float v = static_cast<float>(g.angles_deg[i]);
    char label[48];
    std::snprintf(label, sizeof label, "%s (%c)", kNames[i],
                  convention.intrinsic ? letters[convention.axes[i]] : static_cast<char>(letters[convention.axes[i]] + 32));
    float lo = i == 1 ? middle_lo : -180.0f, hi = i == 1 ? middle_hi : 180.0f;
    if (ImGui::SliderFloat(label, &v, lo, hi, "%.1f deg", ImGuiSliderFlags_AlwaysClamp) && std::isfinite(v)) {
      g.angles_deg[i] = v;
      changed = true;
    }
  }
  if (ImGui::Button("Lock it")) {  // the middle angle at its singular value: the classic demonstration
    g.angles_deg[1] = convention.is_proper() ? 0.0 : 90.0;
    changed = true;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("set the middle angle to its singular value");
  ImGui::SameLine();
  if (ImGui::Button("Zero")) {
    g.angles_deg = glm::dvec3(0.0);
    changed = true;
  }
  if (changed) {
    glm::dquat q = euler_to_quat(g.angles_deg * kDegToRad, convention);
    out.orientation = glm::quat(q);
  }

  GimbalRings rings = gimbal_rings(g.angles_deg * kDegToRad, convention);
  double between_deg = std::acos(std::min(1.0, rings.alignment)) / kDegToRad;
  if (between_deg < kGimbalWarningDeg) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.1f, 1.0f),
                       "gimbal lock: the outer and inner rings are %.2f deg from coplanar; yaw and roll now turn "
                       "the model about the same axis", between_deg);
    ImGui::PopTextWrapPos();
  } else {
    ImGui::TextDisabled("outer / inner ring axes %.1f deg apart", between_deg);
  }
  ImGui::TextDisabled("rings: outer = %s, middle = %s, inner = %s",
                      rings.rings[0].axis_index == 0 ? "x" : rings.rings[0].axis_index == 1 ? "y" : "z",
                      rings.rings[1].axis_index == 0 ? "x" : rings.rings[1].axis_index == 1 ? "y" : "z",
                      rings.rings[2].axis_index == 0 ? "x" : rings.rings[2].axis_index == 1 ? "y" : "z");
}

}  // namespace qv

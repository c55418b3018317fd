#include "ui/lab_section.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "lab/lab_format.h"

namespace qv {
namespace {

constexpr int kMultiplesPerRow = 4;

// "sphere single incremental" -> "sphere 1x incr": the panel is narrow.
std::string short_name(const LabVariant& v) {
  std::string name = v.name;
  for (const auto& [from, to] : {std::pair<const char*, const char*>{"single", "1x"},
                                 {"doubled", "2x"},
                                 {"absolute", "abs"},
                                 {"incremental", "incr"}}) {
    const std::size_t at = name.find(from);
    if (at != std::string::npos) name.replace(at, std::string(from).size(), to);
  }
  return name;
}

void draw_table(const LabResult& r) {
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("lab table", 6, flags)) return;
  for (const char* h : {"variant", "loop\xC2\xB0", "rim\xC2\xB0", "homog", "roll\xC2\xB0", "follow\xC2\xB0"})
    ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  for (const LabMeasures& m : r.variants) {
    ImGui::TableNextRow();
    const std::string values[6] = {short_name(m.variant),
                                   format_lab_value(m.closed_loop_deg, 1),
                                   format_lab_value(m.rim_jump_deg, 2),
                                   format_lab_value(m.homogeneity, 2),
                                   format_lab_value(m.roll_deg, 1),
                                   format_lab_value(m.follow_deg, 1)};
    for (int c = 0; c < 6; ++c) {
      ImGui::TableSetColumnIndex(c);
      ImGui::TextUnformatted(values[c].c_str());
    }
  }
  ImGui::EndTable();
}

// One small multiple: the ball's outline and the model's axes under `q`, orthographic, y up; the label in
// two lines below (the surface, then the rule and mode).
void draw_multiple(ImDrawList* draw, ImVec2 origin, float side, const glm::quat& q, const std::string& label) {
  const ImVec2 c(origin.x + side * 0.5f, origin.y + side * 0.5f);
  const float r = side * 0.4f;
  draw->AddCircle(c, r, IM_COL32(110, 110, 110, 255), 32);
  std::array<std::pair<glm::vec3, ImU32>, 3> axes = {{{q * glm::vec3(1, 0, 0), IM_COL32(230, 70, 70, 255)},
                                                      {q * glm::vec3(0, 1, 0), IM_COL32(70, 210, 90, 255)},
                                                      {q * glm::vec3(0, 0, 1), IM_COL32(90, 140, 255, 255)}}};
  std::sort(axes.begin(), axes.end(), [](const auto& a, const auto& b) { return a.first.z < b.first.z; });
  for (const auto& [v, colour] : axes)
    draw->AddLine(c, ImVec2(c.x + r * v.x, c.y - r * v.y), colour, v.z < 0.0f ? 1.5f : 3.0f);
  const std::size_t space = label.find(' ');
  const ImU32 grey = IM_COL32(200, 200, 200, 255);
  draw->AddText(ImVec2(origin.x, origin.y + side), grey, label.substr(0, space).c_str());
  if (space != std::string::npos)
    draw->AddText(ImVec2(origin.x, origin.y + side + ImGui::GetTextLineHeight()), grey,
                  label.substr(space + 1).c_str());
}

void draw_multiples(const LabResult& r, float scale) {
  const float side = 64.0f * scale;
  const float line = ImGui::GetTextLineHeight();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (std::size_t i = 0; i < r.variants.size(); ++i) {
    if (i % kMultiplesPerRow != 0) ImGui::SameLine();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(side + 8.0f * scale, side + 2.5f * line));
    draw_multiple(draw, origin, side, r.variants[i].end, short_name(r.variants[i].variant));
  }
}

}  // namespace

void draw_lab_section(const PanelContext& context, LabSectionState& state) {
  const bool shown = ImGui::CollapsingHeader("Lab: compare this drag");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the last drag run again through every variant: how far their end orientations differ");
  if (!shown) return;
  const LabDrag* drag = context.last_drag;
  ImGui::BeginDisabled(drag == nullptr);
  if (ImGui::Button("compare this drag") && drag)
    state.result = run_trackball_lab(drag->path, drag->radius_fraction, drag->start, drag->camera_rotation);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("replay the last drag through every trackball variant (quatview trackball-lab)");
  if (!state.result) {
    if (drag)
      ImGui::TextDisabled("the last drag: %zu events", drag->path.points.size());
    else
      ImGui::TextDisabled("drag the model first");
    return;
  }
  const LabResult& r = *state.result;
  ImGui::Text("%zu events, ball %.2f, %s", r.path.points.size(), double(r.radius_fraction),
              r.path.closed() ? "closed" : "open (no loop or roll)");
  draw_table(r);
  draw_multiples(r, context.content_scale);
}

}  // namespace qv

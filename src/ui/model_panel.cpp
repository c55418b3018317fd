#include "ui/model_panel.h"

#include "ui/message_line.h"
#include "ui/number_format.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <imgui.h>
#include <imgui_internal.h>  // GetActiveID: the folder field shows the folder unless it is being edited

namespace qv {

void draw_model_panel(const PanelContext& context, ModelPanelState& s, PanelOutput& out) {
  const ModelInfo& m = context.model;
  if (m.path.empty())
    ImGui::TextDisabled("no model");
  else
    fitted_path(m.path, ImGui::GetStyleColorVec4(ImGuiCol_Text));
  if (!m.path.empty()) {
    ImGui::Text("%s: %llu vertices, %llu triangles", m.container.empty() ? "model" : m.container.c_str(),
                static_cast<unsigned long long>(m.vertex_count), static_cast<unsigned long long>(m.triangle_count));
    ImGui::Text("%d mesh(es), %d primitive(s)", m.mesh_count, m.primitive_count);
    ImGui::Text("%d material(s), %d texture(s)", m.material_count, m.texture_count);
    auto w = [](float v) { return format_number(v, NumberKind::world); };
    ImGui::Text("min  (%s, %s, %s)", w(m.bounds_min.x).c_str(), w(m.bounds_min.y).c_str(), w(m.bounds_min.z).c_str());
    ImGui::Text("max  (%s, %s, %s)", w(m.bounds_max.x).c_str(), w(m.bounds_max.y).c_str(), w(m.bounds_max.z).c_str());
    ImGui::Text("sphere radius %s", w(m.radius).c_str());
  }
  // Lighting (L): the material as authored, or the flat shading the lecture's pictures use.
  int shading = context.viewer->shading == Shading::pbr ? 0 : 1;
  ImGui::TextUnformatted("shading");
  ImGui::SameLine();
  bool changed = ImGui::RadioButton("PBR", &shading, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("flat", &shading, 1);
  if (changed) context.viewer->shading = shading == 0 ? Shading::pbr : Shading::flat;
  ImGui::Checkbox("lighter frames while moving", &context.viewer->interactive_frames);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "While the model moves: a simplified mesh, no multisampling, then fewer pixels,\n"
        "as much as this machine needs for 60 frames a second.\n"
        "The full picture comes back 0.05 s after the motion stops.");
  if (m.levels_pending) {
    ImGui::TextDisabled("simplifying the mesh for interaction ...");
  } else if (!m.level_triangles.empty()) {
    char line[160] = "moving: ";
    for (std::size_t i = 0; i < m.level_triangles.size() && i < 4; ++i) {
      const std::size_t used = std::strlen(line);
      std::snprintf(line + used, sizeof line - used, "%s%s", i ? " / " : "", grouped(m.level_triangles[i]).c_str());
    }
    ImGui::TextDisabled("%s triangles", line);
  } else if (!m.path.empty() && !m.levels_note.empty()) {
    fitted_text("moving: " + m.levels_note);  // "full mesh (why)"
  }
  // The camera's angle (V): the framing seen from three-quarter or straight on; a file camera has its own.
  int angle = context.viewer->camera_angle == CameraAngle::three_quarter ? 0 : 1;
  ImGui::BeginDisabled(m.active_camera >= 0);
  ImGui::TextUnformatted("view (V)");
  ImGui::SameLine();
  bool angle_changed = ImGui::RadioButton("three-quarter", &angle, 0);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "from 20° above and 30° to the right of the front: front, side and top at once.\n"
        "The camera turns, not the model: the orientation stays what it was.");
  ImGui::SameLine();
  angle_changed |= ImGui::RadioButton("straight on", &angle, 1);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("along -Z at the front: a face exactly (keys 1-6 turn each face there)");
  ImGui::EndDisabled();
  if (angle_changed) out.camera_angle = angle == 0 ? CameraAngle::three_quarter : CameraAngle::straight_on;
  if (!m.cameras.empty()) {
    // The framing, then each camera of the file (C steps through them the same way).
    const char* current = m.active_camera < 0 || m.active_camera >= int(m.cameras.size())
                              ? "framing"
                              : m.cameras[std::size_t(m.active_camera)].c_str();
    if (ImGui::BeginCombo("camera (C)", current)) {
      if (ImGui::Selectable("framing", m.active_camera < 0)) out.camera = -1;
      for (int i = 0; i < int(m.cameras.size()); ++i) {
        ImGui::PushID(i);
        if (ImGui::Selectable(m.cameras[std::size_t(i)].c_str(), i == m.active_camera)) out.camera = i;
        ImGui::PopID();
      }
      ImGui::EndCombo();
    }
  }
  if (m.loading) ImGui::ProgressBar(m.loading_progress, ImVec2(-1.0f, 0.0f), "loading");
  // Collapsed, the header still names the first warning (cut to its line, all of them in the tooltip).
  bool warnings_open = false;
  if (!m.warnings.empty()) {
    const std::string header = std::to_string(m.warnings.size()) + " warning(s): " + m.warnings.front();
    const float room = ImGui::GetContentRegionAvail().x - ImGui::GetTreeNodeToLabelSpacing();
    const std::string shown = fitted_label(header, room, CutAt::end);
    warnings_open = ImGui::TreeNode("warnings", "%s", shown.c_str());
    if (ImGui::IsItemHovered()) {
      std::string all;
      for (const std::string& w : m.warnings) all += (all.empty() ? "" : "\n") + w;
      ImGui::SetTooltip("%s", all.c_str());
    }
  }
  if (warnings_open) {
    ImGui::PushTextWrapPos(0.0f);
    for (const std::string& w : m.warnings) ImGui::BulletText("%s", w.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TreePop();
  }
  message_line(m.status, ImVec4(1.0f, 0.6f, 0.45f, 1.0f));

  ImGui::Separator();
  bool entered = ImGui::InputTextWithHint("##path", ".gltf or .glb path", s.path.data(), s.path.size(),
                                          ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || entered) && s.path[0] != '\0') out.open_path = std::string(s.path.data());
  ImGui::SameLine();
  ImGui::BeginDisabled(m.path.empty() || m.loading);
  if (ImGui::Button("Reload")) out.reload = true;
  ImGui::EndDisabled();
  if (!s.recent.empty()) {
    ImGui::TextDisabled("recent");
    // The model shown is the newest entry (draw_panels puts each model that loads first, made absolute).
    // Each on one line cut at its start, so the file names show; the whole path in its tooltip.
    const float width = ImGui::GetContentRegionAvail().x;
    for (const std::string& path : s.recent) {
      ImGui::PushID(&path);
      const std::string shown = fitted_label(path, width, CutAt::start);
      if (ImGui::Selectable(shown.c_str(), &path == &s.recent.front() && !m.path.empty())) {
        out.open_path = path;
        std::strncpy(s.path.data(), path.c_str(), s.path.size() - 1);
      }
      if (shown != path && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
      ImGui::PopID();
    }
  }
  ImGui::TextDisabled("or drop a file on the window");

  // The folder is shown as it is unless the field is being edited; Enter applies what was typed.
  ImGui::Separator();
  ImGui::TextUnformatted("F12 / F9 save to");
  const std::string& folder = output_folder_in_use(s);
  const ImGuiID field_id = ImGui::GetID("##output_folder");
  if (ImGui::GetActiveID() != field_id)
    std::snprintf(s.output_field.data(), s.output_field.size(), "%s", folder.c_str());
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::InputText("##output_folder", s.output_field.data(), s.output_field.size(),
                       ImGuiInputTextFlags_EnterReturnsTrue)) {
    const char* home = std::getenv("HOME");
    const std::string chosen = typed_folder(s.output_field.data(), home ? home : "");
    s.output_folder = chosen == s.default_output_folder ? std::string() : chosen;
    out.output_folder_changed = true;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "%s\n\nScreenshots (F12) and recordings (F9) are written here, made as needed,\n"
        "each under a new name. Type a folder and press Enter; empty: %s",
        folder.c_str(), s.default_output_folder.c_str());
}

const std::string& output_folder_in_use(const ModelPanelState& state) {
  return state.output_folder.empty() ? state.default_output_folder : state.output_folder;
}

std::string typed_folder(const std::string& text, const std::string& home) {
  const std::size_t first = text.find_first_not_of(" \t"), last = text.find_last_not_of(" \t");
  if (first == std::string::npos) return {};
  std::string folder = text.substr(first, last - first + 1);
  if (!home.empty() && (folder == "~" || folder.compare(0, 2, "~/") == 0)) folder = home + folder.substr(1);
  std::error_code error;
  std::filesystem::path path = std::filesystem::absolute(folder, error);
  if (error) return {};
  std::string normal = path.lexically_normal().string();
  while (normal.size() > 1 && normal.back() == '/') normal.pop_back();
  return normal;
}

}  // namespace qv

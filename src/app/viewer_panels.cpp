#include "app/viewer_panels.h"

#include <imgui.h>

#include "app/key_bindings.h"

namespace qv {
namespace {

void draw_help(Viewer& viewer) {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  bool open = true;
  if (ImGui::Begin("Keys and mouse", &open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Left drag: rotate   Right/middle drag: pan   Wheel: zoom   Drop a file: open");
    ImGui::Separator();
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (const KeyBinding& b : key_bindings()) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(b.label);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(b.description);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
  if (!open) viewer.settings().show_help = false;
}

void draw_status(Viewer& viewer, float dt_s) {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(8.0f, io.DisplaySize.y - 8.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.5f);
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                           ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("##status", nullptr, flags)) {
    if (viewer.loading())
      ImGui::ProgressBar(viewer.loading_progress(), ImVec2(200.0f, 0.0f), "loading");
    ImGui::Text("%.1f ms", dt_s * 1000.0f);
    if (!viewer.status().empty()) {
      ImGui::SameLine();
      ImGui::TextUnformatted(viewer.status().c_str());
    }
  }
  ImGui::End();
}

}  // namespace

void draw_viewer_panels(Viewer& viewer, float dt_s) {
  if (viewer.settings().show_help) draw_help(viewer);
  if (viewer.settings().show_panels) draw_status(viewer, dt_s);
}

}  // namespace qv

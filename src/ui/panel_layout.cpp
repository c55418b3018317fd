#include "ui/panel_layout.h"

#include <cfloat>

namespace qv {

bool PanelColumns::begin(const char* title, PanelSide side, bool open_by_default) {
  side_ = side;
  int s = side == PanelSide::left ? 0 : 1;
  ImVec2 pos = side == PanelSide::left ? ImVec2(kPanelMargin, next_y_[s])
                                       : ImVec2(display_.x - kPanelMargin, next_y_[s]);
  ImVec2 pivot = side == PanelSide::left ? ImVec2(0.0f, 0.0f) : ImVec2(1.0f, 0.0f);
  ImGui::SetNextWindowPos(pos, docked_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver, pivot);
  ImGui::SetNextWindowCollapsed(!open_by_default, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(kPanelWidth, 0.0f), ImVec2(kPanelWidth, FLT_MAX));
  ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize;
  if (docked_) flags |= ImGuiWindowFlags_NoMove;
  bool open = ImGui::Begin(title, nullptr, flags);
  if (open) ImGui::PushItemWidth(-130.0f);  // room for the labels on the right
  return open;
}

void PanelColumns::end() {
  int s = side_ == PanelSide::left ? 0 : 1;
  next_y_[s] += ImGui::GetWindowHeight() + kPanelMargin * 0.5f;
  if (!ImGui::IsWindowCollapsed()) ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace qv

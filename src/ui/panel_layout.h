// panel_layout.h: where the panel windows go. Docked (the default), each side's windows are stacked from
// the top edge down, each as tall as its content, so opening one pushes the ones below it down and the
// model's centre stays clear; undocked, they start at the same places and then stay where the user drags
// them (imgui.ini remembers positions, sizes and which are collapsed). Window units.
#pragma once

#include <imgui.h>

namespace qv {

enum class PanelSide { left, right };

inline constexpr float kPanelWidth = 340.0f;  // window units; every panel has this width
inline constexpr float kPanelMargin = 8.0f;

class PanelColumns {
 public:
  PanelColumns(ImVec2 display_size, bool docked) : display_(display_size), docked_(docked) {}
  // Begins a panel window (collapsed the first time unless open_by_default). Call end() whatever it
  // returns; draw the contents only when it returns true.
  bool begin(const char* title, PanelSide side, bool open_by_default);
  void end();

 private:
  ImVec2 display_;
  bool docked_;
  float next_y_[2] = {kPanelMargin, kPanelMargin};
  PanelSide side_ = PanelSide::left;
};

}  // namespace qv

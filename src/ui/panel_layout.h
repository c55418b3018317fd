// panel_layout.h: the panel windows placed by view_layout.h. Each frame it reads which panels are open
// (ImGui's collapsed state, which imgui.ini keeps) and how tall each one's contents were last frame, lays
// the window out, then begins each panel at its place: docked (the default), every window is pinned to
// its rectangle and an open panel taller than its room scrolls; undocked, the windows start at the same
// places and then stay where the user drags them (the view then keeps the whole window). Clicking a title
// (or its arrow) opens or closes the panel; in the narrow layout the tab strip opens one panel at a time.
// Window units.
#pragma once

#include <array>
#include <vector>

#include <imgui.h>

#include "ui/view_layout.h"

namespace qv {

struct PanelSlot {
  const char* title;
  PanelSide side;
  bool open_by_default;
};

// What the layout keeps from frame to frame (part of PanelState).
struct PanelLayoutState {
  static constexpr int kMaxPanels = 9;
  std::array<float, kMaxPanels> wanted_h{};  // each panel's height when open, measured when last drawn open
  int narrow_open = -1;                      // the open tab in the narrow layout
  std::vector<PanelRequest> requests;        // scratch, kept to reuse its storage
  ViewLayout layout;                         // this frame's
};

// The metrics of ImGui's current style and font (window units).
LayoutMetrics imgui_layout_metrics(float content_scale);

class PanelWindows {
 public:
  // Lays the window out for this frame (fills state.layout). slots: every panel, in stacking order.
  PanelWindows(const std::vector<PanelSlot>& slots, PanelLayoutState& state, float content_scale, bool show_panels,
               bool docked);
  // The narrow layout's tab strip (nothing when wide or hidden).
  void draw_tabs();
  // Begins panel `index`'s window. Call end() only when it returns true... and draw the contents only when
  // open() is then true: a closed panel is its title bar.
  bool begin(int index);
  bool open() const { return open_; }
  void end();

 private:
  const std::vector<PanelSlot>& slots_;
  PanelLayoutState& state_;
  bool show_;
  bool docked_;
  int current_ = -1;
  bool open_ = false;
};

}  // namespace qv

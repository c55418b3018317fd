// view_layout.h: how the window is shared between the panels, the status line and the 3D view. Pure
// geometry, no ImGui: the panels are docked at the window's edges, the status line runs along the bottom,
// and the 3D viewport is the rectangle they leave (the camera, the trackball's ball, picking and the
// overlay all use it). Wide windows stack the panels down the left and right edges while the view keeps
// at least kViewShareMin of the window's width, else all of them down the left edge (one column); below
// kNarrowBelow (window units over the content scale) they collapse to a strip of titled tabs along the top,
// one open at a time, docked at the left under the strip. In a column every open panel keeps at least
// kOpenPanelMinimum of height (or what it wants, if less; or an equal share of what the title bars leave
// when the column is too short for that) before the panels above it take more. Panels never overlap
// each other, the view or the status line, and never leave the window: an open panel taller than its room scrolls. A
// window smaller than kPanelsMinimum (times the content scale) shows the view alone. Window units: origin top-left, y
// down (HiDPI framebuffer pixels never appear here).
#pragma once

#include <vector>

#include <glm/vec2.hpp>

namespace qv {

struct ScreenRect {
  float x = 0.0f, y = 0.0f, w = 0.0f, h = 0.0f;
  float right() const { return x + w; }
  float bottom() const { return y + h; }
  bool contains(glm::vec2 p) const { return p.x >= x && p.x < x + w && p.y >= y && p.y < y + h; }
  bool empty() const { return !(w > 0.0f) || !(h > 0.0f); }
  bool operator==(const ScreenRect& o) const { return x == o.x && y == o.y && w == o.w && h == o.h; }
  bool operator!=(const ScreenRect& o) const { return !(*this == o); }
};

enum class PanelSide { left, right };

// Logical window units (content scale 1); everything scales with LayoutMetrics::scale.
inline constexpr float kNarrowBelow = 900.0f;
// Two columns leave the view less than this share of the width below 1187 units (a 340-unit panel on each
// side): 900-1186 wide then puts every panel in one column at the left (a 544-unit view at 900).
inline constexpr float kViewShareMin = 0.4f;
inline constexpr float kOpenPanelMinimum = 160.0f;  // about six rows of widgets
inline constexpr glm::vec2 kPanelsMinimum{480.0f, 320.0f};

// Sizes the layout needs from the UI toolkit (ImGui's style at the content scale), in window units.
struct LayoutMetrics {
  float scale = 1.0f;      // content scale (HiDPI): 1 or 2
  float title_h = 19.0f;   // a collapsed panel: its title bar
  float status_h = 25.0f;  // the status line
  float tab_h = 21.0f;     // one row of the narrow layout's tabs
  float margin = 8.0f;     // between panels and the window's edge
};

// The panel width for a window of `window_w` units: 340 logical units up to 1280 wide, growing to 400 at
// 1920 and wider (the Orientation panel's fields get room to spare), times the content scale.
float panel_width_for(float window_w, float scale);

struct PanelRequest {
  PanelSide side = PanelSide::left;
  bool open = false;      // wide layout: expanded (narrow: the open tab decides)
  float wanted_h = 0.0f;  // the whole window's height when open: title bar, padding and contents
  float tab_w = 0.0f;     // its tab's width in the narrow layout (title text and padding)
};

struct PanelPlace {
  ScreenRect rect;     // the window's place when shown
  bool shown = false;  // drawn this frame (narrow: only the open tab's panel)
  bool open = false;   // expanded (false: only the title bar)
};

struct ViewLayout {
  glm::vec2 window{0.0f};
  ScreenRect viewport;                // the 3D view
  ScreenRect status;                  // the status line (empty when the view is alone)
  ScreenRect tabs;                    // the narrow layout's tab strip (empty when wide)
  std::vector<ScreenRect> tab_rects;  // one per panel, narrow only
  std::vector<PanelPlace> panels;     // one per request
  float panel_width = 0.0f;
  bool narrow = false;
  bool one_column = false;  // wide, but every panel in the left column (two would squeeze the view)
  bool view_alone = false;  // the window is below the panels' minimum: no panels, no status line
};

// Fills `out` (reusing its storage). show_panels false keeps the status line and gives the panels' room
// to the view. narrow_open: the open tab in the narrow layout (-1: none).
void layout_view(glm::vec2 window, const LayoutMetrics& metrics, bool show_panels,
                 const std::vector<PanelRequest>& panels, int narrow_open, ViewLayout& out);

// Whether a window of this size (window units) at this content scale has room for the panels.
bool panels_fit(glm::vec2 window, float scale);

}  // namespace qv

#include "ui/view_layout.h"

#include <algorithm>
#include <cmath>

namespace qv {

float panel_width_for(float window_w, float scale) {
  float s = scale > 0.0f ? scale : 1.0f;
  float logical = window_w / s;
  float grow = std::clamp((logical - 1280.0f) / 640.0f, 0.0f, 1.0f);
  return (340.0f + 60.0f * grow) * s;
}

bool panels_fit(glm::vec2 window, float scale) {
  float s = scale > 0.0f ? scale : 1.0f;
  return window.x >= kPanelsMinimum.x * s && window.y >= kPanelsMinimum.y * s;
}

namespace {

// The least height a panel keeps in its column: its title bar when closed, when open what it wants up to
// open_least.
float least_height(const PanelRequest& request, const LayoutMetrics& m, float open_least) {
  return request.open ? std::clamp(request.wanted_h, m.title_h, std::max(open_least, m.title_h)) : m.title_h;
}

// Stacks a column's panels (one side's, or all when `all_sides`) from `top` down to `bottom`: collapsed
// ones take their title bar, open ones what they want, but never so much that the panels below lose their
// least height: kOpenPanelMinimum, or when the column cannot give every open panel that, an equal share
// of what the title bars leave. A panel whose contents do not fit scrolls.
void stack_column(const std::vector<PanelRequest>& panels, PanelSide side, bool all_sides, float x, float w, float top,
                  float bottom, const LayoutMetrics& m, ViewLayout& out) {
  static thread_local std::vector<std::size_t> column;  // kept: a steady frame allocates nothing
  column.clear();
  for (std::size_t i = 0; i < panels.size(); ++i)
    if (all_sides || panels[i].side == side) column.push_back(i);
  const float gap = 0.5f * m.margin;
  const float s = m.scale > 0.0f ? m.scale : 1.0f;
  int open_count = 0;
  for (std::size_t i : column) open_count += panels[i].open;
  const float titles = static_cast<float>(column.size() - static_cast<std::size_t>(open_count)) * (m.title_h + gap);
  const float share =
      open_count > 0 ? (bottom - top - titles) / static_cast<float>(open_count) - gap : kOpenPanelMinimum * s;
  const float open_least = std::min(kOpenPanelMinimum * s, share);
  float y = top;
  for (std::size_t k = 0; k < column.size(); ++k) {
    const PanelRequest& request = panels[column[k]];
    PanelPlace& place = out.panels[column[k]];
    // Room for the panels below this one.
    float reserved = 0.0f;
    for (std::size_t j = k + 1; j < column.size(); ++j)
      reserved += least_height(panels[column[j]], m, open_least) + gap;
    float room = std::max(bottom - y - reserved, m.title_h);
    float h = request.open ? std::clamp(request.wanted_h, m.title_h, room) : m.title_h;
    place.rect = {x, y, w, h};
    place.open = request.open;
    place.shown = true;
    y += h + gap;
  }
}

}  // namespace

void layout_view(glm::vec2 window, const LayoutMetrics& m, bool show_panels, const std::vector<PanelRequest>& panels,
                 int narrow_open, ViewLayout& out) {
  out.window = window;
  out.panels.assign(panels.size(), PanelPlace{});
  out.tab_rects.clear();
  out.tabs = {};
  out.status = {};
  out.narrow = false;
  out.one_column = false;
  out.view_alone = false;
  const float s = m.scale > 0.0f ? m.scale : 1.0f;
  const float width = std::max(window.x, 0.0f), height = std::max(window.y, 0.0f);
  out.panel_width = panel_width_for(width, s);
  if (!panels_fit({width, height}, s)) {
    out.view_alone = true;
    out.viewport = {0.0f, 0.0f, width, height};
    return;
  }
  out.status = {0.0f, height - m.status_h, width, m.status_h};
  const float bottom = out.status.y - m.margin;  // panels end above the status line
  out.viewport = {0.0f, 0.0f, width, out.status.y};
  if (!show_panels) return;

  out.narrow = width < kNarrowBelow * s;
  if (!out.narrow) {
    bool any[2] = {false, false};
    for (const PanelRequest& p : panels) any[p.side == PanelSide::left ? 0 : 1] = true;
    const float w = out.panel_width;
    const float column_w = m.margin + w + m.margin;
    out.one_column = any[0] && any[1] && width - 2.0f * column_w < kViewShareMin * width;
    if (out.one_column) {
      stack_column(panels, PanelSide::left, true, m.margin, w, m.margin, bottom, m, out);
      out.viewport = {column_w, 0.0f, std::max(width - column_w, 0.0f), out.status.y};
      return;
    }
    stack_column(panels, PanelSide::left, false, m.margin, w, m.margin, bottom, m, out);
    stack_column(panels, PanelSide::right, false, width - m.margin - w, w, m.margin, bottom, m, out);
    float left = any[0] ? m.margin + w + m.margin : 0.0f;
    float right = any[1] ? width - m.margin - w - m.margin : width;
    out.viewport = {left, 0.0f, std::max(right - left, 0.0f), out.status.y};
    return;
  }

  // Narrow: the tabs wrap into as many rows as they need along the top.
  float x = m.margin, y = m.margin;
  const float gap = 0.5f * m.margin;
  out.tab_rects.resize(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    float w = std::min(panels[i].tab_w, width - 2.0f * m.margin);
    if (x > m.margin && x + w > width - m.margin) {
      x = m.margin;
      y += m.tab_h + gap;
    }
    out.tab_rects[i] = {x, y, w, m.tab_h};
    x += w + gap;
  }
  out.tabs = {0.0f, 0.0f, width, y + m.tab_h + gap};
  const float top = out.tabs.bottom() + gap;
  out.viewport = {0.0f, out.tabs.bottom(), width, std::max(out.status.y - out.tabs.bottom(), 0.0f)};
  if (narrow_open < 0 || narrow_open >= static_cast<int>(panels.size())) return;
  // The open tab's panel at the left under the strip; the view takes the rest of the width.
  const float w = std::min(out.panel_width, width - 2.0f * m.margin);
  PanelPlace& place = out.panels[static_cast<std::size_t>(narrow_open)];
  float room = std::max(bottom - top, m.title_h);
  place.rect = {m.margin, top, w, std::clamp(panels[static_cast<std::size_t>(narrow_open)].wanted_h, m.title_h, room)};
  place.open = true;
  place.shown = true;
  float left = m.margin + w + m.margin;
  out.viewport = {left, out.tabs.bottom(), std::max(width - left, 0.0f), out.viewport.h};
}

}  // namespace qv

// panel_cache.h: Dear ImGui's panels drawn through a cached layer (render/ui_layer.h). ImGui still builds
// its draw lists every frame (it must, to see input), but a window's list is drawn again only when it
// differs from last frame's: only the rectangles of changed windows are cleared and redrawn (every list
// clipped to them, so overlapping windows stay right), and the layer is laid over the frame inside the
// windows' rectangles. A hover that lights one button redraws that window; a drag that changes only the
// Orientation panel's numbers redraws that panel.
#pragma once

#include <cstdint>
#include <vector>

#include <imgui.h>

#include "error/error.h"
#include "render/ui_layer.h"

namespace qv {

class PanelCache {
 public:
  Expected<void> init();
  // Draws `data` (after ImGui::Render) over the bound framebuffer.
  void draw(ImDrawData* data);
  // Framebuffer pixels redrawn into the layer by the last draw (0: the layer was reused as it was).
  long long redrawn_pixels() const { return redrawn_pixels_; }

  // A rectangle of framebuffer pixels, top-left origin, [x0, x1) x [y0, y1).
  struct Rect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
  };
  // Joins rectangles that overlap or touch; more than `limit` become their bounding box. Exposed for tests.
  static void merge(std::vector<Rect>& rects, std::size_t limit = 8);

 private:
  struct ListState {
    const ImDrawList* list = nullptr;
    std::uint64_t hash = 0;
    Rect bounds;
  };
  void redraw(ImDrawData* data, const Rect& rect);

  UiLayer layer_;
  std::vector<ListState> previous_, current_;
  std::vector<Rect> dirty_, covered_;
  std::vector<PixelRect> gl_rects_;
  std::vector<ImVec4> clips_;  // the commands' own clip rectangles while a redraw narrows them
  ImVec2 previous_origin_{0.0f, 0.0f}, previous_scale_{0.0f, 0.0f};
  long long redrawn_pixels_ = 0;
};

}  // namespace qv

// panel_cache.h: Dear ImGui's panels drawn through a cached layer (render/ui_layer.h). ImGui still builds
// its draw lists every frame (it must, to see input), but a window's list is drawn again only when it
// differs from last frame's: only the rectangles of changed windows are cleared and redrawn (every list
// clipped to them, so overlapping windows stay right). Those rectangles are the frame's panel damage:
// the viewer repaints the scene there, and the layer is laid over wherever the frame was repainted. A
// hover that lights one button redraws and repaints that window; a drag that changes only the
// Orientation panel's numbers, that panel and the 3D view.
#pragma once

#include <cstdint>
#include <vector>

#include <imgui.h>

#include "error/error.h"
#include "render/pixel_rects.h"
#include "render/ui_layer.h"

namespace qv {

class PanelCache {
 public:
  Expected<void> init();
  // After ImGui::Render: redraws the windows whose lists changed into the layer.
  void update(ImDrawData* data);
  // Where the panels changed in the last update (framebuffer pixels, GL's origin, disjoint): the old and
  // the new rectangles of each changed window, everything when windows came, went or changed order.
  const std::vector<PixelRect>& damage() const { return damage_; }
  // Lays the layer over the bound framebuffer where the panels are, inside `regions` (disjoint).
  void composite(const std::vector<PixelRect>& regions);
  // Framebuffer pixels redrawn into the layer by the last update (0: the layer was reused as it was).
  long long redrawn_pixels() const { return redrawn_pixels_; }

 private:
  struct ListState {
    const ImDrawList* list = nullptr;
    std::uint64_t hash = 0;
    PixelRect bounds;  // GL's origin
  };
  void redraw(ImDrawData* data, const PixelRect& rect, int height);

  UiLayer layer_;
  std::vector<ListState> previous_, current_;
  std::vector<PixelRect> damage_, covered_, pieces_;
  std::vector<ImVec4> clips_;  // the commands' own clip rectangles while a redraw narrows them
  ImVec2 previous_origin_{0.0f, 0.0f}, previous_scale_{0.0f, 0.0f};
  long long redrawn_pixels_ = 0;
};

}  // namespace qv

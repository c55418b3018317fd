// imgui_layer.h: Dear ImGui's context and backends for one host. The renderer backend is ImGui's OpenGL3
// backend compiled against our loader, so the same panels draw in the window and headless; the platform
// backend (GLFW) is used only in the window. Headless, display size and time come from the caller.
#pragma once

#include <string>

#include <glm/vec2.hpp>

#include "error/error.h"
#include "hosts/panel_cache.h"
#include "ui/panel_settings_ini.h"

namespace qv {
class GlfwWindow;
}

namespace qv {

// One per process (Dear ImGui's context is global), so neither copied nor moved.
class ImGuiLayer {
 public:
  ImGuiLayer() = default;
  ~ImGuiLayer() { shutdown(); }
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;
  // window: GLFW input and clipboard; nullptr for headless. ImGui keeps no ini file of its own
  // (io.IniFilename is null): the window's settings go through settings_file.h. content_scale (HiDPI, 1 or 2): the font
  // is rasterised at 13 px times it and the style's sizes scale. no_display when it fails.
  Expected<void> init(GlfwWindow* window, float content_scale = 1.0f);
  void shutdown();
  bool ready() const { return ready_; }

  // Window: GLFW supplies sizes and input. Headless: window_size (units) and framebuffer scale given here.
  void begin_frame(glm::ivec2 window_size, glm::vec2 framebuffer_scale, float dt_s);
  // Ends the frame's UI pass without drawing it (a second pass follows in the same frame).
  void discard_frame();
  // Ends the frame's UI pass and redraws the windows that changed into the panel layer (panel_cache.h);
  // draw() then lays them over the bound framebuffer.
  void end_frame();
  // Where the panels changed this frame (for Viewer::set_framebuffer_kept); everything when uncached.
  const std::vector<PixelRect>& damage() const { return cached_ ? cache_.damage() : everything_; }
  // The panels over the bound framebuffer, everywhere.
  void draw();
  // ... or only inside `regions` (disjoint): where the frame was repainted (Viewer::repainted).
  void draw(const std::vector<PixelRect>& regions);
  // Off: ImGui's lists are drawn straight every frame (for comparison); on by default.
  void set_cached(bool cached) { cached_ = cached; }
  const PanelCache& cache() const { return cache_; }
  void end_frame_and_draw() {
    end_frame();
    draw();
  }

  // The panels' own entry in ImGui's settings (ui/panel_settings_ini.h), read into and written from
  // `panels` and `axis_demo`; the binding lives here, as long as the context. After init.
  void register_panel_settings(PanelState* panels, AxisDemoSettings* axis_demo);

  bool wants_mouse() const;
  bool wants_keyboard() const;

 private:
  bool ready_ = false;
  bool cached_ = true;
  PanelCache cache_;
  std::vector<PixelRect> everything_;
  bool has_platform_ = false;
  PanelSettingsBinding panel_settings_;
};

// Whether this build can draw panels headless (the ImGui OpenGL3 backend source was found at build time).
bool imgui_headless_available();

}  // namespace qv

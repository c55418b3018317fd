#include "hosts/imgui_layer.h"

#include <iostream>
#include <string>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "hosts/panel_font.h"
#include "platform/glfw_window.h"
#include "render/gl_loader.h"

namespace qv {

bool imgui_headless_available() { return QUATVIEW_IMGUI_GL3_FROM_SOURCE != 0; }

Expected<void> ImGuiLayer::init(GlfwWindow* window, float content_scale) {
  if (!window && !imgui_headless_available()) {
    return fail(ErrorKind::no_display,
                "this build has no headless ImGui renderer (imgui_impl_opengl3.cpp from libimgui-dev was "
                "missing when it was built; scripts/deps restores it)");
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no file of ImGui's own: a planted link or FIFO must not reach it
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  ImGui::GetStyle().ItemSpacing.y = 3.0f;  // the left column's two panels fit 800 units of height
  // HiDPI: the font drawn at its size in pixels (not a stretched 13 px atlas), every padding scaled alike.
  const float scale = content_scale >= 1.5f ? 2.0f : 1.0f;
  std::string no_wide_font;
  if (!add_panel_font(*io.Fonts, 13.0f * scale, kWideFontPath, no_wide_font))
    std::cerr << "quatview: " << kWideFontPath << ": " << no_wide_font
              << "; the panels show only ImGui's own glyphs (scripts/deps installs fonts-dejavu-core)\n";
  if (scale != 1.0f) ImGui::GetStyle().ScaleAllSizes(scale);
  if (window) {
    if (!ImGui_ImplGlfw_InitForOpenGL(window->handle(), true)) {
      ImGui::DestroyContext();
      return fail(ErrorKind::no_display, "ImGui could not attach to the GLFW window");
    }
    has_platform_ = true;
    window->put_callbacks_in_front();  // quick key taps reach ImGui (glfw_window.h)
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    if (has_platform_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return fail(ErrorKind::no_display, "ImGui's OpenGL3 renderer failed to initialise");
  }
  if (Expected<void> cache = cache_.init(); !cache) {
    ImGui_ImplOpenGL3_Shutdown();
    if (has_platform_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return fail(ErrorKind::no_display, "the panel layer: " + cache.error().message);
  }
  ready_ = true;
  return {};
}

void ImGuiLayer::shutdown() {
  if (!ready_) return;
  cache_ = PanelCache();  // its GL objects go while the context is still current
  ImGui_ImplOpenGL3_Shutdown();
  if (has_platform_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  ready_ = false;
  has_platform_ = false;
}

void ImGuiLayer::begin_frame(glm::ivec2 window_size, glm::vec2 framebuffer_scale, float dt_s) {
  ImGui_ImplOpenGL3_NewFrame();
  if (has_platform_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(window_size.x), static_cast<float>(window_size.y));
    io.DisplayFramebufferScale = ImVec2(framebuffer_scale.x, framebuffer_scale.y);
    io.DeltaTime = dt_s > 0.0f ? dt_s : 1.0f / 60.0f;
  }
  ImGui::NewFrame();
}

void ImGuiLayer::discard_frame() { ImGui::EndFrame(); }

void ImGuiLayer::end_frame() {
  ImGui::Render();
  ImDrawData* data = ImGui::GetDrawData();
  const glm::ivec2 size(static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x),
                        static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y));
  everything_.assign(1, PixelRect{0, 0, size.x, size.y});
  if (cached_) cache_.update(data);
}

void ImGuiLayer::draw() { draw(everything_); }

void ImGuiLayer::draw(const std::vector<PixelRect>& regions) {
  if (cached_)
    cache_.composite(regions);
  else
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void ImGuiLayer::register_panel_settings(PanelState* panels, AxisDemoSettings* axis_demo) {
  panel_settings_ = {panels, axis_demo};
  register_panel_settings_handler(&panel_settings_);
}

bool ImGuiLayer::wants_mouse() const { return ready_ && ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wants_keyboard() const { return ready_ && ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace qv

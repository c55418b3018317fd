// glfw_window.h: the interactive host: a GLFW window with an OpenGL 3.3 core context (no multisampling: the
// viewer's still frames are multisampled offscreen), vsync,
// and its input turned into InputEvents. GL is loaded through glfwGetProcAddress. Every event is filled
// from the callback stream itself: a button, wheel or key event takes the position of the last
// cursor-position callback and the time of its own callback (glfwGetCursorPos would ask the X server
// where the pointer is now, after later motion).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "error/error.h"
#include "input/input_event.h"

struct GLFWwindow;

namespace qv {

class GlfwWindow {
 public:
  // A no_display error (one sentence) when there is no display or no GL 3.3.
  static Expected<std::unique_ptr<GlfwWindow>> create(int width, int height, const std::string& title);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // Call after a UI library (Dear ImGui's GLFW backend) installed its callbacks: ours go in front and
  // forward to it, holding back a key's release that comes in the same batch as its press until the next
  // batch, so a UI that samples key state once per frame still sees a quick tap (xdotool's, or any tap on
  // a slow frame).
  void put_callbacks_in_front();

  // Waits for input for at most timeout_s (0 = poll), then returns the events since the last call.
  const std::vector<InputEvent>& wait_events(double timeout_s);
  bool should_close() const;
  // True once after the window system asked for the picture again (the window was mapped or uncovered).
  bool take_refresh_request();
  void swap_buffers();
  // How many frames old the back buffer is now (platform/back_buffer_age.h): 1 = it holds the last frame.
  int back_buffer_age() const;
  void set_title(const std::string& title);

  glm::ivec2 window_size() const;       // window units: input coordinates
  glm::ivec2 framebuffer_size() const;  // pixels: glViewport and screenshots (differs on HiDPI)
  // How much larger than at 96 dpi text should be in window units: the monitor's content scale over the
  // framebuffer's own scale (X11 at 192 dpi: 2; macOS Retina, whose window units are points: 1).
  float ui_scale() const;
  double time_s() const;
  GLFWwindow* handle() const { return window_; }

 private:
  GlfwWindow() = default;
  static GlfwWindow* self(GLFWwindow* window);
  static void key_callback(GLFWwindow* window, int key, int scancode, int action, int mods);
  void forward_key(int key, int scancode, int action, int mods);
  InputEvent make_event(InputEvent::Type type) const;

  GLFWwindow* window_ = nullptr;
  double cursor_x_ = 0.0, cursor_y_ = 0.0;  // from the last cursor-position callback
  bool refresh_requested_ = true;
  // Forwarding to the UI's callbacks (put_callbacks_in_front).
  struct HeldKey {
    int key, scancode, mods;
  };
  void (*ui_key_callback_)(GLFWwindow*, int, int, int, int) = nullptr;
  std::vector<int> pressed_this_batch_;
  std::vector<HeldKey> held_releases_;
  bool forwarding_ = false;
  std::vector<InputEvent> events_;
  std::vector<InputEvent> delivered_;
};

}  // namespace qv

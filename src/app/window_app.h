// window_app.h: the interactive viewer's options and the pieces main.cpp's recipe calls.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "app/imgui_layer.h"
#include "app/viewer.h"
#include "platform/glfw_window.h"

namespace qv {

struct WindowOptions {
  std::string model;  // empty: the bundled model
  glm::ivec2 size{1280, 800};
  double exit_after_s = 0.0;       // > 0: quit after this long (tests)
  std::string screenshot_on_exit;  // write the last frame here when quitting (tests)
};

// Parses `quatview [MODEL] [--size WxH] ...`. Returns an exit code >= 0 when the process should stop now
// (help printed, or a usage error), -1 to go on.
int parse_window_options(const std::vector<std::string>& args, WindowOptions* options, std::ostream& out,
                         std::ostream& err);

// The bundled model's path: the copy beside the executable's source tree or the installed one.
std::string bundled_model_path();

// One turn of the main loop: input, frame, panels, screenshots. Returns false when the viewer quits.
bool run_window_frame(GlfwWindow& window, ImGuiLayer& ui, Viewer& viewer, const WindowOptions& options);

}  // namespace qv

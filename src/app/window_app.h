// window_app.h: the interactive viewer's options and the pieces main.cpp's recipe calls.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "app/event_script.h"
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

// F9's recorder: the trackball's share of the window's input (left-button drags, the trackball keys, and
// settings changes) as an event script (docs/event-script.md), times from the start of the recording.
// Pans, zooms, panels and picks are not trackball input and are not recorded. A replay starts at the
// identity orientation, so press R before recording to replay exactly what the window showed.
class ScriptRecorder {
 public:
  bool recording() const { return recording_; }
  void start(glm::ivec2 window_size, const TrackballSettings& settings, double t_s);
  // An event the viewer handled; ui_captured: Dear ImGui took it (not trackball input).
  void record(const InputEvent& event, bool ui_captured);
  // Call once per frame: a settings change becomes a "set" line.
  void record_settings(const TrackballSettings& settings, double t_s);
  // Ends the recording with a "frame" line at t_s (so spins replay to the same moment).
  EventScript stop(double t_s);

 private:
  double since_start(double t_s) const;
  bool recording_ = false;
  bool pressed_ = false;
  double start_s_ = 0.0;
  std::string last_settings_;
  EventScript script_;
};

// What the main loop keeps from one turn to the next.
struct WindowSession {
  ScriptRecorder recorder;
  double last_frame_s = -1.0;  // host time of the last drawn frame; < 0 before the first
};

// One turn of the main loop: input, frame, panels, screenshots. Returns false when the viewer quits.
bool run_window_frame(GlfwWindow& window, ImGuiLayer& ui, Viewer& viewer, WindowSession& session,
                      const WindowOptions& options);

}  // namespace qv

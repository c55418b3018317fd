// window_session.h: the window's session, which main.cpp's recipe drives, and its options (WindowOptions,
// parsed by cli/window_options.h). It passes each window event to Viewer::handle and each panel command to
// Viewer::run (recording them when asked), runs the panels, and alone paces the frames: how long the loop
// sleeps, whether a turn draws (an idle window waits for input and draws nothing), and the turn's one
// Viewer::advance (in needs_frame). It measures the frames (FrameReport), tells the viewer whether the back
// buffer kept the last frame, carries out what the viewer asks of the host (quit, screenshots, recording,
// the title) and at the end writes --record, --state-out and --screenshot-on-exit together. Everything here
// is reachable from tests; main.cpp holds only the order of the steps.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "hosts/frame_stats.h"
#include "hosts/imgui_layer.h"
#include "hosts/input_wait.h"
#include "hosts/kept_buffer_check.h"
#include "image/image.h"
#include "input/input_event.h"
#include "platform/glfw_window.h"
#include "scripts/script_recorder.h"
#include "viewer/viewer.h"
#include "viewer/viewer_panels.h"

namespace qv {

struct WindowOptions {
  std::string model;  // empty: the bundled model
  glm::ivec2 size{1280, 800};
  std::string record_path;         // --record: the whole session as an event script, written at exit (F9 then
                                   // records nothing else)
  std::string state_out_path;      // --state-out: STATE.json at exit (as `quatview render --state-out`)
  double exit_after_s = 0.0;       // > 0: quit after this long (tests)
  std::string screenshot_on_exit;  // write the last frame here when quitting (tests)
  float content_scale = 0.0f;      // --content-scale: 1 or 2 (0: the monitor's)
  bool interactive_frames = true;  // --interactive-frames on|off (viewer/frame_quality.h)
  CameraAngle camera_angle = SettingValues{}.camera_angle;  // --camera-angle (trackball/camera_angle.h)
};

// The window's still frames are drawn with this many samples (interactive frames may drop them).
constexpr int kWindowStillSamples = 4;

class WindowSession {
 public:
  WindowSession(const WindowOptions& options, GlfwWindow& window, ImGuiLayer& ui, Viewer& viewer);

  bool running() const { return running_; }
  // How long the main loop may sleep waiting for input: 0 while something moves or is stale.
  double wait_timeout_s() const;
  // Around each event poll: how long input could wait between polls (hosts/input_wait.h).
  void poll_begins() { input_waits_.poll_begins(window_.time_s()); }
  void poll_returned() { input_waits_.poll_returned(window_.time_s()); }
  // One event, from the window or from the panels: recorded, then handled by the viewer.
  void handle(const InputEvent& event);
  // A turn that draws no frame: the still frame in progress goes on for one piece's time (its pieces lie
  // between event polls, so no input waits behind it; Viewer::draw_still_pieces).
  void draw_still_pieces();
  // Whether this turn draws a frame (something changed, the still frame is due, or it is time to quit).
  bool needs_frame();
  // The panels' UI pass, before the 3D frame, so what they change shows in this frame. A typed
  // orientation runs the pass twice: every field then shows the new value in the same frame.
  void run_panels();
  // The frames so far, as STATE.json reports them.
  FrameReport frame_report() const;
  // The 3D view, into the back buffer. Time advanced once this turn, in needs_frame(): the view is drawn at
  // that time, after the panels had their say.
  void draw_view();
  // After the 3D frame, before the panels are drawn over it: what the viewer asks of the host, and a
  // screenshot without panels.
  void after_view();
  // After the panels are drawn, before the swap: a screenshot with panels, recording, the title.
  void after_frame();
  // After the swap: the frame-time readout and quitting.
  void end_frame();
  // At exit: the recording, STATE.json and the exit picture, placed together or not at all. Returns the
  // process's exit code.
  int finish(std::ostream& err);

 private:
  void toggle_recording(double now);
  // F12: the window's pixels as a PNG under a new name in the Model panel's folder.
  void save_screenshot();
  Image read_window_pixels() const;

  const WindowOptions& options_;
  GlfwWindow& window_;
  ImGuiLayer& ui_;
  Viewer& viewer_;
  ScriptRecorder recorder_;
  InputWaitClock input_waits_;
  std::vector<ViewerCommand> panel_commands_;
  PanelPassHooks panel_hooks_;
  glm::ivec2 pass_window_size_{0};
  glm::vec2 pass_scale_{1.0f};
  bool running_ = true;
  bool quitting_ = false;
  bool ui_involved_ = false;  // an event this turn went to the panels: ImGui settles over a frame more
  // ImGui hides auto-sized windows while it measures them: the first frames must be drawn for the panels
  // to appear at all (the headless render draws three for the same reason).
  int settle_frames_ = 4;
  bool input_this_turn_ = false;  // an event was handled since the last frame
  bool trailing_frame_ = false;   // draw one more frame after a frame that handled input (window_session.cpp)
  bool layers_wanted_ = false;    // scene layers to prepare while idle (Viewer::prepare_layers) ...
  glm::ivec2 prepared_for_{0};    // ... for this framebuffer size
  double frame_start_s_ = 0.0;
  double first_event_s_ = -1.0;      // the first event this frame handles (< 0: none yet)
  double last_input_s_ = -1.0;       // the last pointer, wheel or key event
  double moved_by_itself_s_ = -1.0;  // the last frame that found a spin, snap or animation running
  bool motion_since_still_ = false;  // interactive frames were drawn since the last still one
  FrameStats stats_;
  KeptBufferCheck kept_check_;
  bool exposed_ = false;        // the window system asked for the picture again this turn
  double last_frame_s_ = -1.0;  // host time of the last drawn frame; < 0 before the first
  std::string title_model_;
  HostRequests requests_;
  Image exit_picture_;  // the frame drawn as the window quit, for --screenshot-on-exit
};

}  // namespace qv

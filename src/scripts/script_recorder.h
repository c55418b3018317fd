// script_recorder.h: F9 and --record: what the window's viewer acted on as an event script
// (docs/event-script.md), times from the start of the recording. It keeps pointer events outside the
// panels (hovers with no button down are dropped: they change nothing), keys the panels did not take (but
// not the host's own keys: F9, F12, Ctrl+Q), drops and resizes, every command the panels ran (a typed
// orientation, a camera, an action, a settings change: viewer/viewer_command.h, as the viewer got it),
// plus a "size" and a "set" line of every setting at the start, a "view" line whenever the 3D viewport
// or the camera's tilt changes (the panels move the viewport, and the ball with it) and a "frame" line at
// the end. A replay starts at the identity orientation, so a recording started mid-session replays the
// session's changes from there (start with --record, or press R first, to replay exactly).
#pragma once

#include <glm/vec2.hpp>

#include "input/input_event.h"
#include "scripts/event_script.h"

namespace qv {

class ScriptRecorder {
 public:
  bool recording() const { return recording_; }
  // ball_follows_model: the viewer fits the ball to the model, so radius_fraction is not recorded.
  void start(glm::ivec2 window_size, const SettingValues& settings, bool ball_follows_model, double t_s);
  // An event as the viewer got it; ui_captured: Dear ImGui took it (the viewer ignored it).
  void record(const InputEvent& event, bool ui_captured);
  // A command as the viewer got it (Viewer::run), at t_s on the host's clock; the host's own actions
  // (is_host_action) are left out.
  void record(const ViewerCommand& command, double t_s);
  // Call once per loop turn, after the panels placed the viewport: a change becomes a "view" line.
  void record_view(glm::vec4 viewport, const glm::quat& tilt, double t_s);
  // Ends the recording with a "frame" line at t_s (so spins replay to the same moment).
  EventScript stop(double t_s);

 private:
  double since_start(double t_s) const;
  bool recording_ = false;
  bool buttons_down_[3] = {false, false, false};
  double start_s_ = 0.0;
  bool has_view_ = false;
  glm::vec4 last_viewport_{0.0f};
  glm::quat last_tilt_{1.0f, 0.0f, 0.0f, 0.0f};
  EventScript script_;
};

}  // namespace qv

// viewer_command.h: what a panel asks of the viewer, as a typed command rather than fake input: set the
// orientation, look through a camera, open a file, run an action of the key table, change settings.
// The window runs it (Viewer::run), the recorder writes it as one event-script line and a replay reads
// that line back to the same command, so the three share one path. Raw input stays an InputEvent.
// Script lines: "orient", "camera", "open", "action", "set" (docs/event-script.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <glm/gtc/quaternion.hpp>

#include "trackball/settings_fields.h"
#include "viewer/key_bindings.h"

namespace qv {

// The trackball's orientation, exactly this float quaternion (unit), as one undo step or, for a
// slider's live value, without one.
struct SetOrientation {
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
  bool undo_step = true;
};

// Look through the model file's camera with this index (CameraState::file_camera), -1 the framing.
struct SelectCamera {
  int file_camera = -1;
};

// Open this model (as a drop does); the current one stays until it has loaded.
struct OpenFile {
  std::string path;
};

// What the key bound to `action` does (key_bindings.h), without the key: no typing filter, no wait.
struct RunAction {
  ViewerAction action = ViewerAction::cancel;
};

// Change the named settings (trackball/settings_fields.h). A named radius_fraction means a ball of that
// radius: the ball stops following the model's silhouette.
struct ChangeSettings {
  SettingsChange change;
};

using ViewerCommand = std::variant<SetOrientation, SelectCamera, OpenFile, RunAction, ChangeSettings>;

// The event-script line's "event": "orient", "camera", "open", "action" or "set".
const char* command_name(const ViewerCommand& command);

// An action's name in "action" lines: its enumerator ("undo", "snap_canonical", "view_front", ...).
const char* name_of(ViewerAction action);
std::optional<ViewerAction> parse_viewer_action(std::string_view name);

// Actions that belong to the host, not to what the viewer shows (F9, F12, Shift+F12, Ctrl+Q): a
// recording leaves them out.
bool is_host_action(ViewerAction action);

}  // namespace qv

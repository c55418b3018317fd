// The viewer's typed commands (viewer_command.h): what the panels ask, carried out at once. The window,
// the recorder and a replay all come here, so a recorded command replays to the same state.
#include <algorithm>

#include "viewer/viewer.h"

namespace qv {

void Viewer::catch_up(double t_s) {
  now_s_ = std::max(now_s_, t_s);
  perform_due_keys(t_s);
  // A spin or snap stands where it is at the event's own time, not at the last frame's.
  if (trackball_.spinning() || trackball_.snapping()) dirty_ = trackball_.update(t_s) || dirty_;
}

void Viewer::run(const ViewerCommand& command, double t_s) {
  catch_up(t_s);
  if (const auto* c = std::get_if<SetOrientation>(&command)) {
    if (c->undo_step)
      trackball_.turn_to(c->orientation);
    else
      trackball_.set_orientation(c->orientation);
  } else if (const auto* c = std::get_if<SelectCamera>(&command)) {
    const int n = int(summary_.cameras.size());
    if (c->file_camera >= 0 && (c->file_camera >= n || !summary_.cameras[std::size_t(c->file_camera)].placed)) {
      set_status("no camera " + std::to_string(c->file_camera) + " to look through in this model");
      return;
    }
    camera_state_.file_camera = c->file_camera;
    set_flash(std::string(flash_name(ViewerAction::cycle_camera)) + ": " + action_state(ViewerAction::cycle_camera));
  } else if (const auto* c = std::get_if<OpenFile>(&command)) {
    open_model(c->path);
  } else if (const auto* c = std::get_if<RunAction>(&command)) {
    perform(c->action, t_s);
  } else if (const auto* c = std::get_if<ChangeSettings>(&command)) {
    SettingValues values = setting_values();
    apply(c->change, values);
    // A script's parser checked the values; a command built in code with bad ones is ignored, not asserted.
    if (!validate(values.trackball)) return;
    if (c->change.names("radius_fraction")) settings_.ball_follows_model = false;
    if (!(c->change.fields & trackball_setting_bits())) values.trackball = trackball_.settings();
    take_setting_values(values);
  }
  dirty_ = true;
}

}  // namespace qv

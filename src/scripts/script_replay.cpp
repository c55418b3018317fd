#include "scripts/script_replay.h"

namespace qv {

void apply_settings_line(const SettingsChange& change, Viewer& viewer) {
  if (change.fields & setting_interactive_frames) viewer.settings().interactive_frames = change.interactive_frames;
  if (!(change.fields & setting_all)) return;
  TrackballSettings s = viewer.trackball().settings();
  apply(change, s);
  // The parser checked the values; a script built in code with bad ones is ignored, not asserted.
  if (!validate(s)) return;
  if (change.fields & setting_radius_fraction) viewer.settings().ball_follows_model = false;
  viewer.trackball().set_settings(s);
}

double replay_event_script(const EventScript& script, Viewer& viewer, glm::ivec2 framebuffer_size) {
  double t = 0.0;
  for (const ScriptEvent& e : script.events) {
    t = e.t_s;
    viewer.advance(t);
    switch (e.kind) {
      case ScriptEvent::Kind::size: viewer.set_window_size(e.size); break;
      case ScriptEvent::Kind::view:
        viewer.set_viewport(ScreenRect{e.viewport.x, e.viewport.y, e.viewport.z, e.viewport.w});
        viewer.set_view_tilt(e.tilt);
        break;
      case ScriptEvent::Kind::set: apply_settings_line(e.settings, viewer); break;
      case ScriptEvent::Kind::frame: break;  // the advance above is the frame
      case ScriptEvent::Kind::input: viewer.handle(e.input); break;
    }
    if (viewer.pick_pending()) viewer.draw(framebuffer_size);
  }
  viewer.advance(t);
  return t;
}

}  // namespace qv

#include "app/trackball_replay.h"

namespace qv {

double apply_event_script(const EventScript& script, Trackball& trackball) {
  double t = 0.0;
  for (const ScriptEvent& e : script.events) {
    t = e.t_s;
    trackball.update(t);
    switch (e.type) {
      case ScriptEventType::size: trackball.set_viewport(glm::vec2(e.size)); break;
      case ScriptEventType::set: {
        TrackballSettings s = trackball.settings();
        apply(e.settings, s);
        // The parser checked the values; a script built in code with bad ones is ignored, not asserted.
        if (validate(s).empty()) trackball.set_settings(s);
        break;
      }
      case ScriptEventType::press: trackball.press(e.position_px, e.mods, t); break;
      case ScriptEventType::move: trackball.move(e.position_px, t); break;
      case ScriptEventType::release: trackball.release(e.position_px, t); break;
      case ScriptEventType::frame: break;  // the update above is the frame
      case ScriptEventType::key:
        switch (e.key) {
          case ScriptKey::escape: trackball.cancel(); break;
          case ScriptKey::undo: trackball.undo(); break;
          case ScriptKey::redo: trackball.redo(); break;
          case ScriptKey::reset: trackball.reset(); break;
          case ScriptKey::snap: trackball.snap_to_nearest_canonical(t); break;
        }
        break;
    }
  }
  trackball.update(t);
  return t;
}

ReplayResult replay_event_script(const EventScript& script, const ReplayOptions& options) {
  ReplayResult result;
  if (validate(options.settings).empty()) result.trackball.set_settings(options.settings);
  result.trackball.set_viewport(options.window_size);
  result.end_time_s = apply_event_script(script, result.trackball);
  return result;
}

}  // namespace qv

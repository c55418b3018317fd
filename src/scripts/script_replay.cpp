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

std::uint64_t count_picks(const EventScript& script) {
  DoubleClick clicks;
  std::uint64_t picks = 0;
  for (const ScriptEvent& e : script.events) {
    if (e.kind == ScriptEvent::Kind::input && e.input.type == InputEvent::Type::press &&
        e.input.button == MouseButton::left && clicks.press(e.input.time_s, e.input.position()))
      ++picks;
  }
  return picks;
}

Expected<void> check_replay_work(const EventScript& script, glm::ivec2 picture, int frames) {
  const std::uint64_t picks = count_picks(script);
  const std::uint64_t drawn = picks + std::uint64_t(frames);
  const std::uint64_t pixels = drawn * std::uint64_t(picture.x) * std::uint64_t(picture.y);
  if (pixels <= max_replay_pixels) return {};
  return fail(ErrorKind::bad_input, "the script's " + std::to_string(picks) + " double-clicks and the picture draw " +
                                        std::to_string(drawn) + " frames of " + std::to_string(picture.x) + "x" +
                                        std::to_string(picture.y) + ", " + std::to_string(pixels) +
                                        " pixels in all, over the " + std::to_string(max_replay_pixels) +
                                        " (2^28) a replay may draw; refused before running");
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

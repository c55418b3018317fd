#include "scripts/script_replay.h"

#include <algorithm>
#include <limits>

namespace qv {

namespace {
// Script times closer than this are the same instant: 3 * 0.1 s is 0.30000000000000004 s, and a picture
// every 100 ms of a 0.3 s script still includes the one at 0.3 s, after the line at 0.3 s.
constexpr double kSameTimeS = 1e-9;
}  // namespace

std::size_t pause_count(double end_time_s, double every_s) {
  if (!(every_s > 0.0) || !(end_time_s >= 0.0)) return 0;
  // The quotient's rounding may be off by one either way; the products decide, as the replay's do.
  std::size_t n = static_cast<std::size_t>(std::min(end_time_s / every_s, 1e15)) + 1;
  while (static_cast<double>(n) * every_s <= end_time_s + kSameTimeS) ++n;
  while (n > 0 && static_cast<double>(n - 1) * every_s > end_time_s + kSameTimeS) --n;
  return n;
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
  if (pixels <= kMaxReplayPixels) return {};
  return fail(ErrorKind::bad_input, "the script's " + std::to_string(picks) + " double-clicks and the pictures draw " +
                                        std::to_string(drawn) + " frames of " + std::to_string(picture.x) + "x" +
                                        std::to_string(picture.y) + ", " + std::to_string(pixels) +
                                        " pixels in all, over the " + std::to_string(kMaxReplayPixels) +
                                        " (2^28) a replay may draw; refused before running");
}

double replay_event_script(const EventScript& script, Viewer& viewer, glm::ivec2 framebuffer_size,
                           const ReplayObserver& observer) {
  const std::size_t pauses = observer.at_pause ? pause_count(script.end_time_s(), observer.pause_every_s) : 0;
  std::size_t next_pause = 0;
  // Every pause before `until` (a line at the pause's own time is handled first); all that are left when
  // `until` is infinite.
  const auto pause_before = [&](double until) {
    for (; next_pause < pauses; ++next_pause) {
      // a product, so no sum of steps drifts; never past the script's end (time does not run back)
      const double at = std::min(static_cast<double>(next_pause) * observer.pause_every_s, script.end_time_s());
      if (at + kSameTimeS >= until) return true;
      viewer.advance(at);
      if (!observer.at_pause(static_cast<int>(next_pause), at, viewer)) return false;
    }
    return true;
  };
  double t = 0.0;
  for (const ScriptEvent& e : script.events) {
    if (!pause_before(e.t_s)) return t;
    t = e.t_s;
    viewer.advance(t);
    switch (e.kind) {
      case ScriptEvent::Kind::size: viewer.set_window_size(e.size); break;
      case ScriptEvent::Kind::view:
        viewer.set_viewport(ScreenRect{e.viewport.x, e.viewport.y, e.viewport.z, e.viewport.w});
        viewer.set_view_tilt(e.tilt);
        break;
      case ScriptEvent::Kind::command: viewer.run(e.command, t); break;
      case ScriptEvent::Kind::frame: break;  // the advance above is the frame
      case ScriptEvent::Kind::input: viewer.handle(e.input); break;
    }
    if (viewer.pick_pending()) viewer.draw(framebuffer_size);
    if (observer.after_event) observer.after_event(e, viewer);
  }
  if (!pause_before(std::numeric_limits<double>::infinity())) return t;
  viewer.end_of_input(t);  // a letter key on the last line acts at the end, not never
  viewer.advance(t);
  return t;
}

}  // namespace qv

// script_replay.h: an event script played into a Viewer through the window's own entries: before each line
// the viewer is advanced to the line's t (spin and snap run, the ball follows the window), then the line
// is handled as the window handles it (Viewer::handle for input, Viewer::run for a command); a "size"
// line sets the window's size. A double-click pick is drawn for at once (it reads the depth buffer), into
// the bound framebuffer of framebuffer_size pixels. Time comes only from the script, so a replay gives
// the same state on every machine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include <glm/vec2.hpp>

#include "error/error.h"

#include "scripts/event_script.h"
#include "viewer/viewer.h"

namespace qv {

// What a caller may watch during a replay without taking part in it (a trajectory trace, a picture
// sequence). Both see the viewer between the window's own steps; neither changes what the script does
// (a picture drawn at a pause must leave the trackball and the window's size as it found them).
struct ReplayObserver {
  // After each line has been handled (and a pending pick drawn).
  std::function<void(const ScriptEvent& event, const Viewer& viewer)> after_event;
  // At every multiple k * pause_every_s (k = 0, 1, ...) of script time up to the last line's t: the viewer
  // is advanced to that time, with every line of t <= k * pause_every_s handled. Returns false to stop the
  // replay early (then no later line is handled). Not called when pause_every_s is 0.
  double pause_every_s = 0.0;
  std::function<bool(int k, double t_s, Viewer& viewer)> at_pause;
};

// How many pauses a replay of a script ending at end_time_s makes: the k >= 0 with k * every_s <=
// end_time_s (0 when every_s is not positive). A picture sequence is told its length by this beforehand.
std::size_t pause_count(double end_time_s, double every_s);

// The work a replay and its picture may do, in pixels drawn: each double-click's pick draws a whole frame
// at the picture's size, and the picture takes one frame (four with the panels). 2^28 is four frames of
// the largest picture (2^26 pixels), so a picture alone always fits; 20 picks at 8192 x 8192 (39 s) do not.
constexpr std::uint64_t kMaxReplayPixels = 1ull << 28;

// The double-clicks a replay picks at, by the viewer's own rule (viewer/double_click.h), without running it.
std::uint64_t count_picks(const EventScript& script);

// A bad_input error when the picks and `frames` frames at `picture` pixels would draw more than
// kMaxReplayPixels: "the script's 20 double-clicks and the pictures draw 21 frames of 8192x8192 ...".
Expected<void> check_replay_work(const EventScript& script, glm::ivec2 picture, int frames);

// Returns the time the viewer was last advanced to (the last line's t, or 0 for an empty script).
double replay_event_script(const EventScript& script, Viewer& viewer, glm::ivec2 framebuffer_size,
                           const ReplayObserver& observer = {});

}  // namespace qv

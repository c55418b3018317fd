// trackball_replay.h: applying a parsed event script to a Trackball, headless. Time comes only from the
// script's "t" values, so a replay gives the same state on every machine. Before each event the trackball
// is advanced to the event's time (spin and the snap animation run), and at the end to the last event's t.
#pragma once

#include <glm/vec2.hpp>

#include "app/event_script.h"
#include "trackball/trackball.h"

namespace qv {

// Applies the events in order to `trackball`, which keeps its own viewport, ball centre and settings until
// the script's size and set lines change them. Moves without a press are hovers (no effect). Returns the
// time the trackball was last advanced to (the last event's t, or 0 for an empty script).
double apply_event_script(const EventScript& script, Trackball& trackball);

struct ReplayOptions {
  glm::vec2 window_size{800.0f, 600.0f};  // window units, until the script's first size line
  TrackballSettings settings;             // before the script's first set line
};

struct ReplayResult {
  Trackball trackball;       // the final state (orientation, settings, ball, spin)
  double end_time_s = 0.0;   // the time of the final state
};

// A fresh Trackball from `options`, then apply_event_script.
ReplayResult replay_event_script(const EventScript& script, const ReplayOptions& options = {});

}  // namespace qv

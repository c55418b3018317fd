// state_json.h: STATE.json, the trackball's state after a replay (`quatview render ...
// --state-out STATE.json`), for tests and scripts to check. Keys (docs/event-script.md):
//   "time_s", "orientation" {the keys of `quatview rotation convert --json`}, "window_size" [w, h],
//   "ball" {"center_px": [x, y], "radius_px": [rx, ry]}, "settings" {the keys of a "set" line},
//   "camera_rotation" [w, x, y, z] (the camera in the world: camera_angle.h's tilt undone),
//   "dragging", "snapping", "spinning", "spin" {"frame", "axis", "speed_rad_s", "speed_deg_s",
//   "angular_velocity_rad_s"}, "undo_depth", "redo_depth", and with the panels (`render --ui`) "layout"
//   {"window": [w, h], "viewport": [x, y, w, h], "panels": [{"name", "rect": [x, y, w, h], "open"}]}, and
//   from the window "frames" {"drawn", "interactive" {"count", "p50_ms", "p95_ms", "max_ms"}, "still"
//   {"count", "p50_ms", "max_ms"}, "still_after_input_ms" {"count", "p50", "max"},
//   "input_wait_ms" {"count", "p50", "max"}} (FrameReport).
// Window units (origin top-left, y down); the ball is in the 3D viewport (the window without the panels);
// the spin axis is a unit vector in the spin frame's coordinates.
#pragma once

#include <string>
#include <vector>

#include "error/error.h"
#include "json/json_writer.h"
#include "trackball/trackball.h"
#include "ui/view_layout.h"

namespace qv {

// Where the window's parts were (view_layout.h), for STATE.json. A panel's rect is its window, or in the
// narrow layout its tab while another panel is open.
struct PanelReport {
  std::string name;
  ScreenRect rect;
  bool open = false;
};
struct LayoutReport {
  glm::vec2 window{0.0f};
  ScreenRect viewport;
  std::vector<PanelReport> panels;
};

// The window's frames (hosts/frame_stats.h): an interactive or still frame's time runs from the first
// event it handles (its start when it handles none) to the end of its swap; still_after_input from a
// motion's end (its last event, or for a spin the frame that last saw it turn) to the end of the swap of
// the still frame that followed it. Milliseconds.
struct FrameReport {
  struct Times {
    unsigned long long count = 0;
    double p50_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;
  };
  unsigned long long drawn = 0;  // every frame, including those that showed an unchanged picture again
  Times interactive, still, still_after_input;
  Times input_wait;  // the gaps between event polls while input was live (hosts/input_wait.h)
};

// Writes the state as one JSON object (opens and closes it) at the writer's current position.
void write_trackball_state(JsonWriter& json, const Trackball& trackball, double time_s,
                           const LayoutReport* layout = nullptr, const FrameReport* frames = nullptr);

// The whole STATE.json document (pretty, ending in a newline).
std::string trackball_state_json(const Trackball& trackball, double time_s, const LayoutReport* layout = nullptr,
                                 const FrameReport* frames = nullptr);

// Writes trackball_state_json to path (atomically); a cannot_write error when the file cannot be written.
// layout: the window's layout report ("layout" key), when there is one.
Expected<void> write_trackball_state_file(const std::string& path, const Trackball& trackball, double time_s,
                                          const LayoutReport* layout = nullptr, const FrameReport* frames = nullptr);

}  // namespace qv

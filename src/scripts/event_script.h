// event_script.h: quatview's event scripts, one JSON object per line (JSON Lines): the window's InputEvent
// stream as recorded (F9, --record), plus four lines only a replay needs: "size" (the window's size at
// the start), "view" (the 3D viewport the panels left and the camera's tilt, whenever they change), "set"
// (trackball settings changed in a panel) and "frame" (advance time). Written by the
// recorder and read by `quatview render MODEL --script FILE.jsonl`. Format: docs/event-script.md.
// Positions are in window units (origin top-left, y down), times in seconds from the script's start and
// never decreasing; settings use the names of trackball/trackball_settings.h (degrees and seconds).
// User data: every problem is a returned sentence naming the line, never an assert.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "error/error.h"
#include "image/render_size.h"
#include "input/input_event.h"
#include "trackball/trackball_settings.h"

namespace qv {

// One bit per field a "set" line may name.
enum SettingField : unsigned {
  setting_variant = 1u << 0,
  setting_angle = 1u << 1,
  setting_surface = 1u << 2,
  setting_ball = 1u << 3,
  setting_radius_fraction = 1u << 4,
  setting_gain = 1u << 5,
  setting_spin = 1u << 6,
  setting_half_life_s = 1u << 7,
  setting_max_spin_deg_s = 1u << 8,
  setting_snap_deg = 1u << 9,
  setting_frame = 1u << 10,
  setting_snap_duration_s = 1u << 11,
  setting_skip_back_transform = 1u << 12,
  // The turntable's and the flick's
  setting_up_axis = 1u << 13,
  setting_clamp_elevation = 1u << 14,
  setting_flick_min_deg_s = 1u << 15,
  setting_all = (1u << 16) - 1,  // the trackball's settings
  // The viewer's, not the trackball's: lighter frames while moving (viewer/frame_quality.h). Only the
  // window draws interactive frames; a headless replay keeps the value and draws its still picture.
  setting_interactive_frames = 1u << 16,
};

// A "set" line changes only the fields it names; the others keep their earlier values.
struct SettingsChange {
  TrackballSettings values;  // meaningful only for the fields in `fields`
  unsigned fields = 0;
  bool interactive_frames = true;  // with setting_interactive_frames
};
void apply(const SettingsChange& change, TrackballSettings& settings);
inline SettingsChange change_all(const TrackballSettings& s) { return {s, setting_all}; }
// The fields in which `after` differs from `before`.
SettingsChange change_between(const TrackballSettings& before, const TrackballSettings& after);

struct ScriptEvent {
  enum class Kind {
    input,  // an InputEvent, handled by Viewer::handle as the window handles it
    size,   // the window's size (window units) at this point
    view,   // the 3D viewport (window units) and the camera's tilt
    set,    // trackball settings changed
    frame,  // nothing happens; time advances to t
  };
  Kind kind = Kind::frame;
  double t_s = 0.0;
  InputEvent input;                        // input: its time_s equals t_s
  glm::ivec2 size{0};                      // size
  glm::vec4 viewport{0.0f};                // view: x, y, width, height (window units, origin top-left)
  glm::quat tilt{1.0f, 0.0f, 0.0f, 0.0f};  // view: unit
  SettingsChange settings;                 // set
  int line = 0;                            // 1-based line in the source text (0 when built in code)
};

// The line's "event" name: "size", "view", "set", "frame" or the input event's ("press", "move", ...).
const char* event_name(const ScriptEvent& event);

struct EventScript {
  std::vector<ScriptEvent> events;
  double end_time_s() const { return events.empty() ? 0.0 : events.back().t_s; }
};

// The largest window a script may describe, per side: the render cap's side; it must also pass
// check_render_size (at most 2^26 pixels), so a 52-byte script cannot ask for a 16384 x 16384 render.
constexpr int kMaxScriptWindowSide = kMaxRenderSide;

// Parses JSON Lines text (blank lines allowed). Checks event names, field names and types, key and
// modifier names, value ranges, that t never decreases, that presses and releases of each button pair
// up, and that an "orient" spec is a rotation. A bad_input error names the line: "line 3: unknown field
// \"z\" in a move event".
Expected<EventScript> parse_event_script(std::string_view text);

// Bounds of a script file: what read_event_script_file holds in memory is at most kMaxScriptBytes of
// text plus kMaxScriptEvents events, whatever the file.
constexpr std::size_t kMaxScriptEvents = 1'000'000;
constexpr std::size_t kMaxScriptLineBytes = 64 * 1024;
constexpr std::uint64_t kMaxScriptBytes = 64ull << 20;

// Reads and parses a file; errors start with the path. Only a regular file is read (a FIFO, a device or
// a directory is refused at once, without blocking), line by line within the bounds above.
Expected<EventScript> read_event_script_file(const std::string& path);

// --- Writing (recording) ---
// One event as one line without the newline; numbers in the shortest form that parses back exactly.
std::string format_script_event(const ScriptEvent& event);
// All events, one per line, each ending in '\n'. parse_event_script gives the events back.
std::string format_event_script(const EventScript& script);
// Every setting as one JSON object with a "set" line's keys and numbers ({"variant":"absolute",...}).
std::string format_settings_object(const TrackballSettings& settings);

// An input event as a script line's event (time_s becomes t_s).
ScriptEvent script_event(const InputEvent& input);

}  // namespace qv

// event_script.h: quatview's event scripts, one JSON object per line (JSON Lines): what the window's viewer
// acted on, as recorded (F9, --record): raw input (InputEvent: "press", "move", "key", ...), the panels'
// typed commands (viewer/viewer_command.h: "orient", "camera", "open", "action", "set"), plus lines only
// a replay needs: "size" (the window's size at the start), "view" (the 3D viewport the panels left and
// the camera's tilt, whenever they change) and "frame" (advance time). Written by the recorder and read
// by `quatview render MODEL --script FILE.jsonl`. Format: docs/event-script.md.
// Positions are in window units (origin top-left, y down), times in seconds from the script's start and
// never decreasing; settings use the names of the settings table (trackball/settings_fields.h: degrees
// and seconds).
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
#include "scripts/line_parser.h"
#include "trackball/settings_fields.h"
#include "viewer/viewer_command.h"

namespace qv {

struct ScriptEvent {
  enum class Kind {
    input,    // an InputEvent, handled by Viewer::handle as the window handles it
    command,  // a ViewerCommand, run by Viewer::run as the window runs it
    size,     // the window's size (window units) at this point
    view,     // the 3D viewport (window units) and the camera's tilt
    frame,    // nothing happens; time advances to t
  };
  Kind kind = Kind::frame;
  double t_s = 0.0;
  InputEvent input;                        // input: its time_s equals t_s
  glm::ivec2 size{0};                      // size
  glm::vec4 viewport{0.0f};                // view: x, y, width, height (window units, origin top-left)
  glm::quat tilt{1.0f, 0.0f, 0.0f, 0.0f};  // view: unit
  ViewerCommand command;                   // command
  int line = 0;                            // 1-based line in the source text (0 when built in code)
};

// The line's "event" name: "size", "view", "frame", the command's ("set", "orient", ...) or the input
// event's ("press", "move", ...).
const char* event_name(const ScriptEvent& event);

struct EventScript {
  std::vector<ScriptEvent> events;
  double end_time_s() const { return events.empty() ? 0.0 : events.back().t_s; }
};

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
// An input event as a script line's event (time_s becomes t_s).
ScriptEvent script_event(const InputEvent& input);
// A command run at t_s as a script line's event.
ScriptEvent script_event(const ViewerCommand& command, double t_s);

}  // namespace qv

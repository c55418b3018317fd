// event_script.h: quatview's event scripts, one JSON object per line (JSON Lines), written by the viewer
// when recording and read by `quatview render MODEL --script FILE.jsonl`. Format: docs/event-script.md.
// Positions are in window units (origin top-left, y down), times in seconds from the script's start and
// never decreasing; settings use the names of trackball/trackball_settings.h (degrees and seconds).
// User data: every problem is a returned sentence naming the line, never an assert.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "trackball/modifiers.h"
#include "trackball/trackball_settings.h"

namespace qv {

enum class ScriptEventType { size, set, press, move, release, frame, key };

// Keys a script can press; each is one trackball action.
enum class ScriptKey {
  escape,  // cancel the drag (restores the press orientation) or stop spin and snapping
  undo,
  redo,
  reset,   // back to the identity
  snap,    // slerp to the nearest of the 24 axis-aligned orientations
};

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
  setting_all = (1u << 12) - 1,
};

// A "set" line changes only the fields it names; the others keep their earlier values.
struct SettingsChange {
  TrackballSettings values;  // meaningful only for the fields in `fields`
  unsigned fields = 0;
};
void apply(const SettingsChange& change, TrackballSettings& settings);
inline SettingsChange change_all(const TrackballSettings& s) { return {s, setting_all}; }

struct ScriptEvent {
  ScriptEventType type = ScriptEventType::frame;
  double t_s = 0.0;
  glm::vec2 position_px{0.0f};   // press, move, release
  Modifiers mods;                // press
  glm::ivec2 size{0};            // size: window width and height in window units
  SettingsChange settings;       // set
  ScriptKey key = ScriptKey::escape;  // key
  int line = 0;                  // 1-based line in the source text (0 when built in code)
};

struct EventScript {
  std::vector<ScriptEvent> events;
  double end_time_s() const { return events.empty() ? 0.0 : events.back().t_s; }
};

struct EventScriptParseResult {
  std::optional<EventScript> script;
  std::string error;  // "line 3: unknown field \"z\" in a move event" when script is empty
};

// Parses JSON Lines text (blank lines allowed). Checks field names and types, value ranges, that t never
// decreases, and that presses and releases pair up (a move without a press is a hover and allowed).
EventScriptParseResult parse_event_script(std::string_view text);

// Reads and parses a file; errors start with the path.
EventScriptParseResult read_event_script_file(const std::string& path);

// --- Writing (recording) ---
// One event as one line without the newline; numbers in the shortest form that parses back exactly.
std::string format_script_event(const ScriptEvent& event);
// All events, one per line, each ending in '\n'. parse_event_script gives the events back.
std::string format_event_script(const EventScript& script);
// Every setting as one JSON object with a "set" line's keys and numbers ({"variant":"absolute",...}).
std::string format_settings_object(const TrackballSettings& settings);

const char* name_of(ScriptEventType type);
const char* name_of(ScriptKey key);

}  // namespace qv

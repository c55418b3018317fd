// input_event.h: what a host reports, and what an event script replays: one type, so the window and a
// headless replay run the same code from the event on. Raw input only: what the panels ask is a typed
// command (viewer/viewer_command.h). Positions in window units (origin top-left,
// y down), times in seconds on the host's monotonic clock. Keys are named (input/key_names.h), not GLFW
// codes, so scripts and tests produce them without a window.
#pragma once

#include <string>

#include <glm/vec2.hpp>

namespace qv {

enum class MouseButton { left, right, middle };

// The keyboard modifiers held when the event happened.
struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
  bool operator==(const Modifiers& o) const { return shift == o.shift && ctrl == o.ctrl && alt == o.alt; }
};

struct InputEvent {
  enum class Type {
    press,    // a mouse button went down at (x, y)
    move,     // the pointer moved to (x, y)
    release,  // a mouse button went up at (x, y)
    scroll,   // the wheel turned by scroll_y clicks at (x, y)
    key,      // a key went down (or repeated)
    drop,     // a file was dropped on the window: open it
    resize,   // the window is now width x height window units
  };
  Type type = Type::move;
  double x = 0.0, y = 0.0;  // cursor, window units
  double scroll_y = 0.0;    // wheel clicks, positive away from the user
  MouseButton button = MouseButton::left;
  Modifiers mods;
  std::string key;            // key: a name from key_names() ("r", "escape", "f12", ...)
  std::string text;           // drop: the file's path
  int width = 0, height = 0;  // resize: window units
  double time_s = 0.0;        // host clock, seconds

  glm::vec2 position() const { return {static_cast<float>(x), static_cast<float>(y)}; }
};

// A pointer event (press, move, release, scroll) of the left button at (x, y) window units, at t_s.
InputEvent pointer_event(InputEvent::Type type, double t_s, float x, float y);
// A key event of a key_names() name, at t_s.
InputEvent key_event(const std::string& key, double t_s, Modifiers mods = {});

const char* name_of(InputEvent::Type type);
const char* name_of(MouseButton button);

}  // namespace qv

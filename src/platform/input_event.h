// input_event.h: what a host window reports, in window units (origin top-left, y down); the viewer turns
// these into trackball and UI actions. Keys are named, not GLFW codes, so event scripts and tests can
// produce them without a window.
#pragma once

#include <string>

#include "trackball/modifiers.h"

namespace qv {

enum class MouseButton { left, right, middle };

struct InputEvent {
  enum class Type { press, move, release, scroll, key, drop, resize };
  Type type = Type::move;
  double x = 0.0, y = 0.0;          // cursor, window units
  double scroll_y = 0.0;            // wheel clicks, positive away from the user
  MouseButton button = MouseButton::left;
  Modifiers mods;
  std::string key;                  // "r", "escape", "f12", "left", ... (lower case) for Type::key
  std::string path;                 // Type::drop: the first dropped file
  int width = 0, height = 0;        // Type::resize: window units
  double time_s = 0.0;              // host clock, seconds
};

}  // namespace qv

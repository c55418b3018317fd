// line_parser.h: reads the fields of one event-script line (a parsed JSON object) with the checks every
// line shares: types, finiteness, ranges, known names. Each reader returns false on the first problem and
// keeps it as one sentence naming the line ("line 3: \"x\" must be a number, not string"). Positions in
// window units (origin top-left, y down).
#pragma once

#include <initializer_list>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "image/render_size.h"
#include "input/input_event.h"
#include "json/json_value.h"

namespace qv {

// The largest window a script may describe, per side: the render cap's side; it must also pass
// check_render_size (at most 2^26 pixels), so a 52-byte script cannot ask for a 16384 x 16384 render.
constexpr int kMaxScriptWindowSide = kMaxRenderSide;

class LineParser {
 public:
  LineParser(const JsonValue& object, int line) : object_(object), line_(line) {}

  // Keeps the first failure as "line N: message"; returns false.
  bool fail(const std::string& message);
  const std::string& error() const { return error_; }
  const JsonValue& object() const { return object_; }

  // Refuses any field not in `allowed`, naming the event.
  bool only(std::initializer_list<const char*> allowed, const char* event);
  bool has(const char* key) const { return object_.find(key) != nullptr; }

  bool number(const char* key, double* out);       // finite
  bool float_number(const char* key, float* out);  // finite, within +-1e30
  bool string(const char* key, std::string* out);
  bool boolean(const char* key, bool* out);
  bool integer(const char* key, int lo, int hi, int* out);  // a whole number in [lo, hi]

  // "x" and "y": a float keeps them exactly as the window reported them.
  bool position(InputEvent* e);
  // "width" and "height": whole numbers in [1, kMaxScriptWindowSide] that pass check_render_size.
  bool window_size(glm::ivec2* out);
  // A viewport inside a window of at most kMaxScriptWindowSide per side, and an optional unit "tilt".
  bool view(glm::vec4* viewport, glm::quat* tilt);
  bool button(MouseButton* out);  // optional "button", left when absent
  bool mods(Modifiers* out);      // optional "mods"

 private:
  const JsonValue& object_;
  int line_;
  std::string error_;
};

// "line 1, column 7: expected ':'" from parse_json on one line becomes "line N, column 7: ...".
std::string relocate_json_error(const std::string& error, int line);

}  // namespace qv

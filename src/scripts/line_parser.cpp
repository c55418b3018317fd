#include "scripts/line_parser.h"

#include <cmath>

#include "image/render_size.h"
#include "json/json_writer.h"

namespace qv {
namespace {

std::string quoted(std::string_view s) { return json_quote(s); }

}  // namespace

bool LineParser::fail(const std::string& message) {
  if (error_.empty()) error_ = "line " + std::to_string(line_) + ": " + message;
  return false;
}

bool LineParser::only(std::initializer_list<const char*> allowed, const char* event) {
  for (const auto& [key, value] : object_.object) {
    bool known = false;
    for (const char* name : allowed) known = known || key == name;
    if (!known) return fail("unknown field " + quoted(key) + " in a " + event + " event");
  }
  return true;
}

bool LineParser::number(const char* key, double* out) {
  const JsonValue* v = object_.find(key);
  if (!v) return fail(std::string("missing field \"") + key + "\"");
  if (!v->is_number()) return fail(std::string("\"") + key + "\" must be a number, not " + kind_name(v->kind));
  if (!std::isfinite(v->number)) return fail(std::string("\"") + key + "\" must be finite");
  *out = v->number;
  return true;
}

bool LineParser::float_number(const char* key, float* out) {
  double d;
  if (!number(key, &d)) return false;
  if (std::fabs(d) > 1e30) return fail(std::string("\"") + key + "\" is out of range");
  *out = static_cast<float>(d);
  return true;
}

bool LineParser::string(const char* key, std::string* out) {
  const JsonValue* v = object_.find(key);
  if (!v) return fail(std::string("missing field \"") + key + "\"");
  if (!v->is_string()) return fail(std::string("\"") + key + "\" must be a string, not " + kind_name(v->kind));
  *out = v->string;
  return true;
}

bool LineParser::boolean(const char* key, bool* out) {
  const JsonValue* v = object_.find(key);
  if (!v) return fail(std::string("missing field \"") + key + "\"");
  if (!v->is_bool()) return fail(std::string("\"") + key + "\" must be true or false, not " + kind_name(v->kind));
  *out = v->boolean;
  return true;
}

bool LineParser::position(InputEvent* e) {
  float x = 0.0f, y = 0.0f;
  if (!float_number("x", &x) || !float_number("y", &y)) return false;
  e->x = x;
  e->y = y;
  return true;
}

bool LineParser::window_size(glm::ivec2* out) {
  double w, h;
  if (!number("width", &w) || !number("height", &h)) return false;
  if (w != std::floor(w) || h != std::floor(h) || w < 1 || h < 1 || w > kMaxScriptWindowSide ||
      h > kMaxScriptWindowSide)
    return fail("width and height must be whole numbers in [1, " + std::to_string(kMaxScriptWindowSide) + "]");
  if (const Expected<void> fits = check_render_size(w, h); !fits) return fail(fits.error().message);
  *out = glm::ivec2(static_cast<int>(w), static_cast<int>(h));
  return true;
}

bool LineParser::view(glm::vec4* viewport, glm::quat* tilt) {
  float x = 0, y = 0, w = 0, h = 0;
  if (!float_number("x", &x) || !float_number("y", &y) || !float_number("width", &w) || !float_number("height", &h))
    return false;
  const float side = static_cast<float>(kMaxScriptWindowSide);
  if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > side || y + h > side)
    return fail("a view's x, y, width and height must lie in [0, " + std::to_string(kMaxScriptWindowSide) + "]");
  *viewport = {x, y, w, h};
  *tilt = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  if (!has("tilt")) return true;
  const JsonValue* t = object_.find("tilt");
  if (!t->is_array() || t->array.size() != 4) return fail("\"tilt\" must be a quaternion [w, x, y, z]");
  float q[4];
  for (int i = 0; i < 4; ++i) {
    if (!t->array[i].is_number() || !std::isfinite(t->array[i].number) || std::fabs(t->array[i].number) > 1.0 + 1e-6)
      return fail("\"tilt\" must be a unit quaternion [w, x, y, z]");
    q[i] = static_cast<float>(t->array[i].number);
  }
  glm::quat parsed(q[0], q[1], q[2], q[3]);
  if (std::fabs(glm::length(parsed) - 1.0f) > 1e-3f) return fail("\"tilt\" must be a unit quaternion [w, x, y, z]");
  *tilt = glm::normalize(parsed);
  return true;
}

bool LineParser::button(MouseButton* out) {
  if (!has("button")) return true;  // left
  std::string name;
  if (!string("button", &name)) return false;
  if (name == "left")
    *out = MouseButton::left;
  else if (name == "right")
    *out = MouseButton::right;
  else if (name == "middle")
    *out = MouseButton::middle;
  else
    return fail("unknown button " + quoted(name) + " (one of left, right, middle)");
  return true;
}

bool LineParser::mods(Modifiers* out) {
  const JsonValue* mods = object_.find("mods");
  if (!mods) return true;
  if (!mods->is_array()) return fail("\"mods\" must be an array of \"shift\", \"ctrl\", \"alt\"");
  for (const JsonValue& m : mods->array) {
    if (!m.is_string()) return fail("\"mods\" must be an array of \"shift\", \"ctrl\", \"alt\"");
    if (m.string == "shift")
      out->shift = true;
    else if (m.string == "ctrl")
      out->ctrl = true;
    else if (m.string == "alt")
      out->alt = true;
    else
      return fail("unknown modifier " + quoted(m.string) + " (one of shift, ctrl, alt)");
  }
  return true;
}

bool LineParser::integer(const char* key, int lo, int hi, int* out) {
  double d;
  if (!number(key, &d)) return false;
  if (d != std::floor(d) || d < lo || d > hi)
    return fail(std::string("\"") + key + "\" must be a whole number in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  *out = static_cast<int>(d);
  return true;
}

// "line 1, column 7: expected ':'" from parse_json on one line becomes "line N, column 7: ...".
std::string relocate_json_error(const std::string& error, int line) {
  const std::string prefix = "line 1, ";
  const std::string rest = error.compare(0, prefix.size(), prefix) == 0 ? error.substr(prefix.size()) : error;
  return "line " + std::to_string(line) + ", " + rest;
}

}  // namespace qv

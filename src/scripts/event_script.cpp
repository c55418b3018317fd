#include "scripts/event_script.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "fileio/bounded_lines.h"
#include "image/render_size.h"
#include "input/key_names.h"
#include "json/json_parse.h"
#include "json/json_value.h"
#include "json/json_writer.h"
#include "math/rotation_spec.h"
#include "text/printable.h"

namespace qv {
namespace {

// The "set" fields in the order they are written.
struct FieldName {
  SettingField field;
  const char* name;
};
constexpr FieldName kSettingNames[] = {
    {setting_variant, "variant"},
    {setting_angle, "angle"},
    {setting_surface, "surface"},
    {setting_ball, "ball"},
    {setting_radius_fraction, "radius_fraction"},
    {setting_gain, "gain"},
    {setting_spin, "spin"},
    {setting_half_life_s, "half_life_s"},
    {setting_max_spin_deg_s, "max_spin_deg_s"},
    {setting_snap_deg, "snap_deg"},
    {setting_frame, "frame"},
    {setting_snap_duration_s, "snap_duration_s"},
    {setting_skip_back_transform, "skip_back_transform"},
    {setting_up_axis, "up_axis"},
    {setting_clamp_elevation, "clamp_elevation"},
    {setting_flick_min_deg_s, "flick_min_deg_s"},
    {setting_interactive_frames, "interactive_frames"},
};

constexpr const char* kEventList =
    "one of press, move, release, scroll, key, orient, drop, resize, size, view, set, frame";

std::string quoted(std::string_view s) { return json_quote(s); }

std::string shortest(double v) {
  JsonWriter json(false);
  json.value_shortest(v);
  return json.str();
}

// --- Parsing one line ---

class LineParser {
 public:
  LineParser(const JsonValue& object, int line) : object_(object), line_(line) {}

  // The first failure, "line N: ...".
  bool fail(const std::string& message) {
    if (error_.empty()) error_ = "line " + std::to_string(line_) + ": " + message;
    return false;
  }
  const std::string& error() const { return error_; }

  // Refuses any field not in `allowed`, naming the event.
  bool only(std::initializer_list<const char*> allowed, const char* event) {
    for (const auto& [key, value] : object_.object) {
      bool known = false;
      for (const char* name : allowed) known = known || key == name;
      if (!known) return fail("unknown field " + quoted(key) + " in a " + event + " event");
    }
    return true;
  }

  bool has(const char* key) const { return object_.find(key) != nullptr; }

  bool number(const char* key, double* out) {
    const JsonValue* v = object_.find(key);
    if (!v) return fail(std::string("missing field \"") + key + "\"");
    if (!v->is_number()) return fail(std::string("\"") + key + "\" must be a number, not " + kind_name(v->kind));
    if (!std::isfinite(v->number)) return fail(std::string("\"") + key + "\" must be finite");
    *out = v->number;
    return true;
  }

  bool float_number(const char* key, float* out) {
    double d;
    if (!number(key, &d)) return false;
    if (std::fabs(d) > 1e30) return fail(std::string("\"") + key + "\" is out of range");
    *out = static_cast<float>(d);
    return true;
  }

  bool string(const char* key, std::string* out) {
    const JsonValue* v = object_.find(key);
    if (!v) return fail(std::string("missing field \"") + key + "\"");
    if (!v->is_string()) return fail(std::string("\"") + key + "\" must be a string, not " + kind_name(v->kind));
    *out = v->string;
    return true;
  }

  bool boolean(const char* key, bool* out) {
    const JsonValue* v = object_.find(key);
    if (!v) return fail(std::string("missing field \"") + key + "\"");
    if (!v->is_bool()) return fail(std::string("\"") + key + "\" must be true or false, not " + kind_name(v->kind));
    *out = v->boolean;
    return true;
  }

  // Pointer positions are window units; a float keeps them exactly as the window reported them.
  bool position(InputEvent* e) {
    float x = 0.0f, y = 0.0f;
    if (!float_number("x", &x) || !float_number("y", &y)) return false;
    e->x = x;
    e->y = y;
    return true;
  }

  bool window_size(glm::ivec2* out) {
    double w, h;
    if (!number("width", &w) || !number("height", &h)) return false;
    if (w != std::floor(w) || h != std::floor(h) || w < 1 || h < 1 || w > kMaxScriptWindowSide ||
        h > kMaxScriptWindowSide)
      return fail("width and height must be whole numbers in [1, " + std::to_string(kMaxScriptWindowSide) + "]");
    if (const Expected<void> fits = check_render_size(w, h); !fits) return fail(fits.error().message);
    *out = glm::ivec2(static_cast<int>(w), static_cast<int>(h));
    return true;
  }

  // A viewport inside a window of at most kMaxScriptWindowSide per side, and an optional unit tilt.
  bool view(glm::vec4* viewport, glm::quat* tilt) {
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

  bool button(MouseButton* out) {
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

  bool mods(Modifiers* out) {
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

  template <typename Enum>
  bool choice(const char* key, std::optional<Enum> (*parse)(std::string_view), const char* choices, Enum* out) {
    std::string s;
    if (!string(key, &s)) return false;
    const std::optional<Enum> e = parse(s);
    if (!e) return fail("bad " + std::string(key) + " " + quoted(s) + " (one of " + choices + ")");
    *out = *e;
    return true;
  }

  bool settings(SettingsChange* change) {
    for (const auto& [key, value] : object_.object) {
      if (key == "t" || key == "event") continue;
      const FieldName* field = nullptr;
      for (const FieldName& f : kSettingNames) {
        if (key == f.name) field = &f;
      }
      if (!field) return fail("unknown setting " + quoted(key) + " in a set event");
      change->fields |= field->field;
      TrackballSettings& s = change->values;
      bool ok = true;
      switch (field->field) {
        case setting_variant:
          ok = choice("variant", parse_drag_mode, "absolute, incremental, turntable", &s.mode);
          break;
        case setting_angle: ok = choice("angle", parse_arc_angle, "single, doubled", &s.angle); break;
        case setting_surface:
          ok = choice("surface", parse_projection_surface, "sphere, bell, arcball", &s.surface);
          break;
        case setting_ball: ok = choice("ball", parse_ball_shape, "circle, ellipse", &s.ball); break;
        case setting_frame: ok = choice("frame", parse_rotation_frame, "world, object", &s.frame); break;
        case setting_spin: ok = boolean("spin", &s.spin); break;
        case setting_skip_back_transform: ok = boolean("skip_back_transform", &s.skip_back_transform); break;
        case setting_up_axis: ok = choice("up_axis", parse_up_axis, "y, z", &s.up_axis); break;
        case setting_clamp_elevation: ok = boolean("clamp_elevation", &s.clamp_elevation); break;
        case setting_flick_min_deg_s: ok = float_number("flick_min_deg_s", &s.flick_min_deg_s); break;
        case setting_interactive_frames: ok = boolean("interactive_frames", &change->interactive_frames); break;
        case setting_radius_fraction: ok = float_number("radius_fraction", &s.radius_fraction); break;
        case setting_gain: ok = float_number("gain", &s.gain); break;
        case setting_half_life_s: ok = float_number("half_life_s", &s.spin_half_life_s); break;
        case setting_max_spin_deg_s: ok = float_number("max_spin_deg_s", &s.max_spin_deg_s); break;
        case setting_snap_deg: ok = float_number("snap_deg", &s.snap_deg); break;
        case setting_snap_duration_s: ok = float_number("snap_duration_s", &s.snap_duration_s); break;
        default: break;
      }
      if (!ok) return false;
    }
    if (change->fields == 0) return fail("a set event names no setting");
    return true;
  }

 private:
  const JsonValue& object_;
  int line_;
  std::string error_;
};

// "line 1, column 7: expected ':'" from parse_json on one line becomes "line N, column 7: ...".
std::string relocate_json_error(const std::string& error, int line) {
  const std::string prefix = "line 1, ";
  const std::string rest = error.compare(0, prefix.size(), prefix) == 0 ? error.substr(prefix.size()) : error;
  return "line " + std::to_string(line) + ", " + rest;
}

int button_index(MouseButton b) { return static_cast<int>(b); }

// Parses the fields of one input event of `type` into e (its type set).
bool parse_input(LineParser& p, InputEvent::Type type, InputEvent& e) {
  using T = InputEvent::Type;
  e.type = type;
  switch (type) {
    case T::press:
    case T::release:
      return p.only({"t", "event", "x", "y", "button", "mods"}, name_of(type)) && p.position(&e) &&
             p.button(&e.button) && p.mods(&e.mods);
    case T::move: return p.only({"t", "event", "x", "y"}, "move") && p.position(&e);
    case T::scroll: {
      if (!p.only({"t", "event", "x", "y", "dy", "mods"}, "scroll") || !p.number("dy", &e.scroll_y)) return false;
      if (std::fabs(e.scroll_y) > 1e6) return p.fail("\"dy\" must be within +-1e6 wheel clicks");
      if ((p.has("x") || p.has("y")) && !p.position(&e)) return false;
      return p.mods(&e.mods);
    }
    case T::key: {
      if (!p.only({"t", "event", "key", "mods"}, "key") || !p.string("key", &e.key)) return false;
      if (!is_key_name(e.key))
        return p.fail("unknown key " + quoted(e.key) +
                      " (letters, digits, f1-f12, escape, tab, enter, space, "
                      "minus, equal, ... as docs/event-script.md lists)");
      return p.mods(&e.mods);
    }
    case T::orient: {
      if (!p.only({"t", "event", "spec", "undo"}, "orient") || !p.string("spec", &e.text)) return false;
      if (p.has("undo") && !p.boolean("undo", &e.undo_step)) return false;
      Expected<ParsedRotation> parsed = parse_rotation_spec(e.text);
      if (!parsed) return p.fail("orient: " + parsed.error().message);
      return true;
    }
    case T::drop:
      if (!p.only({"t", "event", "path"}, "drop") || !p.string("path", &e.text)) return false;
      if (e.text.empty()) return p.fail("a drop event needs a non-empty \"path\"");
      return true;
    case T::resize: {
      glm::ivec2 size;
      if (!p.only({"t", "event", "width", "height"}, "resize") || !p.window_size(&size)) return false;
      e.width = size.x;
      e.height = size.y;
      return true;
    }
  }
  return false;
}

}  // namespace

const char* event_name(const ScriptEvent& event) {
  switch (event.kind) {
    case ScriptEvent::Kind::size: return "size";
    case ScriptEvent::Kind::view: return "view";
    case ScriptEvent::Kind::set: return "set";
    case ScriptEvent::Kind::frame: return "frame";
    case ScriptEvent::Kind::input: return name_of(event.input.type);
  }
  return "frame";
}

namespace {

std::optional<InputEvent::Type> input_type_named(std::string_view name) {
  using T = InputEvent::Type;
  for (T t : {T::press, T::move, T::release, T::scroll, T::key, T::orient, T::drop, T::resize})
    if (name == name_of(t)) return t;
  return std::nullopt;
}

}  // namespace

void apply(const SettingsChange& change, TrackballSettings& s) {
  const TrackballSettings& v = change.values;
  const unsigned f = change.fields;
  if (f & setting_variant) s.mode = v.mode;
  if (f & setting_angle) s.angle = v.angle;
  if (f & setting_surface) s.surface = v.surface;
  if (f & setting_ball) s.ball = v.ball;
  if (f & setting_radius_fraction) s.radius_fraction = v.radius_fraction;
  if (f & setting_gain) s.gain = v.gain;
  if (f & setting_spin) s.spin = v.spin;
  if (f & setting_half_life_s) s.spin_half_life_s = v.spin_half_life_s;
  if (f & setting_max_spin_deg_s) s.max_spin_deg_s = v.max_spin_deg_s;
  if (f & setting_snap_deg) s.snap_deg = v.snap_deg;
  if (f & setting_frame) s.frame = v.frame;
  if (f & setting_snap_duration_s) s.snap_duration_s = v.snap_duration_s;
  if (f & setting_skip_back_transform) s.skip_back_transform = v.skip_back_transform;
  if (f & setting_up_axis) s.up_axis = v.up_axis;
  if (f & setting_clamp_elevation) s.clamp_elevation = v.clamp_elevation;
  if (f & setting_flick_min_deg_s) s.flick_min_deg_s = v.flick_min_deg_s;
}

SettingsChange change_between(const TrackballSettings& a, const TrackballSettings& b) {
  SettingsChange c{b, 0};
  if (a.mode != b.mode) c.fields |= setting_variant;
  if (a.angle != b.angle) c.fields |= setting_angle;
  if (a.surface != b.surface) c.fields |= setting_surface;
  if (a.ball != b.ball) c.fields |= setting_ball;
  if (a.radius_fraction != b.radius_fraction) c.fields |= setting_radius_fraction;
  if (a.gain != b.gain) c.fields |= setting_gain;
  if (a.spin != b.spin) c.fields |= setting_spin;
  if (a.spin_half_life_s != b.spin_half_life_s) c.fields |= setting_half_life_s;
  if (a.max_spin_deg_s != b.max_spin_deg_s) c.fields |= setting_max_spin_deg_s;
  if (a.snap_deg != b.snap_deg) c.fields |= setting_snap_deg;
  if (a.frame != b.frame) c.fields |= setting_frame;
  if (a.snap_duration_s != b.snap_duration_s) c.fields |= setting_snap_duration_s;
  if (a.skip_back_transform != b.skip_back_transform) c.fields |= setting_skip_back_transform;
  if (a.up_axis != b.up_axis) c.fields |= setting_up_axis;
  if (a.clamp_elevation != b.clamp_elevation) c.fields |= setting_clamp_elevation;
  if (a.flick_min_deg_s != b.flick_min_deg_s) c.fields |= setting_flick_min_deg_s;
  return c;
}

ScriptEvent script_event(const InputEvent& input) {
  ScriptEvent e;
  e.kind = ScriptEvent::Kind::input;
  e.t_s = input.time_s;
  e.input = input;
  return e;
}

Expected<EventScript> parse_event_script(std::string_view text) {
  EventScript script;
  TrackballSettings running;      // to check each set line's values in context
  int press_line[3] = {0, 0, 0};  // per button: the line of the press not yet released
  double previous_t = 0.0;
  int line = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(start, end - start);
    start = end + 1;
    ++line;
    if (raw.find_first_not_of(" \t\r") == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    const Expected<JsonValue> json = parse_json(raw, 8);
    if (!json) return fail(ErrorKind::bad_input, relocate_json_error(json.error().message, line));
    const JsonValue& obj = *json;
    LineParser p(obj, line);
    auto failed = [&]() { return fail(ErrorKind::bad_input, p.error()); };
    if (!obj.is_object()) {
      p.fail(std::string("expected an object like {\"t\":0,\"event\":\"frame\"}, not ") + kind_name(obj.kind));
      return failed();
    }
    ScriptEvent e;
    e.line = line;
    std::string event_name;
    if (!p.number("t", &e.t_s) || !p.string("event", &event_name)) return failed();
    if (e.t_s < 0.0) {
      p.fail("\"t\" must not be negative");
      return failed();
    }
    if (e.t_s < previous_t) {
      p.fail("t = " + shortest(e.t_s) + " is earlier than the previous line's " + shortest(previous_t));
      return failed();
    }
    previous_t = e.t_s;
    bool ok = true;
    if (event_name == "size") {
      e.kind = ScriptEvent::Kind::size;
      ok = p.only({"t", "event", "width", "height"}, "size") && p.window_size(&e.size);
    } else if (event_name == "view") {
      e.kind = ScriptEvent::Kind::view;
      ok = p.only({"t", "event", "x", "y", "width", "height", "tilt"}, "view") && p.view(&e.viewport, &e.tilt);
    } else if (event_name == "set") {
      e.kind = ScriptEvent::Kind::set;
      ok = p.settings(&e.settings);
      if (ok) {
        apply(e.settings, running);
        if (const Expected<void> valid = validate(running); !valid) ok = p.fail(valid.error().message);
      }
    } else if (event_name == "frame") {
      e.kind = ScriptEvent::Kind::frame;
      ok = p.only({"t", "event"}, "frame");
    } else if (std::optional<InputEvent::Type> type = input_type_named(event_name)) {
      e.kind = ScriptEvent::Kind::input;
      e.input.time_s = e.t_s;
      ok = parse_input(p, *type, e.input);
      int& pressed = press_line[button_index(e.input.button)];
      if (ok && *type == InputEvent::Type::press) {
        if (pressed)
          ok = p.fail(std::string("press of the ") + name_of(e.input.button) + " button while it is down (since line " +
                      std::to_string(pressed) + ")");
        pressed = line;
      } else if (ok && *type == InputEvent::Type::release) {
        if (!pressed) ok = p.fail(std::string("release of the ") + name_of(e.input.button) + " button without a press");
        pressed = 0;
      }
    } else {
      p.fail("unknown event " + quoted(event_name) + " (" + kEventList + ")");
      return failed();
    }
    if (!ok) return failed();
    script.events.push_back(std::move(e));
    if (end == text.size()) break;
  }
  return script;
}

Expected<EventScript> read_event_script_file(const std::string& path) {
  const std::string name = printable(path);
  try {
    // Streamed and bounded before the parser sees a byte: memory stays under kMaxScriptBytes of
    // text plus kMaxScriptEvents events, whatever the file (see event_script.h).
    std::string text;
    std::uint64_t events = 0;
    LineLimits limits;
    limits.max_line_bytes = kMaxScriptLineBytes;
    limits.max_file_bytes = kMaxScriptBytes;
    limits.max_lines = 4 * kMaxScriptEvents;
    const Expected<void> read =
        read_lines_bounded(path, limits, [&](std::string_view line, std::uint64_t number) -> Expected<void> {
          if (line.find_first_not_of(" \t\r") != std::string_view::npos && ++events > kMaxScriptEvents) {
            return fail(ErrorKind::bad_input, "line " + std::to_string(number) + ": more than " +
                                                  std::to_string(kMaxScriptEvents) +
                                                  " events (the cap of an event script)");
          }
          text.append(line.data(), line.size());
          text += '\n';
          return {};
        });
    if (!read) return fail_with_prefix(name + ": ", read.error());
    Expected<EventScript> script = parse_event_script(text);
    if (!script) return fail_with_prefix(name + ": ", script.error());
    return script;
  } catch (const std::bad_alloc&) {  // a script within the bounds still allocates; out of memory is an answer
    return fail(ErrorKind::bad_input, name + ": out of memory reading the event script");
  }
}

// --- Writing ---

namespace {

// Each field the change names, in kSettingNames order: the one place the settings' names and number
// formats are written (set lines and STATE.json both use it).
void write_settings_fields(JsonWriter& json, const SettingsChange& change) {
  const TrackballSettings& s = change.values;
  for (const FieldName& f : kSettingNames) {
    if (!(change.fields & f.field)) continue;
    json.key(f.name);
    switch (f.field) {
      case setting_variant: json.value(name_of(s.mode)); break;
      case setting_angle: json.value(name_of(s.angle)); break;
      case setting_surface: json.value(name_of(s.surface)); break;
      case setting_ball: json.value(name_of(s.ball)); break;
      case setting_frame: json.value(name_of(s.frame)); break;
      case setting_spin: json.value(s.spin); break;
      case setting_skip_back_transform: json.value(s.skip_back_transform); break;
      case setting_up_axis: json.value(name_of(s.up_axis)); break;
      case setting_clamp_elevation: json.value(s.clamp_elevation); break;
      case setting_flick_min_deg_s: json.value_shortest_float(s.flick_min_deg_s); break;
      case setting_radius_fraction: json.value_shortest_float(s.radius_fraction); break;
      case setting_gain: json.value_shortest_float(s.gain); break;
      case setting_half_life_s: json.value_shortest_float(s.spin_half_life_s); break;
      case setting_max_spin_deg_s: json.value_shortest_float(s.max_spin_deg_s); break;
      case setting_snap_deg: json.value_shortest_float(s.snap_deg); break;
      case setting_snap_duration_s: json.value_shortest_float(s.snap_duration_s); break;
      case setting_interactive_frames: json.value(change.interactive_frames); break;
      default: json.null(); break;
    }
  }
}

void write_mods(JsonWriter& json, const Modifiers& m) {
  if (!m.shift && !m.ctrl && !m.alt) return;
  json.key("mods").begin_array();
  if (m.shift) json.value("shift");
  if (m.ctrl) json.value("ctrl");
  if (m.alt) json.value("alt");
  json.end_array();
}

void write_input_fields(JsonWriter& json, const InputEvent& e) {
  using T = InputEvent::Type;
  auto position = [&] {
    json.key("x").value_shortest_float(static_cast<float>(e.x));
    json.key("y").value_shortest_float(static_cast<float>(e.y));
  };
  switch (e.type) {
    case T::press:
    case T::release:
      position();
      if (e.button != MouseButton::left) json.key("button").value(name_of(e.button));
      write_mods(json, e.mods);
      break;
    case T::move: position(); break;
    case T::scroll:
      position();
      json.key("dy").value_shortest(e.scroll_y);
      write_mods(json, e.mods);
      break;
    case T::key:
      json.key("key").value(e.key);
      write_mods(json, e.mods);
      break;
    case T::orient:
      json.key("spec").value(e.text);
      if (!e.undo_step) json.key("undo").value(false);
      break;
    case T::drop: json.key("path").value(e.text); break;
    case T::resize:
      json.key("width").value(e.width);
      json.key("height").value(e.height);
      break;
  }
}

}  // namespace

std::string format_settings_object(const TrackballSettings& settings) {
  JsonWriter json(false);
  json.begin_object();
  write_settings_fields(json, change_all(settings));
  json.end_object();
  return json.str();
}

std::string format_script_event(const ScriptEvent& e) {
  JsonWriter json(false);
  json.begin_object();
  json.key("t").value_shortest(e.t_s);
  json.key("event").value(event_name(e));
  switch (e.kind) {
    case ScriptEvent::Kind::size:
      json.key("width").value(e.size.x);
      json.key("height").value(e.size.y);
      break;
    case ScriptEvent::Kind::view:
      json.key("x").value_shortest_float(e.viewport.x);
      json.key("y").value_shortest_float(e.viewport.y);
      json.key("width").value_shortest_float(e.viewport.z);
      json.key("height").value_shortest_float(e.viewport.w);
      if (e.tilt != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
        json.key("tilt").begin_array();
        for (float c : {e.tilt.w, e.tilt.x, e.tilt.y, e.tilt.z}) json.value_shortest_float(c);
        json.end_array();
      }
      break;
    case ScriptEvent::Kind::set: write_settings_fields(json, e.settings); break;
    case ScriptEvent::Kind::frame: break;
    case ScriptEvent::Kind::input: write_input_fields(json, e.input); break;
  }
  json.end_object();
  return json.str();
}

std::string format_event_script(const EventScript& script) {
  std::string out;
  for (const ScriptEvent& e : script.events) {
    out += format_script_event(e);
    out += '\n';
  }
  return out;
}

}  // namespace qv

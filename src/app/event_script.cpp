#include "app/event_script.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "json/json_parse.h"
#include "json/json_value.h"
#include "json/json_writer.h"

namespace qv {
namespace {

constexpr int k_max_window_side = 65536;
constexpr std::size_t k_max_file_bytes = 256u << 20;

// --- Names ---

struct EventName {
  ScriptEventType type;
  const char* name;
};
constexpr EventName k_event_names[] = {
    {ScriptEventType::size, "size"},       {ScriptEventType::set, "set"},     {ScriptEventType::press, "press"},
    {ScriptEventType::move, "move"},       {ScriptEventType::release, "release"},
    {ScriptEventType::frame, "frame"},     {ScriptEventType::key, "key"},
};

struct KeyName {
  ScriptKey key;
  const char* name;
};
constexpr KeyName k_key_names[] = {{ScriptKey::escape, "escape"}, {ScriptKey::undo, "undo"},
                                   {ScriptKey::redo, "redo"},     {ScriptKey::reset, "reset"},
                                   {ScriptKey::snap, "snap"}};

// The "set" fields in the order they are written.
struct FieldName {
  SettingField field;
  const char* name;
};
constexpr FieldName k_setting_names[] = {
    {setting_variant, "variant"},       {setting_angle, "angle"},
    {setting_surface, "surface"},       {setting_ball, "ball"},
    {setting_radius_fraction, "radius_fraction"}, {setting_gain, "gain"},
    {setting_spin, "spin"},             {setting_half_life_s, "half_life_s"},
    {setting_max_spin_deg_s, "max_spin_deg_s"},   {setting_snap_deg, "snap_deg"},
    {setting_frame, "frame"},           {setting_snap_duration_s, "snap_duration_s"},
};

std::string quoted(std::string_view s) { return json_quote(s); }

// --- Numbers: the shortest text that parses back to the same value ---

std::string shortest(double v) {
  char buf[40];
  // Whole numbers (pixels, sizes, most settings) print as integers, not "4.1e+02".
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string shortest(float v) {
  char buf[40];
  if (v == std::floor(v) && std::fabs(v) < 1e7f) {
    std::snprintf(buf, sizeof buf, "%.0f", static_cast<double>(v));
    return buf;
  }
  for (int precision = 1; precision <= 9; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return buf;
}

// --- Parsing one line ---

class LineParser {
 public:
  LineParser(const JsonValue& object, int line, std::string* error)
      : object_(object), line_(line), error_(error) {}

  bool fail(const std::string& message) {
    if (error_->empty()) *error_ = "line " + std::to_string(line_) + ": " + message;
    return false;
  }

  // Refuses any field not in `allowed` (nullptr-terminated), naming the event.
  bool only(std::initializer_list<const char*> allowed, const char* event) {
    for (const auto& [key, value] : object_.object) {
      bool known = false;
      for (const char* name : allowed) known = known || key == name;
      if (!known) return fail("unknown field " + quoted(key) + " in a " + event + " event");
    }
    return true;
  }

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

  bool position(glm::vec2* out) { return float_number("x", &out->x) && float_number("y", &out->y); }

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
      for (const FieldName& f : k_setting_names) {
        if (key == f.name) field = &f;
      }
      if (!field) return fail("unknown field " + quoted(key) + " in a set event");
      change->fields |= field->field;
      TrackballSettings& s = change->values;
      bool ok = true;
      switch (field->field) {
        case setting_variant:
          ok = choice("variant", parse_drag_mode, "absolute, incremental", &s.mode);
          break;
        case setting_angle: ok = choice("angle", parse_arc_angle, "single, doubled", &s.angle); break;
        case setting_surface:
          ok = choice("surface", parse_projection_surface, "sphere, bell, arcball", &s.surface);
          break;
        case setting_ball: ok = choice("ball", parse_ball_shape, "circle, ellipse", &s.ball); break;
        case setting_frame: ok = choice("frame", parse_rotation_frame, "world, object", &s.frame); break;
        case setting_spin:
          if (!value.is_bool()) return fail("\"spin\" must be true or false, not " + std::string(kind_name(value.kind)));
          s.spin = value.boolean;
          break;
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
  std::string* error_;
};

bool parse_mods(LineParser& p, const JsonValue* mods, Modifiers* out) {
  if (!mods) return true;
  if (!mods->is_array()) return p.fail("\"mods\" must be an array of \"shift\", \"ctrl\", \"alt\"");
  for (const JsonValue& m : mods->array) {
    if (!m.is_string()) return p.fail("\"mods\" must be an array of \"shift\", \"ctrl\", \"alt\"");
    if (m.string == "shift") out->shift = true;
    else if (m.string == "ctrl") out->ctrl = true;
    else if (m.string == "alt") out->alt = true;
    else return p.fail("unknown modifier " + quoted(m.string) + " (one of shift, ctrl, alt)");
  }
  return true;
}

// "line 1, column 7: expected ':'" from parse_json on one line becomes "line N, column 7: ...".
std::string relocate_json_error(const std::string& error, int line) {
  const std::string prefix = "line 1, ";
  const std::string rest = error.compare(0, prefix.size(), prefix) == 0 ? error.substr(prefix.size()) : error;
  return "line " + std::to_string(line) + ", " + rest;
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
}

const char* name_of(ScriptEventType type) {
  for (const EventName& e : k_event_names) {
    if (e.type == type) return e.name;
  }
  return "frame";
}

const char* name_of(ScriptKey key) {
  for (const KeyName& k : k_key_names) {
    if (k.key == key) return k.name;
  }
  return "escape";
}

EventScriptParseResult parse_event_script(std::string_view text) {
  EventScriptParseResult result;
  EventScript script;
  std::string error;
  TrackballSettings running;  // to check each set line's values in context
  bool pressed = false;
  int press_line = 0;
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
    const JsonParseResult json = parse_json(raw, 8);
    if (!json.value) {
      result.error = relocate_json_error(json.error, line);
      return result;
    }
    const JsonValue& obj = *json.value;
    LineParser p(obj, line, &error);
    auto failed = [&]() {
      result.error = error;
      return result;
    };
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
    const EventName* type = nullptr;
    for (const EventName& n : k_event_names) {
      if (event_name == n.name) type = &n;
    }
    if (!type) {
      p.fail("unknown event " + quoted(event_name) + " (one of size, set, press, move, release, frame, key)");
      return failed();
    }
    e.type = type->type;
    bool ok = true;
    switch (e.type) {
      case ScriptEventType::size: {
        double w, h;
        ok = p.only({"t", "event", "width", "height"}, "size") && p.number("width", &w) && p.number("height", &h);
        if (ok && (w != std::floor(w) || h != std::floor(h) || w < 1 || h < 1 || w > k_max_window_side ||
                   h > k_max_window_side)) {
          ok = p.fail("width and height must be whole numbers in [1, " + std::to_string(k_max_window_side) + "]");
        }
        if (ok) e.size = glm::ivec2(static_cast<int>(w), static_cast<int>(h));
        break;
      }
      case ScriptEventType::set:
        ok = p.settings(&e.settings);
        if (ok) {
          apply(e.settings, running);
          const std::string bad = validate(running);
          if (!bad.empty()) ok = p.fail(bad);
        }
        break;
      case ScriptEventType::press:
        ok = p.only({"t", "event", "x", "y", "mods"}, "press") && p.position(&e.position_px) &&
             parse_mods(p, obj.find("mods"), &e.mods);
        if (ok && pressed) ok = p.fail("press while already pressed (since line " + std::to_string(press_line) + ")");
        pressed = true;
        press_line = line;
        break;
      case ScriptEventType::move:
        ok = p.only({"t", "event", "x", "y"}, "move") && p.position(&e.position_px);
        break;
      case ScriptEventType::release:
        ok = p.only({"t", "event", "x", "y"}, "release") && p.position(&e.position_px);
        if (ok && !pressed) ok = p.fail("release without a press");
        pressed = false;
        break;
      case ScriptEventType::frame: ok = p.only({"t", "event"}, "frame"); break;
      case ScriptEventType::key: {
        std::string key;
        ok = p.only({"t", "event", "key"}, "key") && p.string("key", &key);
        if (ok) {
          const KeyName* k = nullptr;
          for (const KeyName& n : k_key_names) {
            if (key == n.name) k = &n;
          }
          if (!k) ok = p.fail("unknown key " + quoted(key) + " (one of escape, undo, redo, reset, snap)");
          else e.key = k->key;
        }
        break;
      }
    }
    if (!ok) return failed();
    script.events.push_back(e);
    if (end == text.size()) break;
  }
  result.script = std::move(script);
  return result;
}

EventScriptParseResult read_event_script_file(const std::string& path) {
  EventScriptParseResult result;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    result.error = path + ": cannot open the event script";
    return result;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.size() > k_max_file_bytes) {
    result.error = path + ": the event script is larger than 256 MiB";
    return result;
  }
  result = parse_event_script(s);
  if (!result.script) result.error = path + ": " + result.error;
  return result;
}

// --- Writing ---

namespace {

// `,"key":value` for each field the change names, in k_setting_names order: the one place the settings'
// names and number formats are written (set lines and STATE.json both use it).
void append_settings_fields(std::string& out, const SettingsChange& change) {
  const TrackballSettings& s = change.values;
  auto field = [&](const char* key, const std::string& value) {
    out += ",\"";
    out += key;
    out += "\":";
    out += value;
  };
  for (const FieldName& f : k_setting_names) {
    if (!(change.fields & f.field)) continue;
    switch (f.field) {
      case setting_variant: field(f.name, quoted(name_of(s.mode))); break;
      case setting_angle: field(f.name, quoted(name_of(s.angle))); break;
      case setting_surface: field(f.name, quoted(name_of(s.surface))); break;
      case setting_ball: field(f.name, quoted(name_of(s.ball))); break;
      case setting_frame: field(f.name, quoted(name_of(s.frame))); break;
      case setting_spin: field(f.name, s.spin ? "true" : "false"); break;
      case setting_radius_fraction: field(f.name, shortest(s.radius_fraction)); break;
      case setting_gain: field(f.name, shortest(s.gain)); break;
      case setting_half_life_s: field(f.name, shortest(s.spin_half_life_s)); break;
      case setting_max_spin_deg_s: field(f.name, shortest(s.max_spin_deg_s)); break;
      case setting_snap_deg: field(f.name, shortest(s.snap_deg)); break;
      case setting_snap_duration_s: field(f.name, shortest(s.snap_duration_s)); break;
      default: break;
    }
  }
}

}  // namespace

std::string format_settings_object(const TrackballSettings& settings) {
  std::string fields;
  append_settings_fields(fields, change_all(settings));
  fields[0] = '{';  // the first field's leading comma
  return fields + "}";
}

std::string format_script_event(const ScriptEvent& e) {
  std::string out = "{\"t\":" + shortest(e.t_s) + ",\"event\":\"" + name_of(e.type) + "\"";
  auto field = [&](const char* key, const std::string& value) {
    out += ",\"";
    out += key;
    out += "\":";
    out += value;
  };
  auto position = [&]() {
    field("x", shortest(e.position_px.x));
    field("y", shortest(e.position_px.y));
  };
  switch (e.type) {
    case ScriptEventType::size:
      field("width", std::to_string(e.size.x));
      field("height", std::to_string(e.size.y));
      break;
    case ScriptEventType::set:
      append_settings_fields(out, e.settings);
      break;
    case ScriptEventType::press: {
      position();
      std::string mods;
      if (e.mods.shift) mods += "\"shift\",";
      if (e.mods.ctrl) mods += "\"ctrl\",";
      if (e.mods.alt) mods += "\"alt\",";
      if (!mods.empty()) {
        mods.pop_back();
        field("mods", "[" + mods + "]");
      }
      break;
    }
    case ScriptEventType::move:
    case ScriptEventType::release: position(); break;
    case ScriptEventType::frame: break;
    case ScriptEventType::key: field("key", quoted(name_of(e.key))); break;
  }
  out += "}";
  return out;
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

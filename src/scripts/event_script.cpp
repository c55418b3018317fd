#include "scripts/event_script.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "fileio/bounded_lines.h"
#include "input/key_names.h"
#include "json/json_parse.h"
#include "json/json_value.h"
#include "json/json_writer.h"
#include "scripts/command_lines.h"
#include "text/printable.h"

namespace qv {
namespace {

constexpr const char* kEventList =
    "one of press, move, release, scroll, key, drop, resize, orient, camera, open, action, set, size, view, frame";

std::string quoted(std::string_view s) { return json_quote(s); }

std::string shortest(double v) {
  JsonWriter json(false);
  json.value_shortest(v);
  return json.str();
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
    case ScriptEvent::Kind::command: return command_name(event.command);
    case ScriptEvent::Kind::frame: return "frame";
    case ScriptEvent::Kind::input: return name_of(event.input.type);
  }
  return "frame";
}

namespace {

std::optional<InputEvent::Type> input_type_named(std::string_view name) {
  using T = InputEvent::Type;
  for (T t : {T::press, T::move, T::release, T::scroll, T::key, T::drop, T::resize})
    if (name == name_of(t)) return t;
  return std::nullopt;
}

}  // namespace

ScriptEvent script_event(const InputEvent& input) {
  ScriptEvent e;
  e.kind = ScriptEvent::Kind::input;
  e.t_s = input.time_s;
  e.input = input;
  return e;
}

ScriptEvent script_event(const ViewerCommand& command, double t_s) {
  ScriptEvent e;
  e.kind = ScriptEvent::Kind::command;
  e.t_s = t_s;
  e.command = command;
  return e;
}

Expected<EventScript> parse_event_script(std::string_view text) {
  EventScript script;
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
    } else if (is_command_event(event_name)) {
      e.kind = ScriptEvent::Kind::command;
      ok = parse_command_line(p, event_name, &e.command);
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
    case T::drop: json.key("path").value(e.text); break;
    case T::resize:
      json.key("width").value(e.width);
      json.key("height").value(e.height);
      break;
  }
}

}  // namespace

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
    case ScriptEvent::Kind::command: write_command_fields(json, e.command); break;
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

#include "scripts/command_lines.h"

#include <cmath>

#include "math/rotation_spec.h"
#include "scripts/settings_lines.h"

namespace qv {
namespace {

// "quat": [w, x, y, z], kept bit for bit (a typed float quaternion, no print and reparse): unit to 1e-3,
// as the trackball renormalises in float whatever it is given.
bool exact_quaternion(LineParser& p, glm::quat* out) {
  const JsonValue* v = p.object().find("quat");
  const char* why = "\"quat\" must be a unit quaternion [w, x, y, z]";
  if (!v->is_array() || v->array.size() != 4) return p.fail(why);
  float q[4];
  for (int i = 0; i < 4; ++i) {
    const JsonValue& c = v->array[std::size_t(i)];
    if (!c.is_number() || !std::isfinite(c.number) || std::fabs(c.number) > 1.0 + 1e-3) return p.fail(why);
    q[i] = static_cast<float>(c.number);
  }
  const glm::quat parsed(q[0], q[1], q[2], q[3]);
  if (!(std::fabs(glm::length(parsed) - 1.0f) <= 1e-3f)) return p.fail(why);
  *out = parsed;
  return true;
}

bool orientation(LineParser& p, SetOrientation* c) {
  if (!p.only({"t", "event", "spec", "quat", "undo"}, "orient")) return false;
  if (p.has("undo") && !p.boolean("undo", &c->undo_step)) return false;
  if (p.has("quat") == p.has("spec")) return p.fail("an orient event needs either \"spec\" or \"quat\"");
  if (p.has("quat")) return exact_quaternion(p, &c->orientation);
  std::string spec;
  if (!p.string("spec", &spec)) return false;
  const Expected<ParsedRotation> parsed = parse_rotation_spec(spec);
  if (!parsed) return p.fail("orient: " + parsed.error().message);
  c->orientation = glm::quat(parsed->rotation);
  return true;
}

bool action(LineParser& p, RunAction* c) {
  std::string name;
  if (!p.only({"t", "event", "action"}, "action") || !p.string("action", &name)) return false;
  const std::optional<ViewerAction> a = parse_viewer_action(name);
  if (!a)
    return p.fail("unknown action " + json_quote(name) +
                  " (undo, redo, reset, snap_canonical, ... as "
                  "docs/event-script.md lists)");
  if (is_host_action(*a)) return p.fail("the action " + json_quote(name) + " is the window's, not a script's");
  c->action = *a;
  return true;
}

}  // namespace

bool is_command_event(std::string_view event) {
  return event == "orient" || event == "camera" || event == "open" || event == "action" || event == "set";
}

bool parse_command_line(LineParser& p, std::string_view event, ViewerCommand* out) {
  if (event == "orient") {
    SetOrientation c;
    if (!orientation(p, &c)) return false;
    *out = c;
  } else if (event == "camera") {
    SelectCamera c;
    if (!p.only({"t", "event", "camera"}, "camera") || !p.integer("camera", -1, 1 << 20, &c.file_camera)) return false;
    *out = c;
  } else if (event == "open") {
    OpenFile c;
    if (!p.only({"t", "event", "path"}, "open") || !p.string("path", &c.path)) return false;
    if (c.path.empty()) return p.fail("an open event needs a non-empty \"path\"");
    *out = c;
  } else if (event == "action") {
    RunAction c;
    if (!action(p, &c)) return false;
    *out = c;
  } else {
    ChangeSettings c;
    if (!parse_settings_line(p, &c.change)) return false;
    *out = c;
  }
  return true;
}

void write_command_fields(JsonWriter& json, const ViewerCommand& command) {
  if (const auto* c = std::get_if<SetOrientation>(&command)) {
    json.key("quat").begin_array();
    for (float v : {c->orientation.w, c->orientation.x, c->orientation.y, c->orientation.z})
      json.value_shortest_float(v);
    json.end_array();
    if (!c->undo_step) json.key("undo").value(false);
  } else if (const auto* c = std::get_if<SelectCamera>(&command)) {
    json.key("camera").value(c->file_camera);
  } else if (const auto* c = std::get_if<OpenFile>(&command)) {
    json.key("path").value(c->path);
  } else if (const auto* c = std::get_if<RunAction>(&command)) {
    json.key("action").value(name_of(c->action));
  } else if (const auto* c = std::get_if<ChangeSettings>(&command)) {
    write_settings_fields(json, c->change);
  }
}

}  // namespace qv

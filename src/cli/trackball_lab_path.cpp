#include "cli/trackball_lab_path.h"

#include "scripts/event_script.h"
#include "text/printable.h"

namespace qv {

Expected<PointerPath> pointer_path_from_script(const std::string& path) {
  const Expected<EventScript> script = read_event_script_file(path);
  if (!script) return fail(ErrorKind::bad_input, script.error().message);
  PointerPath p;
  p.name = printable(path, 64);
  glm::vec2 origin(0.0f);
  bool dragging = false;
  for (const ScriptEvent& e : script->events) {
    if (!dragging && e.kind == ScriptEvent::Kind::size) {
      p.window = glm::vec2(e.size);
      origin = glm::vec2(0.0f);
    }
    if (!dragging && e.kind == ScriptEvent::Kind::view && e.viewport.z > 0.0f && e.viewport.w > 0.0f) {
      origin = glm::vec2(e.viewport.x, e.viewport.y);
      p.window = glm::vec2(e.viewport.z, e.viewport.w);
    }
    if (e.kind != ScriptEvent::Kind::input) continue;
    const InputEvent& in = e.input;
    const bool left = in.button == MouseButton::left;
    if (in.type == InputEvent::Type::press && left && !dragging) {
      dragging = true;
      p.points.push_back(in.position() - origin);
    } else if (dragging && in.type == InputEvent::Type::move) {
      p.points.push_back(in.position() - origin);
    } else if (dragging && in.type == InputEvent::Type::release && left) {
      p.points.push_back(in.position() - origin);
      return p;
    }
  }
  return fail(ErrorKind::bad_input, printable(path) + ": has no left-button drag (a press, moves and a release)");
}

}  // namespace qv

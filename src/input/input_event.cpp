#include "input/input_event.h"

namespace qv {

InputEvent pointer_event(InputEvent::Type type, double t_s, float x, float y) {
  InputEvent e;
  e.type = type;
  e.time_s = t_s;
  e.x = x;
  e.y = y;
  return e;
}

InputEvent key_event(const std::string& key, double t_s, Modifiers mods) {
  InputEvent e;
  e.type = InputEvent::Type::key;
  e.key = key;
  e.mods = mods;
  e.time_s = t_s;
  return e;
}

const char* name_of(InputEvent::Type type) {
  switch (type) {
    case InputEvent::Type::press: return "press";
    case InputEvent::Type::move: return "move";
    case InputEvent::Type::release: return "release";
    case InputEvent::Type::scroll: return "scroll";
    case InputEvent::Type::key: return "key";
    case InputEvent::Type::drop: return "drop";
    case InputEvent::Type::resize: return "resize";
  }
  return "move";
}

const char* name_of(MouseButton button) {
  switch (button) {
    case MouseButton::left: return "left";
    case MouseButton::right: return "right";
    case MouseButton::middle: return "middle";
  }
  return "left";
}

}  // namespace qv

#include "input/input_event.h"

namespace qv {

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

// modifiers.h: the keyboard modifiers held at a pointer press (Shift constrains the drag to an axis).
#pragma once

namespace qv {

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
};

}  // namespace qv

#include "viewer/key_bindings.h"

namespace qv {

const std::vector<KeyBinding>& key_bindings() {
  using A = ViewerAction;
  static const std::vector<KeyBinding> bindings = {
      {"escape", false, false, A::cancel, "Esc", "cancel the drag or spin (restores its start); else close the help"},
      {"q", false, true, A::quit, "Ctrl+Q", "quit (so does the window's close button)"},
      {"r", false, false, A::reset, "R", "reset orientation, camera and the arbitrary-axis turn"},
      {"z", false, true, A::undo, "Ctrl+Z", "undo the last orientation change (drag, view, reset, snap, typed value)"},
      {"u", false, false, A::undo, "U", "undo"},
      {"y", false, true, A::redo, "Ctrl+Y", "redo"},
      {"z", true, true, A::redo, "Ctrl+Shift+Z", "redo"},
      {"s", false, false, A::snap_canonical, "S", "snap to the nearest of the 24 axis-aligned orientations"},
      {"t", false, false, A::upright, "T", "upright: the nearest orientation with the up axis vertical (no roll)"},
      {"1", false, false, A::view_front, "1", "turn the front (+Z) forward: the identity (V to see it straight on)"},
      {"2", false, false, A::view_back, "2", "turn the back (-Z) forward"},
      {"3", false, false, A::view_right, "3", "turn the right side (+X) forward"},
      {"4", false, false, A::view_left, "4", "turn the left side (-X) forward"},
      {"5", false, false, A::view_top, "5", "turn the top (+Y) forward"},
      {"6", false, false, A::view_bottom, "6", "turn the bottom (-Y) forward"},
      {"m", false, false, A::cycle_mode, "M", "trackball mode: absolute / incremental / turntable"},
      {"a", false, false, A::cycle_angle_rule, "A", "angle rule: single / doubled (Shoemake)"},
      {"b", false, false, A::cycle_surface, "B", "surface: sphere / Bell's sheet / arcball"},
      {"e", false, false, A::toggle_ellipse, "E", "ball: circle / ellipse"},
      {"p", false, false, A::toggle_spin, "P", "spin after release on / off"},
      {"f", false, false, A::cycle_frame, "F", "drag axis in world / object frame"},
      {"x", false, false, A::toggle_axis_snap, "X", "snap the drag axis to coordinate axes (10 degrees) on / off"},
      {"o", false, false, A::toggle_overlay, "O", "trackball overlay on / off"},
      {"l", false, false, A::toggle_shading, "L", "lighting: PBR materials / flat teaching shading"},
      {"c", false, false, A::cycle_camera, "C", "camera: the framing, then each camera of the model file"},
      {"v", false, false, A::toggle_camera_angle, "V",
       "view: three-quarter / straight on (the camera turns, not the model)"},
      {"tab", false, false, A::toggle_panels, "Tab", "panels on / off"},
      {"h", false, false, A::toggle_help, "H", "this help"},
      {"f1", false, false, A::toggle_help, "F1", "this help"},
      {"f12", false, false, A::screenshot, "F12", "screenshot with panels (PNG in the Model panel's folder)"},
      {"f12", true, false, A::screenshot_no_panels, "Shift+F12", "screenshot without panels"},
      {"f9", false, false, A::toggle_recording, "F9", "start / stop recording an event script (there too)"},
      {"f5", false, false, A::reload, "F5", "reload the model"},
      {"equal", false, false, A::zoom_in, "+", "zoom in"},
      {"minus", false, false, A::zoom_out, "-", "zoom out"},
  };
  return bindings;
}

const KeyBinding* find_binding(const std::string& key, Modifiers mods) {
  for (const KeyBinding& b : key_bindings())
    if (key == b.key && mods.shift == b.shift && mods.ctrl == b.ctrl) return &b;
  return nullptr;
}

}  // namespace qv

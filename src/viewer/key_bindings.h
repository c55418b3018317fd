// key_bindings.h: every key the viewer answers to, in one table: the viewer dispatches from it and the
// help overlay (H or F1) lists it, so the two cannot disagree.
#pragma once

#include <string>
#include <vector>

#include "input/input_event.h"

namespace qv {

enum class ViewerAction {
  cancel,
  quit,
  reset,
  undo,
  redo,
  snap_canonical,
  upright,
  view_front,
  view_back,
  view_left,
  view_right,
  view_top,
  view_bottom,
  cycle_mode,
  cycle_angle_rule,
  cycle_surface,
  toggle_ellipse,
  toggle_spin,
  cycle_frame,
  toggle_axis_snap,
  toggle_overlay,
  toggle_shading,
  cycle_camera,
  toggle_camera_angle,
  toggle_panels,
  toggle_help,
  screenshot,
  screenshot_no_panels,
  toggle_recording,
  reload,
  zoom_in,
  zoom_out,
};

struct KeyBinding {
  const char* key;  // InputEvent::key name
  bool shift;
  bool ctrl;
  ViewerAction action;
  const char* label;  // shown in the help overlay, e.g. "Ctrl+Z"
  const char* description;
};

const std::vector<KeyBinding>& key_bindings();

// The action bound to a key event, or nullptr.
const KeyBinding* find_binding(const std::string& key, Modifiers mods);

}  // namespace qv

// quaternion_space_panel.h: the Quaternion space panel: where the current orientation's unit quaternion q
// and its antipode -q lie on S3, drawn as two balls (quaternion_space.h: w >= 0 on the left, w <= 0 on
// the right, each the vector parts |v| <= 1, seen obliquely with their x, y, z axes), the trail of the
// current drag, every interpolation method's path (the Interpolation panel's keys, in its colours), and
// the 720 degree belt trick: the model turned twice about the view's vertical, a 360 degree turn ending
// at -q and 720 at q. Drawn with ImGui's draw list; no GL.
#pragma once

#include <vector>

#include "lessons/quaternion_space.h"
#include "ui/panel_context.h"

namespace qv {

struct PanelState;

struct QuaternionSpaceState {
  std::vector<glm::dquat> drag_trail;  // the current (or last) drag's orientations, as the trackball had them
  bool was_dragging = false;
  bool show_paths = true;  // the interpolation methods' paths
  BeltTrick belt;
};

// Every frame: records the drag's trail and plays the belt trick (which drives the orientation).
void update_quaternion_space(const PanelContext& context, QuaternionSpaceState& state, PanelOutput& out);

void draw_quaternion_space_panel(const PanelContext& context, PanelState& state, PanelOutput& out);

}  // namespace qv

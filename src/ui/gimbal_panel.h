// gimbal_panel.h: the Euler gimbals panel, the lecture's (G. Zachmann, "Rotationen", Computer-Graphik I,
// University of Bremen) EulerAnglesViz demo in one panel: a preset (gimbal_presets.h) says what the three
// sliders are, each labelled by its axis and by what that axis is on the model; the margin to gimbal
// lock is always shown. Animation: orientations 1 and 2 as typed triples with "set from current", a
// speed per second, and Animate, which lerps the typed triples (euler_demo.h). Gimbals: the three
// nested rings around the model, outer ring largest (outer and inner turn yellow when they align), and
// a four-gimbal mode that draws the three-gimbal set and a four-gimbal set (four_gimbals.h) one above
// the other on the same orientation, so one locks where the other does not.
#pragma once

#include "ui/panel_context.h"
#include "ui/panel_state.h"

namespace qv {

void draw_gimbal_panel(const PanelContext& context, PanelState& state, PanelOutput& out);

// Every frame, even with the panel collapsed: plays the animation; while the panel is open (hidden by Tab
// counts as open) shows the model in the preset's frame (PanelOutput::model_frame), and when "display
// gimbals" or the four-gimbal mode is on, puts the rings (solid, lit, each labelled with its axis and
// angle) in the scene and asks for the gimbal view.
void update_gimbal_panel(const PanelContext& context, PanelState& state, PanelOutput& out);

// The preset the panel is in (its convention from the shared combo for GimbalPresetKind::convention).
GimbalPreset current_gimbal_preset(const PanelState& state);

// The camera's tilt while the rings show (camera.h's CameraState::tilt): the scene seen from above and to
// the side, so that no ring of the zero pose is edge-on.
glm::quat gimbal_view_tilt();
// The tilt the panels' output asks for: the gimbal view, and with the lecture's frame its up (+z) turned
// up on the screen (seen from behind the aircraft, above and to the side); otherwise the camera angle's.
glm::quat panel_view_tilt(const PanelOutput& out, CameraAngle angle);

// Where the four-gimbal mode puts its two copies, for a model of bounding radius `radius`: in a viewport
// wider than tall three gimbals on the left and four on the right, else three above and four below.
// Offsets from the pivot, and the scale of each copy.
inline constexpr float kGimbalPairScale = 0.38f;
glm::vec3 gimbal_pair_offset(bool four, float radius, float viewport_aspect = 0.75f);

}  // namespace qv

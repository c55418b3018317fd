// panels.h: every panel for one frame (between ImGui::NewFrame and ImGui::Render), laid out by
// panel_layout.h: Trackball and Orientation on the left; Euler gimbals, Interpolation, Quaternion space,
// Arbitrary axis, Change of basis, Drift and Model on the right (a strip of tabs in a narrow window). Trackball and
// Orientation start open, the others collapsed. The layout (state.panel_layout.layout: the 3D viewport,
// the status line, each panel's place) is computed whether or not the panels show. Also runs what
// animates or draws in the scene with the panels collapsed or hidden (interpolation playback, comparison
// ghosts, the Euler demo), and the gimbal rings while the Euler gimbals panel is open.
#pragma once

#include <vector>

#include "ui/panel_context.h"
#include "ui/panel_layout.h"
#include "ui/panel_state.h"

namespace qv {

// Window titles (tests and the docs' screenshots name them).
inline constexpr const char* kPanelTitles[] = {"Trackball", "Orientation",     "Euler gimbals",
                                               "Model",     "Interpolation",   "Arbitrary axis",
                                               "Drift",     "Change of basis", "Quaternion space"};

// Every panel in stacking order (down the left edge, then down the right; the tabs' order when narrow):
// the order of state.panel_layout.layout.panels.
const std::vector<PanelSlot>& panel_slots();

void draw_panels(PanelContext& context, PanelState& state, PanelOutput& out);

}  // namespace qv

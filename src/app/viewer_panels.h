// viewer_panels.h: the viewer's Dear ImGui windows for one frame (between ImGuiLayer::begin_frame and
// end_frame_and_draw): the panels, the help overlay and the status line.
#pragma once

#include "app/viewer.h"

namespace qv {

void draw_viewer_panels(Viewer& viewer, float dt_s);

}  // namespace qv

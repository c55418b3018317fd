// trackball_panel.h: the Trackball panel: every TrackballSettings field (variant, angle rule, surface,
// circle or ellipse, radius, gain, spin and half-life, axis snap and its frame), the Shift constraint's
// state, rotate-object vs orbit-camera, the overlay toggle, and undo / redo / reset / snap; then the
// lecture's sections (trackball_lessons.h): its trackball in one click, the closed loop, and skipping the
// back-transform. Edits a copy of the settings and reports trackball_changed only when validate() accepts it.
#pragma once

#include "ui/panel_context.h"
#include "ui/trackball_lessons.h"

namespace qv {

void draw_trackball_panel(PanelContext& context, TrackballLessonState& lessons, PanelOutput& out);

}  // namespace qv

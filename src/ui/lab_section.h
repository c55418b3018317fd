// lab_section.h: the Lab section of the Trackball panel. "compare this drag" replays the viewer's last
// trackball drag through every variant (lab/trackball_lab.h) from the orientation it started at, and shows
// the lab's table and, as small multiples, where each variant would have left the model: its axes x
// (red), y (green) and z (blue) as the camera sees them, nearer ones drawn last.
#pragma once

#include <optional>

#include "lab/trackball_lab.h"
#include "ui/panel_context.h"

namespace qv {

struct LabSectionState {
  std::optional<LabResult> result;  // the last comparison, kept until the next one
};

void draw_lab_section(const PanelContext& context, LabSectionState& state);

}  // namespace qv

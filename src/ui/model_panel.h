// model_panel.h: the Model panel: the file, its counts and bounds, warnings and the last error; open a
// path (or a recent file) and reload. Opening is the host's job: the panel only asks (open_path, reload).
#pragma once

#include "ui/panel_context.h"
#include "ui/panel_state.h"

namespace qv {

void draw_model_panel(const PanelContext& context, ModelPanelState& state, PanelOutput& out);

}  // namespace qv

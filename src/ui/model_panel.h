// model_panel.h: the Model panel: the file, its counts and bounds, warnings and the last error; open a
// path (or a recent file) and reload; the folder screenshots and recordings go to. Opening and writing
// are the host's job: the panel only asks (open_path, reload) and keeps the folder.
#pragma once

#include <string>

#include "ui/panel_context.h"
#include "ui/panel_state.h"

namespace qv {

void draw_model_panel(const PanelContext& context, ModelPanelState& state, PanelOutput& out);

// The folder F12 and F9 write to: the one chosen in the panel, else the host's default.
const std::string& output_folder_in_use(const ModelPanelState& state);

// A typed folder as an absolute, normal path: "~" and "~/x" under `home`, a relative one under the
// current folder; "" stays "" (back to the default).
std::string typed_folder(const std::string& text, const std::string& home);

}  // namespace qv

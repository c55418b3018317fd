// drift_panel.h: the Drift panel: runs drift_experiment.h on demand and plots ||R R^T - I|| and
// ||q| - 1| over the steps on a log scale, with and without correction.
#pragma once

#include "ui/panel_state.h"

namespace qv {

void draw_drift_panel(DriftPanelState& state);

}  // namespace qv

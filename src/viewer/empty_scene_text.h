// empty_scene_text.h: why a model that loaded draws nothing, in one sentence the 3D view shows where the
// model would be (a warning under the Model panel's collapsed list is easy to miss). Pure: from the
// loader's summary only.
#pragma once

#include <string>

#include "gltf/model_summary.h"

namespace qv {

// Empty when the model draws something (a triangle, a line or a point).
std::string empty_scene_text(const ModelSummary& summary);

}  // namespace qv

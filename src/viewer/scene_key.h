// scene_key.h: the fingerprint of a frame's scene draw parameters (scene_params.h). A frame whose key
// equals the last drawn one shows the scene layer again instead of drawing the model again
// (frame_composition.h). The key is derived from every member of SceneDrawParams, visited without being
// named (aggregate_fields.h): a parameter added to the struct is in the key with no edit here.
#pragma once

#include <cstdint>

#include "viewer/scene_params.h"

namespace qv {

std::uint64_t scene_key(const SceneDrawParams& params);

}  // namespace qv

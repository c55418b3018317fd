// decode_draco.h: KHR_draco_mesh_compression. Each primitive with the extension has its stream decoded
// by libdraco; the decoded attributes and triangles are written, in the component types their accessors
// declare, to a new buffer with one bufferView per attribute, and the primitive is pointed at new
// accessors over them (the file's accessors carry only count, type and bounds). Counts must agree with
// the accessors: decoded vertices with every attribute's count, triangles x 3 with the indices' count.
// The counts the stream's header declares are checked first (draco_header.h), before libdraco sizes
// anything from them: against the accessors, at most 256 triangles and vertices per byte of stream, and
// libdraco's working memory (64 bytes per triangle) within the byte cap.
// validate_model.h then checks the result like any plain primitive. Errors name the primitive:
// "meshes[0].primitives[0]: KHR_draco_mesh_compression: decoded 24 vertices but POSITION's accessor 1 has 20".
// Internal to gltf/: includes tinygltf.
#pragma once

#include <cstdint>
#include <string>

#include <tiny_gltf.h>

#include "error/error.h"

namespace qv {

// `budget_bytes` bounds the decoded bytes (the load's byte cap). A bad_input error (without the file
// name) for a stream that does not decode or disagrees with its accessors.
Expected<void> decode_draco_primitives(std::uint64_t budget_bytes, tinygltf::Model* model);

}  // namespace qv

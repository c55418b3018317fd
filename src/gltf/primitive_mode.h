// primitive_mode.h: glTF 2.0's mesh.primitive.mode values (POINTS 0 ... TRIANGLE_FAN 6; absent means
// TRIANGLES), the one set of names gltf/ compares and writes modes with. tinygltf's TINYGLTF_MODE_* macros
// hold the same numbers (checked in validate_model.cpp); gltf/ does not use them.
#pragma once

namespace qv {

enum : int {
  kModePoints = 0,
  kModeLines = 1,
  kModeLineLoop = 2,
  kModeLineStrip = 3,
  kModeTriangles = 4,
  kModeTriangleStrip = 5,
  kModeTriangleFan = 6,
};

}  // namespace qv

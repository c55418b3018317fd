// representation_storage.h: how many floats each representation of a rotation stores, the storage row of the
// lecture's comparison table (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen: matrix
// 16 floats (perhaps 12), Euler angles 3, quaternion 4, axis + angle 3). The counts are the sizes of the GLM
// types that hold them, divided by sizeof(float), so they are what the program stores, not a figure copied.
#pragma once

#include <optional>
#include <vector>

namespace qv {

struct RepresentationStorage {
  const char* key;             // "matrix_4x4", ...: the JSON key
  const char* stored_as;       // the GLM type(s) and what they hold
  int floats;                  // measured: sizeof / sizeof(float)
  std::optional<int> lecture;  // the lecture's figure; none where its table has no entry
};

// matrix_4x4, matrix_3x4, matrix_3x3, euler, quaternion, axis_angle, rotation_vector.
std::vector<RepresentationStorage> representation_storage();

}  // namespace qv

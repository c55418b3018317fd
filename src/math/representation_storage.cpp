#include "math/representation_storage.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace qv {

namespace {

template <typename T>
constexpr int floats_in() {
  static_assert(sizeof(T) % sizeof(float) == 0, "a representation is a whole number of floats");
  return static_cast<int>(sizeof(T) / sizeof(float));
}

struct AxisAngleFloats {  // what an axis + angle pair is made of
  glm::vec3 axis;
  float angle;
};

}  // namespace

std::vector<RepresentationStorage> representation_storage() {
  return {
      {"matrix_4x4", "glm::mat4, the homogeneous matrix a shader takes", floats_in<glm::mat4>(), 16},
      {"matrix_3x4",
       "glm::mat4x3, three rows of four: the 4x4 without its constant last row (the lecture's \"perhaps 12\")",
       floats_in<glm::mat4x3>(), 12},
      {"matrix_3x3", "glm::mat3, the rotation alone", floats_in<glm::mat3>(), std::nullopt},
      {"euler", "glm::vec3, three angles (the convention is not stored)", floats_in<glm::vec3>(), 3},
      {"quaternion", "glm::quat (w, x, y, z)", floats_in<glm::quat>(), 4},
      {"axis_angle", "glm::vec3 unit axis + float angle", floats_in<AxisAngleFloats>(), 3},
      {"rotation_vector", "glm::vec3 axis * angle (the lecture's 3 floats for axis + angle fit here)",
       floats_in<glm::vec3>(), std::nullopt},
  };
}

}  // namespace qv

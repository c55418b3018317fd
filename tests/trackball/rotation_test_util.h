// rotation_test_util.h: comparing rotations in tests, in double, with formulas that stay accurate at tiny
// angles (acos near 1 does not): q and -q are the same rotation.
#pragma once

#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace qv::test {

// The angle in radians, [0, pi], of the rotation taking a to b.
inline double rotation_angle(const glm::quat& a, const glm::quat& b) {
  const glm::dquat d = glm::dquat(b) * glm::conjugate(glm::dquat(a));
  const double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return 2.0 * std::atan2(s, std::fabs(d.w));
}

inline double rotation_angle(const glm::quat& q) { return rotation_angle(glm::quat(1, 0, 0, 0), q); }

inline double deg(double rad) { return rad * 180.0 / 3.14159265358979323846; }
inline double rad(double deg) { return deg * 3.14159265358979323846 / 180.0; }

inline bool is_finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

inline double norm_error(const glm::quat& q) {
  return std::fabs(std::sqrt(double(q.w) * q.w + double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z) - 1.0);
}

}  // namespace qv::test

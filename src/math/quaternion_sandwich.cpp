#include "math/quaternion_sandwich.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "math/axis_angle.h"

namespace qv {

QuaternionSandwich quaternion_sandwich(const glm::dquat& q, const glm::dvec3& v) {
  QuaternionSandwich s;
  s.q = q;
  s.pure = glm::dquat(0.0, v.x, v.y, v.z);
  s.left = q * s.pure;
  s.result = s.left * glm::conjugate(q);
  const AxisAngle axis_angle = quat_to_axis_angle(q);
  s.angle_rad = axis_angle.angle_rad;
  s.axis = axis_angle.axis;
  s.axis_defined = axis_angle.axis_defined;
  if (!s.axis_defined) {
    s.split_sum = v;  // phi = 0: v' = v whatever the axis
    return s;
  }
  const glm::dvec3& r = s.axis;
  s.r_cross_v = glm::cross(r, v);
  const glm::dvec3 r_cross_r_cross_v = glm::cross(r, s.r_cross_v);
  s.along = v + r_cross_r_cross_v;
  s.across = -r_cross_r_cross_v;
  s.sin_term = std::sin(s.angle_rad) * s.r_cross_v;
  s.cos_term = std::cos(s.angle_rad) * s.across;
  s.split_sum = s.along + s.sin_term + s.cos_term;
  return s;
}

}  // namespace qv

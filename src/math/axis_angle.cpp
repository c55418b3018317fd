#include "math/axis_angle.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "math/quaternion.h"

namespace qv {

std::optional<glm::dvec3> try_unit_vector(const glm::dvec3& axis) {
  if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z)) return std::nullopt;
  double largest = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
  if (largest == 0.0) return std::nullopt;
  glm::dvec3 scaled = axis / largest;  // exact for a power-of-two largest; otherwise one rounding each
  return scaled / glm::length(scaled);
}

bool direction_defined(const glm::dvec3& v) { return try_unit_vector(v).has_value(); }

bool rotation_axis_defined(const glm::dquat& q) { return direction_defined(glm::dvec3(q.x, q.y, q.z)); }

glm::dquat axis_angle_to_quat(const glm::dvec3& axis, double angle_rad) {
  std::optional<glm::dvec3> unit = try_unit_vector(axis);
  if (!unit || !std::isfinite(angle_rad)) return glm::dquat(1.0, 0.0, 0.0, 0.0);
  return glm::angleAxis(angle_rad, *unit);
}

glm::dquat axis_angle_to_quat(const AxisAngle& axis_angle) {
  return axis_angle_to_quat(axis_angle.axis, axis_angle.angle_rad);
}

AxisAngle quat_to_axis_angle(const glm::dquat& q) {
  glm::dquat c = canonical(q);
  glm::dvec3 xyz(c.x, c.y, c.z);
  AxisAngle out;
  std::optional<glm::dvec3> unit = try_unit_vector(xyz);
  out.axis_defined = unit.has_value();  // = rotation_axis_defined(c)
  if (!out.axis_defined) return out;    // identity: keep the placeholder (1, 0, 0)
  out.axis = *unit;
  out.angle_rad = 2.0 * std::atan2(glm::dot(xyz, *unit), c.w);  // |xyz| without its square underflowing
  return out;
}

glm::dquat rotvec_to_quat(const glm::dvec3& rotvec) {
  double angle = glm::length(rotvec);
  double half = 0.5 * angle;
  // sin(half)/angle; the Taylor series 1/2 - half^2/12 is exact to double precision below 1e-4.
  double scale = half < 1e-4 ? 0.5 - half * half / 12.0 : std::sin(half) / angle;
  return glm::dquat(std::cos(half), scale * rotvec.x, scale * rotvec.y, scale * rotvec.z);
}

glm::dvec3 quat_to_rotvec(const glm::dquat& q) {
  glm::dquat c = canonical(q);
  glm::dvec3 xyz(c.x, c.y, c.z);
  double sin_half = glm::length(xyz);
  if (sin_half == 0.0) return glm::dvec3(0.0);
  double angle = 2.0 * std::atan2(sin_half, c.w);
  return xyz * (angle / sin_half);
}

}  // namespace qv

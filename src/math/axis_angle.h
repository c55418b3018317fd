// axis_angle.h: axis + angle and the rotation vector (Euler vector: direction = axis, length = angle in
// radians), and their conversions to and from unit quaternions. Right-handed: a positive angle turns
// counter-clockwise when the axis points at the viewer. Angles in radians.
#pragma once

#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace qv {

struct AxisAngle {
  glm::dvec3 axis{1.0, 0.0, 0.0};  // unit length
  double angle_rad = 0.0;          // in [0, pi] when produced by the functions below
  bool axis_defined = true;        // false for the identity: `axis` is then a placeholder, not an axis
};

// Whether a vector names a direction: false for the zero vector and a non-finite one. The one test behind
// every "undefined" axis the program shows (a rotation's, and each of the matrix decomposition's sources).
bool direction_defined(const glm::dvec3& v);

// Whether the rotation q (any non-zero length) has an axis: false exactly when its vector part is zero,
// the identity (angle 0), where every axis is as good as any other.
bool rotation_axis_defined(const glm::dquat& q);

// axis / |axis|, scaled by its largest component first so that neither 1e-200 nor 1e200 under- or
// overflows in the square; nothing for the zero vector or a non-finite one.
std::optional<glm::dvec3> try_unit_vector(const glm::dvec3& axis);

// The rotation by angle_rad about axis (any non-zero length; normalised by try_unit_vector). A zero or non-finite axis
// gives the identity: no rotation is better than a NaN.
glm::dquat axis_angle_to_quat(const glm::dvec3& axis, double angle_rad);
glm::dquat axis_angle_to_quat(const AxisAngle& axis_angle);

// Unit q -> axis + angle with angle in [0, pi] (q and -q give the same answer). The angle is
// 2*atan2(|xyz|, |w|), accurate for tiny angles where 2*acos(w) is not. At angle 0 the axis is
// undefined: axis_defined is false and (1, 0, 0) is the placeholder (Eigen's AngleAxis returns the same); at exactly pi
// both axis signs are the same rotation and the canonical() quaternion's axis is returned.
AxisAngle quat_to_axis_angle(const glm::dquat& q);

// Rotation vector v (radians) -> unit quaternion (cos(|v|/2), sin(|v|/2) v/|v|), with the series for
// sin(x)/x near 0 so that tiny vectors stay accurate. The zero vector is the identity.
glm::dquat rotvec_to_quat(const glm::dvec3& rotvec);

// Unit q -> rotation vector with length in [0, pi] (the shortest one: the logarithm map, doubled).
glm::dvec3 quat_to_rotvec(const glm::dquat& q);

}  // namespace qv

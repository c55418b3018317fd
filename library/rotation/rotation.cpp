// The public Rotation (include/quatview/rotation.h) on the rotation maths of src/math: every function
// here wraps one of math's, so the library and the program compute the same numbers.
#include <quatview/rotation.h>

#include <cmath>
#include <string>

#include "math/axis_angle.h"
#include "math/euler.h"
#include "math/interpolation.h"
#include "math/quaternion.h"
#include "math/rotation_about_line.h"
#include "math/rotation_matrix.h"
#include "math/rotation_spec.h"
#include "text/printable.h"

namespace qv {
namespace {

Result<EulerConvention> convention_named(std::string_view name) {
  if (std::optional<EulerConvention> convention = parse_euler_convention(name)) return *convention;
  return Result<EulerConvention>::failure("bad Euler convention " + quoted_printable(name) +
                                          " (three of x, y, z, neighbours different, all uppercase for "
                                          "intrinsic or all lowercase for extrinsic: XYZ, zxz, ...)");
}

}  // namespace

const char* library_version() { return QUATVIEW_VERSION_STRING; }

Rotation Rotation::from_quat(const glm::dquat& q) { return Rotation(normalize_or_identity(q)); }

Rotation Rotation::from_wxyz(const std::array<double, 4>& wxyz) {
  return from_quat(glm::dquat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]));
}

Rotation Rotation::from_axis_angle(const glm::dvec3& axis, double angle_rad) {
  return from_quat(axis_angle_to_quat(axis, angle_rad));
}

Rotation Rotation::from_rotation_vector(const glm::dvec3& rotvec) { return from_quat(rotvec_to_quat(rotvec)); }

Result<Rotation> Rotation::from_matrix(const glm::dmat3& m) {
  const RotationCheck check = check_rotation(m);
  if (!check.ok) return Result<Rotation>::failure("not a rotation matrix: " + check.error);
  const std::optional<glm::dmat3> nearest = nearest_rotation(m);
  if (!nearest) return Result<Rotation>::failure("not a rotation matrix: it is singular");
  return Rotation(matrix_to_quat(*nearest));
}

Result<Rotation> Rotation::from_euler(std::string_view convention, const glm::dvec3& angles_rad) {
  const Result<EulerConvention> named = convention_named(convention);
  if (!named) return Result<Rotation>::failure(named.error());
  return from_quat(euler_to_quat(angles_rad, *named));
}

Result<Rotation> Rotation::from_euler_deg(std::string_view convention, const glm::dvec3& angles_deg) {
  const Result<EulerConvention> named = convention_named(convention);
  if (!named) return Result<Rotation>::failure(named.error());
  return from_quat(euler_degrees_to_quat(angles_deg, *named));
}

Result<Rotation> Rotation::parse(std::string_view spec) {
  const Expected<ParsedRotation> parsed = parse_rotation_spec(spec);
  if (!parsed) return Result<Rotation>::failure(parsed.error().message);
  return Rotation(parsed->rotation);  // unit already, and kept bit for bit so that spec() round-trips
}

std::array<double, 4> Rotation::wxyz() const { return {q_.w, q_.x, q_.y, q_.z}; }

Rotation::AxisAngle Rotation::axis_angle() const {
  const qv::AxisAngle a = quat_to_axis_angle(q_);
  return {a.axis, a.angle_rad};
}

glm::dvec3 Rotation::rotation_vector() const { return quat_to_rotvec(q_); }

glm::dmat3 Rotation::matrix() const { return quat_to_matrix(q_); }

Result<Rotation::Euler> Rotation::euler(std::string_view convention) const {
  const Result<EulerConvention> named = convention_named(convention);
  if (!named) return Result<Euler>::failure(named.error());
  const EulerAngles angles = quat_to_euler(q_, *named);
  return Euler{angles.angles_rad, angles.gimbal_lock};
}

std::string Rotation::spec() const { return format_quat_spec(q_); }

glm::dvec3 Rotation::apply(const glm::dvec3& v) const { return q_ * v; }

Rotation Rotation::inverse() const { return Rotation(glm::conjugate(q_)); }

double Rotation::angle_to(const Rotation& other) const { return angle_between(q_, other.q_); }

Rotation operator*(const Rotation& a, const Rotation& b) { return Rotation::from_quat(a.quat() * b.quat()); }

std::vector<std::string> euler_conventions() {
  std::vector<std::string> names;
  for (const EulerConvention& convention : all_euler_conventions()) names.push_back(convention.name());
  return names;
}

Rotation slerp(const Rotation& a, const Rotation& b, double t) {
  return Rotation::from_quat(slerp(a.quat(), b.quat(), t));
}

Rotation nlerp(const Rotation& a, const Rotation& b, double t) {
  return Rotation::from_quat(nlerp(a.quat(), b.quat(), t));
}

Rotation bezier(const Rotation& q0, const Rotation& q1, const Rotation& q2, const Rotation& q3, double t) {
  return Rotation::from_quat(bezier(q0.quat(), q1.quat(), q2.quat(), q3.quat(), t));
}

glm::dmat4 rotation_about_line(const glm::dvec3& point, const glm::dvec3& axis, double angle_rad) {
  const bool finite =
      std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z) && std::isfinite(angle_rad);
  if (!finite) return glm::dmat4(1.0);  // the identity, as for a zero axis: never a NaN
  return rotation_about_line_quaternion(point, axis, angle_rad);
}

}  // namespace qv

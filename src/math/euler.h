// euler.h: Euler angles in all 12 axis sequences, each intrinsic or extrinsic: 24 conventions.
//
// Naming (scipy.spatial.transform.Rotation, also Shuster's and Diebel's usage): three letters name the
// axes in the order the rotations are applied; uppercase = intrinsic (each turn about the body's already
// rotated axes), lowercase = extrinsic (about the fixed world axes). Angles (a, b, c) belong to the
// letters in order. So, with R_x(t) the elementary rotation about x by t:
//   "XYZ" (a, b, c):  R = R_x(a) R_y(b) R_z(c)      (intrinsic: product written in letter order)
//   "xyz" (a, b, c):  R = R_z(c) R_y(b) R_x(a)      (extrinsic: later turns multiply on the left)
// hence intrinsic "ABC" with (a, b, c) equals extrinsic "cba" with (c, b, a). Worked example: the
// roll/pitch/yaw matrix R(r, p, y) = R_z(y) R_x(p) R_y(r) is "ZXY" with (y, p, r), or "yxz" with (r, p, y).
// Tait-Bryan sequences use three different axes (XYZ, ...): the middle angle is in [-90, 90] degrees and
// gimbal lock is at +-90. Proper Euler sequences repeat the first axis (ZXZ, ...): the middle angle is in
// [0, 180] and gimbal lock is at 0 and 180. First and third angles are in [-180, 180]. Radians here.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace qv {

struct EulerConvention {
  int axes[3] = {0, 1, 2};  // 0 = x, 1 = y, 2 = z, in the order the rotations are applied
  bool intrinsic = true;

  // "XYZ" / "zxz": the text parse_euler_convention accepts.
  std::string name() const;
  // Tait-Bryan (three different axes) vs proper Euler (first == third).
  bool is_proper() const { return axes[0] == axes[2]; }
  bool operator==(const EulerConvention& other) const;
  bool operator!=(const EulerConvention& other) const { return !(*this == other); }
};

// Three letters from x, y, z, all uppercase (intrinsic) or all lowercase (extrinsic), neighbours
// different. Nothing for anything else ("XXY", "XyZ", "abc", "XY").
std::optional<EulerConvention> parse_euler_convention(std::string_view text);

// The 24 conventions: the 12 sequences intrinsic (XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ), then
// the same 12 extrinsic.
const std::vector<EulerConvention>& all_euler_conventions();

// The angles (radians, one per letter of the convention) -> unit quaternion, as the product of the
// three elementary quaternions in the order the header comment gives.
glm::dquat euler_to_quat(const glm::dvec3& angles_rad, const EulerConvention& convention);
glm::quat euler_to_quat(const glm::vec3& angles_rad, const EulerConvention& convention);

// The same rotation built literally from the three elementary 3x3 matrices (an independent route, used
// to check euler_to_quat and to show the textbook product).
glm::dmat3 euler_to_matrix(const glm::dvec3& angles_rad, const EulerConvention& convention);

// Angles typed in degrees (one per letter), each reduced exactly into (-360, 360] first
// (reduce_degrees_keeping_sign, degrees.h), so 1e20 degrees is the 280 it is and a triple lerped through
// 180 keeps its quaternion's sign (the path on S3 has no jump). What the command line and the panels use
// for typed triples.
glm::dquat euler_degrees_to_quat(const glm::dvec3& angles_deg, const EulerConvention& convention);

// Elementary rotation matrix about axis 0/1/2 by angle_rad.
glm::dmat3 elementary_rotation(int axis, double angle_rad);

struct EulerAngles {
  glm::dvec3 angles_rad{0.0};  // one per letter; ranges as in the header comment
  // The middle angle is within kGimbalLockTolerance of a singular value: the first and third axes are
  // (anti)parallel and only their sum (or difference) is defined. The third angle is then set to 0 and the
  // first carries the whole turn, so the triple still rebuilds the same rotation.
  bool gimbal_lock = false;
};

// Radians from the singular middle angle within which gimbal lock is reported (scipy uses 1e-7 too).
inline constexpr double kGimbalLockTolerance = 1e-7;

// How far the middle angle is from its nearest singular value, in [0, pi/2] radians: 0 at gimbal lock.
// Tait-Bryan: pi/2 - |remainder(middle, pi)| (singular at +-90 degrees); proper: |remainder(middle, pi)|
// (singular at 0 and 180). Any middle angle, extracted or typed (remainder makes 270 the same as -90).
double gimbal_margin_rad(double middle_rad, const EulerConvention& convention);

// Unit q -> Euler angles in the convention, directly from the quaternion (Bernardes & Viollet, "Quaternion
// to Euler angles conversion: a direct, general and computationally efficient method", PLoS ONE 17(11),
// 2022, the algorithm scipy >= 1.11 uses). euler_to_quat(result) == +-q for every q and convention.
EulerAngles quat_to_euler(const glm::dquat& q, const EulerConvention& convention);

struct EulerAnglesF {
  glm::vec3 angles_rad{0.0f};
  bool gimbal_lock = false;
};
// Float: computed in double and rounded once.
EulerAnglesF quat_to_euler(const glm::quat& q, const EulerConvention& convention);

}  // namespace qv

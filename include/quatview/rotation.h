// quatview/rotation.h: rotations on GLM, the library quatview::rotation (GLM only; link
// quatview::rotation or `pkg-config quatview-rotation`). A Rotation is a unit quaternion in double;
// everything that makes one gives a unit quaternion, never a NaN: degenerate input (a zero axis, a zero
// or non-finite quaternion) is the identity, and input that can be wrong (a matrix, a convention, a text
// spec) returns a Result with a sentence instead.
//
// Conventions:
//   - Quaternions are scalar first wherever quatview stores, reads or prints them: (w, x, y, z) in
//     wxyz(), from_wxyz(), glm::dquat's constructor and the text "quat:w,x,y,z". (GLM's memory order
//     is x, y, z, w; index a glm::quat by .w, .x, .y, .z, never by position.)
//   - Right-handed: a positive angle turns counter-clockwise when the axis points at the viewer.
//     Angles in radians unless the name says _deg.
//   - Matrices act on column vectors (v' = R v); GLM storage is column-major (m[column][row]).
//   - q and -q are the same rotation: compare rotations with angle_to(), never component by component.
//   - a * b is b first, then a (as matrices multiply).
//   - Euler conventions are three letters naming the axes in the order the turns are applied:
//     uppercase intrinsic (about the turned body axes), lowercase extrinsic (about the fixed axes).
//     "XYZ" with (a, b, c) is R = Rx(a) Ry(b) Rz(c); "xyz" with (a, b, c) is Rz(c) Ry(b) Rx(a).
//     The roll/pitch/yaw matrix R = Rz(yaw) Rx(pitch) Ry(roll) is "yxz" with (roll, pitch, yaw).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <quatview/export.h>
#include <quatview/result.h>
#include <quatview/version.h>

#ifdef GLM_FORCE_QUAT_DATA_WXYZ
#error "quatview's libraries are built with GLM's default quaternion layout; do not define GLM_FORCE_QUAT_DATA_WXYZ"
#endif

namespace qv {

// The version of the library linked (QUATVIEW_VERSION_STRING is that of the headers): "0.1.0".
QUATVIEW_API const char* library_version();

class QUATVIEW_API Rotation {
 public:
  struct AxisAngle {
    glm::dvec3 axis{1.0, 0.0, 0.0};  // unit; (1, 0, 0) for the identity, where any axis is right
    double angle_rad = 0.0;          // in [0, pi]
  };
  struct Euler {
    glm::dvec3 angles_rad{0.0};  // one per letter: first and third in [-pi, pi]; the middle in
                                 // [-pi/2, pi/2] (three different axes) or [0, pi] (first == third)
    // The middle angle is within 1e-7 rad of gimbal lock: the first and third axes line up and only their
    // sum or difference is defined; the third angle is then 0 and the first carries the whole turn.
    bool gimbal_lock = false;
  };

  Rotation() = default;  // the identity

  // --- Never fail (degenerate input is the identity) ---
  // q / |q|; a zero, tiny (|q| < 1e-150) or non-finite q is the identity.
  static Rotation from_quat(const glm::dquat& q);
  static Rotation from_wxyz(const std::array<double, 4>& wxyz);
  // angle_rad about axis (any non-zero length; normalised without overflow or underflow).
  static Rotation from_axis_angle(const glm::dvec3& axis, double angle_rad);
  // The rotation vector: direction = axis, length = angle in radians.
  static Rotation from_rotation_vector(const glm::dvec3& rotvec);

  // --- Can fail: a Result with the reason ---
  // A rotation matrix within 1e-6 of orthogonal with determinant +1 (7 significant digits pass), projected
  // onto the nearest rotation; anything else (a reflection, a scaled or non-finite matrix) fails.
  static Result<Rotation> from_matrix(const glm::dmat3& m);
  // Euler angles in one of the 24 conventions (euler_conventions()); fails on any other text.
  static Result<Rotation> from_euler(std::string_view convention, const glm::dvec3& angles_rad);
  // The same with degrees, each reduced exactly mod 360 first (1e20 degrees is exactly 280).
  static Result<Rotation> from_euler_deg(std::string_view convention, const glm::dvec3& angles_deg);
  // The text forms of `quatview rotation` (docs/rotation.md), angles in degrees:
  //   quat:w,x,y,z  axis:x,y,z:DEG  rotvec:x,y,z  euler:SEQ:a,b,c  rpy:R,P,Y  ypr:Y,P,R
  //   matrix:r00,r01,...,r22 (row-major)  basis:u1,u2,u3;v1,v2,v3;w1,w2,w3 (the images of x, y, z)
  static Result<Rotation> parse(std::string_view spec);

  // --- The same rotation in every representation ---
  const glm::dquat& quat() const { return q_; }  // unit, as made (q or -q: both are this rotation)
  std::array<double, 4> wxyz() const;            // (w, x, y, z) of quat()
  AxisAngle axis_angle() const;                  // accurate near 0 (atan2, not acos)
  glm::dvec3 rotation_vector() const;            // length in [0, pi]
  glm::dmat3 matrix() const;
  // Fails only for a convention that is not one of the 24.
  Result<Euler> euler(std::string_view convention) const;
  // "quat:w,x,y,z" with 17 significant digits: parse() gives back exactly this quaternion.
  std::string spec() const;

  // --- Operations ---
  glm::dvec3 apply(const glm::dvec3& v) const;  // R v
  Rotation inverse() const;
  // The angle in [0, pi] of the rotation from this one to other (0 for q and -q), accurate to 1e-15 near 0.
  double angle_to(const Rotation& other) const;

 private:
  explicit Rotation(const glm::dquat& unit_q) : q_(unit_q) {}
  glm::dquat q_{1.0, 0.0, 0.0, 0.0};
};

// b first, then a; renormalised.
QUATVIEW_API Rotation operator*(const Rotation& a, const Rotation& b);

// The 24 Euler conventions: the 12 sequences intrinsic (XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ),
// then the same 12 extrinsic (lowercase).
QUATVIEW_API std::vector<std::string> euler_conventions();

// --- Interpolation from a (t = 0) to b (t = 1) along the shorter arc; t outside [0, 1] extrapolates ---
// Constant angular speed about one axis (Shoemake 1985).
QUATVIEW_API Rotation slerp(const Rotation& a, const Rotation& b, double t);
// The same great arc, normalised linear interpolation: cheaper, slower at the ends, faster in the middle.
QUATVIEW_API Rotation nlerp(const Rotation& a, const Rotation& b, double t);
// The cubic Bezier curve on q0..q3 by De Casteljau's construction with slerp: q0 at t = 0, q3 at t = 1.
QUATVIEW_API Rotation bezier(const Rotation& q0, const Rotation& q1, const Rotation& q2, const Rotation& q3, double t);

// The 4x4 rigid motion turning angle_rad about the line through `point` along `axis` (any non-zero
// length): v -> p + q (v - p) q*, for points (w = 1). A zero or non-finite axis gives the identity.
QUATVIEW_API glm::dmat4 rotation_about_line(const glm::dvec3& point, const glm::dvec3& axis, double angle_rad);

}  // namespace qv

// rotation_matrix.h: 3x3 rotation matrices on GLM. GLM is column-major: m[c][r] is row r of column c;
// matrices act on column vectors (v' = R v). A rotation matrix is orthogonal (R R^T = I) with det +1.
// Conversions to and from unit quaternions, validation with a stated tolerance, a nearest-rotation
// projection for slightly noisy matrices, the matrix built from a basis, and the lecture's (G. Zachmann, "Rotationen",
// Computer-Graphik I, University of Bremen) trace/adjugate route to axis + angle.
#pragma once

#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "math/axis_angle.h"

namespace qv {

// Accepted deviation for check_rotation: max |(R R^T - I)_ij| and |det R - 1|. Matrices typed with 7 or
// more significant digits pass (0.7071068 is 1.2e-8 from 1/sqrt 2); 0.7071 (1.4e-4) does not.
inline constexpr double kRotationTolerance = 1e-6;

struct RotationCheck {
  double orthogonality_error = 0.0;  // max |(R R^T - I)_ij|
  double frobenius_error = 0.0;      // ||R R^T - I|| (Frobenius)
  double det = 1.0;
  bool ok = true;
  std::string error;  // when !ok: which property fails and by how much, one sentence
};

// Checks R R^T = I and det = +1 within tolerance; a non-finite entry fails too.
RotationCheck check_rotation(const glm::dmat3& m, double tolerance = kRotationTolerance);

// The matrix whose columns are u, v, w (the images of x, y, z). Not checked: call check_rotation.
glm::dmat3 matrix_from_basis(const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& w);

// Nearest rotation in the Frobenius norm: the orthogonal polar factor, by Higham's Newton iteration
// X <- (X + X^-T) / 2 (quadratic convergence). Nothing when m is not finite or det(m) <= 1e-12 (no
// rotation is near a singular or reflecting matrix; that is not noise).
std::optional<glm::dmat3> nearest_rotation(const glm::dmat3& m);

// Unit quaternion -> rotation matrix (glm::mat3_cast of the normalised quaternion).
glm::dmat3 quat_to_matrix(const glm::dquat& q);
glm::mat3 quat_to_matrix(const glm::quat& q);

// Rotation matrix -> canonical() unit quaternion by Shepperd's largest-diagonal method (glm::quat_cast
// divides by the largest of 4w^2, 4x^2, 4y^2, 4z^2, so no branch loses precision, even at 180 degrees).
glm::dquat matrix_to_quat(const glm::dmat3& m);
glm::quat matrix_to_quat(const glm::mat3& m);

// The adjugate (transposed cofactor matrix): adj(A) A = A adj(A) = det(A) I.
glm::dmat3 adjugate(const glm::dmat3& m);

// The lecture's decomposition of a rotation matrix into axis + angle, every intermediate kept so that it
// can be shown. trace(R) = 1 + 2 cos(theta) gives cos(theta); the axis n is a column of
// adj(R - I) = (2 - 2 cos theta) n n^T (every column is a multiple of n; the one with the largest diagonal
// entry, the largest |n_j|, is taken). The skew part R - R^T = 2 sin(theta) [n]x adds what makes the
// answer accurate at every angle:
//   - theta = atan2(sin, cos) with sin(theta) = |vec(R - R^T)| / 2, good to ~1e-16 rad everywhere, where
//     acos of the trace alone is not: near 0 and 180 degrees an error of 1e-16 in the trace becomes
//     ~1e-8 rad (acos(1 - x) ~ sqrt(2x)), and 1e-7 degrees from either end is invisible to it;
//   - the axis's sign (the adjugate gives n n^T, blind to it);
//   - below 90 degrees, the axis itself: the adjugate, proportional to 1 - cos(theta) ~ theta^2 / 2, is
//     built from R's diagonal minus 1, so it keeps only ~1e-16 / theta^2 of relative precision, while
//     vec(R - R^T) comes from entries of size theta and keeps ~1e-16. From 90 degrees on the adjugate
//     column is the better one (vec(R - R^T) vanishes at 180) and is used.
// At exactly 180 degrees the sign is not in the matrix and the axis whose first non-zero component is
// positive is taken (as canonical() does for quaternions). At the identity the axis is undefined.
struct TraceDecomposition {
  double trace = 3.0;
  double cos_theta = 1.0;       // (trace - 1) / 2, clamped to [-1, 1]
  double sin_theta = 0.0;       // |vec(R - R^T)| / 2
  double angle_rad = 0.0;       // atan2(sin_theta, cos_theta), in [0, pi]
  double acos_angle_rad = 0.0;  // acos(cos_theta): the trace alone, for comparison
  glm::dmat3 r_minus_i{0.0};
  glm::dmat3 adjugate{0.0};                 // adj(R - I)
  int column = 0;                           // the column of adjugate with the largest diagonal entry
  glm::dvec3 adjugate_axis{1.0, 0.0, 0.0};  // that column, normalised, signed
  glm::dvec3 skew_axis{1.0, 0.0, 0.0};      // vec(R - R^T), normalised
  glm::dvec3 axis{1.0, 0.0, 0.0};           // the answer: adjugate_axis from 90 degrees on, skew_axis below
  bool axis_defined = false;                // false at the identity (both sources are zero)
  bool skew_axis_defined = false;           // false where R - R^T = 0: the identity and exactly 180 degrees
  bool adjugate_axis_defined = false;       // false where adj(R - I) = 0: the identity
  bool axis_from_skew = false;
  bool sign_from_skew = false;  // false at 180 degrees, where the sign rule above applies
};
TraceDecomposition decompose_rotation_matrix(const glm::dmat3& r);

// decompose_rotation_matrix's axis and angle ((1, 0, 0) and 0 at the identity).
AxisAngle matrix_to_axis_angle_trace(const glm::dmat3& r);

}  // namespace qv

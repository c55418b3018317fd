#include "math/rotation_matrix.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "math/quaternion.h"

namespace qv {

RotationCheck check_rotation(const glm::dmat3& m, double tolerance) {
  RotationCheck check;
  glm::dmat3 gram = m * glm::transpose(m) - glm::dmat3(1.0);
  double sum_sq = 0.0;
  bool finite = true;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      finite = finite && std::isfinite(m[c][r]);
      check.orthogonality_error = std::max(check.orthogonality_error, std::abs(gram[c][r]));
      sum_sq += gram[c][r] * gram[c][r];
    }
  }
  check.frobenius_error = std::sqrt(sum_sq);
  check.det = glm::determinant(m);
  char buf[200];
  if (!finite) {
    check.ok = false;
    check.error = "the matrix has a non-finite entry";
  } else if (!(check.orthogonality_error <= tolerance)) {
    check.ok = false;
    std::snprintf(buf, sizeof buf,
                  "the matrix is not orthogonal: max |(R R^T - I)_ij| = %.3g exceeds the tolerance %.3g",
                  check.orthogonality_error, tolerance);
    check.error = buf;
  } else if (!(std::abs(check.det - 1.0) <= tolerance)) {
    check.ok = false;
    std::snprintf(buf, sizeof buf,
                  "the matrix is not a rotation: det = %.17g, more than %.3g from +1 (det -1 is a reflection)",
                  check.det, tolerance);
    check.error = buf;
  }
  return check;
}

glm::dmat3 matrix_from_basis(const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& w) {
  return glm::dmat3(u, v, w);  // GLM's constructor takes columns
}

std::optional<glm::dmat3> nearest_rotation(const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      if (!std::isfinite(m[c][r])) return std::nullopt;
    }
  }
  // Scale-invariant singularity test: det relative to the cube of the Frobenius norm / sqrt 3.
  double norm = std::sqrt(glm::dot(m[0], m[0]) + glm::dot(m[1], m[1]) + glm::dot(m[2], m[2])) / std::sqrt(3.0);
  if (!(norm > 0.0)) return std::nullopt;
  glm::dmat3 x = m / norm;
  if (!(glm::determinant(x) > 1e-12)) return std::nullopt;
  for (int i = 0; i < 100; ++i) {
    glm::dmat3 next = 0.5 * (x + glm::transpose(glm::inverse(x)));
    double change = 0.0;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) change = std::max(change, std::abs(next[c][r] - x[c][r]));
    }
    x = next;
    if (change < 1e-15) break;
  }
  return x;
}

glm::dmat3 quat_to_matrix(const glm::dquat& q) { return glm::mat3_cast(normalize_or_identity(q)); }

glm::mat3 quat_to_matrix(const glm::quat& q) { return glm::mat3_cast(normalize_or_identity(q)); }

glm::dquat matrix_to_quat(const glm::dmat3& m) { return canonical(normalize_or_identity(glm::quat_cast(m))); }

glm::quat matrix_to_quat(const glm::mat3& m) { return glm::quat(matrix_to_quat(glm::dmat3(m))); }

glm::dmat3 adjugate(const glm::dmat3& m) {
  glm::dvec3 c0 = m[0], c1 = m[1], c2 = m[2];
  glm::dvec3 r0 = glm::cross(c1, c2), r1 = glm::cross(c2, c0), r2 = glm::cross(c0, c1);
  // The rows of adj(m) are the cross products of m's columns: then adj(m) m = [r_i . c_j] = det(m) I.
  return glm::transpose(glm::dmat3(r0, r1, r2));
}

TraceDecomposition decompose_rotation_matrix(const glm::dmat3& r) {
  TraceDecomposition d;
  d.trace = r[0][0] + r[1][1] + r[2][2];
  d.cos_theta = std::clamp(0.5 * (d.trace - 1.0), -1.0, 1.0);
  // vec(R - R^T) = 2 sin(theta) n; GLM's r[c][row].
  glm::dvec3 skew(r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]);
  d.sin_theta = 0.5 * glm::length(skew);
  d.angle_rad = std::atan2(d.sin_theta, d.cos_theta);
  d.acos_angle_rad = std::acos(d.cos_theta);
  d.r_minus_i = r - glm::dmat3(1.0);
  d.adjugate = adjugate(d.r_minus_i);
  for (int j = 1; j < 3; ++j) {
    if (d.adjugate[j][j] > d.adjugate[d.column][d.column]) d.column = j;
  }
  std::optional<glm::dvec3> from_skew = try_unit_vector(skew);
  if (from_skew) d.skew_axis = *from_skew;
  std::optional<glm::dvec3> from_adjugate = try_unit_vector(d.adjugate[d.column]);
  if (from_adjugate && d.adjugate[d.column][d.column] > 0.0) {
    d.adjugate_axis = *from_adjugate;
    // The skew part fixes the sign unless it is rounding noise (180 degrees: sin = 0).
    double along = glm::dot(skew, d.adjugate_axis);
    d.sign_from_skew = std::abs(along) > 8.0 * 2.220446049250313e-16;
    if (d.sign_from_skew) {
      if (along < 0.0) d.adjugate_axis = -d.adjugate_axis;
    } else {
      glm::dvec3& n = d.adjugate_axis;
      double first = n.x != 0.0 ? n.x : (n.y != 0.0 ? n.y : n.z);
      if (first < 0.0) n = -n;
    }
    d.adjugate_axis += glm::dvec3(0.0);  // -0 -> 0
  } else {
    from_adjugate.reset();
  }
  d.axis_from_skew = from_skew && (d.cos_theta > 0.0 || !from_adjugate);
  if (d.axis_from_skew) {
    d.axis = d.skew_axis;
    d.sign_from_skew = true;
  } else if (from_adjugate) {
    d.axis = d.adjugate_axis;
  }
  d.skew_axis_defined = from_skew.has_value();
  d.adjugate_axis_defined = from_adjugate.has_value();
  d.axis_defined = d.skew_axis_defined || d.adjugate_axis_defined;
  return d;
}

AxisAngle matrix_to_axis_angle_trace(const glm::dmat3& r) {
  TraceDecomposition d = decompose_rotation_matrix(r);
  AxisAngle out;
  if (!d.axis_defined) return out;
  out.axis = d.axis;
  out.axis_defined = true;
  out.angle_rad = d.angle_rad;
  return out;
}

}  // namespace qv

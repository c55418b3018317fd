#include "math/euler.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "math/degrees.h"
#include "math/quaternion.h"
#include "math/rotation_matrix.h"

namespace qv {

std::string EulerConvention::name() const {
  std::string out;
  for (int axis : axes) out += static_cast<char>((intrinsic ? 'X' : 'x') + axis);
  return out;
}

bool EulerConvention::operator==(const EulerConvention& other) const {
  return axes[0] == other.axes[0] && axes[1] == other.axes[1] && axes[2] == other.axes[2] &&
         intrinsic == other.intrinsic;
}

std::optional<EulerConvention> parse_euler_convention(std::string_view text) {
  if (text.size() != 3) return std::nullopt;
  bool upper = text[0] >= 'X' && text[0] <= 'Z';
  EulerConvention out;
  out.intrinsic = upper;
  for (int i = 0; i < 3; ++i) {
    char base = upper ? 'X' : 'x';
    if (text[i] < base || text[i] > base + 2) return std::nullopt;
    out.axes[i] = text[i] - base;
  }
  if (out.axes[0] == out.axes[1] || out.axes[1] == out.axes[2]) return std::nullopt;
  return out;
}

const std::vector<EulerConvention>& all_euler_conventions() {
  static const std::vector<EulerConvention> all = [] {
    const char* sequences[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
    std::vector<EulerConvention> out;
    for (bool intrinsic : {true, false}) {
      for (const char* sequence : sequences) {
        EulerConvention convention = *parse_euler_convention(sequence);
        convention.intrinsic = intrinsic;
        out.push_back(convention);
      }
    }
    return out;
  }();
  return all;
}

namespace {

glm::dquat elementary_quat(int axis, double angle_rad) {
  glm::dquat q(std::cos(0.5 * angle_rad), 0.0, 0.0, 0.0);
  q[axis] = std::sin(0.5 * angle_rad);  // GLM indexes a quaternion as x, y, z, w
  return q;
}

double wrap_pi(double angle) {
  if (angle < -glm::pi<double>()) return angle + 2.0 * glm::pi<double>();
  if (angle > glm::pi<double>()) return angle - 2.0 * glm::pi<double>();
  return angle;
}

}  // namespace

glm::dquat euler_to_quat(const glm::dvec3& angles_rad, const EulerConvention& convention) {
  glm::dquat q0 = elementary_quat(convention.axes[0], angles_rad[0]);
  glm::dquat q1 = elementary_quat(convention.axes[1], angles_rad[1]);
  glm::dquat q2 = elementary_quat(convention.axes[2], angles_rad[2]);
  return convention.intrinsic ? q0 * q1 * q2 : q2 * q1 * q0;
}

glm::quat euler_to_quat(const glm::vec3& angles_rad, const EulerConvention& convention) {
  return glm::quat(euler_to_quat(glm::dvec3(angles_rad), convention));
}

glm::dquat euler_degrees_to_quat(const glm::dvec3& angles_deg, const EulerConvention& convention) {
  glm::dvec3 rad(degrees_to_radians_keeping_sign(angles_deg[0]), degrees_to_radians_keeping_sign(angles_deg[1]),
                 degrees_to_radians_keeping_sign(angles_deg[2]));
  return euler_to_quat(rad, convention);
}

double gimbal_margin_rad(double middle_rad, const EulerConvention& convention) {
  double r = std::abs(std::remainder(middle_rad, glm::pi<double>()));  // in [0, pi/2]
  return convention.is_proper() ? r : std::max(0.0, 0.5 * glm::pi<double>() - r);
}

glm::dmat3 elementary_rotation(int axis, double angle_rad) {
  double c = std::cos(angle_rad), s = std::sin(angle_rad);
  int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane turned: i -> j by +90 degrees
  glm::dmat3 m(1.0);
  m[i][i] = c;
  m[j][j] = c;
  m[i][j] = s;  // column i, row j: the image of e_i gains +s along e_j
  m[j][i] = -s;
  return m;
}

glm::dmat3 euler_to_matrix(const glm::dvec3& angles_rad, const EulerConvention& convention) {
  glm::dmat3 r0 = elementary_rotation(convention.axes[0], angles_rad[0]);
  glm::dmat3 r1 = elementary_rotation(convention.axes[1], angles_rad[1]);
  glm::dmat3 r2 = elementary_rotation(convention.axes[2], angles_rad[2]);
  return convention.intrinsic ? r0 * r1 * r2 : r2 * r1 * r0;
}

EulerAngles quat_to_euler(const glm::dquat& q_in, const EulerConvention& convention) {
  const double pi = glm::pi<double>();
  glm::dquat q = normalize_or_identity(q_in);
  // The method is written for extrinsic sequences; intrinsic "ABC" is extrinsic "cba" with the angles
  // reversed, so reverse the axes and write the results back in reverse order.
  bool extrinsic = !convention.intrinsic;
  int i = extrinsic ? convention.axes[0] : convention.axes[2];
  int j = convention.axes[1];
  int k = extrinsic ? convention.axes[2] : convention.axes[0];
  bool proper = i == k;
  if (proper) k = 3 - i - j;                   // the axis not in the sequence
  int sign = (i - j) * (j - k) * (k - i) / 2;  // +1 for an even permutation of (x, y, z), -1 for odd

  double qv[3] = {q.x, q.y, q.z};
  double a, b, c, d;
  if (proper) {
    a = q.w;
    b = qv[i];
    c = qv[j];
    d = qv[k] * sign;
  } else {
    // A Tait-Bryan sequence is a proper one about (i, j, k) after a 90-degree turn about j.
    a = q.w - qv[j];
    b = qv[i] + qv[k] * sign;
    c = qv[j] + q.w;
    d = qv[k] * sign - qv[i];
  }

  int first = extrinsic ? 0 : 2, third = extrinsic ? 2 : 0;
  EulerAngles out;
  glm::dvec3& angles = out.angles_rad;
  angles[1] = 2.0 * std::atan2(std::hypot(c, d), std::hypot(a, b));
  bool at_zero = std::abs(angles[1]) <= kGimbalLockTolerance;
  bool at_pi = std::abs(angles[1] - pi) <= kGimbalLockTolerance;
  double half_sum = std::atan2(b, a);
  double half_diff = std::atan2(d, c);
  if (!at_zero && !at_pi) {
    angles[first] = half_sum - half_diff;
    angles[third] = half_sum + half_diff;
  } else {
    // Gimbal lock: only first +- third is defined. Put it all in the first angle of the user's
    // convention, third = 0.
    out.gimbal_lock = true;
    angles[2] = 0.0;
    angles[0] = at_zero ? 2.0 * half_sum : 2.0 * half_diff * (extrinsic ? -1.0 : 1.0);
  }
  if (!proper) {
    angles[third] *= sign;
    angles[1] -= 0.5 * pi;
  }
  for (int n = 0; n < 3; ++n) angles[n] = wrap_pi(angles[n]) + 0.0;  // + 0.0 turns -0 into 0 for printing
  return out;
}

EulerAnglesF quat_to_euler(const glm::quat& q, const EulerConvention& convention) {
  EulerAngles angles = quat_to_euler(glm::dquat(q), convention);
  return {glm::vec3(angles.angles_rad), angles.gimbal_lock};
}

}  // namespace qv

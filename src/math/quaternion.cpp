#include "math/quaternion.h"

#include <algorithm>
#include <cmath>

namespace qv {

namespace {

template <typename T>
T angle_between_impl(const glm::qua<T>& a, const glm::qua<T>& b) {
  // For unit a, b at dot = cos(phi): |a - b| = 2 sin(phi/2), |a + b| = 2 cos(phi/2), so this is
  // 4 * phi/2 = 2*acos(dot), accurate at every angle. The sign flip makes q and -q equal.
  glm::qua<T> near_b = glm::dot(a, b) < T(0) ? -b : b;
  glm::qua<T> diff = a - near_b, sum = a + near_b;
  return T(4) * std::atan2(std::sqrt(glm::dot(diff, diff)), std::sqrt(glm::dot(sum, sum)));
}

}  // namespace

double angle_between(const glm::dquat& a, const glm::dquat& b) { return angle_between_impl(a, b); }

float angle_between(const glm::quat& a, const glm::quat& b) { return angle_between_impl(a, b); }

bool is_finite(const glm::dquat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

std::optional<glm::dquat> try_normalize(const glm::dquat& q) {
  if (!is_finite(q)) return std::nullopt;
  // Scale by the largest component first so that |q|^2 neither overflows nor underflows.
  double largest = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  if (!(largest >= 1e-150)) return std::nullopt;
  glm::dquat scaled = q / largest;
  return scaled / std::sqrt(glm::dot(scaled, scaled));
}

glm::dquat normalize_or_identity(const glm::dquat& q) {
  return try_normalize(q).value_or(glm::dquat(1.0, 0.0, 0.0, 0.0));
}

glm::quat normalize_or_identity(const glm::quat& q) {
  return glm::quat(normalize_or_identity(glm::dquat(q)));
}

glm::dquat canonical(const glm::dquat& q) {
  bool flip = q.w < 0.0;
  if (q.w == 0.0) {
    double first = q.x != 0.0 ? q.x : (q.y != 0.0 ? q.y : q.z);
    flip = first < 0.0;
  }
  glm::dquat out = flip ? -q : q;
  if (out.w == 0.0) out.w = 0.0;  // turn -0 into +0 so the printed text is unique
  return out;
}

glm::dquat same_hemisphere(const glm::dquat& a, const glm::dquat& b) {
  return glm::dot(a, b) < 0.0 ? -b : b;
}

}  // namespace qv

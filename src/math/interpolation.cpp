#include "math/interpolation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include "math/axis_angle.h"
#include "math/quaternion.h"
#include "math/rotation_matrix.h"

namespace qv {

glm::dquat euler_lerp(const glm::dvec3& a_rad, const glm::dvec3& b_rad, const EulerConvention& convention, double t) {
  return euler_to_quat(a_rad + t * (b_rad - a_rad), convention);
}

glm::dquat euler_lerp(const glm::dquat& a, const glm::dquat& b, const EulerConvention& convention, double t) {
  return euler_lerp(quat_to_euler(a, convention).angles_rad, quat_to_euler(b, convention).angles_rad, convention, t);
}

glm::dmat3 matrix_lerp_raw(const glm::dmat3& a, const glm::dmat3& b, double t) { return a * (1.0 - t) + b * t; }

std::optional<glm::dquat> matrix_lerp_projected(const glm::dquat& a, const glm::dquat& b, double t) {
  std::optional<glm::dmat3> projected = nearest_rotation(matrix_lerp_raw(quat_to_matrix(a), quat_to_matrix(b), t));
  if (!projected) return std::nullopt;
  return same_hemisphere(nlerp(a, b, t), matrix_to_quat(*projected));
}

glm::dquat nlerp(const glm::dquat& a, const glm::dquat& b, double t) {
  glm::dquat near_b = same_hemisphere(a, b);
  return normalize_or_identity(a * (1.0 - t) + near_b * t);
}

glm::quat nlerp(const glm::quat& a, const glm::quat& b, float t) {
  return glm::quat(nlerp(glm::dquat(a), glm::dquat(b), static_cast<double>(t)));
}

glm::dquat slerp(const glm::dquat& a, const glm::dquat& b, double t) {
  return normalize_or_identity(glm::slerp(a, b, t));
}

glm::quat slerp(const glm::quat& a, const glm::quat& b, float t) { return normalize_or_identity(glm::slerp(a, b, t)); }

Expected<SlerpPlan> plan_slerp(const glm::dquat& q1, const glm::dquat& q2, SlerpArc arc) {
  SlerpPlan plan;
  plan.from = q1;
  plan.dot = glm::dot(q1, q2);
  plan.negated = arc == SlerpArc::shortest && plan.dot < 0.0;
  plan.to = plan.negated ? -q2 : q2;
  const glm::dquat diff = plan.from - plan.to, sum = plan.from + plan.to;
  const double sum_length = glm::length(sum);
  if (sum_length == 0.0) {
    return fail(ErrorKind::bad_input,
                "the two ends are q and -q, the same rotation: the long way round is a full turn about any axis, "
                "so no one arc is defined");
  }
  plan.theta_rad = 2.0 * std::atan2(glm::length(diff), sum_length);
  plan.long_way = plan.theta_rad > 0.5 * glm::pi<double>();
  return plan;
}

SlerpWeights slerp_weights(double theta_rad, double t) {
  const double s = std::sin(theta_rad);
  if (s == 0.0) return {1.0 - t, t};
  return {std::sin((1.0 - t) * theta_rad) / s, std::sin(t * theta_rad) / s};
}

glm::dquat slerp_along(const SlerpPlan& plan, double t) {
  const SlerpWeights w = slerp_weights(plan.theta_rad, t);
  return normalize_or_identity(w.from * plan.from + w.to * plan.to);
}

std::vector<OrientationSample> sample_orientation_path(const OrientationCurve& curve, const glm::dquat& start,
                                                       int steps, double h) {
  std::vector<OrientationSample> samples;
  steps = std::max(steps, 1);
  for (int i = 0; i <= steps; ++i) {
    OrientationSample s;
    s.t = static_cast<double>(i) / steps;
    s.q = curve(s.t);
    if (s.q) {
      s.angle_from_start_rad = angle_between(start, *s.q);
      const double lo = std::max(0.0, s.t - h), hi = std::min(1.0, s.t + h);
      const std::optional<glm::dquat> q_lo = curve(lo), q_hi = curve(hi);
      if (q_lo && q_hi) s.speed_rad = angle_between(*q_lo, *q_hi) / (hi - lo);
    }
    samples.push_back(s);
  }
  return samples;
}

glm::dquat bezier(const glm::dquat& q0, const glm::dquat& q1, const glm::dquat& q2, const glm::dquat& q3, double t) {
  glm::dquat a = slerp(q0, q1, t), b = slerp(q1, q2, t), c = slerp(q2, q3, t);
  glm::dquat d = slerp(a, b, t), e = slerp(b, c, t);
  return slerp(d, e, t);
}

namespace {

// log(a^-1 b) as a body-frame rotation vector (radians), the short way.
glm::dvec3 relative_rotvec(const glm::dquat& a, const glm::dquat& b) { return quat_to_rotvec(glm::conjugate(a) * b); }

}  // namespace

OrientationSpline::OrientationSpline(std::vector<glm::dquat> keys) : keys_(std::move(keys)) {
  if (keys_.empty()) keys_.push_back(glm::dquat(1.0, 0.0, 0.0, 0.0));
  for (glm::dquat& key : keys_) key = normalize_or_identity(key);
  for (size_t i = 1; i < keys_.size(); ++i) keys_[i] = same_hemisphere(keys_[i - 1], keys_[i]);
  size_t n = keys_.size();
  out_control_.resize(n);
  in_control_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 tangent(0.0);
    if (n >= 2) {
      if (i == 0) {
        tangent = relative_rotvec(keys_[0], keys_[1]);
      } else if (i == n - 1) {
        tangent = -relative_rotvec(keys_[i], keys_[i - 1]);
      } else {
        tangent = 0.5 * (relative_rotvec(keys_[i], keys_[i + 1]) - relative_rotvec(keys_[i], keys_[i - 1]));
      }
    }
    out_control_[i] = keys_[i] * rotvec_to_quat(tangent / 3.0);
    in_control_[i] = keys_[i] * rotvec_to_quat(-tangent / 3.0);
  }
}

glm::dquat OrientationSpline::evaluate(double u) const {
  int n = key_count();
  if (n < 2 || !(u > 0.0)) return keys_.front();
  if (u >= n - 1) return keys_.back();
  int segment = std::min(static_cast<int>(u), n - 2);
  double t = u - segment;
  return bezier(keys_[segment], out_control_[segment], in_control_[segment + 1], keys_[segment + 1], t);
}

double angular_speed(const std::function<glm::dquat(double)>& curve, double t, double h, bool clamp01) {
  double lo = t - h, hi = t + h;
  if (clamp01) {
    lo = std::max(lo, 0.0);
    hi = std::min(hi, 1.0);
  }
  if (!(hi > lo)) return 0.0;
  return angle_between(curve(lo), curve(hi)) / (hi - lo);
}

}  // namespace qv

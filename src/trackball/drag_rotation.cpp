#include "trackball/drag_rotation.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace qv {
namespace {

// Below this sine of the arc angle the axis p0 x p1 is mostly rounding noise (a naive float cross product
// gives a NaN or random axis on about 2 % of one-ulp drags).
constexpr float kMinSine = 1e-6f;

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A unit axis perpendicular to u (unit) in the view plane when possible: the axis a straight drag through
// the centre from u towards -u turns about.
glm::vec3 perpendicular_axis(glm::vec3 u) {
  glm::vec3 a = glm::cross(u, glm::vec3(0.0f, 0.0f, 1.0f));
  if (glm::dot(a, a) < 1e-12f) a = glm::cross(u, glm::vec3(1.0f, 0.0f, 0.0f));
  return glm::normalize(a);
}

}  // namespace

glm::quat drag_rotation(glm::vec3 p0, glm::vec3 p1, ArcAngle rule, float gain) {
  const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
  if (!finite(p0) || !finite(p1) || !std::isfinite(gain)) return identity;
  const float len0 = glm::length(p0);
  const float len1 = glm::length(p1);
  if (!(len0 > 0.0f) || !(len1 > 0.0f)) return identity;
  const glm::vec3 u0 = p0 / len0;
  const glm::vec3 u1 = p1 / len1;
  const glm::vec3 c = glm::cross(u0, u1);
  const float sine = glm::length(c);
  const float cosine = glm::dot(u0, u1);

  glm::vec3 axis;
  float arc_rad;
  if (sine < kMinSine) {
    if (cosine > 0.0f) return identity;  // no motion
    axis = perpendicular_axis(u0);       // antiparallel: any perpendicular axis turns u0 to u1
    arc_rad = glm::pi<float>();
  } else {
    if (gain == 1.0f) {
      // No trigonometry at unit gain. Shoemake: p1 * conj(p0) = (u0 . u1, u0 x u1), twice the arc angle.
      // Single: (1 + u0 . u1, u0 x u1) = 2 cos(a/2) (cos(a/2), sin(a/2) axis), the arc angle itself.
      // Both are unit up to a positive factor; renormalise with sqrt.
      const float w = rule == ArcAngle::doubled ? cosine : 1.0f + cosine;
      return glm::normalize(glm::quat(w, c.x, c.y, c.z));
    }
    axis = c / sine;
    arc_rad = std::atan2(sine, cosine);  // accurate at tiny and near-pi angles, unlike acos
  }
  const float angle_rad = arc_rad * arc_angle_factor(rule) * gain;
  return glm::angleAxis(angle_rad, axis);
}

float angle_about_axis(glm::vec3 p0, glm::vec3 p1, glm::vec3 axis) {
  const glm::vec3 q0 = p0 - glm::dot(p0, axis) * axis;
  const glm::vec3 q1 = p1 - glm::dot(p1, axis) * axis;
  const float l0 = glm::length(q0);
  const float l1 = glm::length(q1);
  if (!(l0 > 1e-6f) || !(l1 > 1e-6f)) return 0.0f;
  const float s = glm::dot(axis, glm::cross(q0, q1)) / (l0 * l1);
  const float c = glm::dot(q0, q1) / (l0 * l1);
  return std::atan2(s, c);
}

}  // namespace qv

// quaternion_sandwich.h: the lecture's theorem "Rotation mittels eines Quaternions" (G. Zachmann,
// "Rotationen", Computer-Graphik I, University of Bremen) worked through for one vector, every step kept so
// that it can be shown: v embedded as the pure quaternion (0, v), the two Hamilton products q (0, v) and
// then (q (0, v)) q*, whose scalar part is zero again, and the slide's split of the result into its named
// terms,
//   v' = m + sin(phi) r x v + cos(phi) (-r x (r x v)),   m = v + r x (r x v),
// m the part of v along the axis r (left alone), -r x (r x v) = v - m the part across it (turned in its
// plane). Quaternions (w, x, y, z) on GLM; phi in radians.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace qv {

struct QuaternionSandwich {
  glm::dquat q{1.0, 0.0, 0.0, 0.0};       // unit, with the sign given: -q gives the same v'
  glm::dquat pure{0.0, 0.0, 0.0, 0.0};    // (0, v)
  glm::dquat left{0.0, 0.0, 0.0, 0.0};    // q (0, v)
  glm::dquat result{0.0, 0.0, 0.0, 0.0};  // q (0, v) q*: (0, v') up to rounding in the scalar part
  double angle_rad = 0.0;                 // phi, in [0, pi]
  glm::dvec3 axis{1.0, 0.0, 0.0};         // r, unit
  bool axis_defined = false;              // false for the identity: the split's terms then have no axis
  glm::dvec3 along{0.0};                  // m = v + r x (r x v) = (r . v) r
  glm::dvec3 r_cross_v{0.0};              // r x v
  glm::dvec3 across{0.0};                 // -r x (r x v) = v - m
  glm::dvec3 sin_term{0.0};               // sin(phi) r x v
  glm::dvec3 cos_term{0.0};               // cos(phi) (-r x (r x v))
  glm::dvec3 split_sum{0.0};              // m + sin_term + cos_term
};

// q must be unit (callers normalise a typed quaternion first); v any finite vector.
QuaternionSandwich quaternion_sandwich(const glm::dquat& q, const glm::dvec3& v);

}  // namespace qv

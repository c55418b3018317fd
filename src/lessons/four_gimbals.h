// four_gimbals.h: a fourth, redundant gimbal outside the three of an Euler convention, driven so that the
// middle one never comes near gimbal lock (the remedy the lecture's (G. Zachmann, "Rotationen",
// Computer-Graphik I, University of Bremen) Apollo anecdote ends with, and what later platforms built).
// The redundant ring hangs in the world and turns about the world axis the middle ring has at the zero
// pose (as a four-gimbal platform's outer roll gimbal parallels its inner roll gimbal). For any
// orientation q the redundant angle r is chosen so that the three inner gimbals, which realise
// E(middle axis, -r) q, have their middle angle at its safest value: 0 for Tait-Bryan, 90 degrees for
// proper Euler conventions (their outer and inner axes at right angles). That is one rotation about the
// world middle axis that brings one vector into a plane, so it always exists; it is unique except where
// it does not matter (the inner ring's axis along the middle axis, where every r keeps the margin),
// and there the previous r is kept so the ring does not jump. Radians.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "lessons/gimbal_rings.h"
#include "math/euler.h"

namespace qv {

struct FourGimbalAngles {
  double redundant_rad = 0.0;  // the fourth, outermost gimbal
  glm::dvec3 angles_rad{0.0};  // the three inner gimbals, one per letter of the convention
};

// The world axis (0 = x, 1 = y, 2 = z) the redundant gimbal turns about: the convention's middle letter.
int redundant_axis(const EulerConvention& convention);

// The angles for unit q; previous_redundant_rad is kept where r is free (see the header).
FourGimbalAngles four_gimbal_angles(const glm::dquat& q, const EulerConvention& convention,
                                    double previous_redundant_rad = 0.0);

// E(redundant axis, r) * euler_to_quat(angles): the orientation the four gimbals hold.
glm::dquat four_gimbal_orientation(const FourGimbalAngles& angles, const EulerConvention& convention);

// The four rings, outermost (the redundant one) first, each as gimbal_rings describes them; `alignment`
// is that of the three inner rings (their outer and inner axes), which the redundant gimbal keeps at 0.
struct FourGimbalRings {
  std::array<GimbalRing, 4> rings;
  double alignment = 0.0;
};
FourGimbalRings four_gimbal_rings(const FourGimbalAngles& angles, const EulerConvention& convention);

}  // namespace qv

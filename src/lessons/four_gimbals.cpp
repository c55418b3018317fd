#include "lessons/four_gimbals.h"

#include <cmath>

namespace qv {
namespace {

glm::dvec3 unit_axis(int i) {
  glm::dvec3 e(0.0);
  e[i] = 1.0;
  return e;
}

}  // namespace

int redundant_axis(const EulerConvention& convention) { return convention.axes[1]; }

FourGimbalAngles four_gimbal_angles(const glm::dquat& q, const EulerConvention& convention,
                                    double previous_redundant_rad) {
  // The equivalent intrinsic sequence (A, B, C), A on the world side: its middle angle b shows in where
  // the innermost axis C ends up, u = M e_C (M the orientation the three hold): u . e_A = +-sin b for
  // Tait-Bryan (A, B, C all different), cos b for proper Euler (C = A). Either way the safe middle angle
  // is u . e_A = 0. Turning about the world B axis moves u within the plane of e_A and e_F, F the third
  // axis, so the turn that takes u's part in that plane onto +e_F does it.
  const int a = convention.intrinsic ? convention.axes[0] : convention.axes[2];
  const int c = convention.intrinsic ? convention.axes[2] : convention.axes[0];
  const int b = convention.axes[1];
  const int f = 3 - a - b;
  glm::dvec3 u = glm::normalize(q) * unit_axis(c);
  glm::dvec3 p = u - glm::dot(u, unit_axis(b)) * unit_axis(b);
  FourGimbalAngles out;
  out.redundant_rad = previous_redundant_rad;
  if (glm::length(p) > 1e-9) {
    glm::dvec3 target = unit_axis(f);
    double phi = std::atan2(glm::dot(unit_axis(b), glm::cross(p, target)), glm::dot(p, target));  // turns p onto target
    out.redundant_rad = -phi;
  }
  glm::dquat inner = glm::angleAxis(-out.redundant_rad, unit_axis(b)) * q;
  out.angles_rad = quat_to_euler(inner, convention).angles_rad;
  return out;
}

glm::dquat four_gimbal_orientation(const FourGimbalAngles& angles, const EulerConvention& convention) {
  return glm::angleAxis(angles.redundant_rad, unit_axis(redundant_axis(convention))) *
         euler_to_quat(angles.angles_rad, convention);
}

FourGimbalRings four_gimbal_rings(const FourGimbalAngles& angles, const EulerConvention& convention) {
  const int b = redundant_axis(convention);
  glm::dquat outer = glm::angleAxis(angles.redundant_rad, unit_axis(b));
  GimbalRings three = gimbal_rings(angles.angles_rad, convention);
  FourGimbalRings out;
  GimbalRing& r = out.rings[0];
  r.axis_index = b;
  r.angle_rad = angles.redundant_rad;
  r.axis = unit_axis(b);
  r.u = outer * unit_axis((b + 1) % 3);
  r.v = outer * unit_axis((b + 2) % 3);
  for (int i = 0; i < 3; ++i) {
    GimbalRing ring = three.rings[i];
    ring.axis = outer * ring.axis;  // the three hang in the redundant ring
    ring.u = outer * ring.u;
    ring.v = outer * ring.v;
    out.rings[i + 1] = ring;
  }
  out.alignment = three.alignment;  // a rotation of all three keeps their mutual angles
  return out;
}

}  // namespace qv

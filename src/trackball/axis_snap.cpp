#include "trackball/axis_snap.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace qv {

NearestAxis nearest_coordinate_axis(glm::vec3 unit_axis) {
  int best = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::fabs(unit_axis[i]) > std::fabs(unit_axis[best])) best = i;
  }
  NearestAxis result;
  result.axis = glm::vec3(0.0f);
  result.axis[best] = unit_axis[best] < 0.0f ? -1.0f : 1.0f;
  // atan2 of the off-axis part against the on-axis part: accurate near 0, unlike acos.
  const float off = std::sqrt(std::fmax(0.0f, glm::dot(unit_axis, unit_axis) - unit_axis[best] * unit_axis[best]));
  result.angle_rad = std::atan2(off, std::fabs(unit_axis[best]));
  return result;
}

bool snap_axis(glm::vec3 unit_axis, float snap_rad, glm::vec3* snapped) {
  if (!(snap_rad > 0.0f)) return false;
  const NearestAxis nearest = nearest_coordinate_axis(unit_axis);
  if (!(nearest.angle_rad <= snap_rad)) return false;
  *snapped = nearest.axis;
  return true;
}

int constraint_axis_nearest(glm::vec3 p, const glm::vec3 axes[3]) {
  const float len = glm::length(p);
  const glm::vec3 u = len > 0.0f ? p / len : glm::vec3(0.0f, 0.0f, 1.0f);
  int best = 0;
  float best_dot = std::fabs(glm::dot(u, axes[0]));
  for (int i = 1; i < 3; ++i) {
    const float d = std::fabs(glm::dot(u, axes[i]));
    if (d < best_dot) {
      best_dot = d;
      best = i;
    }
  }
  return best;
}

}  // namespace qv

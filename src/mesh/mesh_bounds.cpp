#include "mesh/mesh_bounds.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace qv {

Bounds bounds_of_points(const std::vector<glm::vec3>& positions) {
  Bounds bounds;
  if (positions.empty()) return bounds;
  bounds.min = bounds.max = positions.front();
  for (const glm::vec3& p : positions) {
    bounds.min = glm::min(bounds.min, p);
    bounds.max = glm::max(bounds.max, p);
  }
  bounds.center = 0.5f * (bounds.min + bounds.max);
  float radius_sq = 0.0f;
  for (const glm::vec3& p : positions) {
    const glm::vec3 d = p - bounds.center;
    radius_sq = std::max(radius_sq, glm::dot(d, d));
  }
  // nudge outward by one float ulp-ish margin: sqrt rounding may otherwise leave the farthest point a hair outside
  bounds.radius = std::sqrt(radius_sq) * (1.0f + 1e-6f);
  return bounds;
}

}  // namespace qv

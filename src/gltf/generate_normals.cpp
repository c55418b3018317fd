#include "gltf/generate_normals.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace qv {

glm::vec3 safe_normalize(const glm::vec3& normal) {
  // Divide by the largest component first: squaring 1e-20 underflows and squaring 1e20 overflows floats,
  // and either would give a normal that is not unit length.
  const float largest = std::max({std::fabs(normal.x), std::fabs(normal.y), std::fabs(normal.z)});
  if (!(largest > 0.0f) || !std::isfinite(largest)) return glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::vec3 scaled = normal / largest;
  return scaled / glm::length(scaled);
}

glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return safe_normalize(glm::cross(b - a, c - a));
}

void smooth_normals(const glm::vec3* positions, std::size_t vertex_count, const std::uint32_t* indices,
                    std::size_t index_count, glm::vec3* normals) {
  for (std::size_t i = 0; i < vertex_count; ++i) normals[i] = glm::vec3(0.0f);
  for (std::size_t t = 0; t + 2 < index_count; t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    // Unnormalised: the cross product's length is twice the area, which is the weight we want.
    const glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    normals[a] += n;
    normals[b] += n;
    normals[c] += n;
  }
  for (std::size_t i = 0; i < vertex_count; ++i) normals[i] = safe_normalize(normals[i]);
}

}  // namespace qv

// generate_normals.h: normals for primitives that have none (glTF 2.0 3.7.2.1 says a client should
// then use flat normals; quatview defaults to smooth ones and offers flat). Triangles are counter-
// clockwise front faces, so the cross product (b - a) x (c - a) points outward. A vertex used only by
// degenerate triangles gets +z rather than NaN.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

namespace qv {

// Smooth: the area-weighted sum of the face normals around each vertex, normalised. `indices` are
// triangle-list indices into `positions`; normals[i] is written for every i < vertex_count.
void smooth_normals(const glm::vec3* positions, std::size_t vertex_count, const std::uint32_t* indices,
                    std::size_t index_count, glm::vec3* normals);

// The unit normal of triangle (a, b, c), or +z when it has no area.
glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// `normal` normalised (also when tiny or huge), or +z for a zero or non-finite vector.
glm::vec3 safe_normalize(const glm::vec3& normal);

}  // namespace qv

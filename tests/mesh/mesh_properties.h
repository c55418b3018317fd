// mesh_properties.h: geometric checks shared by the mesh and .glb tests — closed parts, their signed
// volumes (positive when every triangle is counter-clockwise seen from outside), holes, and face normals.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh_data.h"

namespace qv::test {

// The triangle t's vertices.
glm::vec3 corner(const MeshData& mesh, std::size_t t, int k);

// Unnormalised cross product of triangle t's edges: its direction is the winding's outward side.
glm::vec3 winding_normal(const MeshData& mesh, std::size_t t);

struct Parts {
  // Every directed edge a->b (compared by exact position) is matched by exactly one b->a: each part
  // is a closed, consistently oriented, edge-manifold surface.
  bool closed = false;
  // One per connected part (triangles joined through shared positions): Σ a·(b×c)/6 in double.
  std::vector<double> signed_volumes;
};
Parts closed_parts(const MeshData& mesh);

// Directed edges a->b (by exact position) not matched by as many b->a: 0 for a surface without holes or
// cracks, even where it folds over itself (which closed_parts counts as not closed).
std::size_t unmatched_edges(const MeshData& mesh);

}  // namespace qv::test

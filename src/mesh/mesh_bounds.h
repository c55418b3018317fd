// mesh_bounds.h: the Bounds (mesh_data.h) of a point set. The sphere is centred on the box centre with the
// largest distance to it as radius: not the minimal sphere (at most √3 times larger for a cube's corners),
// but exact to compute, order independent, and it always contains every point.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh_data.h"

namespace qv {

// Positions in any one frame; the result is in that frame. No points gives the all-zero Bounds.
Bounds bounds_of_points(const std::vector<glm::vec3>& positions);

}  // namespace qv

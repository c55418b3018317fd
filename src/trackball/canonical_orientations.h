// canonical_orientations.h: the 24 axis-aligned orientations (the rotation group of the cube), each of
// which maps every coordinate axis onto a coordinate axis. As unit quaternions (w, x, y, z) they are the
// 4 with one component 1, the 12 with two components +-1/sqrt(2), and the 8 with all four +-1/2; one
// representative of {q, -q} each.
#pragma once

#include <array>

#include <glm/gtc/quaternion.hpp>

namespace qv {

const std::array<glm::quat, 24>& canonical_orientations();

// The canonical orientation nearest to the unit q (largest |dot|), returned in the hemisphere of q
// (dot(q, result) >= 0) so that slerp from q to it takes the short way.
glm::quat nearest_canonical_orientation(const glm::quat& q);

}  // namespace qv

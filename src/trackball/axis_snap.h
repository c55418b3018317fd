// axis_snap.h: locking a rotation axis to a coordinate axis of a frame (world or object).
// Axes here are unit vectors in the frame's own coordinates, so a snapped axis is exactly (+-1, 0, 0),
// (0, +-1, 0) or (0, 0, +-1), bit for bit. Angles in radians.
#pragma once

#include <glm/vec3.hpp>

namespace qv {

// The coordinate axis (with sign) nearest to the unit axis, and the angle between them.
struct NearestAxis {
  glm::vec3 axis{0.0f, 0.0f, 1.0f};
  float angle_rad = 0.0f;
};
NearestAxis nearest_coordinate_axis(glm::vec3 unit_axis);

// Whether unit_axis is within snap_rad of a coordinate axis; if so *snapped receives that axis exactly.
// snap_rad <= 0 never snaps.
bool snap_axis(glm::vec3 unit_axis, float snap_rad, glm::vec3* snapped);

// Shoemake's constraint-axis choice: the coordinate axis (unsigned, positive) whose great circle passes
// nearest to the point p on the ball, i.e. the axis most nearly perpendicular to p. The axes are given in
// the point's coordinates as the columns of `axes` (orthonormal); the result is the index 0, 1 or 2.
int constraint_axis_nearest(glm::vec3 p, const glm::vec3 axes[3]);

}  // namespace qv

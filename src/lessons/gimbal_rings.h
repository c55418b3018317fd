// gimbal_rings.h: the three nested rings of a physical gimbal that realises an Euler-angle convention
// (the lecture's (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen) EulerAnglesViz), in world
// coordinates, and how close the outer and inner rings are to lying in one plane (gimbal lock). Ring 0 is the
// outermost: it turns about a world axis by the first intrinsic angle; ring 1 rides on it, ring 2 on ring 1, and the
// model on ring 2. An extrinsic convention "abc" is built as the intrinsic "CBA" with the angles reversed (euler.h), so
// its outer ring is its last letter. Angles in radians.
#pragma once

#include <array>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lessons/world_segment.h"
#include "math/euler.h"

namespace qv {

struct GimbalRing {
  int axis_index = 0;              // 0 = x, 1 = y, 2 = z: the body axis the ring turns about
  double angle_rad = 0.0;          // its own turn
  glm::dvec3 axis{1.0, 0.0, 0.0};  // the turn axis in world coordinates (unit)
  glm::dvec3 u{0.0, 1.0, 0.0};     // u, v: unit, spanning the ring's plane, turning with the ring
  glm::dvec3 v{0.0, 0.0, 1.0};
};

struct GimbalRings {
  std::array<GimbalRing, 3> rings;  // outermost first
  // |cos| of the angle between the outer and inner rings' axes: 1 exactly at gimbal lock, where the two
  // rings are coplanar and turn the model about the same axis.
  double alignment = 0.0;
};

// The rings for the angles (one per letter of `convention`, radians). The inner ring's frame
// (u, v, axis ordered as the body axes) is the orientation euler_to_quat gives.
GimbalRings gimbal_rings(const glm::dvec3& angles_rad, const EulerConvention& convention);

// Radians between the middle angle and its nearest singular value (Tait-Bryan +-90 deg, proper 0 and
// 180 deg): 0 at gimbal lock.
double gimbal_lock_margin_rad(double middle_angle_rad, const EulerConvention& convention);

// Circles of the given radii (outer first, world units) around `center`, as segments; rings whose axes
// are within `highlight_rad` of parallel (the outer and inner ones near lock) are drawn in the warning
// colour, the others in the colour of their axis letter (x red, y green, z blue).
// One ring: a circle of `radius` around `center` in the ring's plane and the two pivot stubs on its axis.
void append_ring_segments(const GimbalRing& ring, const glm::vec3& center, float radius, const glm::vec4& color,
                          int segments, std::vector<WorldSegment>& out);
// The colour of a ring turning about axis 0/1/2 (x red, y green, z blue), and the gimbal-lock warning colour.
glm::vec4 ring_axis_color(int axis_index);
inline const glm::vec4 kRingWarningColor{1.0f, 0.85f, 0.1f, 1.0f};

std::vector<WorldSegment> gimbal_ring_segments(const GimbalRings& rings, const glm::vec3& center,
                                               const std::array<float, 3>& radii, double highlight_rad,
                                               int segments_per_ring = 96);

}  // namespace qv

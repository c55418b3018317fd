// quaternion_space.h: the unit quaternions S3 as a picture, without ImGui. S3 is two solid balls glued
// along their boundary spheres: the hemisphere w >= 0 and the hemisphere w <= 0, each shown by its vector
// part v = (x, y, z), |v| <= 1 (w = ±sqrt(1 - |v|²) is then implied). q and -q are the same rotation and
// sit at v and -v in opposite balls; a path that crosses w = 0 leaves one ball through its surface and
// enters the other at the same point of that surface (the boundary spheres are one sphere of S3). The
// belt trick: q(φ) = (cos φ/2, sin φ/2 n) q0 turns by φ about n; at φ = 360 degrees the model is back
// where it started but q = -q0, the same point of the other ball; at 720 degrees q = q0 again.
#pragma once

#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "lessons/interpolation_player.h"

namespace qv {

// Where a unit quaternion is drawn: which ball, and its vector part there.
struct BallPoint {
  bool upper = true;  // w >= 0
  glm::dvec3 v{0.0};  // |v| <= 1
};
BallPoint ball_point(const glm::dquat& q);

// A piece of a path inside one ball.
struct BallSegment {
  bool upper = true;
  glm::dvec3 a{0.0}, b{0.0};
};

// Consecutive samples as segments, each inside one ball; where w changes sign between two samples, the
// segment is cut at the boundary crossing (on the great arc between them, w = 0 there) and continues in
// the other ball from the same surface point.
std::vector<BallSegment> ball_segments(const std::vector<glm::dquat>& path);

// q0 turned by phi_deg about the unit axis n (world frame, as the trackball applies a drag): the belt
// trick's orientation, with the sign the turn gives (never made canonical).
glm::dquat belt_trick_orientation(const glm::dquat& q0, const glm::dvec3& axis, double phi_deg);

// An interpolation method's path from the setup: count + 1 samples at t from 0 to 1 by
// math/interpolation.h's sample_orientation_path, signs as the curve gives them (no sign is chosen per
// sample, so the path is continuous on S3); a t where the method has no orientation is left out.
std::vector<glm::dquat> method_path(InterpolationMethod method, const InterpolationSetup& setup, int count);

struct BeltTrick {
  bool playing = false;
  double phi_deg = 0.0;  // 0 .. 720
  double speed_deg_s = 120.0;
  glm::dquat start{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 axis{0.0, 1.0, 0.0};  // the view's vertical
};

// Moves the belt trick on by dt_s; stops at 720 degrees. Returns whether phi changed.
bool advance_belt_trick(BeltTrick& belt, double dt_s);

}  // namespace qv

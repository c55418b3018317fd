// The lecture's theorem v' = q (0, v) q* worked through (math/quaternion_sandwich.h): the slide's quarter turn
// by hand, and for random rotations the three routes (the sandwich, the slide's split, the matrix) agreeing.
#include "math/quaternion_sandwich.h"

#include <cmath>

#include <gtest/gtest.h>

#include "math/rotation_matrix.h"
#include "random_rotations.h"

namespace qv {
namespace {

TEST(QuaternionSandwich, AQuarterTurnAboutZTakesXToY) {
  // q = (s, 0, 0, s), s = 1/sqrt 2; by hand q (0, x) = (0, s, s, 0) and (0, s, s, 0) q* = (0, 0, 1, 0).
  const double s = std::sqrt(0.5);
  QuaternionSandwich w = quaternion_sandwich(glm::dquat(s, 0, 0, s), glm::dvec3(1, 0, 0));
  EXPECT_EQ(w.pure, glm::dquat(0, 1, 0, 0));
  EXPECT_NEAR(glm::length(w.left - glm::dquat(0, s, s, 0)), 0.0, 1e-16);
  EXPECT_NEAR(glm::length(w.result - glm::dquat(0, 0, 1, 0)), 0.0, 3e-16);
  EXPECT_TRUE(w.axis_defined);
  EXPECT_NEAR(glm::length(w.split_sum - glm::dvec3(0, 1, 0)), 0.0, 3e-16);
}

TEST(QuaternionSandwich, SandwichSplitAndMatrixAgree) {
  auto rotations = test::random_rotations(200, 5);
  for (size_t n = 0; n + 1 < rotations.size(); n += 2) {
    const glm::dquat& q = rotations[n];
    glm::dvec3 v(rotations[n + 1].x * 3, rotations[n + 1].y * -2, rotations[n + 1].w);
    QuaternionSandwich w = quaternion_sandwich(q, v);
    glm::dvec3 by_matrix = quat_to_matrix(q) * v;
    EXPECT_NEAR(w.result.w, 0.0, 1e-15);  // a pure quaternion again
    EXPECT_LT(glm::length(glm::dvec3(w.result.x, w.result.y, w.result.z) - by_matrix), 1e-14);
    EXPECT_LT(glm::length(w.split_sum - by_matrix), 1e-14);
    // m is v's part along the axis: parallel to r, and v - m is at right angles to r.
    EXPECT_LT(glm::length(glm::cross(w.along, w.axis)), 1e-14);
    EXPECT_NEAR(glm::dot(w.across, w.axis), 0.0, 1e-14);
    // -q gives the same v'.
    QuaternionSandwich minus = quaternion_sandwich(-q, v);
    EXPECT_LT(glm::length(glm::dvec3(minus.result.x, minus.result.y, minus.result.z) - by_matrix), 1e-14);
  }
}

TEST(QuaternionSandwich, TheIdentityHasNoAxisAndLeavesVAlone) {
  QuaternionSandwich w = quaternion_sandwich(glm::dquat(-1, 0, 0, 0), glm::dvec3(1, 2, 3));
  EXPECT_FALSE(w.axis_defined);
  EXPECT_EQ(w.split_sum, glm::dvec3(1, 2, 3));
  EXPECT_EQ(w.result, glm::dquat(0, 1, 2, 3));
}

}  // namespace
}  // namespace qv

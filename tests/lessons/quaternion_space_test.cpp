// Tests of ui/quaternion_space.h, the picture of S3 as two balls: q and -q sit at opposite points of
// opposite balls; a path through w = 0 leaves one ball and enters the other at the same surface point;
// the belt trick's quaternion after 360 degrees is -q0 (the model back where it started) and after 720
// degrees q0 (worked by hand: cos(180 deg) = -1); a long-way slerp crosses from one ball to the other.
#include "lessons/quaternion_space.h"

#include <cmath>

#include <gtest/gtest.h>

#include "math/quaternion.h"

namespace qv {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(QuaternionSpace, QAndMinusQAreOppositePointsOfOppositeBalls) {
  const glm::dquat q = glm::angleAxis(70.0 * kDeg, glm::normalize(glm::dvec3(1, 2, 3)));
  const BallPoint a = ball_point(q), b = ball_point(-q);
  EXPECT_NE(a.upper, b.upper);
  EXPECT_LT(glm::length(a.v + b.v), 1e-15);
  EXPECT_NEAR(glm::length(a.v), std::sin(35.0 * kDeg), 1e-12);  // |v| = sin(angle / 2)
}

TEST(QuaternionSpace, APathThroughWZeroCrossesAtOneSurfacePoint) {
  // Turning about z from 150 to 210 degrees: w = cos(75 deg) .. cos(105 deg) changes sign at 180.
  const glm::dvec3 z(0, 0, 1);
  std::vector<glm::dquat> path = {glm::angleAxis(150.0 * kDeg, z), glm::angleAxis(210.0 * kDeg, z)};
  const std::vector<BallSegment> segments = ball_segments(path);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_TRUE(segments[0].upper);
  EXPECT_FALSE(segments[1].upper);
  EXPECT_EQ(segments[0].b, segments[1].a);  // the same surface point in both balls
  EXPECT_NEAR(glm::length(segments[0].b), 1.0, 1e-12);
  EXPECT_LT(glm::length(segments[0].b - z), 1e-12);  // 180 degrees about z: (0, 0, 0, 1)
}

TEST(QuaternionSpace, TheBeltTrickEndsAtMinusQAfter360AndAtQAfter720) {
  const glm::dquat q0 = glm::angleAxis(40.0 * kDeg, glm::dvec3(1, 0, 0));
  const glm::dvec3 y(0, 1, 0);
  const glm::dquat at360 = belt_trick_orientation(q0, y, 360.0);
  const glm::dquat at720 = belt_trick_orientation(q0, y, 720.0);
  EXPECT_LT(glm::length(glm::dvec4(at360.w + q0.w, at360.x + q0.x, at360.y + q0.y, at360.z + q0.z)), 1e-12);
  EXPECT_LT(angle_between(at360, q0), 1e-7);  // ... which is the same rotation
  EXPECT_LT(glm::length(glm::dvec4(at720.w - q0.w, at720.x - q0.x, at720.y - q0.y, at720.z - q0.z)), 1e-12);
  BeltTrick belt;
  belt.playing = true;
  EXPECT_TRUE(advance_belt_trick(belt, 3.0));  // 120 deg/s
  EXPECT_NEAR(belt.phi_deg, 360.0, 1e-12);
  EXPECT_TRUE(advance_belt_trick(belt, 10.0));
  EXPECT_EQ(belt.phi_deg, 720.0);
  EXPECT_FALSE(belt.playing);
}

TEST(QuaternionSpace, TheLongWaySlerpCrossesIntoTheOtherBallAndTheShortOneDoesNot) {
  InterpolationSetup s;
  s.to = glm::angleAxis(90.0 * kDeg, glm::dvec3(0, 0, 1));
  auto crossings = [&] {
    int n = 0;
    const std::vector<glm::dquat> path = method_path(InterpolationMethod::slerp, s, 32);
    EXPECT_EQ(path.size(), 33u);
    for (std::size_t k = 1; k < path.size(); ++k) n += (path[k - 1].w >= 0.0) != (path[k].w >= 0.0);
    return n;
  };
  EXPECT_EQ(crossings(), 0);
  s.long_way = true;
  EXPECT_EQ(crossings(), 1);  // 270 degrees: w = cos(135 deg) < 0 at the end
}

}  // namespace
}  // namespace qv

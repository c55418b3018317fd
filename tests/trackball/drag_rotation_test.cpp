// drag_rotation against Shoemake's arcball facts and the degenerate drags that give naive code NaNs.
#include "trackball/drag_rotation.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "rotation_test_util.h"
#include "trackball/projection_surface.h"

namespace qv {
namespace {

using test::deg;
using test::rotation_angle;

const glm::vec3 kCentre(0.0f, 0.0f, 1.0f);

glm::vec3 random_on_ball(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.2f, 1.2f);
  return project_to_surface(ProjectionSurface::arcball, {u(rng), u(rng)}, 1.0f);
}

TEST(DragRotation, RightwardDragTurnsAboutPlusYAndMovesTheFrontRight) {
  const glm::vec3 p1 = project_to_surface(ProjectionSurface::sphere, {0.1f, 0.0f}, 1.0f);
  for (ArcAngle rule : {ArcAngle::single, ArcAngle::doubled}) {
    const glm::quat q = drag_rotation(kCentre, p1, rule, 1.0f);
    EXPECT_GT(q.y, 0.0f);
    EXPECT_GT((q * kCentre).x, 0.0f);
  }
}

TEST(DragRotation, ShoemakeCentreToRimIsHalfATurn) {
  const glm::quat q = drag_rotation(kCentre, {1.0f, 0.0f, 0.0f}, ArcAngle::doubled, 1.0f);
  EXPECT_NEAR(deg(rotation_angle(q)), 180.0, 1e-4);
  const glm::quat single = drag_rotation(kCentre, {1.0f, 0.0f, 0.0f}, ArcAngle::single, 1.0f);
  EXPECT_NEAR(deg(rotation_angle(single)), 90.0, 1e-4);
}

TEST(DragRotation, ShoemakeRimToOppositeRimIsIdentityWithoutNaN) {
  const glm::quat q = drag_rotation({1.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, ArcAngle::doubled, 1.0f);
  ASSERT_TRUE(test::is_finite(q));
  EXPECT_NEAR(rotation_angle(q), 0.0, 1e-6);
  // The single rule turns it half way round, about an axis perpendicular to the drag.
  const glm::quat s = drag_rotation({1.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, ArcAngle::single, 1.0f);
  ASSERT_TRUE(test::is_finite(s));
  EXPECT_NEAR(deg(rotation_angle(s)), 180.0, 1e-4);
  const glm::vec3 moved = s * glm::vec3(1.0f, 0.0f, 0.0f);
  EXPECT_NEAR(moved.x, -1.0f, 1e-6f);
}

TEST(DragRotation, ShoemakeIsTransitive) {
  std::mt19937 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 a = random_on_ball(rng), b = random_on_ball(rng), c = random_on_ball(rng);
    const glm::quat two_steps =
        drag_rotation(b, c, ArcAngle::doubled, 1.0f) * drag_rotation(a, b, ArcAngle::doubled, 1.0f);
    const glm::quat one_shot = drag_rotation(a, c, ArcAngle::doubled, 1.0f);
    ASSERT_LT(rotation_angle(two_steps, one_shot), 2e-6) << i;
  }
}

TEST(DragRotation, ShoemakeTangentialMotionOutsideTheRimRollsByTwiceTheAngle) {
  const float phi0 = 0.3f, dphi = 0.2f;
  // Beyond the silhouette the point is pulled to the rim, so radius 2 behaves as the rim.
  const glm::vec3 a = project_to_surface(ProjectionSurface::arcball, {2 * std::cos(phi0), 2 * std::sin(phi0)}, 1.0f);
  const glm::vec3 b =
      project_to_surface(ProjectionSurface::arcball, {2 * std::cos(phi0 + dphi), 2 * std::sin(phi0 + dphi)}, 1.0f);
  const glm::quat q = drag_rotation(a, b, ArcAngle::doubled, 1.0f);
  EXPECT_NEAR(rotation_angle(q), 2 * dphi, 1e-5);
  EXPECT_NEAR(std::fabs(q.z) / std::sqrt(1 - q.w * q.w), 1.0, 1e-5);  // a roll: about the view axis
  EXPECT_GT(q.z, 0.0f);  // counter-clockwise on screen rolls counter-clockwise
}

TEST(DragRotation, GainMultipliesTheAngle) {
  const glm::vec3 p1 = glm::normalize(glm::vec3(0.3f, 0.2f, 0.9f));
  const double base = rotation_angle(drag_rotation(kCentre, p1, ArcAngle::single, 1.0f));
  EXPECT_NEAR(rotation_angle(drag_rotation(kCentre, p1, ArcAngle::single, 2.5f)), 2.5 * base, 1e-5);
  EXPECT_NEAR(rotation_angle(drag_rotation(kCentre, p1, ArcAngle::doubled, 1.0f)), 2.0 * base, 1e-5);
  EXPECT_NEAR(rotation_angle(drag_rotation(kCentre, p1, ArcAngle::doubled, 0.5f)), base, 1e-5);
}

TEST(DragRotation, ZeroLengthOneUlpAndAntiparallelDragsGiveNoNaN) {
  std::mt19937 rng(11);
  for (int i = 0; i < 100000; ++i) {
    const glm::vec3 p0 = random_on_ball(rng);
    glm::vec3 p1 = p0;
    p1[i % 3] = std::nextafter(p1[i % 3], (i & 4) ? 2.0f : -2.0f);
    for (ArcAngle rule : {ArcAngle::single, ArcAngle::doubled}) {
      const glm::quat same = drag_rotation(p0, p0, rule, 1.0f);
      ASSERT_EQ(same, glm::quat(1, 0, 0, 0));
      const glm::quat ulp = drag_rotation(p0, p1, rule, 3.0f);
      ASSERT_TRUE(test::is_finite(ulp)) << i;
      ASSERT_LT(test::norm_error(ulp), 1e-6);
      ASSERT_LT(rotation_angle(ulp), 1e-5);  // an ulp of motion is (almost) no rotation
      const glm::quat anti = drag_rotation(p0, -p0, rule, 1.0f);
      ASSERT_TRUE(test::is_finite(anti)) << i;
    }
  }
}

TEST(DragRotation, NonFiniteInputIsTheIdentity) {
  EXPECT_EQ(drag_rotation({NAN, 0, 1}, kCentre, ArcAngle::single, 1.0f), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(drag_rotation(kCentre, {0, INFINITY, 1}, ArcAngle::doubled, 1.0f), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(drag_rotation(glm::vec3(0.0f), kCentre, ArcAngle::doubled, 1.0f), glm::quat(1, 0, 0, 0));
}

TEST(DragRotation, AngleAboutAxisIsSignedAndIgnoresTheAxialPart) {
  const glm::vec3 z(0, 0, 1);
  EXPECT_NEAR(angle_about_axis({1, 0, 0.5f}, {0, 1, -0.3f}, z), glm::half_pi<float>(), 1e-6f);
  EXPECT_NEAR(angle_about_axis({0, 1, 0}, {1, 0, 0}, z), -glm::half_pi<float>(), 1e-6f);
  EXPECT_EQ(angle_about_axis({0, 0, 1}, {1, 0, 0}, z), 0.0f);  // on the axis: no defined angle
}

}  // namespace
}  // namespace qv

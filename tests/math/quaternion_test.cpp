#include "math/quaternion.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "random_rotations.h"

namespace qv {
namespace {

const double kPi = 3.141592653589793;

TEST(GlmQuaternion, ConstructorIsWFirstAndRotationIsRightHanded) {
  glm::dquat q(1.0, 2.0, 3.0, 4.0);
  EXPECT_EQ(q.w, 1.0);
  EXPECT_EQ(q.x, 2.0);
  EXPECT_EQ(q.z, 4.0);
  // A quarter turn about +z takes +x to +y (right-handed).
  glm::dvec3 v = glm::angleAxis(kPi / 2, glm::dvec3(0, 0, 1)) * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(v.x, 0.0, 1e-15);
  EXPECT_NEAR(v.y, 1.0, 1e-15);
}

TEST(AngleBetween, QAndMinusQAreTheSameRotation) {
  for (const glm::dquat& q : test::random_rotations(200)) {
    EXPECT_EQ(angle_between(q, -q), 0.0);
    EXPECT_EQ(angle_between(q, q), 0.0);
  }
}

TEST(AngleBetween, EqualsTheAngleOfTheRelativeRotation) {
  // Rotating by theta about any axis: the result is theta for theta in [0, pi], 2 pi - theta beyond.
  auto rotations = test::random_rotations(100);
  auto angles = test::random_uniform(100, 0.0, 2 * kPi);
  for (size_t i = 0; i < rotations.size(); ++i) {
    glm::dquat q = rotations[i] * glm::angleAxis(angles[i], glm::normalize(glm::dvec3(1, -2, 0.5)));
    double expected = angles[i] <= kPi ? angles[i] : 2 * kPi - angles[i];
    EXPECT_NEAR(angle_between(rotations[i], q), expected, 1e-13);
  }
  float a = angle_between(glm::quat(1, 0, 0, 0), glm::angleAxis(1.0f, glm::vec3(0, 1, 0)));
  EXPECT_NEAR(a, 1.0f, 1e-6f);
}

TEST(AngleBetween, NeverNaNWhenDotRoundsPastOne) {
  glm::dquat q = glm::normalize(glm::dquat(0.5, 0.5, 0.5, 0.5000000000000001));
  glm::dquat p = q * (1.0 + 1e-16);
  EXPECT_FALSE(std::isnan(angle_between(q, p)));
}

TEST(Normalize, RefusesZeroTinyAndNonFinite) {
  EXPECT_FALSE(try_normalize(glm::dquat(0, 0, 0, 0)));
  EXPECT_FALSE(try_normalize(glm::dquat(1e-200, 0, 0, 0)));
  EXPECT_FALSE(try_normalize(glm::dquat(std::nan(""), 0, 0, 0)));
  EXPECT_FALSE(try_normalize(glm::dquat(std::numeric_limits<double>::infinity(), 0, 0, 0)));
  glm::dquat identity(1, 0, 0, 0);
  EXPECT_EQ(normalize_or_identity(glm::dquat(0, 0, 0, 0)), identity);
  EXPECT_EQ(normalize_or_identity(glm::quat(0, 0, 0, 0)), glm::quat(1, 0, 0, 0));
}

TEST(Normalize, HugeAndSmallComponentsDoNotOverflow) {
  // 1e200^2 overflows a double; scaling first keeps it exact: (3, 4)/5.
  auto q = try_normalize(glm::dquat(3e200, 4e200, 0, 0));
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->w, 0.6, 1e-15);
  EXPECT_NEAR(q->x, 0.8, 1e-15);
  auto small = try_normalize(glm::dquat(0, 0, 3e-140, 4e-140));
  ASSERT_TRUE(small);
  EXPECT_NEAR(small->z, 0.8, 1e-15);
}

TEST(Canonical, PicksNonNegativeWAndIsTheSameRotation) {
  for (const glm::dquat& q : test::random_rotations(100)) {
    glm::dquat c = canonical(q);
    EXPECT_GE(c.w, 0.0);
    EXPECT_EQ(angle_between(c, q), 0.0);
    EXPECT_EQ(canonical(-q), c);
  }
  // 180 degrees (w = 0): the first non-zero vector component is made positive.
  EXPECT_EQ(canonical(glm::dquat(0, 0, -1, 0)), glm::dquat(0, 0, 1, 0));
  EXPECT_EQ(canonical(glm::dquat(-0.0, -0.6, 0.8, 0)), glm::dquat(0, 0.6, -0.8, 0));
}

TEST(SameHemisphere, ChoosesThePartnerWithNonNegativeDot) {
  glm::dquat a(1, 0, 0, 0), b(-0.6, 0.8, 0, 0);
  EXPECT_EQ(same_hemisphere(a, b), -b);
  EXPECT_EQ(same_hemisphere(a, -b), -b);
}

}  // namespace
}  // namespace qv

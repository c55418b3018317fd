// The double cover in interpolation: which arc slerp takes, the lecture's weights, and sample paths that keep
// their sign. Expected values are worked by hand from the half-angle form q = (cos(phi/2), sin(phi/2) n).
#include <cmath>

#include <gtest/gtest.h>

#include "math/axis_angle.h"
#include "math/euler.h"
#include "math/interpolation.h"
#include "math/quaternion.h"
#include "random_rotations.h"

namespace qv {
namespace {

const double kPi = 3.141592653589793;
const double kDeg = kPi / 180.0;

// -100 and +100 degrees about z: (cos 50, 0, 0, -+sin 50); q1 . q2 = cos^2 50 - sin^2 50 = cos 100 < 0.
const glm::dquat kMinus100(std::cos(50 * kDeg), 0, 0, -std::sin(50 * kDeg));
const glm::dquat kPlus100(std::cos(50 * kDeg), 0, 0, std::sin(50 * kDeg));

TEST(SlerpArc, ShortestNegatesTheSecondEndWhenTheDotIsNegative) {
  Expected<SlerpPlan> plan = plan_slerp(kMinus100, kPlus100, SlerpArc::shortest);
  ASSERT_TRUE(plan);
  EXPECT_NEAR(plan->dot, std::cos(100 * kDeg), 1e-15);
  EXPECT_TRUE(plan->negated);
  EXPECT_FALSE(plan->long_way);
  EXPECT_NEAR(plan->theta_rad, 80 * kDeg, 1e-15);  // half of the 160-degree turn through 180
  // Midway the orientation is 180 about z, reached as (0, 0, 0, -1): z never changes sign on the way.
  glm::dquat mid = slerp_along(*plan, 0.5);
  EXPECT_NEAR(mid.w, 0.0, 1e-15);
  EXPECT_NEAR(mid.z, -1.0, 1e-15);
}

TEST(SlerpArc, LiteralTakesTheLongWayThroughTheIdentity) {
  Expected<SlerpPlan> plan = plan_slerp(kMinus100, kPlus100, SlerpArc::literal);
  ASSERT_TRUE(plan);
  EXPECT_FALSE(plan->negated);
  EXPECT_TRUE(plan->long_way);
  EXPECT_NEAR(plan->theta_rad, 100 * kDeg, 1e-15);  // the 200-degree turn through 0
  glm::dquat mid = slerp_along(*plan, 0.5);
  EXPECT_NEAR(mid.w, 1.0, 1e-15);
  EXPECT_NEAR(mid.z, 0.0, 1e-15);
  EXPECT_NEAR(angle_between(slerp_along(*plan, 0.25), axis_angle_to_quat({0, 0, 1}, -50 * kDeg)), 0.0, 1e-14);
  // With the dot positive both arcs are the same one.
  Expected<SlerpPlan> near = plan_slerp(glm::dquat(1, 0, 0, 0), kPlus100, SlerpArc::literal);
  ASSERT_TRUE(near);
  EXPECT_FALSE(near->long_way);
}

TEST(SlerpArc, QAndMinusQHaveNoLongWay) {
  glm::dquat q = axis_angle_to_quat({1, 2, 3}, 0.7);
  Expected<SlerpPlan> plan = plan_slerp(q, -q, SlerpArc::literal);
  ASSERT_FALSE(plan);
  EXPECT_NE(plan.error().message.find("q and -q"), std::string::npos);
  Expected<SlerpPlan> shortest = plan_slerp(q, -q, SlerpArc::shortest);
  ASSERT_TRUE(shortest);
  EXPECT_EQ(shortest->theta_rad, 0.0);
  EXPECT_LT(angle_between(slerp_along(*shortest, 0.3), q), 1e-15);
}

TEST(SlerpArc, WeightsAreTheLecturesAndSumToOneOnlyAtTheEnds) {
  // theta = 90 degrees on S3, t = 1/2: sin(45)/sin(90) each.
  SlerpWeights w = slerp_weights(kPi / 2, 0.5);
  EXPECT_NEAR(w.from, std::sqrt(0.5), 2e-16);
  EXPECT_NEAR(w.to, std::sqrt(0.5), 2e-16);
  SlerpWeights start = slerp_weights(1.0, 0.0), end = slerp_weights(1.0, 1.0);
  EXPECT_EQ(start.from, 1.0);
  EXPECT_EQ(start.to, 0.0);
  EXPECT_NEAR(end.from, 0.0, 1e-16);
  EXPECT_NEAR(end.to, 1.0, 1e-16);
  SlerpWeights equal = slerp_weights(0.0, 0.25);  // the limit (1 - t, t)
  EXPECT_EQ(equal.from, 0.75);
  EXPECT_EQ(equal.to, 0.25);
}

TEST(SlerpArc, ShortestArcAgreesWithGlmSlerp) {
  auto q = test::random_rotations(100, 11);
  for (int n = 0; n + 1 < 100; n += 2) {
    Expected<SlerpPlan> plan = plan_slerp(q[n], q[n + 1], SlerpArc::shortest);
    ASSERT_TRUE(plan);
    for (double t : {0.0, 0.2, 0.5, 0.9, 1.0}) {
      EXPECT_LT(angle_between(slerp_along(*plan, t), slerp(q[n], q[n + 1], t)), 1e-13);
      // The same sign too: both follow the short arc from q[n].
      EXPECT_GT(glm::dot(slerp_along(*plan, t), glm::slerp(q[n], q[n + 1], t)), 0.0);
    }
  }
}

// Neighbouring samples less than 90 degrees apart on S3 have a positive dot: no jump from q to -q.
void expect_continuous(const std::vector<OrientationSample>& samples) {
  for (size_t n = 1; n < samples.size(); ++n) {
    ASSERT_TRUE(samples[n].q && samples[n - 1].q);
    EXPECT_GT(glm::dot(*samples[n - 1].q, *samples[n].q), 0.0) << "between samples " << n - 1 << " and " << n;
  }
}

TEST(SamplePath, SlerpSamplesKeepTheirSignAndEndAtMinusQ2) {
  Expected<SlerpPlan> plan = plan_slerp(kMinus100, kPlus100, SlerpArc::shortest);
  ASSERT_TRUE(plan);
  std::vector<OrientationSample> samples =
      sample_orientation_path([&](double t) { return std::optional<glm::dquat>(slerp_along(*plan, t)); }, kMinus100, 4);
  ASSERT_EQ(samples.size(), 5u);
  expect_continuous(samples);
  for (const OrientationSample& s : samples) EXPECT_LT(s.q->z, 0.0);
  EXPECT_NEAR(samples[4].q->w, -kPlus100.w, 1e-15);  // -q2: the same rotation as q2
  EXPECT_NEAR(samples[4].angle_from_start_rad, 160 * kDeg, 1e-13);
  EXPECT_NEAR(*samples[2].speed_rad, 160 * kDeg, 1e-6);
}

TEST(SamplePath, MatrixLerpSamplesFollowTheArcWithoutJumps) {
  glm::dquat a = axis_angle_to_quat({0, 0, 1}, -100 * kDeg), b = axis_angle_to_quat({0, 0, 1}, 100 * kDeg);
  std::vector<OrientationSample> samples =
      sample_orientation_path([&](double t) { return matrix_lerp_projected(a, b, t); }, a, 8);
  expect_continuous(samples);
  EXPECT_GT(glm::dot(*samples[0].q, a), 0.999999);  // starts at a, not at its canonical sign
}

TEST(SamplePath, EulerLerpThroughHalfATurnKeepsItsSign) {
  // Yaw 170 -> 190 passes 180, where reducing into (-180, 180] would turn q into -q.
  EulerConvention zyx = *parse_euler_convention("ZYX");
  std::vector<OrientationSample> samples = sample_orientation_path(
      [&](double t) {
        return std::optional<glm::dquat>(euler_degrees_to_quat({170 + 20 * t, 0, 0}, zyx));
      },
      euler_degrees_to_quat({170, 0, 0}, zyx), 10);
  expect_continuous(samples);
  // 190 degrees about z is (cos 95, 0, 0, sin 95): w < 0, as typed.
  EXPECT_NEAR(samples[10].q->w, std::cos(95 * kDeg), 1e-15);
  EXPECT_NEAR(samples[10].q->z, std::sin(95 * kDeg), 1e-15);
}

TEST(AxisDefined, TheIdentityHasNoAxisEveryOtherRotationHasOne) {
  EXPECT_FALSE(rotation_axis_defined(glm::dquat(1, 0, 0, 0)));
  EXPECT_FALSE(rotation_axis_defined(glm::dquat(-1, 0, 0, 0)));
  EXPECT_TRUE(rotation_axis_defined(axis_angle_to_quat({0, 1, 0}, 1e-300)));
  EXPECT_TRUE(rotation_axis_defined(glm::dquat(0, 0, 0, 1)));
  EXPECT_FALSE(quat_to_axis_angle(glm::dquat(1, 0, 0, 0)).axis_defined);
  AxisAngle tiny = quat_to_axis_angle(glm::dquat(1, 0, 1e-170, 0));
  EXPECT_TRUE(tiny.axis_defined);
  EXPECT_EQ(tiny.axis, glm::dvec3(0, 1, 0));
  EXPECT_NEAR(tiny.angle_rad, 2e-170, 1e-184);
  EXPECT_FALSE(direction_defined(glm::dvec3(0.0)));
  EXPECT_FALSE(direction_defined(glm::dvec3(std::nan(""), 0, 0)));
}

}  // namespace
}  // namespace qv

#include "math/interpolation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "math/axis_angle.h"
#include "math/quaternion.h"
#include "math/rotation_matrix.h"
#include "random_rotations.h"

namespace qv {
namespace {

const double kPi = 3.141592653589793;

struct Pair {
  glm::dquat a, b;
  double theta;  // angle between them
};

std::vector<Pair> random_pairs(int count, unsigned seed) {
  auto rotations = test::random_rotations(2 * count, seed);
  std::vector<Pair> out;
  for (int i = 0; i < count; ++i) {
    glm::dquat a = rotations[2 * i], b = rotations[2 * i + 1];
    out.push_back({a, b, angle_between(a, b)});
  }
  return out;
}

TEST(Slerp, EndpointsAndConstantAngularSpeed) {
  for (const Pair& p : random_pairs(100, 1)) {
    EXPECT_LT(angle_between(slerp(p.a, p.b, 0.0), p.a), 1e-12);
    EXPECT_LT(angle_between(slerp(p.a, p.b, 1.0), p.b), 1e-12);
    for (double t : {0.1, 0.25, 0.5, 0.9}) {
      // On the great arc the angle travelled is t * theta exactly.
      EXPECT_NEAR(angle_between(p.a, slerp(p.a, p.b, t)), t * p.theta, 1e-12);
      EXPECT_NEAR(angular_speed([&](double s) { return slerp(p.a, p.b, s); }, t), p.theta, 1e-7);
    }
  }
}

TEST(Slerp, TakesTheShortArcSoQAndMinusQAgree) {
  for (const Pair& p : random_pairs(100, 2)) {
    for (double t : {0.2, 0.5, 0.8}) {
      EXPECT_LT(angle_between(slerp(p.a, p.b, t), slerp(p.a, -p.b, t)), 1e-12);
      EXPECT_LT(angle_between(nlerp(p.a, p.b, t), nlerp(p.a, -p.b, t)), 1e-12);
    }
    EXPECT_LE(p.theta, kPi);
  }
}

TEST(Slerp, NearEqualAndEqualInputsGiveNoNaN) {
  glm::dquat a = glm::normalize(glm::dquat(0.4, 0.1, -0.8, 0.3));
  for (double tiny : {0.0, 1e-300, 1e-15, 1e-12, 1e-8}) {
    glm::dquat b = a * axis_angle_to_quat(glm::dvec3(0, 1, 0), tiny);
    glm::dquat mid = slerp(a, b, 0.5);
    EXPECT_TRUE(is_finite(mid));
    EXPECT_NEAR(glm::length(mid), 1.0, 1e-15);
    EXPECT_NEAR(angle_between(a, mid), 0.5 * tiny, 1e-15);
    glm::quat af(a), bf(b);
    EXPECT_TRUE(is_finite(glm::dquat(slerp(af, bf, 0.5f))));
  }
}

TEST(Nlerp, FollowsTheArcButNotAtConstantSpeed) {
  // nlerp's chord point at t, seen from a, is at angle 2*atan2(t sin(theta/2), 1 - t + t cos(theta/2))
  // (hand derivation: the chord from a to b in the plane of the arc, normalised).
  glm::dquat a(1, 0, 0, 0);
  double theta = 2.0;  // radians
  glm::dquat b = axis_angle_to_quat(glm::dvec3(0, 0, 1), theta);
  for (double t : {0.1, 0.3, 0.5, 0.7}) {
    double expected = 2.0 * std::atan2(t * std::sin(theta / 2), 1 - t + t * std::cos(theta / 2));
    EXPECT_NEAR(angle_between(a, nlerp(a, b, t)), expected, 1e-14);
  }
  auto curve = [&](double s) { return nlerp(a, b, s); };
  // Differentiating that: speed(t) = 2 sin(theta/2) / (t^2 sin^2(theta/2) + (1 - t (1 - cos(theta/2)))^2).
  double sh = std::sin(theta / 2), ch = std::cos(theta / 2);
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    double expected = 2 * sh / (t * t * sh * sh + std::pow(1 - t * (1 - ch), 2));
    EXPECT_NEAR(angular_speed(curve, t, 1e-7), expected, 1e-5) << t;
  }
  // So slower than slerp's constant theta at the ends and faster in the middle.
  EXPECT_LT(angular_speed(curve, 0.0), theta);
  EXPECT_GT(angular_speed(curve, 0.5), theta);
}

TEST(MatrixLerp, RawIsNotARotationProjectedFollowsTheArc) {
  double theta = kPi / 2;
  glm::dquat a(1, 0, 0, 0), b = axis_angle_to_quat(glm::dvec3(0, 0, 1), theta);
  glm::dmat3 mid = matrix_lerp_raw(quat_to_matrix(a), quat_to_matrix(b), 0.5);
  // In the xy-plane (I + R)/2 = [[1/2, -1/2], [1/2, 1/2]]: det 1/2, the z row stays 1 (hand).
  RotationCheck check = check_rotation(mid);
  EXPECT_FALSE(check.ok);
  EXPECT_NEAR(check.det, 0.5, 1e-15);
  // (1 - t) I + t R(theta) has polar factor R(atan2(t sin theta, 1 - t + t cos theta)) (hand).
  for (double t : {0.2, 0.5, 0.8}) {
    auto q = matrix_lerp_projected(a, b, t);
    ASSERT_TRUE(q);
    double expected = std::atan2(t * std::sin(theta), 1 - t + t * std::cos(theta));
    EXPECT_NEAR(angle_between(a, *q), expected, 1e-13);
  }
  // 180 degrees apart the midpoint (I + R)/2 = n n^T is singular: no rotation, no NaN.
  glm::dquat half = axis_angle_to_quat(glm::dvec3(0, 1, 0), kPi);
  EXPECT_FALSE(matrix_lerp_projected(a, half, 0.5));
}

TEST(EulerLerp, EndpointsAndTheLongWayRound) {
  EulerConvention zyx = *parse_euler_convention("ZYX");
  for (const Pair& p : random_pairs(50, 3)) {
    EXPECT_LT(angle_between(euler_lerp(p.a, p.b, zyx, 0.0), p.a), 1e-12);
    EXPECT_LT(angle_between(euler_lerp(p.a, p.b, zyx, 1.0), p.b), 1e-12);
  }
  // Yaw 170 to yaw -170: the Euler midpoint is yaw 0; slerp's is yaw 180, 180 degrees away (hand).
  glm::dquat a = euler_to_quat(glm::dvec3(170 * kPi / 180, 0, 0), zyx);
  glm::dquat b = euler_to_quat(glm::dvec3(-170 * kPi / 180, 0, 0), zyx);
  EXPECT_LT(angle_between(euler_lerp(a, b, zyx, 0.5), glm::dquat(1, 0, 0, 0)), 1e-12);
  EXPECT_NEAR(angle_between(euler_lerp(a, b, zyx, 0.5), slerp(a, b, 0.5)), kPi, 1e-12);
  // Along one axis, within range, Euler lerp is slerp: 10 -> 50 degrees of yaw.
  glm::dquat c = euler_to_quat(glm::dvec3(0.2, 0, 0), zyx), d = euler_to_quat(glm::dvec3(0.9, 0, 0), zyx);
  EXPECT_LT(angle_between(euler_lerp(c, d, zyx, 0.3), slerp(c, d, 0.3)), 1e-12);
}

TEST(Bezier, EndpointsAndEndTangents) {
  auto r = test::random_rotations(40, 4);
  for (int i = 0; i < 10; ++i) {
    glm::dquat q0 = r[4 * i], q1 = same_hemisphere(q0, r[4 * i + 1]);
    glm::dquat q2 = same_hemisphere(q1, r[4 * i + 2]), q3 = same_hemisphere(q2, r[4 * i + 3]);
    EXPECT_LT(angle_between(bezier(q0, q1, q2, q3, 0.0), q0), 1e-12);
    EXPECT_LT(angle_between(bezier(q0, q1, q2, q3, 1.0), q3), 1e-12);
    // Body-frame angular velocity at the ends: 3 log(q0^-1 q1) and 3 log(q2^-1 q3) (as for 3 (p1 - p0)).
    double h = 1e-6;
    glm::dvec3 start = quat_to_rotvec(glm::conjugate(q0) * bezier(q0, q1, q2, q3, h)) / h;
    glm::dvec3 expected_start = 3.0 * quat_to_rotvec(glm::conjugate(q0) * q1);
    EXPECT_LT(glm::length(start - expected_start), 1e-4 * (1 + glm::length(expected_start)));
    glm::dvec3 end = quat_to_rotvec(glm::conjugate(bezier(q0, q1, q2, q3, 1 - h)) * q3) / h;
    glm::dvec3 expected_end = 3.0 * quat_to_rotvec(glm::conjugate(q2) * q3);
    EXPECT_LT(glm::length(end - expected_end), 1e-4 * (1 + glm::length(expected_end)));
  }
}

TEST(Bezier, EvenlySpacedControlPointsOnOneArcGiveSlerp) {
  glm::dquat a = glm::normalize(glm::dquat(0.9, 0.1, 0.3, -0.2)), b = glm::normalize(glm::dquat(0.1, 0.7, -0.2, 0.6));
  glm::dquat c1 = slerp(a, b, 1.0 / 3), c2 = slerp(a, b, 2.0 / 3);
  for (double t : {0.1, 0.4, 0.75}) {
    EXPECT_LT(angle_between(bezier(a, c1, c2, b, t), slerp(a, b, t)), 1e-12);
  }
}

TEST(OrientationSpline, PassesThroughKeysAndIsC1) {
  auto keys = test::random_rotations(6, 11);
  // Keep neighbours under 120 degrees apart so each segment is well defined.
  for (size_t i = 1; i < keys.size(); ++i) {
    keys[i] = slerp(keys[i - 1], keys[i], 0.5);
  }
  OrientationSpline spline(keys);
  ASSERT_EQ(spline.key_count(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_LT(angle_between(spline.evaluate(i), keys[i]), 1e-12);
  // At interior keys the body-frame angular velocity from the left equals that from the right.
  double h = 1e-6;
  for (int i = 1; i < 5; ++i) {
    glm::dquat k = spline.evaluate(i);
    glm::dvec3 right = quat_to_rotvec(glm::conjugate(k) * spline.evaluate(i + h)) / h;
    glm::dvec3 left = quat_to_rotvec(glm::conjugate(spline.evaluate(i - h)) * k) / h;
    EXPECT_LT(glm::length(right - left), 1e-4 * (1 + glm::length(right))) << "key " << i;
  }
  // Clamped outside, finite everywhere.
  EXPECT_LT(angle_between(spline.evaluate(-3), keys.front()), 1e-15);
  EXPECT_LT(angle_between(spline.evaluate(99), keys.back()), 1e-15);
}

TEST(OrientationSpline, TwoKeysIsSlerpAndOneKeyIsConstant) {
  glm::dquat a = glm::normalize(glm::dquat(0.9, 0.1, 0.3, -0.2)), b = glm::normalize(glm::dquat(0.5, 0.7, -0.2, 0.3));
  OrientationSpline two({a, b});
  for (double t : {0.2, 0.5, 0.9}) EXPECT_LT(angle_between(two.evaluate(t), slerp(a, b, t)), 1e-12);
  OrientationSpline one({a});
  EXPECT_LT(angle_between(one.evaluate(0.5), a), 1e-15);
  OrientationSpline none({});
  EXPECT_EQ(none.evaluate(0.0), glm::dquat(1, 0, 0, 0));
}

}  // namespace
}  // namespace qv

// The lecture's (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen) decomposition of a
// rotation matrix by its trace and the adjugate of R - I, against hand values and against matrices built
// here from Rodrigues' formula (an independent route), near 0 and 180 degrees in particular.
#include <cmath>

#include <gtest/gtest.h>

#include "math/rotation_matrix.h"
#include "random_rotations.h"

namespace qv {
namespace {

const double kPi = 3.141592653589793;
using test::max_abs_diff;

// R = cos(t) I + sin(t) [n]x + (1 - cos(t)) n n^T, entry by entry (columns), for unit n.
glm::dmat3 rodrigues(glm::dvec3 n, double t) {
  double c = std::cos(t), s = std::sin(t), k = 1.0 - c;
  glm::dmat3 r;
  r[0] = glm::dvec3(c + k * n.x * n.x, k * n.x * n.y + s * n.z, k * n.x * n.z - s * n.y);
  r[1] = glm::dvec3(k * n.y * n.x - s * n.z, c + k * n.y * n.y, k * n.y * n.z + s * n.x);
  r[2] = glm::dvec3(k * n.z * n.x + s * n.y, k * n.z * n.y - s * n.x, c + k * n.z * n.z);
  return r;
}

TEST(TraceDecomposition, HandExampleRz90) {
  // Rz(90) = [[0,-1,0],[1,0,0],[0,0,1]]: trace 1, cos 0, sin 1. R - I = [[-1,-1,0],[1,-1,0],[0,0,0]] and its
  // adjugate is (2 - 2 cos 90) e_z e_z^T = diag(0, 0, 2) (hand: the only non-zero cofactor is the 2x2
  // minor of the upper left block, (-1)(-1) - (-1)(1) = 2).
  glm::dmat3 rz90(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  TraceDecomposition d = decompose_rotation_matrix(rz90);
  EXPECT_EQ(d.trace, 1.0);
  EXPECT_EQ(d.cos_theta, 0.0);
  EXPECT_EQ(d.sin_theta, 1.0);
  EXPECT_NEAR(d.angle_rad, kPi / 2, 1e-16);
  glm::dmat3 expected(0.0);
  expected[2][2] = 2.0;
  EXPECT_EQ(d.adjugate, expected);
  EXPECT_EQ(d.column, 2);
  EXPECT_EQ(d.adjugate_axis, glm::dvec3(0, 0, 1));
  EXPECT_EQ(d.axis, glm::dvec3(0, 0, 1));
  // Every column of adj(R - I) is a multiple of the axis: (R - I) adj(R - I) = det(R - I) I = 0.
  for (const glm::dquat& q : test::random_rotations(100, 9)) {
    TraceDecomposition r = decompose_rotation_matrix(glm::mat3_cast(q));
    EXPECT_LT(max_abs_diff(r.r_minus_i * r.adjugate, glm::dmat3(0.0)), 1e-14);
  }
}

TEST(TraceDecomposition, AccurateOneTenMillionthOfADegreeFrom180) {
  // 180 - 1e-7 degrees: cos = -1 + 1.5e-18 rounds to -1, so acos of the trace says 180 exactly and misses
  // by 1e-7 degrees; atan2 with sin from R - R^T is good to ~1e-14 degrees.
  for (const glm::dquat& q : test::random_rotations(200, 11)) {
    glm::dvec3 n = glm::normalize(glm::dvec3(q.x, q.y, q.z));
    for (double theta : {kPi - 1e-7 * kPi / 180, kPi - 1e-7}) {
      glm::dmat3 r = rodrigues(n, theta);
      TraceDecomposition d = decompose_rotation_matrix(r);
      EXPECT_NEAR(d.angle_rad, theta, 4e-16) << "theta = pi - " << kPi - theta;
      EXPECT_FALSE(d.axis_from_skew);
      EXPECT_TRUE(d.sign_from_skew);
      EXPECT_LT(glm::length(d.axis - n), 1e-15);
    }
    glm::dmat3 r = rodrigues(n, kPi - 1e-7 * kPi / 180);
    EXPECT_GT(std::abs(decompose_rotation_matrix(r).acos_angle_rad - (kPi - 1e-7 * kPi / 180)), 1e-9);
  }
}

TEST(TraceDecomposition, AccurateNearZero) {
  // 1e-7 degrees: the trace is 3 to the last bit, the adjugate ~ theta^2 = 3e-18 is built from noise in the
  // diagonal; sin(theta) and the axis come from R - R^T, relative error ~1e-16.
  for (const glm::dquat& q : test::random_rotations(200, 13)) {
    glm::dvec3 n = glm::normalize(glm::dvec3(q.x, q.y, q.z));
    for (double theta : {1e-7 * kPi / 180, 1e-7, 1e-3}) {
      TraceDecomposition d = decompose_rotation_matrix(rodrigues(n, theta));
      EXPECT_NEAR(d.angle_rad / theta, 1.0, 1e-15) << theta;
      EXPECT_TRUE(d.axis_from_skew);
      EXPECT_LT(glm::length(d.axis - n), 1e-15) << theta;
    }
  }
  TraceDecomposition identity = decompose_rotation_matrix(glm::dmat3(1.0));
  EXPECT_FALSE(identity.axis_defined);
  EXPECT_FALSE(identity.skew_axis_defined);
  EXPECT_FALSE(identity.adjugate_axis_defined);
  EXPECT_EQ(identity.angle_rad, 0.0);
  EXPECT_EQ(identity.axis, glm::dvec3(1, 0, 0));
}

TEST(TraceDecomposition, ExactlyHalfATurnTakesTheCanonicalSign) {
  // 180 about (1, -2, 2)/3 is 2 n n^T - I (hand); the sign is not in the matrix: first component positive.
  glm::dvec3 n = glm::dvec3(-1, 2, -2) / 3.0;
  glm::dmat3 r = 2.0 * glm::outerProduct(n, n) - glm::dmat3(1.0);
  TraceDecomposition d = decompose_rotation_matrix(r);
  EXPECT_NEAR(d.angle_rad, kPi, 1e-15);
  EXPECT_FALSE(d.sign_from_skew);
  EXPECT_LT(glm::length(d.axis + n), 1e-15);
}

TEST(TraceDecomposition, AtHalfATurnTheSkewAxisIsUndefined) {
  // The swap of x and y with z negated is 180 degrees about (1, 1, 0)/sqrt 2: symmetric, so R - R^T = 0 and
  // only the adjugate, 2 2 0 / 2 2 0 / 0 0 0 (hand), gives the axis.
  glm::dmat3 r(0, 1, 0, 1, 0, 0, 0, 0, -1);
  TraceDecomposition d = decompose_rotation_matrix(r);
  EXPECT_FALSE(d.skew_axis_defined);
  EXPECT_TRUE(d.adjugate_axis_defined);
  EXPECT_TRUE(d.axis_defined);
  EXPECT_FALSE(d.axis_from_skew);
  EXPECT_EQ(d.adjugate[0], glm::dvec3(2, 2, 0));
  EXPECT_NEAR(d.axis.x, std::sqrt(0.5), 2e-16);
  EXPECT_NEAR(d.axis.y, std::sqrt(0.5), 2e-16);
}

TEST(TraceDecomposition, EveryAngleAgreesWithRodrigues) {
  auto angles = test::random_uniform(500, 0.0, kPi, 15);
  auto rotations = test::random_rotations(500, 17);
  for (int i = 0; i < 500; ++i) {
    glm::dvec3 n = glm::normalize(glm::dvec3(rotations[i].x, rotations[i].y, rotations[i].z));
    TraceDecomposition d = decompose_rotation_matrix(rodrigues(n, angles[i]));
    EXPECT_NEAR(d.angle_rad, angles[i], 1e-15);
    EXPECT_LT(glm::length(d.axis - n), 2e-15) << angles[i];
  }
}

}  // namespace
}  // namespace qv

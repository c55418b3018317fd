#include "math/euler.h"

#include <cmath>
#include <set>

#define GLM_ENABLE_EXPERIMENTAL
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

#include "math/quaternion.h"
#include "math/rotation_matrix.h"
#include "random_rotations.h"

namespace qv {
namespace {

const double kPi = 3.141592653589793;
using test::max_abs_diff;

EulerConvention conv(const char* name) { return *parse_euler_convention(name); }

// Elementary rotations from GLM (independent of elementary_rotation).
glm::dmat3 rx(double a) { return glm::dmat3(glm::rotate(glm::dmat4(1.0), a, glm::dvec3(1, 0, 0))); }
glm::dmat3 ry(double a) { return glm::dmat3(glm::rotate(glm::dmat4(1.0), a, glm::dvec3(0, 1, 0))); }
glm::dmat3 rz(double a) { return glm::dmat3(glm::rotate(glm::dmat4(1.0), a, glm::dvec3(0, 0, 1))); }

TEST(EulerConvention, ParsesCaseAsIntrinsicOrExtrinsic) {
  EulerConvention zxy = conv("ZXY");
  EXPECT_TRUE(zxy.intrinsic);
  EXPECT_EQ(zxy.axes[0], 2);
  EXPECT_EQ(zxy.axes[1], 0);
  EXPECT_EQ(zxy.axes[2], 1);
  EXPECT_FALSE(conv("zxz").intrinsic);
  EXPECT_TRUE(conv("zxz").is_proper());
  EXPECT_EQ(conv("yxz").name(), "yxz");
  for (const char* bad : {"XXY", "XYY", "XyZ", "xYz", "abc", "XY", "XYZW", "", "123", "XYz"}) {
    EXPECT_FALSE(parse_euler_convention(bad)) << bad;
  }
}

TEST(EulerConvention, TwentyFourDistinctConventions) {
  const auto& all = all_euler_conventions();
  ASSERT_EQ(all.size(), 24u);
  std::set<std::string> names;
  int proper = 0, intrinsic = 0;
  for (const EulerConvention& c : all) {
    names.insert(c.name());
    proper += c.is_proper();
    intrinsic += c.intrinsic;
    EXPECT_EQ(parse_euler_convention(c.name()), c);
  }
  EXPECT_EQ(names.size(), 24u);
  EXPECT_EQ(proper, 12);
  EXPECT_EQ(intrinsic, 12);
}

TEST(EulerToRotation, ElementaryMatricesMatchGlmRotate) {
  for (double a : {0.3, -1.2, 2.9}) {
    EXPECT_LT(max_abs_diff(elementary_rotation(0, a), rx(a)), 1e-15);
    EXPECT_LT(max_abs_diff(elementary_rotation(1, a), ry(a)), 1e-15);
    EXPECT_LT(max_abs_diff(elementary_rotation(2, a), rz(a)), 1e-15);
  }
}

TEST(EulerToRotation, IntrinsicIsLetterOrderProductExtrinsicIsReversed) {
  double a = 0.4, b = -0.9, c = 2.2;
  EXPECT_LT(max_abs_diff(euler_to_matrix({a, b, c}, conv("XYZ")), rx(a) * ry(b) * rz(c)), 1e-15);
  EXPECT_LT(max_abs_diff(euler_to_matrix({a, b, c}, conv("xyz")), rz(c) * ry(b) * rx(a)), 1e-15);
  EXPECT_LT(max_abs_diff(euler_to_matrix({a, b, c}, conv("ZXZ")), rz(a) * rx(b) * rz(c)), 1e-15);
  // GLM's gtx eulerAngleXYZ(t1, t2, t3) is X(t1) Y(t2) Z(t3): our intrinsic XYZ.
  EXPECT_LT(max_abs_diff(euler_to_matrix({a, b, c}, conv("XYZ")), glm::dmat3(glm::eulerAngleXYZ(a, b, c))), 1e-15);
  EXPECT_LT(max_abs_diff(euler_to_matrix({a, b, c}, conv("YXZ")), glm::dmat3(glm::eulerAngleYXZ(a, b, c))), 1e-15);
}

TEST(EulerToRotation, SeedRollPitchYawExample) {
  // R(r, p, y) = R_z(y) R_x(p) R_y(r): intrinsic ZXY with (y, p, r), extrinsic yxz with (r, p, y).
  double r = 0.1, p = 0.2, y = 0.3;
  glm::dmat3 expected = rz(y) * rx(p) * ry(r);
  EXPECT_LT(max_abs_diff(euler_to_matrix({y, p, r}, conv("ZXY")), expected), 1e-15);
  EXPECT_LT(max_abs_diff(euler_to_matrix({r, p, y}, conv("yxz")), expected), 1e-15);
}

TEST(EulerToRotation, QuaternionAndMatrixRoutesAgreeInAll24) {
  auto angles = test::random_uniform(300, -kPi, kPi);
  for (const EulerConvention& c : all_euler_conventions()) {
    for (int n = 0; n < 100; ++n) {
      glm::dvec3 e(angles[3 * n], angles[3 * n + 1], angles[3 * n + 2]);
      EXPECT_LT(max_abs_diff(quat_to_matrix(euler_to_quat(e, c)), euler_to_matrix(e, c)), 1e-14) << c.name();
    }
  }
}

TEST(EulerToRotation, IntrinsicAbcEqualsExtrinsicCbaWithReversedAngles) {
  auto angles = test::random_uniform(30, -kPi, kPi, 31);
  for (const EulerConvention& c : all_euler_conventions()) {
    if (!c.intrinsic) continue;
    EulerConvention reversed;
    reversed.intrinsic = false;
    for (int i = 0; i < 3; ++i) reversed.axes[i] = c.axes[2 - i];
    for (int n = 0; n < 10; ++n) {
      glm::dvec3 e(angles[3 * n], angles[3 * n + 1], angles[3 * n + 2]);
      EXPECT_LT(angle_between(euler_to_quat(e, c), euler_to_quat(glm::dvec3(e[2], e[1], e[0]), reversed)), 1e-12)
          << c.name() << " vs " << reversed.name();
    }
  }
}

TEST(QuatToEuler, RoundTripRandomRotationsAll24) {
  auto rotations = test::random_rotations(1000, 2024);
  for (const EulerConvention& c : all_euler_conventions()) {
    for (const glm::dquat& q : rotations) {
      EulerAngles e = quat_to_euler(q, c);
      EXPECT_FALSE(e.gimbal_lock);
      EXPECT_LT(angle_between(euler_to_quat(e.angles_rad, c), q), 1e-12) << c.name();
      for (int i : {0, 2}) {
        EXPECT_LE(std::abs(e.angles_rad[i]), kPi);
      }
      if (c.is_proper()) {
        EXPECT_GE(e.angles_rad[1], 0.0);
        EXPECT_LE(e.angles_rad[1], kPi);
      } else {
        EXPECT_LE(std::abs(e.angles_rad[1]), kPi / 2);
      }
    }
  }
}

TEST(QuatToEuler, RecoversAnglesInsideTheirRanges) {
  // Within the ranges (away from the seams and the singular middle angle) the triple is unique.
  auto u = test::random_uniform(600, -1.0, 1.0, 8);
  for (const EulerConvention& c : all_euler_conventions()) {
    for (int n = 0; n < 200; ++n) {
      double middle = c.is_proper() ? kPi / 2 + 1.4 * u[3 * n + 1] : 1.4 * u[3 * n + 1];
      glm::dvec3 e(3.0 * u[3 * n], middle, 3.0 * u[3 * n + 2]);
      glm::dvec3 back = quat_to_euler(euler_to_quat(e, c), c).angles_rad;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], e[i], 1e-12) << c.name();
    }
  }
}

TEST(QuatToEuler, GimbalLockInAll24IsFlaggedAndRebuildsTheRotation) {
  auto u = test::random_uniform(40, -3.0, 3.0, 9);
  for (const EulerConvention& c : all_euler_conventions()) {
    std::vector<double> singular =
        c.is_proper() ? std::vector<double>{0.0, kPi} : std::vector<double>{kPi / 2, -kPi / 2};
    for (double middle : singular) {
      for (int n = 0; n < 20; ++n) {
        glm::dvec3 e(u[2 * n], middle, u[2 * n + 1]);
        glm::dquat q = euler_to_quat(e, c);
        EulerAngles back = quat_to_euler(q, c);
        EXPECT_TRUE(back.gimbal_lock) << c.name() << " middle " << middle;
        EXPECT_EQ(back.angles_rad[2], 0.0);
        EXPECT_FALSE(std::signbit(back.angles_rad[2]));  // printed as 0, not -0
        EXPECT_LT(angle_between(euler_to_quat(back.angles_rad, c), q), 1e-12) << c.name();
        EXPECT_LT(max_abs_diff(euler_to_matrix(back.angles_rad, c), quat_to_matrix(q)), 1e-12);
      }
    }
  }
}

// Within the tolerance but not exactly at lock, setting the third angle to 0 moves the rotation. For the
// proper form R_i(a) R_j(b) R_i(c) with b = d (the margin), moving all of c into a changes the rotation by
// R_i(c) R_j(d) R_i(-c) against R_j(d): two turns by d about axes c apart, 4 asin(sin(d/2) |sin(c/2)|)
// ~ 2 d |sin(c/2)| apart (by hand). So the rebuilt rotation is within 2 * margin < 2e-7 rad, and exact only
// at exact lock.
TEST(QuatToEuler, NearGimbalLockTheRebuildIsWithinTwiceTheMargin) {
  const double deg = kPi / 180;
  EulerConvention xyz = *parse_euler_convention("XYZ");
  // The example euler:XYZ:10,89.999995,20: margin 5e-6 degrees, third angle 20.
  glm::dquat q = euler_to_quat(glm::dvec3(10 * deg, 89.999995 * deg, 20 * deg), xyz);
  EulerAngles back = quat_to_euler(q, xyz);
  ASSERT_TRUE(back.gimbal_lock);
  double margin = 5e-6 * deg;
  double expected = 4 * std::asin(std::sin(margin / 2) * std::sin(10 * deg));
  EXPECT_NEAR(angle_between(euler_to_quat(back.angles_rad, xyz), q), expected, 1e-6 * expected);
  EXPECT_GT(expected, 3.0e-8);  // the 3e-8 rad seen
  auto u = test::random_uniform(60, -3.1, 3.1, 21);
  for (const EulerConvention& c : all_euler_conventions()) {
    for (double d : {1e-9, 4e-8, 9.9e-8}) {
      for (int n = 0; n < 30; ++n) {
        double middle = c.is_proper() ? d : kPi / 2 - d;
        glm::dquat turned = euler_to_quat(glm::dvec3(u[2 * n], middle, u[2 * n + 1]), c);
        EulerAngles locked = quat_to_euler(turned, c);
        ASSERT_TRUE(locked.gimbal_lock) << c.name();
        double error = angle_between(euler_to_quat(locked.angles_rad, c), turned);
        EXPECT_LE(error, 2 * d + 1e-15) << c.name();
        EXPECT_NEAR(error, 4 * std::asin(std::sin(d / 2) * std::abs(std::sin(u[2 * n + 1] / 2))), 1e-14) << c.name();
      }
    }
  }
}

TEST(QuatToEuler, JustOutsideTheToleranceIsNotGimbalLock) {
  for (const EulerConvention& c : all_euler_conventions()) {
    double middle = (c.is_proper() ? 0.0 : kPi / 2) + (c.is_proper() ? 1e-6 : -1e-6);
    glm::dquat q = euler_to_quat(glm::dvec3(0.5, middle, -0.7), c);
    EulerAngles back = quat_to_euler(q, c);
    EXPECT_FALSE(back.gimbal_lock) << c.name();
    EXPECT_LT(angle_between(euler_to_quat(back.angles_rad, c), q), 1e-12) << c.name();
  }
}

TEST(QuatToEuler, FloatRoundTrip) {
  for (const glm::dquat& qd : test::random_rotations(300, 4)) {
    glm::quat q(qd);
    for (const EulerConvention& c : all_euler_conventions()) {
      EulerAnglesF e = quat_to_euler(q, c);
      EXPECT_LT(angle_between(euler_to_quat(e.angles_rad, c), q), 1e-6f) << c.name();
    }
  }
}

TEST(QuatToEuler, KnownValue) {
  // 90 degrees about z is yaw 90 in ZYX, and in xyz it is (0, 0, 90).
  glm::dquat q(std::sqrt(0.5), 0, 0, std::sqrt(0.5));
  glm::dvec3 zyx = quat_to_euler(q, conv("ZYX")).angles_rad;
  EXPECT_NEAR(zyx[0], kPi / 2, 1e-15);
  EXPECT_NEAR(zyx[1], 0.0, 1e-15);
  glm::dvec3 xyz = quat_to_euler(q, conv("xyz")).angles_rad;
  EXPECT_NEAR(xyz[2], kPi / 2, 1e-15);
  EXPECT_NEAR(quat_to_euler(glm::dquat(1, 0, 0, 0), conv("ZXZ")).angles_rad[0], 0.0, 1e-15);
  EXPECT_TRUE(quat_to_euler(glm::dquat(1, 0, 0, 0), conv("ZXZ")).gimbal_lock);  // middle 0: proper lock
}

}  // namespace
}  // namespace qv

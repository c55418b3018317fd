// Tests of ui/four_gimbals.h: the four gimbals hold exactly the orientation asked for, their middle
// gimbal stays at right angles in every convention, and on a path through the three-gimbal set's lock
// the four-gimbal set keeps its margin while its redundant gimbal turns smoothly.
#include "lessons/four_gimbals.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "math/quaternion.h"

namespace qv {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dquat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(glm::dquat(n(rng), n(rng), n(rng), n(rng)));
}

TEST(FourGimbals, HoldTheOrientationWithTheMiddleGimbalAtRightAnglesInAll24Conventions) {
  std::mt19937 rng(12);
  for (const EulerConvention& c : all_euler_conventions()) {
    for (int i = 0; i < 200; ++i) {
      glm::dquat q = random_rotation(rng);
      FourGimbalAngles a = four_gimbal_angles(q, c);
      EXPECT_LT(angle_between(four_gimbal_orientation(a, c), q), 1e-9) << c.name();
      // 90 degrees is the largest margin there is: the middle angle at 0 (Tait-Bryan) or 90 (proper).
      EXPECT_NEAR(gimbal_margin_rad(a.angles_rad[1], c), 0.5 * kPi, 1e-7) << c.name();
      EXPECT_NEAR(four_gimbal_rings(a, c).alignment, 0.0, 1e-7) << c.name();
    }
  }
}

TEST(FourGimbals, OnAPathThroughTheThreeGimbalLockOnlyTheThreeLock) {
  // Intrinsic XYZ with the middle angle running from 60 to 120 degrees: the three-gimbal set passes
  // gimbal lock at 90; the four-gimbal set keeps 90 degrees of margin all the way.
  EulerConvention c = *parse_euler_convention("XYZ");
  double redundant = 0.0, previous = 0.0, min_three = 1.0, max_step = 0.0;
  for (int k = 0; k <= 600; ++k) {
    double b = (60.0 + 0.1 * k) * kPi / 180.0;
    glm::dquat q = euler_to_quat(glm::dvec3(0.4, b, -0.7), c);
    min_three = std::min(min_three, gimbal_margin_rad(quat_to_euler(q, c).angles_rad[1], c));
    FourGimbalAngles a = four_gimbal_angles(q, c, redundant);
    EXPECT_NEAR(gimbal_margin_rad(a.angles_rad[1], c), 0.5 * kPi, 1e-7) << k;
    if (k > 0) max_step = std::max(max_step, std::abs(std::remainder(a.redundant_rad - previous, 2.0 * kPi)));
    previous = redundant = a.redundant_rad;
  }
  EXPECT_LT(min_three, 1e-6);            // the three lock
  EXPECT_LT(max_step, 1.0 * kPi / 180);  // 0.1-degree steps never make the fourth gimbal jump by a degree
}

TEST(FourGimbals, TheRedundantRingTurnsAboutTheFixedMiddleAxisAndCarriesTheOthers) {
  std::mt19937 rng(5);
  for (const EulerConvention& c : all_euler_conventions()) {
    glm::dquat q = random_rotation(rng);
    FourGimbalAngles a = four_gimbal_angles(q, c);
    FourGimbalRings r = four_gimbal_rings(a, c);
    glm::dvec3 e(0.0);
    e[c.axes[1]] = 1.0;
    EXPECT_LT(glm::length(r.rings[0].axis - e), 1e-12) << c.name();
    // The innermost ring turns with the model: its axis is the model's axis of that letter.
    int inner_letter = c.intrinsic ? c.axes[2] : c.axes[0];
    glm::dvec3 body(0.0);
    body[inner_letter] = 1.0;
    EXPECT_LT(glm::length(r.rings[3].axis - q * body), 1e-9) << c.name();
  }
}

TEST(FourGimbals, WhereTheRedundantAngleIsFreeThePreviousOneIsKept) {
  // Intrinsic XYZ: the inner axis z along the world middle axis y is the free case.
  EulerConvention c = *parse_euler_convention("XYZ");
  glm::dquat q = glm::angleAxis(-0.5 * kPi, glm::dvec3(1, 0, 0));  // takes z to y
  FourGimbalAngles a = four_gimbal_angles(q, c, 0.3);
  EXPECT_DOUBLE_EQ(a.redundant_rad, 0.3);
  EXPECT_LT(angle_between(four_gimbal_orientation(a, c), q), 1e-9);
}

}  // namespace
}  // namespace qv

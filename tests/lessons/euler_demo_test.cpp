// Tests of ui/euler_demo.h: the demo lerps the typed triples, not angles re-extracted from the
// orientations, so what it shows is what the numbers say.
#include "lessons/euler_demo.h"

#include <gtest/gtest.h>

#include "math/quaternion.h"

namespace qv {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(EulerDemo, LerpsTheTypedTriplesSo170To190GoesTheShortWay) {
  EulerDemo demo;
  demo.from_deg = {170, 0, 0};
  demo.to_deg = {190, 0, 0};  // re-extracted, 190 would read -170, and the lerp would pass through 0
  GimbalPreset c = gimbal_preset(GimbalPresetKind::convention, *parse_euler_convention("XYZ"));
  EXPECT_EQ(euler_demo_angles_deg(demo, 0.5), glm::dvec3(180, 0, 0));
  EXPECT_LT(angle_between(euler_demo_orientation(demo, c, 0.5), glm::angleAxis(kPi, glm::dvec3(1, 0, 0))), 1e-12);
}

TEST(EulerDemo, TwoTurnsTypedAreTwoTurnsAnimated) {
  EulerDemo demo;
  demo.from_deg = {0, 0, 0};
  demo.to_deg = {0, 0, 720};
  GimbalPreset c = gimbal_preset(GimbalPresetKind::convention, *parse_euler_convention("ZYX"));
  // A quarter of the way is 180 degrees about the last letter's axis (x); three quarters is 540 = 180.
  for (double t : {0.25, 0.75})
    EXPECT_LT(angle_between(euler_demo_orientation(demo, c, t), glm::angleAxis(kPi, glm::dvec3(1, 0, 0))), 1e-12);
  EXPECT_LT(angle_between(euler_demo_orientation(demo, c, 0.5), glm::dquat(1, 0, 0, 0)), 1e-12);
}

TEST(EulerDemo, TheTableIsTheLecturesYawPitchRollUnderTheAircraftPreset) {
  // Orientation 1 of the slide's table: yaw 168, pitch 2.7, roll 2.8, i.e. Rz(168) Rx(2.7) Ry(2.8).
  EulerDemo demo;
  EXPECT_EQ(demo.from_deg, glm::dvec3(168.0, 2.7, 2.8));
  EXPECT_EQ(demo.to_deg, glm::dvec3(71.6, 55.1, 32.8));
  GimbalPreset p = gimbal_preset(GimbalPresetKind::aircraft, *parse_euler_convention("XYZ"));
  const double d = kPi / 180.0;
  glm::dquat expected = glm::angleAxis(168.0 * d, glm::dvec3(0, 0, 1)) * glm::angleAxis(2.7 * d, glm::dvec3(1, 0, 0)) *
                        glm::angleAxis(2.8 * d, glm::dvec3(0, 1, 0));
  EXPECT_LT(angle_between(euler_demo_orientation(demo, p, 0.0), expected), 1e-12);
  // Orientation 2 at t = 1: Rz(71.6) Rx(55.1) Ry(32.8).
  expected = glm::angleAxis(71.6 * d, glm::dvec3(0, 0, 1)) * glm::angleAxis(55.1 * d, glm::dvec3(1, 0, 0)) *
             glm::angleAxis(32.8 * d, glm::dvec3(0, 1, 0));
  EXPECT_LT(angle_between(euler_demo_orientation(demo, p, 1.0), expected), 1e-12);
}

TEST(EulerDemo, SpeedIsAFractionOfTheWayPerSecond) {
  EulerDemo demo;
  demo.speed_per_s = 0.25;
  play(demo.player);
  EXPECT_TRUE(advance_euler_demo(demo, 2.0));
  EXPECT_NEAR(demo.player.t, 0.5, 1e-12);
  demo.speed_per_s = 0.0;  // refused: no step, no division by zero
  EXPECT_FALSE(advance_euler_demo(demo, 1.0));
}

}  // namespace
}  // namespace qv

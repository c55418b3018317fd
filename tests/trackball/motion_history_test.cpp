#include "trackball/motion_history.h"

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

namespace qv {
namespace {

TEST(MotionHistory, ConstantSpeedIsMeasuredOverTime) {
  MotionHistory h;
  const glm::vec3 y(0, 1, 0);
  for (int i = 0; i <= 20; ++i) h.add(i * 0.01, glm::angleAxis(0.02f * i, y));  // 2 rad/s
  const AngularVelocity w = h.velocity(0.20, 0.1, RotationFrame::world);
  EXPECT_NEAR(w.speed_rad_s, 2.0, 1e-4);
  EXPECT_NEAR(w.axis.y, 1.0f, 1e-6f);
}

TEST(MotionHistory, APauseBeforeReleaseMeansNoSpin) {
  MotionHistory h;
  h.add(0.0, glm::quat(1, 0, 0, 0));
  h.add(0.05, glm::angleAxis(0.1f, glm::vec3(1, 0, 0)));
  EXPECT_EQ(h.velocity(0.2, 0.1, RotationFrame::world).speed_rad_s, 0.0);
  EXPECT_GT(h.velocity(0.1, 0.1, RotationFrame::world).speed_rad_s, 0.0);
}

TEST(MotionHistory, ObjectFrameAxisIsInTheObjectsCoordinates) {
  MotionHistory h;
  const glm::quat base = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 0, 1));  // object x = world y
  h.add(0.0, base);
  h.add(0.05, glm::angleAxis(0.1f, glm::vec3(0, 1, 0)) * base);  // about world y
  EXPECT_NEAR(h.velocity(0.05, 0.1, RotationFrame::world).axis.y, 1.0f, 1e-6f);
  EXPECT_NEAR(h.velocity(0.05, 0.1, RotationFrame::object).axis.x, 1.0f, 1e-6f);
}

TEST(MotionHistory, OneSampleIsNoVelocityAndTheRingNeverGrows) {
  MotionHistory h;
  h.add(0.0, glm::quat(1, 0, 0, 0));
  EXPECT_EQ(h.velocity(0.0, 0.1, RotationFrame::world).speed_rad_s, 0.0);
  for (int i = 0; i < 1000; ++i) h.add(i * 1e-3, glm::angleAxis(1e-3f * i, glm::vec3(0, 0, 1)));
  EXPECT_EQ(h.size(), MotionHistory::kCapacity);
  EXPECT_NEAR(h.velocity(0.999, 0.1, RotationFrame::world).speed_rad_s, 1.0, 1e-3);
}

}  // namespace
}  // namespace qv

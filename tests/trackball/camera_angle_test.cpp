// The camera's angle: where the three-quarter view puts the eye (worked out by hand from 20° up and 30° to
// the right), that the world's vertical stays vertical on the screen, that a horizontal drag under it turns
// about the camera's up (the lecture's back-transform) and that the names round-trip.
#include "trackball/camera_angle.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "trackball/trackball.h"

namespace qv {
namespace {

const float kDeg = 3.14159265358979f / 180.0f;

TEST(CameraAngle, ThreeQuarterLooksFrom20DegreesAboveAnd30ToTheRight) {
  // The eye's direction from the target in the world: the tilt undone from the camera's +z.
  const glm::vec3 eye = glm::conjugate(camera_angle_tilt(CameraAngle::three_quarter)) * glm::vec3(0, 0, 1);
  const glm::vec3 by_hand(std::cos(20 * kDeg) * std::sin(30 * kDeg), std::sin(20 * kDeg),
                          std::cos(20 * kDeg) * std::cos(30 * kDeg));
  EXPECT_LT(glm::length(eye - by_hand), 1e-6f);
  EXPECT_NEAR(std::asin(eye.y) / kDeg, 20.0f, 1e-4f);          // elevation
  EXPECT_NEAR(std::atan2(eye.x, eye.z) / kDeg, 30.0f, 1e-4f);  // azimuth, towards +x (the viewer's right)
  EXPECT_NEAR(glm::length(camera_angle_tilt(CameraAngle::three_quarter)), 1.0f, 1e-6f);
}

TEST(CameraAngle, TheWorldsVerticalStaysVerticalOnTheScreen) {
  // Seen through the tilt, +y has no screen-x component: upright models stand upright, no roll.
  const glm::vec3 up_seen = camera_angle_tilt(CameraAngle::three_quarter) * glm::vec3(0, 1, 0);
  EXPECT_NEAR(up_seen.x, 0.0f, 1e-7f);
  EXPECT_GT(up_seen.y, 0.9f);
}

TEST(CameraAngle, StraightOnIsTheIdentity) {
  EXPECT_EQ(camera_angle_tilt(CameraAngle::straight_on), glm::quat(1, 0, 0, 0));
}

TEST(CameraAngle, NamesRoundTripAndOthersAreRefused) {
  for (CameraAngle a : {CameraAngle::three_quarter, CameraAngle::straight_on})
    EXPECT_EQ(parse_camera_angle(name_of(a)), a);
  EXPECT_STREQ(name_of(CameraAngle::three_quarter), "three-quarter");
  EXPECT_STREQ(name_of(CameraAngle::straight_on), "straight-on");
  EXPECT_FALSE(parse_camera_angle("three_quarter"));
  EXPECT_FALSE(parse_camera_angle(""));
}

TEST(CameraAngle, AHorizontalDragTurnsAboutTheCamerasUpInTheWorld) {
  // The camera's up in the world, by hand: R_y(30°) R_x(−20°) (0, 1, 0).
  const glm::vec3 camera_up(-std::sin(20 * kDeg) * std::sin(30 * kDeg), std::cos(20 * kDeg),
                            -std::sin(20 * kDeg) * std::cos(30 * kDeg));
  TrackballSettings s;
  s.spin = false;
  Trackball tb(s);
  tb.set_viewport({800, 800});
  tb.set_camera_rotation(glm::conjugate(camera_angle_tilt(CameraAngle::three_quarter)));
  tb.press({400, 400}, {}, 0.0);
  tb.move({480, 400}, 0.1);
  tb.release({480, 400}, 0.2);
  const glm::quat q = tb.orientation();
  const glm::vec3 axis = glm::normalize(glm::vec3(q.x, q.y, q.z)) * (q.w < 0 ? -1.0f : 1.0f);
  EXPECT_LT(glm::length(axis - camera_up), 1e-5f) << axis.x << " " << axis.y << " " << axis.z;
  EXPECT_GT(2.0f * std::acos(std::fabs(q.w)) / kDeg, 5.0f);  // a real turn, not a no-op
}

}  // namespace
}  // namespace qv

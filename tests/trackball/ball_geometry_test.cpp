#include "trackball/ball_geometry.h"

#include <gtest/gtest.h>

namespace qv {
namespace {

TEST(BallGeometry, CircleIsAFractionOfHalfTheShorterSide) {
  const BallGeometry b = ball_geometry({1920, 1080}, BallShape::circle, 0.8f);
  EXPECT_EQ(b.center_px, glm::vec2(960, 540));
  EXPECT_FLOAT_EQ(b.radius_px.x, 0.8f * 540);
  EXPECT_FLOAT_EQ(b.radius_px.y, 0.8f * 540);
}

TEST(BallGeometry, EllipseNormalisesEachSide) {
  const BallGeometry b = ball_geometry({1920, 1080}, BallShape::ellipse, 1.0f);
  EXPECT_EQ(b.radius_px, glm::vec2(960, 540));
  // The window's corners are the ellipse's (1, +-1) points.
  EXPECT_EQ(window_to_ball({1920, 0}, b), glm::vec2(1, 1));
  EXPECT_EQ(window_to_ball({0, 1080}, b), glm::vec2(-1, -1));
}

TEST(BallGeometry, WindowYDownIsBallYUpAndTheMapsAreInverse) {
  const glm::vec2 c(300, 200);
  const BallGeometry b = ball_geometry({800, 600}, BallShape::circle, 0.5f, &c);
  EXPECT_EQ(window_to_ball({300, 50}, b), glm::vec2(0, 1));  // 150 px above the centre, radius 150
  const glm::vec2 p(123.5f, 456.25f);
  const glm::vec2 back = ball_to_window(window_to_ball(p, b), b);
  EXPECT_NEAR(back.x, p.x, 1e-4f);
  EXPECT_NEAR(back.y, p.y, 1e-4f);
}

TEST(BallGeometry, ZeroSizeStaysFinite) {
  const BallGeometry b = ball_geometry({0, 0}, BallShape::circle, 0.8f);
  EXPECT_GT(b.radius_px.x, 0.0f);
}

}  // namespace
}  // namespace qv

#include "math/degrees.h"

#include <cmath>

#include <gtest/gtest.h>

namespace qv {
namespace {

const double kPi = 3.141592653589793;

TEST(Degrees, ReducesExactlyIntoTheHalfOpenTurn) {
  // Expected values from exact integer arithmetic on the doubles (Python: int(1e20) % 360 == 280,
  // int(7.5e18) % 360 == 120, int(-1e20) % 360 == 80), then moved into (-180, 180].
  EXPECT_EQ(reduce_degrees(1e20), -80.0);
  EXPECT_EQ(reduce_degrees(7.5e18), 120.0);
  EXPECT_EQ(reduce_degrees(-1e20), 80.0);
  EXPECT_EQ(reduce_degrees(540.0), 180.0);
  EXPECT_EQ(reduce_degrees(-180.0), 180.0);
  EXPECT_EQ(reduce_degrees(180.0), 180.0);
  EXPECT_EQ(reduce_degrees(-190.0), 170.0);
  EXPECT_EQ(reduce_degrees(359.5), -0.5);
  EXPECT_EQ(reduce_degrees(0.1), 0.1);  // already in range: untouched, bit for bit
  EXPECT_FALSE(std::signbit(reduce_degrees(-0.0)));
  EXPECT_FALSE(std::signbit(reduce_degrees(-720.0)));
  EXPECT_TRUE(std::isnan(reduce_degrees(std::nan(""))));
}

TEST(Degrees, ToRadiansIsOneRoundingOfTheReducedAngle) {
  EXPECT_EQ(degrees_to_radians(1e20), -80.0 * (kPi / 180.0));
  EXPECT_EQ(degrees_to_radians(90.0), kPi / 2);
  EXPECT_EQ(degrees_to_radians(450.0), kPi / 2);
}

TEST(Degrees, KeepingTheSignReducesModuloTwoTurns) {
  // (-360, 360]: the half angle, and so the quaternion's sign, is unchanged.
  EXPECT_EQ(reduce_degrees_keeping_sign(190.0), 190.0);
  EXPECT_EQ(reduce_degrees_keeping_sign(360.0), 360.0);
  EXPECT_EQ(reduce_degrees_keeping_sign(-360.0), 360.0);
  EXPECT_EQ(reduce_degrees_keeping_sign(-540.0), 180.0);
  EXPECT_EQ(reduce_degrees_keeping_sign(730.0), 10.0);
  // 1e20 is exact, = 0 mod 16 and = 10 mod 45, so 640 mod 720 (by hand): -80.
  EXPECT_EQ(reduce_degrees_keeping_sign(1e20), -80.0);
  EXPECT_FALSE(std::signbit(reduce_degrees_keeping_sign(-720.0)));
  EXPECT_EQ(degrees_to_radians_keeping_sign(270.0), 270.0 * (kPi / 180.0));
}

}  // namespace
}  // namespace qv

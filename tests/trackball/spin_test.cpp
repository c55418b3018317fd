// Spin closed forms against their definition (integral of the speed) and the half-life property.
#include "trackball/spin.h"

#include <cmath>

#include <gtest/gtest.h>

namespace qv {
namespace {

TEST(Spin, UndampedAngleIsSpeedTimesTime) {
  EXPECT_DOUBLE_EQ(spin_angle_rad(2.0, 0.0, 3.0), 6.0);
  EXPECT_DOUBLE_EQ(spin_speed_rad_s(2.0, 0.0, 100.0), 2.0);
  EXPECT_TRUE(std::isinf(spin_stop_time_s(2.0, 0.0)));
}

TEST(Spin, SpeedHalvesEveryHalfLife) {
  EXPECT_NEAR(spin_speed_rad_s(4.0, 0.5, 0.5), 2.0, 1e-12);
  EXPECT_NEAR(spin_speed_rad_s(4.0, 0.5, 1.5), 0.5, 1e-12);
  // The angle in the second half-life is half the angle in the first.
  const double first = spin_angle_rad(4.0, 0.5, 0.5);
  const double second = spin_angle_rad(4.0, 0.5, 1.0) - first;
  EXPECT_NEAR(first / second, 2.0, 1e-12);
}

TEST(Spin, DampedAngleIsTheIntegralOfTheSpeed) {
  const double omega0 = 3.0, h = 0.4, t_end = 1.7;
  const int n = 200000;
  double integral = 0.0;  // trapezoid rule
  for (int i = 0; i < n; ++i) {
    const double a = t_end * i / n, b = t_end * (i + 1) / n;
    integral += 0.5 * (b - a) * (spin_speed_rad_s(omega0, h, a) + spin_speed_rad_s(omega0, h, b));
  }
  EXPECT_NEAR(spin_angle_rad(omega0, h, t_end), integral, 1e-9);
}

TEST(Spin, DampedTotalIsOmegaTimesHalfLifeOverLnTwo) {
  const double omega0 = 3.0, h = 0.4;
  EXPECT_NEAR(spin_total_angle_rad(omega0, h), omega0 * h / std::log(2.0), 1e-12);
  const double stop = spin_stop_time_s(omega0, h);
  EXPECT_NEAR(spin_speed_rad_s(omega0, h, stop), kSpinStopRadS, 1e-12);
  // What is left after the stop is the tail of a spin at the stop speed.
  EXPECT_NEAR(spin_total_angle_rad(omega0, h) - spin_angle_rad(omega0, h, stop), spin_total_angle_rad(kSpinStopRadS, h),
              1e-12);
}

TEST(Spin, NegativeTimeTurnsNothing) {
  EXPECT_EQ(spin_angle_rad(3.0, 0.5, -1.0), 0.0);
  EXPECT_EQ(spin_stop_time_s(1e-6, 0.5), 0.0);
}

}  // namespace
}  // namespace qv

// Tests of ui/interpolation_player.h: how play, pause and scrub map wall-clock time to t, and the
// methods' end points and speeds (Shoemake 1985: slerp turns at a constant rate, nlerp does not).
#include "lessons/interpolation_player.h"

#include <cmath>

#include <gtest/gtest.h>

#include "math/quaternion.h"

namespace qv {
namespace {

InterpolationPlayer playing(PlayMode mode, double t) {
  InterpolationPlayer p;
  p.mode = mode;
  p.t = t;
  p.duration_s = 2.0;
  play(p);
  return p;
}

TEST(InterpolationPlayer, PausedOrBadStepsChangeNothing) {
  InterpolationPlayer p;
  p.t = 0.3;
  EXPECT_FALSE(advance(p, 0.5));
  EXPECT_EQ(p.t, 0.3);
  play(p);
  EXPECT_FALSE(advance(p, std::nan("")));
  EXPECT_FALSE(advance(p, -1.0));
  EXPECT_FALSE(advance(p, INFINITY));
  p.duration_s = 0.0;
  EXPECT_FALSE(advance(p, 0.1));
  EXPECT_EQ(p.t, 0.3);
}

TEST(InterpolationPlayer, TAdvancesByDtOverDuration) {
  InterpolationPlayer p = playing(PlayMode::loop, 0.0);
  EXPECT_TRUE(advance(p, 0.5));
  EXPECT_DOUBLE_EQ(p.t, 0.25);
  // Frame-rate independent: 60 steps of 1/60 s equal one step of 1 s.
  InterpolationPlayer a = playing(PlayMode::loop, 0.0), b = playing(PlayMode::loop, 0.0);
  for (int i = 0; i < 60; ++i) advance(a, 1.0 / 60.0);
  advance(b, 1.0);
  EXPECT_NEAR(a.t, b.t, 1e-12);
}

TEST(InterpolationPlayer, LoopWrapsPingPongReflectsOnceStops) {
  InterpolationPlayer loop = playing(PlayMode::loop, 0.9);
  advance(loop, 0.4);  // + 0.2
  EXPECT_NEAR(loop.t, 0.1, 1e-12);

  InterpolationPlayer pp = playing(PlayMode::ping_pong, 0.9);
  advance(pp, 0.4);  // up to 1 then back 0.1
  EXPECT_NEAR(pp.t, 0.9, 1e-12);
  EXPECT_EQ(pp.direction, -1);
  advance(pp, 0.4);
  EXPECT_NEAR(pp.t, 0.7, 1e-12);
  // A long step: 0.7 going down, then 2.5 units of t = down to 0, up to 1, down to 0.2.
  advance(pp, 5.0);
  EXPECT_NEAR(pp.t, 0.2, 1e-12);
  EXPECT_EQ(pp.direction, -1);

  InterpolationPlayer once = playing(PlayMode::once, 0.8);
  advance(once, 1.0);
  EXPECT_EQ(once.t, 1.0);
  EXPECT_FALSE(once.playing);
  play(once);  // from the end it starts again
  EXPECT_EQ(once.t, 0.0);
}

TEST(InterpolationPlayer, ScrubSetsClampedTAndPauses) {
  InterpolationPlayer p = playing(PlayMode::loop, 0.0);
  scrub(p, 0.42);
  EXPECT_EQ(p.t, 0.42);
  EXPECT_FALSE(p.playing);
  scrub(p, 7.0);
  EXPECT_EQ(p.t, 1.0);
  scrub(p, -3.0);
  EXPECT_EQ(p.t, 0.0);
  scrub(p, std::nan(""));
  EXPECT_EQ(p.t, 0.0);
}

InterpolationSetup setup_between(glm::dquat a, glm::dquat b) {
  InterpolationSetup s;
  s.from = a;
  s.to = b;
  s.convention = *parse_euler_convention("ZYX");
  return s;
}

TEST(Interpolation, EveryMethodStartsAtOneAndEndsAtTwo) {
  glm::dquat a = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2)), b = glm::normalize(glm::dquat(0.2, 0.7, 0.4, -0.5));
  InterpolationSetup s = setup_between(a, b);
  s.middle_keys.push_back(glm::normalize(glm::dquat(0.5, 0.5, 0.5, 0.5)));
  for (int m = 0; m < kInterpolationMethodCount; ++m) {
    auto method = static_cast<InterpolationMethod>(m);
    auto q0 = interpolate(method, s, 0.0), q1 = interpolate(method, s, 1.0);
    ASSERT_TRUE(q0 && q1) << name_of(method);
    EXPECT_LT(angle_between(*q0, a), 1e-9) << name_of(method);
    EXPECT_LT(angle_between(*q1, b), 1e-9) << name_of(method);
  }
  // The spline passes through its middle key at the middle of t (keys are evenly spread).
  auto mid = interpolate(InterpolationMethod::spline, s, 0.5);
  ASSERT_TRUE(mid);
  EXPECT_LT(angle_between(*mid, s.middle_keys[0]), 1e-9);
}

TEST(Interpolation, BezierIsTheSlerpUntilItsControlsAreMovedThenDeCasteljausConstruction) {
  glm::dquat a = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2)), b = glm::normalize(glm::dquat(0.2, 0.7, 0.4, -0.5));
  InterpolationSetup s = setup_between(a, b);
  for (double t : {0.2, 0.5, 0.9})
    EXPECT_LT(angle_between(*interpolate(InterpolationMethod::bezier, s, t), slerp(a, b, t)), 1e-9) << t;
  s.controls_set = true;
  s.control1 = glm::normalize(glm::dquat(0.5, 0.5, 0.5, 0.5));
  s.control2 = glm::normalize(glm::dquat(0.3, -0.6, 0.1, 0.7));
  // t = 1/2 by hand: three levels of halfway slerps between neighbouring controls.
  glm::dquat l1[3] = {slerp(a, s.control1, 0.5), slerp(s.control1, s.control2, 0.5), slerp(s.control2, b, 0.5)};
  glm::dquat l2[2] = {slerp(l1[0], l1[1], 0.5), slerp(l1[1], l1[2], 0.5)};
  EXPECT_LT(angle_between(*interpolate(InterpolationMethod::bezier, s, 0.5), slerp(l2[0], l2[1], 0.5)), 1e-9);
  EXPECT_GT(angle_between(*interpolate(InterpolationMethod::bezier, s, 0.5), slerp(a, b, 0.5)), 0.1);
}

TEST(Interpolation, MatrixLerpThroughAHalfTurnJumpsAtTheMiddle) {
  // I and Rz(180) = diag(-1, -1, 1): the lerp is diag(1 - 2t, 1 - 2t, 1), whose nearest rotation is I
  // before t = 1/2 and Rz(180) after; at t = 1/2 it is singular and there is no orientation at all.
  InterpolationSetup s = setup_between({1, 0, 0, 0}, {0, 0, 0, 1});
  EXPECT_FALSE(interpolate(InterpolationMethod::matrix_lerp, s, 0.5).has_value());
  EXPECT_LT(angle_between(*interpolate(InterpolationMethod::matrix_lerp, s, 0.49), glm::dquat(1, 0, 0, 0)), 1e-12);
  std::vector<double> speed = angular_speed_curve(InterpolationMethod::matrix_lerp, s, 5);  // t = 0, .25, .5, ...
  EXPECT_NEAR(speed[1], 0.0, 1e-9);
  EXPECT_NEAR(speed[3], 0.0, 1e-9);
  EXPECT_GT(speed[2], 1e3);  // the whole half turn within the difference step
}

TEST(Interpolation, SlerpTurnsAtAConstantRateAndNlerpRushesInTheMiddle) {
  // 120 degrees about z: slerp's speed is 120 degrees per unit t everywhere.
  double theta = 2.0 * 3.14159265358979323846 / 3.0;
  InterpolationSetup s = setup_between({1, 0, 0, 0}, glm::angleAxis(theta, glm::dvec3(0, 0, 1)));
  std::vector<double> slerp_speed = angular_speed_curve(InterpolationMethod::slerp, s, 21);
  for (double w : slerp_speed) EXPECT_NEAR(w, 120.0, 1e-3);
  std::vector<double> nlerp_speed = angular_speed_curve(InterpolationMethod::nlerp, s, 21);
  EXPECT_LT(nlerp_speed.front(), 120.0);
  EXPECT_GT(nlerp_speed[10], 120.0);
  // nlerp's speed at the ends, in closed form: q(t) = normalize((1 - t) q1 + t q2) over a half-angle
  // a = 60 degrees turns by 2 atan(t sin a / (1 - t + t cos a)), whose slope at t = 0 is 2 sin a rad per
  // unit t: 2 sin 60 = 1.7320508 rad = 99.2392 degrees.
  EXPECT_NEAR(nlerp_speed.front(), 2.0 * std::sin(theta / 2.0) * 180.0 / 3.14159265358979323846, 1e-2);
}

TEST(Interpolation, TheLongWayTurns360MinusTheShortTurnAboutTheOppositeDirection) {
  // 1 = identity, 2 = 90 degrees about z. Short: 45 degrees about +z at t = 1/2. Long: 270 degrees in
  // all, so 135 degrees about -z at t = 1/2 (worked by hand), and the same end rotation.
  const double d = 3.14159265358979323846 / 180.0;
  InterpolationSetup s = setup_between({1, 0, 0, 0}, glm::angleAxis(90.0 * d, glm::dvec3(0, 0, 1)));
  EXPECT_LT(
      angle_between(*interpolate(InterpolationMethod::slerp, s, 0.5), glm::angleAxis(45.0 * d, glm::dvec3(0, 0, 1))),
      1e-12);
  s.long_way = true;
  const Expected<SlerpPlan> plan = slerp_plan(s);
  ASSERT_TRUE(plan.has_value());
  EXPECT_TRUE(plan->long_way);
  EXPECT_NEAR(plan->theta_rad / d, 135.0, 1e-9);  // on S3: half of the 270 degrees turned
  EXPECT_LT(
      angle_between(*interpolate(InterpolationMethod::slerp, s, 0.5), glm::angleAxis(135.0 * d, glm::dvec3(0, 0, -1))),
      1e-12);
  EXPECT_LT(angle_between(*interpolate(InterpolationMethod::slerp, s, 1.0), s.to), 1e-12);
  for (double w : angular_speed_curve(InterpolationMethod::slerp, s, 11)) EXPECT_NEAR(w, 270.0, 1e-3);
  // Between equal rotations there is no long way (a whole turn about no axis in particular).
  s.to = s.from;
  EXPECT_FALSE(slerp_plan(s).has_value());
  EXPECT_FALSE(interpolate(InterpolationMethod::slerp, s, 0.5).has_value());
}

}  // namespace
}  // namespace qv

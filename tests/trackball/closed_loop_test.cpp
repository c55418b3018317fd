// Tests of trackball/closed_loop.h against the literature: an absolute drag round a closed circle
// returns to the start; an incremental single-angle drag on the plain sphere leaves 2π(1 − √(1 − ρ²/r²)),
// 11.43 degrees for ρ = 0.2, r = 0.8 (Henriksen, Sporring, Hornbæk 2004); Shoemake's doubled angle
// composes exactly, so its incremental loop returns too.
#include "trackball/closed_loop.h"

#include <gtest/gtest.h>

namespace qv {
namespace {

TrackballSettings lecture() { return lecture_trackball_settings(); }

TEST(ClosedLoop, TheLiteratureValueForRho02InABallOf08Is11Point43Degrees) {
  // The closed form alone, worked by hand: 2π(1 − √(1 − 1/16)) = 0.1995173 rad = 11.4315 degrees.
  EXPECT_NEAR(incremental_circle_closed_form_deg(0.2 / 0.8), 11.4315, 1e-3);
  ClosedLoop loop;
  loop.circle_radius = 0.2 / 0.8;
  loop.steps = 2000;
  EXPECT_NEAR(closed_loop_net_rotation_deg(lecture(), DragMode::incremental, loop), 11.43, 0.02);
  EXPECT_LT(closed_loop_net_rotation_deg(lecture(), DragMode::absolute, loop), 1e-2);
}

TEST(ClosedLoop, ALargerCircleLeavesTensOfDegreesIncrementallyAndNothingAbsolutely) {
  ClosedLoop loop;  // ρ = r / 2: 2π(1 − √0.75) = 48.23 degrees
  EXPECT_NEAR(incremental_circle_closed_form_deg(0.5), 48.2309, 1e-3);
  EXPECT_NEAR(closed_loop_net_rotation_deg(lecture(), DragMode::incremental, loop), 48.23, 0.1);
  EXPECT_LT(closed_loop_net_rotation_deg(lecture(), DragMode::absolute, loop), 1e-2);
}

TEST(ClosedLoop, ShoemakesDoubledAngleReturnsEvenIncrementally) {
  TrackballSettings s = lecture();
  s.angle = ArcAngle::doubled;
  ClosedLoop loop;
  EXPECT_LT(closed_loop_net_rotation_deg(s, DragMode::incremental, loop), 0.05);
}

TEST(ClosedLoop, TheLecturePresetIsThePlainSphereSingleAngleAbsoluteWithoutSpin) {
  const TrackballSettings s = lecture();
  EXPECT_EQ(s.surface, ProjectionSurface::sphere);
  EXPECT_EQ(s.angle, ArcAngle::single);
  EXPECT_EQ(s.mode, DragMode::absolute);
  EXPECT_FALSE(s.spin);
  EXPECT_EQ(s.snap_deg, 0.0f);
  EXPECT_EQ(s.gain, 1.0f);
  EXPECT_TRUE(validate(s).has_value());
}

}  // namespace
}  // namespace qv

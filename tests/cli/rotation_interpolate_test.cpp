// `quatview rotation interpolate` (src/cli/rotation_interpolate.cpp): slerp turns evenly and nlerp does not,
// matrix and Euler lerp, Euler lerp of typed triples, the Bezier by De Casteljau on four controls.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "rotation_run.h"

namespace qv {
namespace {

using test::CommandRun;
using test::has_no_nan;
using test::numbers;
using test::run;
using test::run_json;

TEST(RotationCommand, InterpolateSlerpConstantNlerpNot) {
  JsonValue s = run_json({"interpolate", "quat:1,0,0,0", "axis:0,0,1:120", "--method", "slerp", "--steps", "4"});
  const JsonValue* samples = s.find("samples");
  ASSERT_TRUE(samples && samples->array.size() == 5u);
  for (const JsonValue& sample : samples->array) {
    double t = sample.find("t")->number;
    EXPECT_NEAR(sample.find("angle_from_start_deg")->number, 120 * t, 1e-10);
    EXPECT_NEAR(sample.find("angular_speed_deg")->number, 120, 1e-4);
  }
  JsonValue n = run_json({"interpolate", "quat:1,0,0,0", "axis:0,0,1:120", "--method=nlerp", "--steps=4"});
  const JsonValue& ends = n.find("samples")->array.front();
  const JsonValue& middle = n.find("samples")->array[2];
  EXPECT_LT(ends.find("angular_speed_deg")->number, 120 - 1);
  EXPECT_GT(middle.find("angular_speed_deg")->number, 120 + 1);
  EXPECT_NEAR(middle.find("angle_from_start_deg")->number, 60, 1e-10);  // symmetric: midpoint is halfway
}

TEST(RotationCommand, InterpolateMatrixAndEuler) {
  JsonValue m = run_json({"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "matrix", "--steps", "2"});
  const JsonValue& mid = m.find("samples")->array[1];
  EXPECT_NEAR(mid.find("raw_det")->number, 0.5, 1e-15);  // (I + Rz(90))/2: det 1/2 (hand)
  EXPECT_NEAR(mid.find("angle_from_start_deg")->number, 45, 1e-10);
  // 180 degrees apart: the midpoint is singular; reported, not NaN.
  CommandRun half =
      run({"interpolate", "quat:1,0,0,0", "axis:0,0,1:180", "--method", "matrix", "--steps", "2", "--json"});
  EXPECT_EQ(half.code, 0);
  EXPECT_NE(half.out.find("singular"), std::string::npos);
  EXPECT_TRUE(has_no_nan(half.out));
  JsonValue e =
      run_json({"interpolate", "euler:ZYX:170,0,0", "euler:ZYX:-170,0,0", "--method", "euler:ZYX", "--steps", "2"});
  // Euler lerp goes the long way: 170 -> 0 -> -170, so the midpoint is 170 degrees from the start.
  EXPECT_NEAR(e.find("samples")->array[1].find("angle_from_start_deg")->number, 170, 1e-10);
  EXPECT_NEAR(e.find("angle_deg")->number, 20, 1e-10);
}

TEST(RotationCommand, EulerLerpOfTypedTriples) {
  // Typed in the method's convention: lerped as typed. 0 -> 270 yaw: the midpoint is 135 from the start
  // (hand), where the extracted ends (0 and -90) would give 45.
  JsonValue typed =
      run_json({"interpolate", "euler:ZYX:0,0,0", "euler:ZYX:270,0,0", "--method", "euler:ZYX", "--steps", "2"});
  EXPECT_EQ(typed.find("euler_source")->string, "typed");
  const JsonValue& mid = typed.find("samples")->array[1];
  EXPECT_NEAR(mid.find("angle_from_start_deg")->number, 135, 1e-10);
  EXPECT_EQ(numbers(mid.find("euler_deg")), (std::vector<double>{135, 0, 0}));
  JsonValue extracted =
      run_json({"interpolate", "euler:ZYX:0,0,0", "euler:ZYX:270,0,0", "--method", "euler:XYZ", "--steps", "2"});
  EXPECT_EQ(extracted.find("euler_source")->string, "extracted");
  JsonValue quat_ends =
      run_json({"interpolate", "quat:1,0,0,0", "axis:0,0,1:270", "--method", "euler:ZYX", "--steps", "2"});
  EXPECT_EQ(quat_ends.find("euler_source")->string, "extracted");
  EXPECT_NEAR(quat_ends.find("samples")->array[1].find("angle_from_start_deg")->number, 45, 1e-10);
  // rpy: two full yaw turns typed: the lerp passes 180 from the start at t = 1/4 and 3/4 (hand), while the
  // rotations at the ends are both the identity.
  JsonValue turns = run_json({"interpolate", "rpy:0,0,0", "rpy:0,0,720", "--method", "rpy", "--steps", "4"});
  EXPECT_EQ(turns.find("convention")->string, "yxz");
  EXPECT_NEAR(turns.find("angle_deg")->number, 0, 1e-10);
  const std::vector<double> expected = {0, 180, 0, 180, 0};
  for (int i = 0; i < 5; ++i) {
    const JsonValue& s = turns.find("samples")->array[i];
    EXPECT_NEAR(s.find("angle_from_start_deg")->number, expected[i], 1e-9) << i;
    EXPECT_NEAR(s.find("euler_deg")->array[2].number, 180.0 * i, 1e-12) << i;
    EXPECT_NEAR(s.find("gimbal_margin_deg")->number, 90, 1e-12);
  }
}

TEST(RotationCommand, BezierByDeCasteljauWithFourControls) {
  // Controls equally spaced on one great circle (0, 30, 60, 90 about z): the Bezier of equally spaced
  // points is the line itself, so the angle is 90 t and the speed a constant 90 (hand, Bernstein).
  JsonValue even = run_json({"interpolate", "axis:0,0,1:0", "axis:0,0,1:90", "--method", "bezier", "--controls",
                             "axis:0,0,1:30", "axis:0,0,1:60", "--steps", "4"});
  for (const JsonValue& s : even.find("samples")->array) {
    double t = s.find("t")->number;
    EXPECT_NEAR(s.find("angle_from_start_deg")->number, 90 * t, 1e-10);
    EXPECT_NEAR(s.find("angular_speed_deg")->number, 90, 1e-4);
  }
  EXPECT_EQ(even.find("controls")->array.size(), 2u);
  // Controls doubled at the ends (0, 0, 90, 90): angle 90 (3t^2 - 2t^3), speed 0 at both ends (hand).
  JsonValue ease = run_json({"interpolate", "axis:0,0,1:0", "axis:0,0,1:90", "--method", "bezier", "--controls",
                             "axis:0,0,1:0", "axis:0,0,1:90", "--steps", "4"});
  for (const JsonValue& s : ease.find("samples")->array) {
    double t = s.find("t")->number;
    EXPECT_NEAR(s.find("angle_from_start_deg")->number, 90 * (3 * t * t - 2 * t * t * t), 1e-10) << t;
  }
  EXPECT_NEAR(ease.find("samples")->array[0].find("angular_speed_deg")->number, 0, 1e-3);
  // Off one circle the curve still starts and ends at the ends.
  JsonValue bent = run_json({"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method=bezier", "--controls",
                             "axis:1,0,0:40", "axis:0,1,0:40"});
  EXPECT_NEAR(bent.find("samples")->array.back().find("angle_from_start_deg")->number, 90, 1e-10);
}

}  // namespace
}  // namespace qv

#include "cli/rotation_command.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "math/axis_angle.h"
#include "math/euler.h"
#include "math/quaternion.h"
#include "math/rotation_spec.h"
#include "rotation_run.h"

namespace qv {
namespace {

const double kPi = 3.141592653589793;

using test::CommandRun;
using test::expect_one_line_exit_two;
using test::has_no_nan;
using test::numbers;
using test::quat_of;
using test::run;
using test::run_json;

TEST(RotationCommand, ConvertIssueExampleHasEveryMember) {
  JsonValue v = run_json({"convert", "euler:ZXY:30,20,10"});
  for (const char* key : {"quat_wxyz", "axis", "angle_deg", "rotvec", "matrix", "euler", "gimbal_lock", "checks"}) {
    EXPECT_TRUE(v.find(key)) << key;
  }
  ASSERT_TRUE(v.find("euler") && v.find("euler")->is_object());
  EXPECT_EQ(v.find("euler")->object.size(), 24u);
  EXPECT_EQ(v.find("gimbal_lock")->object.size(), 24u);
  // The ZXY entry gives back the input angles, and xyz-reversed is the extrinsic equivalent (yxz: 10,20,30).
  std::vector<double> zxy = numbers(v.find("euler")->find("ZXY"));
  ASSERT_EQ(zxy.size(), 3u);
  EXPECT_NEAR(zxy[0], 30, 1e-12);
  EXPECT_NEAR(zxy[1], 20, 1e-12);
  EXPECT_NEAR(zxy[2], 10, 1e-12);
  std::vector<double> yxz = numbers(v.find("euler")->find("yxz"));
  EXPECT_NEAR(yxz[0], 10, 1e-12);
  EXPECT_NEAR(yxz[2], 30, 1e-12);
  const JsonValue* checks = v.find("checks");
  EXPECT_NEAR(checks->find("quat_norm")->number, 1.0, 1e-15);
  EXPECT_NEAR(checks->find("det")->number, 1.0, 1e-14);
  EXPECT_LT(checks->find("orthogonality_error")->number, 1e-14);
}

TEST(RotationCommand, ConvertOutputIsConsistentAcrossRepresentations) {
  JsonValue v = run_json({"convert", "axis:1,2,2:100"});
  glm::dquat q = quat_of(v);
  glm::dquat expected = axis_angle_to_quat(glm::dvec3(1, 2, 2) / 3.0, 100 * kPi / 180);
  EXPECT_LT(angle_between(q, expected), 1e-15);
  EXPECT_NEAR(v.find("angle_deg")->number, 100, 1e-12);
  std::vector<double> axis = numbers(v.find("axis"));
  EXPECT_NEAR(axis[0], 1.0 / 3, 1e-15);
  std::vector<double> rotvec = numbers(v.find("rotvec"));
  EXPECT_NEAR(rotvec[2], 2.0 / 3 * 100 * kPi / 180, 1e-15);
  // Row-major matrix: row 0 is (R e_x).x, (R e_y).x, (R e_z).x.
  const JsonValue* matrix = v.find("matrix");
  ASSERT_TRUE(matrix && matrix->array.size() == 3);
  glm::dvec3 ey = expected * glm::dvec3(0, 1, 0);
  EXPECT_NEAR(matrix->array[0].array[1].number, ey.x, 1e-15);
  EXPECT_NEAR(matrix->array[2].array[1].number, ey.z, 1e-15);
  // Every Euler triple rebuilds the rotation.
  for (const EulerConvention& c : all_euler_conventions()) {
    std::vector<double> e = numbers(v.find("euler")->find(c.name()));
    glm::dquat back = euler_to_quat(glm::dvec3(e[0], e[1], e[2]) * (kPi / 180), c);
    EXPECT_LT(angle_between(back, q), 1e-12) << c.name();
  }
}

TEST(RotationCommand, PrintedQuaternionRoundTripsExactly) {
  for (const char* spec : {"euler:ZXY:30,20,10", "axis:0.3,-1,7:123.456", "rotvec:1,2,-0.5", "quat:0.1,0.2,0.3,0.4"}) {
    JsonValue v = run_json({"convert", spec});
    glm::dquat q = quat_of(v);
    JsonValue again = run_json({"convert", format_quat_spec(q)});
    glm::dquat q2 = quat_of(again);
    EXPECT_EQ(std::memcmp(&q, &q2, sizeof q), 0) << spec;
  }
}

TEST(RotationCommand, GimbalLockIsFlagged) {
  JsonValue v = run_json({"convert", "euler:XYZ:10,90,20"});
  EXPECT_TRUE(v.find("gimbal_lock")->find("XYZ")->boolean);
  EXPECT_TRUE(v.find("gimbal_lock")->find("zyx")->boolean);  // the same sequence, extrinsic reversed
  EXPECT_FALSE(v.find("gimbal_lock")->find("ZYX")->boolean);
  // Identity: every proper sequence (middle 0) is locked, no Tait-Bryan one is.
  JsonValue id = run_json({"convert", "quat:1,0,0,0"});
  EXPECT_TRUE(id.find("gimbal_lock")->find("ZXZ")->boolean);
  EXPECT_FALSE(id.find("gimbal_lock")->find("XYZ")->boolean);
  // The identity has no axis: null, with axis_defined false.
  ASSERT_TRUE(id.find("axis"));
  EXPECT_TRUE(id.find("axis")->is_null());
  EXPECT_FALSE(id.find("axis_defined")->boolean);
  EXPECT_TRUE(run_json({"convert", "axis:0,0,1:1"}).find("axis_defined")->boolean);
}

TEST(RotationCommand, TableIsTheDefault) {
  CommandRun r = run({"convert", "axis:0,0,1:90"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("quat_wxyz"), std::string::npos);
  EXPECT_NE(r.out.find("ZXZ *"), std::string::npos);  // 90 about z in ZXZ: middle 0, locked
  EXPECT_NE(r.out.find("angle_deg    90"), std::string::npos);
  EXPECT_TRUE(has_no_nan(r.out));
}

TEST(RotationCommand, ComposeAppliesTheFirstSpecFirst) {
  // 90 about Z then 90 about Y = 120 about (1, 1, 1)/sqrt 3 (the lecture's (G. Zachmann, "Rotationen", Computer-Graphik
  // I, University of Bremen) example).
  JsonValue v = run_json({"compose", "axis:0,0,1:90", "axis:0,1,0:90"});
  EXPECT_NEAR(v.find("angle_deg")->number, 120, 1e-12);
  std::vector<double> axis = numbers(v.find("axis"));
  for (double c : axis) EXPECT_NEAR(c, 1 / std::sqrt(3.0), 1e-15);
  // The other order (Ry then Rz: x->-z->-z, y->y->-x, z->x->y, so R(a, b, c) = (-b, c, -a)) fixes
  // (-1, 1, 1): 120 degrees about (-1, 1, 1)/sqrt 3 (hand).
  JsonValue w = run_json({"compose", "axis:0,1,0:90", "axis:0,0,1:90"});
  EXPECT_NEAR(w.find("angle_deg")->number, 120, 1e-12);
  std::vector<double> axis2 = numbers(w.find("axis"));
  EXPECT_NEAR(axis2[0], -1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(axis2[1], 1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(axis2[2], 1 / std::sqrt(3.0), 1e-15);
}

TEST(RotationCommand, ApplyRotatesTheVector) {
  JsonValue v = run_json({"apply", "axis:0,0,1:90", "1,0,0"});
  std::vector<double> r = numbers(v.find("rotated"));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], 0, 1e-15);
  EXPECT_NEAR(r[1], 1, 1e-15);
  CommandRun t = run({"apply", "axis:0,0,1:90", "-2,0,0"});  // a leading '-' is a number, not an option
  EXPECT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("rotated"), std::string::npos);
}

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

TEST(RotationCommand, AboutAxisDerivationsAgree) {
  JsonValue v = run_json({"about-axis", "--point", "1,1,0", "--axis", "0,0,1", "--angle", "90"});
  EXPECT_LT(v.find("max_difference")->number, 1e-12);
  EXPECT_NEAR(v.find("beta_deg")->number, 90, 1e-12);
  // (1, 0, 0) -> (2, 1, 0) (hand): the 4x4 applied to (1, 0, 0, 1).
  const JsonValue* m = v.find("matrix");
  ASSERT_TRUE(m && m->array.size() == 4);
  double x = m->array[0].array[0].number + m->array[0].array[3].number;
  double y = m->array[1].array[0].number + m->array[1].array[3].number;
  EXPECT_NEAR(x, 2, 1e-15);
  EXPECT_NEAR(y, 1, 1e-15);
  EXPECT_EQ(v.find("composite")->find("steps")->array.size(), 7u);
  CommandRun t = run({"about-axis", "--axis", "1,1,1", "--angle", "-30"});
  EXPECT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("max_difference"), std::string::npos);
}

TEST(RotationCommand, BadInputIsOneLineAndExitTwo) {
  const std::vector<std::vector<std::string>> cases = {
      {"convert", "quat:0,0,0,0"},
      {"convert", "matrix:1,0,0,0,1,0,0,0,-1"},
      {"convert", "matrix:1.1,0,0,0,1,0,0,0,1"},
      {"convert", "euler:XYX:1,2"},
      {"convert", "euler:ABC:1,2,3"},
      {"convert", "quat:nan,0,0,1"},
      {"convert", "axis:0,0,1:inf"},
      {"convert"},
      {"convert", "quat:1,0,0,0", "extra"},
      {"convert", "junk"},
      {"convert", "quat:1,0,0,0", "--colour", "red"},
      {"compose", "quat:1,0,0,0"},
      {"apply", "quat:1,0,0,0", "1,2"},
      {"apply", "axis:0,0,1:45", "1.5e308,1.5e308,0"},
      {"interpolate", "quat:1,0,0,0", "quat:0,1,0,0"},
      {"interpolate", "quat:1,0,0,0", "quat:0,1,0,0", "--method", "cubic"},
      {"interpolate", "quat:1,0,0,0", "quat:0,1,0,0", "--method", "euler:XXZ"},
      {"interpolate", "quat:1,0,0,0", "quat:0,1,0,0", "--method", "slerp", "--steps", "0"},
      {"interpolate", "quat:1,0,0,0", "quat:0,1,0,0", "--method", "slerp", "--steps", "2.5"},
      {"interpolate", "quat:1,0,0,0", "quat:0,1,0,0", "--method"},
      {"about-axis", "--axis", "0,0,0", "--angle", "10"},
      {"about-axis", "--axis", "0,0,1"},
      {"about-axis", "--axis", "0,0,1", "--angle", "nan"},
      {"spin"},
  };
  for (const auto& args : cases) expect_one_line_exit_two(args);
  // Which check failed and by how much.
  EXPECT_NE(run({"convert", "matrix:1.1,0,0,0,1,0,0,0,1"}).err.find("not orthogonal: max |(R R^T - I)_ij| = 0.21"),
            std::string::npos);
}

TEST(RotationCommand, HelpAndNoArguments) {
  CommandRun help = run({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("usage: quatview rotation"), std::string::npos);
  CommandRun sub_help = run({"interpolate", "--help"});
  EXPECT_EQ(sub_help.code, 0);
  CommandRun none = run({});
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("usage"), std::string::npos);
}

// --- The lecture's slides on the command line ---

std::string spec_of_matrix(const glm::dmat3& m) {  // row-major, %.17g
  std::string out = "matrix:";
  char buf[40];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      std::snprintf(buf, sizeof buf, "%s%.17g", (r || c) ? "," : "", m[c][r]);
      out += buf;
    }
  }
  return out;
}

std::vector<std::vector<double>> rows(const JsonValue* v) {
  std::vector<std::vector<double>> out;
  if (v && v->is_array()) {
    for (const JsonValue& row : v->array) out.push_back(numbers(&row));
  }
  return out;
}

TEST(RotationCommand, ConvertGivesNamedConventionsAndMargins) {
  JsonValue v = run_json({"convert", "rpy:10,20,30"});
  const JsonValue* rpy = v.find("rpy");
  ASSERT_TRUE(rpy && rpy->is_object());
  EXPECT_NEAR(rpy->find("roll")->number, 10, 1e-12);
  EXPECT_NEAR(rpy->find("pitch")->number, 20, 1e-12);
  EXPECT_NEAR(rpy->find("yaw")->number, 30, 1e-12);
  EXPECT_EQ(rpy->find("convention")->string, "yxz");
  EXPECT_NEAR(rpy->find("gimbal_margin_deg")->number, 70, 1e-12);  // 90 - pitch (hand)
  // The same rotation is euler:ZXY:30,20,10 (the docs' example): same quaternion.
  EXPECT_LT(angle_between(quat_of(v), quat_of(run_json({"convert", "euler:ZXY:30,20,10"}))), 1e-15);
  // ypr of 90 yaw only: yaw 90, pitch 0, roll 0, margin 90.
  JsonValue y = run_json({"convert", "ypr:90,0,0"});
  EXPECT_NEAR(y.find("ypr")->find("yaw")->number, 90, 1e-12);
  EXPECT_NEAR(y.find("ypr")->find("gimbal_margin_deg")->number, 90, 1e-12);
  // Margins per convention: euler:XYZ:10,60,20 has middle 60, so 30 from lock; ZXZ of the identity is locked.
  JsonValue m = run_json({"convert", "euler:XYZ:10,60,20"});
  ASSERT_TRUE(m.find("gimbal_margin_deg"));
  EXPECT_EQ(m.find("gimbal_margin_deg")->object.size(), 24u);
  EXPECT_NEAR(m.find("gimbal_margin_deg")->find("XYZ")->number, 30, 1e-12);
  EXPECT_NEAR(run_json({"convert", "quat:1,0,0,0"}).find("gimbal_margin_deg")->find("ZXZ")->number, 0, 1e-12);
  CommandRun table = run({"convert", "rpy:10,20,30"});
  EXPECT_NE(table.out.find("rpy          roll "), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("margin"), std::string::npos);
}

TEST(RotationCommand, AnglesReducedInDegreesAndNoNegativeZero) {
  JsonValue v = run_json({"convert", "axis:1,0,0:1e20"});  // 1e20 mod 360 = 280: 80 about -x
  EXPECT_NEAR(v.find("angle_deg")->number, 80, 1e-12);
  EXPECT_EQ(numbers(v.find("axis")), (std::vector<double>{-1, 0, 0}));
  JsonValue tiny = run_json({"convert", "axis:1e-200,0,0:90"});
  EXPECT_NEAR(tiny.find("angle_deg")->number, 90, 1e-12);
  for (std::vector<std::string> args :
       std::vector<std::vector<std::string>>{{"convert", "axis:0,0,-1:90"},
                                             {"about-axis", "--axis", "0,0,1", "--angle", "90"},
                                             {"apply", "axis:0,0,1:180", "1,0,0"},
                                             {"change-basis", "axis:0,-1,0:90", "-1,0,0"},
                                             {"convert", "matrix:-1,0,0,0,-1,0,0,0,1", "--explain"}}) {
    for (bool json : {false, true}) {
      if (json) args.push_back("--json");
      CommandRun r = run(args);
      EXPECT_EQ(r.code, 0) << r.err;
      // "-0" followed by a separator, never "-0." or "-0e": that would be a real negative number.
      for (size_t at = r.out.find("-0"); at != std::string::npos; at = r.out.find("-0", at + 1)) {
        char next = at + 2 < r.out.size() ? r.out[at + 2] : ' ';
        EXPECT_TRUE(next == '.' || next == 'e') << args[0] << ": " << r.out.substr(at, 20);
      }
    }
  }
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

TEST(RotationCommand, AboutAxisBasisFormAndSteps) {
  JsonValue v = run_json({"about-axis", "--axis", "1,2,2", "--angle", "70", "--point", "1,0,-1"});
  const JsonValue* form = v.find("basis_form");
  ASSERT_TRUE(form);
  auto b = rows(form->find("B")), m = rows(form->find("M"));
  ASSERT_EQ(b.size(), 3u);
  ASSERT_EQ(m.size(), 3u);
  // First column of B is the unit axis (1, 2, 2)/3; M is Rodrigues' matrix about it (computed here).
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(b[r][0], (r == 0 ? 1.0 : 2.0) / 3.0, 1e-15);
  glm::dvec3 n = glm::dvec3(1, 2, 2) / 3.0;
  double t = 70 * kPi / 180, c = std::cos(t), s = std::sin(t);
  double k[3][3] = {{0, -n.z, n.y}, {n.z, 0, -n.x}, {-n.y, n.x, 0}};
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      double expected = (r == col ? c : 0.0) + s * k[r][col] + (1 - c) * n[r] * n[col];
      EXPECT_NEAR(m[r][col], expected, 1e-15) << r << col;
    }
  }
  EXPECT_LT(v.find("max_difference")->number, 1e-14);
  CommandRun text = run({"about-axis", "--axis", "1,2,2", "--angle", "70"});
  for (const char* label :
       {"1. T1 = translate(-p)", "4. Rx(theta)", "7. T2 = translate(p)", "B            ", "B Rx B^T"}) {
    EXPECT_NE(text.out.find(label), std::string::npos) << label;
  }
  // --angle is reduced in degrees too: 1e20 is 280.
  JsonValue big = run_json({"about-axis", "--axis", "1,0,0", "--angle", "1e20"});
  auto mb = rows(big.find("matrix"));
  EXPECT_NEAR(mb[1][1], std::cos(280 * kPi / 180), 1e-15);
  EXPECT_NEAR(mb[2][1], std::sin(280 * kPi / 180), 1e-15);
}

TEST(RotationCommand, ChangeBasisGivesTheSamePointInUvw) {
  // Rz(90): u = y, v = -x, w = z. p = (1, 0, 0) is (u.p, v.p, w.p) = (0, -1, 0) in uvw; R p = (0, 1, 0).
  JsonValue v = run_json({"change-basis", "axis:0,0,1:90", "1,0,0"});
  std::vector<double> uvw = numbers(v.find("point_uvw")), rotated = numbers(v.find("rotated"));
  EXPECT_NEAR(uvw[0], 0, 1e-15);
  EXPECT_NEAR(uvw[1], -1, 1e-15);
  EXPECT_NEAR(rotated[1], 1, 1e-15);
  // A typed basis: u = (0, 1, 0), v = (-1, 0, 0), w = (0, 0, 1); p = (2, 3, 4) -> (3, -2, 4) (hand).
  JsonValue b = run_json({"change-basis", "basis:0,1,0;-1,0,0;0,0,1", "2,3,4"});
  std::vector<double> b_uvw = numbers(b.find("point_uvw"));
  ASSERT_EQ(b_uvw.size(), 3u);
  EXPECT_NEAR(b_uvw[0], 3, 1e-15);
  EXPECT_NEAR(b_uvw[1], -2, 1e-15);
  EXPECT_NEAR(b_uvw[2], 4, 1e-15);
  EXPECT_EQ(b.find("orthogonality")->find("of")->string, "the matrix as typed");
  // Orthogonality facts of a matrix typed to 8 digits, against the typed numbers: column norm
  // sqrt(2 * 0.70710678^2) = 0.999999996..., det = 2 * 0.70710678^2 (the 2x2 block), lengths preserved.
  JsonValue t = run_json({"change-basis", "matrix:0.70710678,-0.70710678,0,0.70710678,0.70710678,0,0,0,1", "3,4,0"});
  const JsonValue* o = t.find("orthogonality");
  ASSERT_TRUE(o);
  double a = 0.70710678;
  EXPECT_NEAR(numbers(o->find("column_norms"))[0], std::sqrt(2 * a * a), 1e-16);
  EXPECT_NEAR(o->find("det")->number, 2 * a * a, 1e-16);
  EXPECT_FALSE(o->find("reflection")->boolean);
  EXPECT_NEAR(rows(o->find("r_rt"))[0][0], 2 * a * a, 1e-16);
  EXPECT_NEAR(o->find("length")->find("p")->number, 5, 1e-15);
  EXPECT_NEAR(o->find("length")->find("r_p")->number, 5 * std::sqrt(2 * a * a), 1e-14);
  EXPECT_NEAR(numbers(o->find("column_dots"))[0], 0, 1e-17);  // u . v = a(-a) + a a = 0 exactly
  CommandRun text = run({"change-basis", "axis:0,0,1:90", "1,0,0"});
  EXPECT_NE(text.out.find("point_uvw"), std::string::npos);
  EXPECT_NE(text.out.find("det R"), std::string::npos);
}

TEST(RotationCommand, ExplainDecomposesTheMatrixNear180) {
  // 180 - 1e-7 degrees about (1, 2, 2)/3, the matrix built here by Rodrigues' formula.
  double theta = kPi - 1e-7 * kPi / 180;
  glm::dvec3 n = glm::dvec3(1, 2, 2) / 3.0;
  double c = std::cos(theta), s = std::sin(theta);
  glm::dmat3 r;
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) {
      double k = 0.0;
      if (row != col) {
        int other = 3 - row - col;
        k = ((col - row + 3) % 3 == 1 ? -1.0 : 1.0) * n[other];  // [n]x: (0,-z,y; z,0,-x; -y,x,0)
      }
      r[col][row] = (row == col ? c : 0.0) + s * k + (1 - c) * n[row] * n[col];
    }
  }
  JsonValue v = run_json({"convert", spec_of_matrix(r), "--explain"});
  const JsonValue* e = v.find("explain");
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->find("trace")->number, 1 + 2 * c, 1e-15);
  EXPECT_NEAR(e->find("angle_deg")->number, 180 - 1e-7, 1e-12);                 // the stated precision: ~1e-14 degrees
  EXPECT_GT(std::abs(e->find("acos_angle_deg")->number - (180 - 1e-7)), 1e-8);  // the trace alone misses it
  std::vector<double> axis = numbers(e->find("axis"));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(axis[i], n[i], 1e-15);
  EXPECT_EQ(e->find("axis_from")->string, "adjugate");
  // adj(R - I) = (2 - 2 cos theta) n n^T: column 1 (the largest |n_j| first) is (2 - 2c) n_1 n.
  auto adj = rows(e->find("adjugate"));
  ASSERT_EQ(adj.size(), 3u);
  for (int row = 0; row < 3; ++row) EXPECT_NEAR(adj[row][1], (2 - 2 * c) * n[1] * n[row], 1e-14);
  EXPECT_EQ(e->find("column")->number, 1);
  EXPECT_EQ(e->find("adjugate_columns")->array.size(), 3u);
  CommandRun text = run({"convert", spec_of_matrix(r), "--explain"});
  EXPECT_NE(text.out.find("adj(R - I)"), std::string::npos);
  EXPECT_NE(text.out.find("acos of the trace alone"), std::string::npos);
}

TEST(RotationCommand, ExplainShowsTheProductAsMatricesAndTheSwappedOrder) {
  // A = 90 about z, B = 90 about y. p = q_B q_A is 120 about (1, 1, 1); q_A q_B is 120 about (-1, 1, 1).
  JsonValue v = run_json({"compose", "axis:0,0,1:90", "axis:0,1,0:90", "--explain"});
  const JsonValue* e = v.find("explain");
  ASSERT_TRUE(e);
  double h = std::sqrt(0.5);
  auto left = rows(e->find("left_matrix")), right = rows(e->find("right_matrix"));
  ASSERT_EQ(left.size(), 4u);
  // L(q_B) for q_B = (h, 0, h, 0), from the lecture's pattern [[w,-a,-b,-c],[a,w,-c,b],[b,c,w,-a],[c,-b,a,w]].
  const double l[4][4] = {{h, 0, -h, 0}, {0, h, 0, h}, {h, 0, h, 0}, {0, -h, 0, h}};
  // R(q_A) for q_A = (h, 0, 0, h): [[w,-a,-b,-c],[a,w,c,-b],[b,-c,w,a],[c,b,-a,w]].
  const double rr[4][4] = {{h, 0, 0, -h}, {0, h, h, 0}, {0, -h, h, 0}, {h, 0, 0, h}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(left[i][j], l[i][j], 2e-16) << i << j;
      EXPECT_NEAR(right[i][j], rr[i][j], 2e-16) << i << j;
    }
  }
  // p = (1/2)(1, 1, 1, 1) (hand: (h + h j)(h + h k) = 1/2 (1 + i + j + k)); swapped (1/2)(1, -1, 1, 1).
  std::vector<double> p = numbers(e->find("product")), swapped = numbers(e->find("swapped")->find("quat_wxyz"));
  std::vector<double> p_expected = {0.5, 0.5, 0.5, 0.5}, swapped_expected = {0.5, -0.5, 0.5, 0.5};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p[i], p_expected[i], 1e-15);
    EXPECT_NEAR(swapped[i], swapped_expected[i], 1e-15);
  }
  // The two rotations differ by 2 acos(|p . swapped|) = 2 acos(1/2) = 120 degrees.
  EXPECT_NEAR(e->find("angle_between_deg")->number, 120, 1e-12);
  // The sign is kept as computed: i then j is j i = -k, not canonicalised to +k.
  JsonValue ij = run_json({"compose", "quat:0,1,0,0", "quat:0,0,1,0", "--explain"});
  EXPECT_EQ(numbers(ij.find("explain")->find("product")), (std::vector<double>{0, 0, 0, -1}));
  EXPECT_EQ(numbers(ij.find("explain")->find("swapped")->find("quat_wxyz")), (std::vector<double>{0, 0, 0, 1}));
  CommandRun text = run({"compose", "axis:0,0,1:90", "axis:0,1,0:90", "--explain"});
  EXPECT_NE(text.out.find("L(q_B)"), std::string::npos);
  EXPECT_NE(text.out.find("q_A q_B"), std::string::npos);
}

TEST(RotationCommand, FlopsAreCountedBesideTheLecture) {
  JsonValue v = run_json({"flops"});
  struct Expected {
    const char* key;
    double mul, add, lecture;
  };
  // Hand counts of the formulas (see tests/math/flop_count_test.cpp) and the lecture's table.
  for (const Expected& e : {Expected{"matrix_vector", 9, 6, 15}, Expected{"matrix_concatenation", 27, 18, 45},
                            Expected{"quaternion_product", 16, 12, 28}, Expected{"quaternion_vector", 18, 12, 30},
                            Expected{"axis_angle_vector", 18, 13, 40}}) {
    const JsonValue* op = v.find(e.key);
    ASSERT_TRUE(op) << e.key;
    EXPECT_EQ(op->find("mul")->number, e.mul) << e.key;
    EXPECT_EQ(op->find("add")->number, e.add) << e.key;
    EXPECT_EQ(op->find("total")->number, e.mul + e.add) << e.key;
    EXPECT_EQ(op->find("lecture")->number, e.lecture) << e.key;
  }
  EXPECT_TRUE(v.find("quaternion_sandwich")->find("lecture")->is_null());
  CommandRun text = run({"flops"});
  EXPECT_NE(text.out.find("matrix_vector            9    6     15       15"), std::string::npos) << text.out;
}

TEST(RotationCommand, LectureCommandsRefuseBadInputInOneLine) {
  const std::vector<std::vector<std::string>> cases = {
      {"change-basis", "matrix:1,0,0,0,1,0,0,0,-1", "1,2,3"},  // a reflection
      {"change-basis", "matrix:2,0,0,0,2,0,0,0,2", "1,2,3"},
      {"change-basis", "axis:0,0,1:90"},
      {"change-basis", "axis:0,0,1:90", "1,2"},
      {"change-basis", "axis:0,0,1:90", "1e308,1e308,1e308"},
      {"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "bezier"},
      {"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "bezier", "--controls", "axis:0,0,1:30"},
      {"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "bezier", "--controls", "axis:0,0,1:30", "--steps",
       "4"},
      {"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "bezier", "--controls", "quat:0,0,0,0",
       "axis:0,0,1:60"},
      {"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "bezier", "--controls", "a", "b", "c"},
      {"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "slerp", "--controls", "axis:0,0,1:30",
       "axis:0,0,1:60"},
      {"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "bezier", "--controls=axis:0,0,1:30"},
      {"convert", "axis:0,0,1:90", "--explain"},
      {"convert", "rpy:1,2,3", "--explain"},
      {"convert", "matrix:1,0,0,0,1,0,0,0,1", "--explain=yes"},
      {"compose", "axis:0,0,1:90", "axis:0,1,0:90", "axis:1,0,0:90", "--explain"},
      {"convert", "rpy:1,2"},
      {"convert", "ypr:1,2,3,4"},
      {"flops", "extra"},
  };
  for (const auto& args : cases) expect_one_line_exit_two(args);
  EXPECT_NE(run({"change-basis", "matrix:1,0,0,0,1,0,0,0,-1", "1,2,3"}).err.find("reflection"), std::string::npos);
  EXPECT_NE(run({"convert", "axis:0,0,1:90", "--explain"}).err.find("matrix: or basis:"), std::string::npos);
  EXPECT_NE(run({"interpolate", "quat:1,0,0,0", "axis:0,0,1:90", "--method", "bezier", "--controls", "axis:0,0,1:30"})
                .err.find("exactly two"),
            std::string::npos);
}

}  // namespace
}  // namespace qv

// `quatview rotation convert` (src/cli/rotation_convert.cpp): every representation of one rotation, the
// table and --json, gimbal lock, the named conventions and their margins, --explain near 180 degrees.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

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
using test::has_no_nan;
using test::numbers;
using test::quat_of;
using test::rows;
using test::run;
using test::run_json;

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

}  // namespace
}  // namespace qv

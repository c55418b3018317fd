// `quatview rotation compose` (src/cli/rotation_compose.cpp): the first spec is applied first, and --explain
// shows the product as matrices and in the swapped order.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "rotation_run.h"

namespace qv {
namespace {

using test::CommandRun;
using test::numbers;
using test::rows;
using test::run;
using test::run_json;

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

}  // namespace
}  // namespace qv

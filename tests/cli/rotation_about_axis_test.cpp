// `quatview rotation about-axis` (src/cli/rotation_about_axis.cpp): the derivations agree, the basis form
// and the seven steps.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "rotation_run.h"

namespace qv {
namespace {

const double kPi = 3.141592653589793;

using test::CommandRun;
using test::rows;
using test::run;
using test::run_json;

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

}  // namespace
}  // namespace qv

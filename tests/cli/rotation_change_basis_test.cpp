// `quatview rotation change-basis` (src/cli/rotation_change_basis.cpp): the same point in uvw coordinates.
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

}  // namespace
}  // namespace qv

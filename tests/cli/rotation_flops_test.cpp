// `quatview rotation flops` (src/cli/rotation_flops.cpp): operation counts beside the lecture's.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "math/axis_angle.h"
#include "rotation_run.h"

namespace qv {
namespace {

using test::CommandRun;
using test::run;
using test::run_json;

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

}  // namespace
}  // namespace qv

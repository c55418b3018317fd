// `quatview rotation apply` (src/cli/rotation_apply.cpp): the rotated vector.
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
using test::run;
using test::run_json;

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

}  // namespace
}  // namespace qv

// `quatview rotation` as one command (src/cli/rotation_command.cpp): what every subcommand shares: bad input
// is one line and exit 2, --help and no arguments, angles reduced in degrees without a negative zero.
#include "cli/rotation_command.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "rotation_run.h"

namespace qv {
namespace {

using test::CommandRun;
using test::expect_one_line_exit_two;
using test::numbers;
using test::run;
using test::run_json;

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

// hostile_exits_test.cpp: the exit codes a script can rely on (3 when an output or stdout cannot be
// written, 2 for bad input, also when memory runs out) and messages that are safe to print: control
// characters escaped, long input cut, degenerate quaternions named by their norm, never a NaN.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hostile_cli.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

// --- Exit codes ---

TEST_F(Hostile, StdoutThatCannotBeWrittenExitsThree) {
  for (const std::string& redirect : {std::string(">/dev/full"), std::string(">&-")}) {
    for (const std::string& command :
         {std::string("rotation convert quat:1,0,0,0"), "info " + q(kModel),
          "render " + q(kModel) + " --size 8x8 -o " + q(file("out.png")), std::string("rotation --help")}) {
      const ProcessRun r = quatview(command + " " + redirect);
      EXPECT_EQ(r.exit_code, 3) << command << " " << redirect << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, "cannot write to standard output")) << r.output;
      EXPECT_EQ(line_count(r.output), 1) << r.output;
    }
  }
}

TEST_F(Hostile, OutputsThatCannotBeWrittenExitThreeAndBadInputTwo) {
  const ProcessRun png = quatview("render " + q(kModel) + " -o /nonexistent/dir/out.png");
  EXPECT_EQ(png.exit_code, 3) << png.output;
  const ProcessRun glb = quatview("generate aircraft -o /nonexistent/dir/plane.glb");
  EXPECT_EQ(glb.exit_code, 3) << glb.output;
  const ProcessRun model = quatview("render /nonexistent/model.glb -o " + q(file("out.png")));
  EXPECT_EQ(model.exit_code, 2) << model.output;
}

TEST_F(Hostile, RunningOutOfMemoryIsOneLineNotAnAbort) {
  if (kSanitized) GTEST_SKIP() << "ASan needs terabytes of address space; ulimit -v stops it starting";
  const ProcessRun r = run_process(
      "ulimit -v 150000; exec " + shell_quote(kBin) + " generate sphere --triangles 5000000 -o " + q(file("s.glb")),
      60);
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "out of memory")) << r.output;
  EXPECT_EQ(line_count(r.output), 1) << r.output;
  EXPECT_FALSE(fs::exists(file("s.glb")));
}

TEST_F(Hostile, EveryHelpListsTheExitCodes) {
  for (const char* command : {"render --help", "generate --help", "info --help", "rotation --help"}) {
    const ProcessRun r = quatview(command);
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_TRUE(contains(r.output, "3 ")) << command << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "2 bad")) << command << "\n" << r.output;
  }
}

// --- Messages are safe to print ---

TEST_F(Hostile, ControlCharactersInInputAreEscaped) {
  const std::string esc = "$'\\033[31mred\\033[0m\\n\\a'";  // a shell ANSI-C string: ESC, newline, BEL
  for (const std::string& command :
       {"rotation convert quat:" + esc, "render " + esc + ".glb -o " + q(file("out.png")), "info " + esc,
        "render " + q(kModel) + " -o " + q(file("out.png")) + " --bogus" + esc, "frobnicate" + esc}) {
    const ProcessRun r = run_process("exec bash -c " + shell_quote(shell_quote(kBin) + " " + command), 20);
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_FALSE(contains(r.output, "\033")) << command << "\n" << r.output;
    EXPECT_FALSE(contains(r.output, "\a")) << command;
    EXPECT_TRUE(contains(r.output, "\\x1b[31mred")) << command << "\n" << r.output;
  }
}

TEST_F(Hostile, LongInputIsCutInMessages) {
  const std::string spec = "quat:" + std::string(120 * 1024, '7');
  const ProcessRun r = quatview("rotation convert " + q(spec));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.output.size(), 1024u) << r.output.size();
  EXPECT_TRUE(contains(r.output, "\xE2\x80\xA6")) << r.output;
  EXPECT_EQ(line_count(r.output), 1);
}

TEST_F(Hostile, DegenerateQuaternionsAreNamedByTheirNorm) {
  const ProcessRun tiny = quatview("rotation convert quat:1e-160,1e-160,1e-160,1e-160");
  EXPECT_EQ(tiny.exit_code, 2);
  EXPECT_TRUE(contains(tiny.output, "norm 2e-160 is too small to normalise")) << tiny.output;
  const ProcessRun huge = quatview("rotation convert quat:1e308,1e308,1e308,1e308");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_TRUE(contains(huge.output, "is too large to normalise")) << huge.output;
  const ProcessRun zero = quatview("rotation convert quat:0,0,0,0");
  EXPECT_TRUE(contains(zero.output, "a zero quaternion is not a rotation")) << zero.output;
  // Small but normalisable: accepted, and the result is the unit quaternion.
  const ProcessRun small = quatview("rotation convert quat:0,3e-100,0,4e-100 --json");
  EXPECT_EQ(small.exit_code, 0) << small.output;
  EXPECT_TRUE(contains(small.output, "\"quat_wxyz\": [0, 0.59999999999999")) << small.output;
  EXPECT_TRUE(contains(small.output, ", 0, 0.8000000000000")) << small.output;
}

// The lecture's commands on hostile numbers: refused in one line naming the argument (exit 2), or answered,
// and never a NaN or infinity in any output.
TEST_F(Hostile, LectureCommandsNeverPrintNaN) {
  const std::pair<std::string, std::string> refused[] = {
      {"rotation interpolate rpy:-1e308,0,0 rpy:1e308,0,0 --method rpy", "FROM \"rpy:-1e308,0,0\""},
      {"rotation interpolate rpy:-1e308,0,0 rpy:1e308,0,0 --method rpy --json", "differ by more than a double"},
      {"rotation quat inverse quat:0,0,0,0", "argument 1 is the zero quaternion"},
      {"rotation quat inverse quat:0,0,0,1e-320", "argument 1 has norm"},
      {"rotation quat mul quat:1e308,1e308,0,0 quat:1e308,0,0,0", "overflows a double"},
      {"rotation quat mul quat:1e308,0,0,0 quat:1e308,0,0,0 quat:0,0,0,0", "overflows a double"},
      {"rotation quat norm quat:1e308,1e308,1e308,1e308", "overflows a double"},
      {"rotation quat scale 1e308 quat:1e308,0,0,0", "overflows a double"},
      {"rotation quat mul i quat:1,2", "argument 2 \"quat:1,2\""},
      {"rotation quat mul i quat:nan,0,0,0", "argument 2"},
      {"rotation quat sum i " + q("quat:1e400,0,0,0"), "argument 2"},
      {"rotation interpolate quat:1,0,0,0 quat:-1,0,0,0 --method slerp --long-way", "q and -q"},
  };
  for (const auto& [command, named] : refused) {
    const ProcessRun r = quatview(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_EQ(line_count(r.output), 1) << command << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, named)) << command << "\n" << r.output;
    EXPECT_FALSE(contains(r.output, "-nan") || contains(r.output, " nan") || contains(r.output, "inf,")) << r.output;
  }
  for (const std::string command :
       {"rotation interpolate rpy:-1e308,0,0 rpy:0,0,0 --method rpy --steps 3",
        "rotation quat inverse quat:0,0,0,1e-300", "rotation quat mul quat:1e-200,0,0,0 quat:1e-200,0,0,0",
        "rotation apply axis:0,0,1:90 1e300,-1e300,1e300 --explain",
        "rotation interpolate quat:1,0,0,0 quat:-0.9999999,0.0001,0,0 --method slerp --long-way --explain"}) {
    for (const std::string format : {"", " --json"}) {
      const ProcessRun r = quatview(command + format);
      EXPECT_EQ(r.exit_code, 0) << command << format << "\n" << r.output;
      EXPECT_FALSE(contains(r.output, "nan") || contains(r.output, "inf")) << command << format << "\n" << r.output;
    }
  }
}

}  // namespace
}  // namespace qv

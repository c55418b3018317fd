// `quatview render --reference / --trace / --reference-trace` run as a user's CI runs it: exit 0 when the
// picture and the trajectory match (nothing written), 4 when one differs (the picture, the difference
// image and the trace written, the first differing line named), 2 for a reference that is missing, not a
// PNG, of another size or a malformed trace (nothing written).
#include <filesystem>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "image/png_io.h"
#include "json/json_parse.h"
#include "model_testing.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

// The reference picture of the front view at 160x120, and the same model turned.
struct References : TempFolder {
  References() {
    EXPECT_EQ(quatview(*this, "render " + bundled_model() + " --size 160x120 -o ref.png").exit_code, 0);
    EXPECT_EQ(quatview(*this, "render " + bundled_model() + " --size 160x120 --orientation axis:0,1,0:30 -o turned.png")
                  .exit_code,
              0);
  }
};

TEST(RenderReference, AMatchingPictureExitsZeroWithOneLineAndWritesNothing) {
  References f;
  const ProcessRun r =
      quatview(f, "render " + bundled_model() + " --size 160x120 --reference ref.png -o actual.png --diff diff.png");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("reference 'ref.png': PASS: failing pixels 0 = 0.0000%", 0), 0u) << r.output;
  EXPECT_FALSE(fs::exists(f.file("actual.png")));
  EXPECT_FALSE(fs::exists(f.file("diff.png")));
}

TEST(RenderReference, ADifferentPictureExitsFourAndWritesThePictureAndTheDifference) {
  References f;
  const ProcessRun r =
      quatview(f, "render " + bundled_model() + " --size 160x120 --reference turned.png -o actual.png --diff diff.png");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_EQ(r.output.rfind("reference 'turned.png': FAIL: failing pixels ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("EXCEEDED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nactual.png\ndiff.png\n"), std::string::npos) << r.output;
  // The picture written is the picture drawn: byte for byte the reference made the same way.
  const Expected<Image> actual = read_png(f.file("actual.png")), front = read_png(f.file("ref.png"));
  ASSERT_TRUE(actual && front);
  EXPECT_EQ(actual->rgba, front->rgba);
  const Expected<Image> diff = read_png(f.file("diff.png"));
  ASSERT_TRUE(diff);
  EXPECT_EQ(diff->width, 160);
  EXPECT_EQ(diff->height, 120);
}

TEST(RenderReference, JsonCarriesTheMeasuredValuesAndThresholdChangesTheVerdict) {
  References f;
  const ProcessRun differs =
      quatview(f, "render " + bundled_model() + " --size 160x120 --reference turned.png --json 2>/dev/null");
  EXPECT_EQ(differs.exit_code, 4);
  const Expected<JsonValue> json = parse_json(differs.output);
  ASSERT_TRUE(json) << differs.output;
  const JsonValue* picture = json->find("picture");
  ASSERT_TRUE(picture && picture->find("match") && picture->find("max_diff") && picture->find("thresholds"));
  EXPECT_FALSE(picture->find("match")->boolean);
  EXPECT_GT(picture->find("failing_fraction")->number, 0.001);
  EXPECT_EQ(picture->find("thresholds")->find("pixel")->number, 8);  // the goldens' default
  // Every threshold at its loosest: the same two pictures match.
  const ProcessRun loose = quatview(f, "render " + bundled_model() +
                                           " --size 160x120 --reference turned.png"
                                           " --threshold pixel=255,failing=100%,mean=255,max=255");
  EXPECT_EQ(loose.exit_code, 0) << loose.output;
  const ProcessRun bad = quatview(f, "render " + bundled_model() + " --reference ref.png --threshold mean=lots");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST(RenderReference, AMissingUnreadableOrOtherSizeReferenceExitsTwoAndWritesNothing) {
  References f;
  write_text(f.file("notes.png"), "not a picture\n");
  ASSERT_EQ(::mkfifo(f.file("fifo.png").c_str(), 0600), 0);
  const struct {
    std::string args, says;
  } cases[] = {
      {"--size 160x120 --reference missing.png", "does not exist"},
      {"--size 160x120 --reference notes.png", "not a PNG"},
      {"--size 160x120 --reference fifo.png", "FIFO"},  // refused at once, never waited on
      {"--size 80x60 --reference ref.png", "different sizes never match"},
      {"--size 160x120 --reference ref.png -o ref.png", "same file"},
      {"--size 160x120 --diff diff.png", "--diff needs --reference"},
  };
  for (const auto& c : cases) {
    const ProcessRun r = quatview(f, "render " + bundled_model() + " -o actual.png --diff diff.png " + c.args);
    ASSERT_FALSE(r.timed_out) << c.args;
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_LE(count_lines(r.output), 2) << r.output;  // the line, and at most the pointer to --help
    EXPECT_FALSE(fs::exists(f.file("actual.png"))) << c.args;
    EXPECT_FALSE(fs::exists(f.file("diff.png"))) << c.args;
  }
  EXPECT_TRUE(read_png(f.file("ref.png")));  // the reference named as -o is untouched
}

// --- Trajectories ---

struct Flick : TempFolder {
  Flick() {
    write_text(file("flick.jsonl"), flick_script("0.5"));
    write_text(file("flick_fast_decay.jsonl"), flick_script("0.25"));
    const ProcessRun made =
        quatview(*this, "render " + bundled_model() + " --script flick.jsonl -o flick.png --trace flick.trace.jsonl");
    EXPECT_EQ(made.exit_code, 0) << made.output;
    EXPECT_EQ(made.output, "flick.png\nflick.trace.jsonl\n");
  }
};

TEST(RenderTrace, OneSamplePerScriptLineWithTheSpinAfterTheRelease) {
  Flick f;
  const std::string trace = read_text(f.file("flick.trace.jsonl"));
  ASSERT_EQ(count_lines(trace), 10) << trace;
  const std::string release = trace.substr(0, trace.find("\"event\":\"frame\""));
  EXPECT_NE(release.find("{\"line\":6,\"t\":0.032,\"event\":\"release\""), std::string::npos) << trace;
  // Spinning from the release until the front view stops it: the key of line 9 acts 0.1 s after its line
  // (a letter or digit waits that long to be told from typing), so line 9 still spins; incremental throughout.
  int spinning = 0;
  for (std::size_t at = trace.find("\"spinning\":true"); at != std::string::npos;
       at = trace.find("\"spinning\":true", at + 1))
    ++spinning;
  EXPECT_EQ(spinning, 4) << trace;  // lines 6, 7, 8 and 9
  // The default mode until the "set" line of line 2 makes it incremental.
  EXPECT_LT(trace.find("\"mode\":\"absolute\""), trace.find('\n')) << trace;
  EXPECT_EQ(trace.find("\"mode\":\"absolute\"", trace.find('\n')), std::string::npos) << trace;
}

TEST(RenderTrace, TheSameScriptMatchesItsTraceAndWritesNothing) {
  Flick f;
  const ProcessRun r = quatview(f, "render " + bundled_model() +
                                       " --script flick.jsonl --reference flick.png --reference-trace "
                                       "flick.trace.jsonl -o actual.png --trace actual.trace.jsonl");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reference trace 'flick.trace.jsonl': PASS: 10 samples compared, largest orientation "
                          "difference 0 deg (tolerance 0.01 deg)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(f.file("actual.png")));
  EXPECT_FALSE(fs::exists(f.file("actual.trace.jsonl")));
}

// The spin decays twice as fast; the front view at the end makes the last picture the same, so only the
// trace sees it, at the first frame after the release.
TEST(RenderTrace, ATraceCatchesAChangedHalfLifeWhoseLastPictureStillMatches) {
  Flick f;
  const ProcessRun r = quatview(f, "render " + bundled_model() +
                                       " --script flick_fast_decay.jsonl --reference flick.png --reference-trace "
                                       "flick.trace.jsonl -o actual.png --trace actual.trace.jsonl --json");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  const Expected<JsonValue> json = parse_json(r.output);
  ASSERT_TRUE(json) << r.output;
  EXPECT_TRUE(json->find("picture")->find("match")->boolean) << r.output;
  const JsonValue& trace = *json->find("trace");
  EXPECT_FALSE(trace.find("match")->boolean);
  const JsonValue& first = *trace.find("first_difference");
  EXPECT_EQ(first.find("line")->number, 7) << r.output;
  EXPECT_EQ(first.find("t")->number, 0.5);
  EXPECT_GT(trace.find("max_angle_deg")->number, 1.0) << r.output;  // degrees, not rounding
  EXPECT_TRUE(fs::exists(f.file("actual.png")));
  EXPECT_EQ(count_lines(read_text(f.file("actual.trace.jsonl"))), 10);
  // Without --json: one line per comparison, the first difference named with its angle.
  const ProcessRun line =
      quatview(f, "render " + bundled_model() + " --script flick_fast_decay.jsonl --reference-trace flick.trace.jsonl");
  EXPECT_EQ(line.exit_code, 4);
  EXPECT_NE(line.output.find("FAIL: first difference: line 7 (t 0.500 s, frame): the orientation differs by "),
            std::string::npos)
      << line.output;
}

TEST(RenderTrace, AMalformedOrMissingTraceExitsTwoAndWritesNothing) {
  Flick f;
  std::string trace = read_text(f.file("flick.trace.jsonl"));
  trace.insert(trace.find('\n', trace.find('\n') + 1) + 1, "{\"line\":3,\"t\":0}\n");  // a broken line 3
  write_text(f.file("broken.jsonl"), trace);
  ASSERT_EQ(::mkfifo(f.file("fifo.jsonl").c_str(), 0600), 0);
  const struct {
    std::string args, says;
  } cases[] = {
      {"--script flick.jsonl --reference-trace broken.jsonl", "line 3: no \"event\""},
      {"--script flick.jsonl --reference-trace missing.jsonl", "missing.jsonl"},
      {"--script flick.jsonl --reference-trace fifo.jsonl", "FIFO"},
      {"--reference-trace flick.trace.jsonl", "needs --script"},
      {"--trace t.jsonl", "needs --script"},
      {"--script flick.jsonl --reference-trace flick.trace.jsonl --trace-tolerance-deg -1", "--trace-tolerance-deg"},
  };
  for (const auto& c : cases) {
    const ProcessRun r = quatview(f, "render " + bundled_model() + " " + c.args + " -o actual.png");
    ASSERT_FALSE(r.timed_out) << c.args;
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_LE(count_lines(r.output), 2) << r.output;
    EXPECT_FALSE(fs::exists(f.file("actual.png"))) << c.args;
  }
}

}  // namespace
}  // namespace qv

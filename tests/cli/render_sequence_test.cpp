// `quatview render --turntable N` and `--script S --every MS` with an -o pattern: the pictures named by the
// pattern, each the picture a single render of that moment gives; a pattern without {frame}, one that
// would overwrite an input, too many pictures, or a picture that cannot be written: one line, the exit
// code, and no file of the set written.
#include <filesystem>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "image/png_io.h"
#include "model_testing.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

bool same_picture(const std::string& a, const std::string& b) {
  const Expected<Image> ia = read_png(a), ib = read_png(b);
  return ia && ib && compare_images(*ia, *ib).pass;
}

TEST(RenderSequence, ATurntableIsTheModelTurnedAboutTheUpAxisInEqualSteps) {
  TempFolder f;
  const ProcessRun r = quatview(f, "render " + bundled_model() + " --size 120x90 --turntable 4 -o 'tt_{frame:02}.png'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "tt_00.png\ntt_01.png\ntt_02.png\ntt_03.png\n");
  for (const char* deg : {"0", "90", "180", "270"})
    ASSERT_EQ(quatview(f, "render " + bundled_model() + " --size 120x90 --orientation axis:0,1,0:" + deg + " -o at_" +
                              deg + ".png")
                  .exit_code,
              0);
  EXPECT_TRUE(same_picture(f.file("tt_00.png"), f.file("at_0.png")));
  EXPECT_TRUE(same_picture(f.file("tt_01.png"), f.file("at_90.png")));
  EXPECT_TRUE(same_picture(f.file("tt_02.png"), f.file("at_180.png")));
  EXPECT_TRUE(same_picture(f.file("tt_03.png"), f.file("at_270.png")));
  EXPECT_FALSE(same_picture(f.file("tt_01.png"), f.file("at_270.png")));  // the turn has a direction
}

TEST(RenderSequence, EveryMsOfScriptTimeUpToItsEndTheLastBeingTheFinalPicture) {
  TempFolder f;
  write_text(f.file("flick.jsonl"), flick_script("0.5"));
  const ProcessRun r = quatview(f, "render " + bundled_model() + " --script flick.jsonl --every 500 -o 'f{frame}.png'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "f0.png\nf1.png\nf2.png\nf3.png\nf4.png\n");  // t = 0, 0.5, 1, 1.5, 2 s
  ASSERT_EQ(quatview(f, "render " + bundled_model() + " --script flick.jsonl -o final.png").exit_code, 0);
  EXPECT_TRUE(same_picture(f.file("f4.png"), f.file("final.png")));
  EXPECT_TRUE(same_picture(f.file("f0.png"), f.file("f3.png")));   // front view at 0 s and again after the key
  EXPECT_FALSE(same_picture(f.file("f0.png"), f.file("f1.png")));  // spinning at 0.5 s
}

TEST(RenderSequence, BadPatternsCollisionsAndTooManyPicturesExitTwoAndWriteNothing) {
  TempFolder f;
  write_text(f.file("flick.jsonl"), flick_script("0.5"));
  fs::copy_file(QUATVIEW_BUNDLED_MODEL, f.file("m_1.glb"));
  const std::string model_before = read_text(f.file("m_1.glb"));
  write_text(f.file("s_0.jsonl"), flick_script("0.5"));
  const struct {
    std::string args, says;
  } cases[] = {
      {bundled_model() + " --turntable 3 -o plain.png", "no {frame}"},
      {bundled_model() + " --turntable 3 -o 'p_{frame:4}.png'", "{frame:0W}"},
      {bundled_model() + " --turntable 3 -o 'p_{frame}_{frame}.png'", "no other brace"},
      {"m_1.glb --turntable 3 -o 'm_{frame}.glb'", "same file as the model"},
      {bundled_model() + " --script s_0.jsonl --every 100 -o 's_{frame}.jsonl'", "same file as --script"},
      {bundled_model() + " --turntable 1001 -o 'p_{frame}.png'", "from 1 to 1000"},
      {bundled_model() + " --script flick.jsonl --every 1 -o 'p_{frame}.png'",
       "2001 pictures, more than the maximum of 1000"},
      {bundled_model() + " --every 100 -o 'p_{frame}.png'", "--every needs --script"},
      {bundled_model() + " --turntable 3 --every 100 --script flick.jsonl -o 'p_{frame}.png'", "give one"},
      {bundled_model() + " --turntable 3 --reference ref.png -o 'p_{frame}.png'", "takes no --reference"},
  };
  for (const auto& c : cases) {
    const ProcessRun r = quatview(f, "render " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_LE(count_lines(r.output), 2) << r.output;
  }
  EXPECT_EQ(read_text(f.file("m_1.glb")), model_before);
  EXPECT_EQ(read_text(f.file("s_0.jsonl")), flick_script("0.5"));
  for (const auto& entry : fs::directory_iterator(f.path()))
    EXPECT_NE(entry.path().filename().string().rfind("p_", 0), 0u) << entry.path();
}

TEST(RenderSequence, APictureThatCannotBeWrittenLeavesNoneOfTheSet) {
  TempFolder f;
  fs::create_directory(f.file("q_2.png"));  // picture 2's name is taken by a folder
  const ProcessRun r = quatview(f, "render " + bundled_model() + " --size 64x48 --turntable 4 -o 'q_{frame}.png'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("q_2.png"), std::string::npos) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(f.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1u);  // the folder alone: no picture, no temporary
}

// Picture 2 goes to a folder where no file can be created, even by root (/proc): the failure comes after
// pictures 0 and 1 are drawn and written to their temporaries, and neither they nor a temporary remain.
TEST(RenderSequence, AWriteFailingMidSequenceLeavesNoneOfTheSet) {
  TempFolder f;
  for (const char* d : {"d0", "d1", "d3"}) fs::create_directory(f.file(d));
  fs::create_directory_symlink("/proc", f.file("d2"));
  const ProcessRun r = quatview(f, "render " + bundled_model() + " --size 64x48 --turntable 4 -o 'd{frame}/p.png'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("d2/p.png"), std::string::npos) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  for (const char* d : {"d0", "d1", "d3"}) EXPECT_TRUE(fs::is_empty(f.file(d))) << d;
}

}  // namespace
}  // namespace qv

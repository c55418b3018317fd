// The interactive frame's steps: what each drops, in the order the cost model gives (a simplified level,
// then multisampling, then resolution), and how measured frame times move between them.
#include <gtest/gtest.h>

#include "viewer/frame_quality.h"

namespace qv {
namespace {

TEST(InteractiveQuality, StepsDropLevelsThenSamplesThenResolution) {
  InteractiveQuality q;
  q.reset(2, 4);
  ASSERT_EQ(q.step_count(), 7);
  // Walk the steps by measuring slow frames (each over the limit moves one step, twice as slow two).
  std::vector<FrameQuality> steps{q.interactive()};
  for (int i = 1; i < q.step_count(); ++i) {
    q.report_interactive(InteractiveQuality::kSlowMs + 1.0);
    steps.push_back(q.interactive());
  }
  EXPECT_EQ(steps[0], (FrameQuality{0, 4, 1.0f, true}));
  EXPECT_EQ(steps[1], (FrameQuality{1, 4, 1.0f, true}));
  EXPECT_EQ(steps[2], (FrameQuality{2, 4, 1.0f, true}));
  EXPECT_EQ(steps[3], (FrameQuality{2, 0, 1.0f, true}));
  EXPECT_EQ(steps[4], (FrameQuality{2, 0, 0.75f, true}));
  EXPECT_EQ(steps[5], (FrameQuality{2, 0, 0.5f, true}));
  EXPECT_EQ(steps[6], (FrameQuality{2, 0, 0.35f, true}));
  EXPECT_EQ(q.coarsest(), steps[6]);
  EXPECT_EQ(q.still(), (FrameQuality{0, 4, 1.0f, false}));
  q.report_interactive(1000.0);  // no step past the coarsest
  EXPECT_EQ(q.interactive(), steps[6]);
}

TEST(InteractiveQuality, WithoutLevelsOrSamplesOnlyResolutionIsLeft) {
  InteractiveQuality q;
  q.reset(0, 0, 60000);  // a large model without levels, headless
  ASSERT_EQ(q.step_count(), 4);
  EXPECT_EQ(q.interactive(), (FrameQuality{0, 0, 1.0f, true}));
  EXPECT_EQ(q.coarsest(), (FrameQuality{0, 0, 0.35f, true}));
}

// A small model (the bundled aircraft has 408 triangles) never looks blocky: however slow the frames, its
// interactive frame drops only multisampling, never resolution.
TEST(InteractiveQuality, ASmallModelKeepsFullResolution) {
  InteractiveQuality q;
  q.reset(0, 4, 408);
  ASSERT_EQ(q.step_count(), 2);
  for (int i = 0; i < 10; ++i) q.report_interactive(1000.0);
  EXPECT_EQ(q.interactive(), (FrameQuality{0, 0, 1.0f, true}));
  EXPECT_EQ(q.coarsest(), (FrameQuality{0, 0, 1.0f, true}));
  InteractiveQuality large;
  large.reset(0, 4, InteractiveQuality::kReduceResolutionFromTriangles);
  EXPECT_EQ(large.coarsest(), (FrameQuality{0, 0, InteractiveQuality::kMinScale, true}));
}

TEST(InteractiveQuality, AFrameTwiceTooSlowJumpsTwoStepsAndFastFramesComeBackOneAtATime) {
  InteractiveQuality q;
  q.reset(2, 4);
  q.report_interactive(2.0 * InteractiveQuality::kSlowMs + 1.0);
  EXPECT_EQ(q.step(), 2);
  // Fast frames: one step back only after kFastFrames in a row; a frame in between resets the run.
  for (int i = 0; i < InteractiveQuality::kFastFrames - 1; ++i) q.report_interactive(1.0);
  EXPECT_EQ(q.step(), 2);
  q.report_interactive(10.0);  // neither fast nor slow
  for (int i = 0; i < InteractiveQuality::kFastFrames - 1; ++i) q.report_interactive(1.0);
  EXPECT_EQ(q.step(), 2);
  q.report_interactive(1.0);
  EXPECT_EQ(q.step(), 1);
  for (int i = 0; i < 10 * InteractiveQuality::kFastFrames; ++i) q.report_interactive(1.0);
  EXPECT_EQ(q.step(), 0);  // never past the full picture
}

TEST(InteractiveQuality, ASlowStillFrameStartsTheFirstDragWhereItPredicts) {
  InteractiveQuality q;
  q.reset(2, 4);
  q.report_still(InteractiveQuality::kSlowMs * 0.9);  // fast enough: the full picture while moving too
  EXPECT_EQ(q.step(), 0);
  q.report_still(InteractiveQuality::kSlowMs * 3.5);  // each step about halves it: two steps under
  EXPECT_EQ(q.step(), 2);
  q.report_interactive(10.0);  // measured: still frames no longer move it
  q.report_still(InteractiveQuality::kSlowMs * 100.0);
  EXPECT_EQ(q.step(), 2);
}

}  // namespace
}  // namespace qv

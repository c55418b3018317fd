// The frame's bookkeeping: damage rectangles made disjoint without changing what they cover, and the
// frame-time histogram's percentiles against a sorted list of the same samples.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hosts/frame_stats.h"
#include "render/pixel_rects.h"

namespace qv {
namespace {

// How many rectangles of the set cover each pixel of a w x h grid.
std::vector<int> coverage(const std::vector<PixelRect>& rects, int w, int h) {
  std::vector<int> count(std::size_t(w * h), 0);
  for (const PixelRect& r : rects)
    for (int y = std::max(r.y, 0); y < std::min(r.y + r.h, h); ++y)
      for (int x = std::max(r.x, 0); x < std::min(r.x + r.w, w); ++x) ++count[std::size_t(y * w + x)];
  return count;
}

TEST(PixelRects, MergingMakesTheSetDisjointAndCoversTheSamePixels) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> position(0, 60), extent(0, 30);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<PixelRect> rects;
    for (int i = 0; i < 6; ++i) rects.push_back({position(random), position(random), extent(random), extent(random)});
    const std::vector<int> before = coverage(rects, 100, 100);
    std::vector<PixelRect> merged = rects;
    merge_rects(merged, 1000);
    const std::vector<int> after = coverage(merged, 100, 100);
    for (std::size_t i = 0; i < before.size(); ++i) {
      ASSERT_EQ(after[i] > 0, before[i] > 0) << "trial " << trial << " pixel " << i;
      ASSERT_LE(after[i], 1) << "trial " << trial << ": a pixel covered twice";
    }
  }
}

TEST(PixelRects, SideBySideRectanglesStayApart) {
  // A panel beside the view: merging must not turn them into one box over both.
  std::vector<PixelRect> rects = {{0, 0, 340, 700}, {340, 20, 600, 680}};
  merge_rects(rects);
  ASSERT_EQ(rects.size(), 2u);
  EXPECT_EQ(rects[0], (PixelRect{0, 0, 340, 700}));
  EXPECT_EQ(rects[1], (PixelRect{340, 20, 600, 680}));
}

TEST(PixelRects, TooManyPiecesBecomeTheirBoundingBox) {
  std::vector<PixelRect> rects;
  for (int i = 0; i < 10; ++i) rects.push_back({i * 10, 0, 5, 5});
  merge_rects(rects, 4);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0], (PixelRect{0, 0, 95, 5}));
}

TEST(TimeHistogram, PercentilesMatchTheSortedSamplesToABin) {
  std::mt19937 random(3);
  std::lognormal_distribution<double> frame_ms(2.5, 0.6);  // ~12 ms, a long tail
  TimeHistogram histogram;
  std::vector<double> samples;
  for (int i = 0; i < 5000; ++i) {
    samples.push_back(frame_ms(random));
    histogram.add(samples.back());
  }
  std::sort(samples.begin(), samples.end());
  // Nearest rank: the ceil(p/100 * n)-th smallest sample.
  for (double p : {50.0, 95.0, 99.0}) {
    const double expected = samples[std::size_t(std::ceil(p / 100.0 * samples.size())) - 1];
    EXPECT_NEAR(histogram.percentile(p), expected, TimeHistogram::kBinMs) << "p" << p;
  }
  EXPECT_DOUBLE_EQ(histogram.max(), samples.back());
  EXPECT_EQ(histogram.count(), 5000u);
}

TEST(TimeHistogram, EmptyIsZeroAndBadTimesCountAsZero) {
  TimeHistogram histogram;
  EXPECT_EQ(histogram.percentile(50), 0.0);
  histogram.add(std::nan(""));
  histogram.add(-3.0);
  histogram.add(1e9);  // beyond the last bin: counted there, the maximum kept exactly
  EXPECT_EQ(histogram.count(), 3u);
  EXPECT_EQ(histogram.max(), 1e9);
  EXPECT_LT(histogram.percentile(50), TimeHistogram::kBinMs);
}

}  // namespace
}  // namespace qv

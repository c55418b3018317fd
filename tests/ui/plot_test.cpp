// Tests of ui/plot.h's legend: entries wrap to the width the panel has, so the Interpolation panel's six
// names fit its column at 1280x800 instead of being cut ("Be" for "Bezier").
#include "ui/plot.h"

#include <gtest/gtest.h>

namespace qv {
namespace {

TEST(PlotLegend, WrapsToTheAvailableWidth) {
  // Widths 50, 60, 70 with spacing 10 in 130: 50 + 10 + 60 = 120 fits, 70 goes to a new row.
  EXPECT_EQ(legend_rows({50, 60, 70}, 130, 10), (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(legend_rows({50, 60, 70}, 1000, 10), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(legend_rows({200, 20}, 100, 10), (std::vector<int>{0, 1}));  // too wide alone: its own row
  EXPECT_TRUE(legend_rows({}, 100, 10).empty());
}

TEST(PlotLegend, EveryRowFitsWhateverTheWidth) {
  const std::vector<float> widths = {54, 60, 52, 52, 60, 60};  // swatch + ImGui's default font for the names
  for (float available = 60; available <= 700; available += 7) {
    const std::vector<int> rows = legend_rows(widths, available, 8);
    float x = 0;
    for (std::size_t i = 0; i < widths.size(); ++i) {
      if (i > 0 && rows[i] != rows[i - 1]) x = 0;
      EXPECT_LE(x + widths[i], available) << "entry " << i << " at width " << available;
      x += widths[i] + 8;
    }
  }
}

}  // namespace
}  // namespace qv

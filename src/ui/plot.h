// plot.h: several curves in one box, drawn with ImGui's draw list (ImGui 1.86's PlotLines draws one
// curve; there is no ImPlot in Debian). Optional log10 y axis for error plots, a vertical marker (the
// interpolation's t) and a legend that wraps to the width it has. No GL calls.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

namespace qv {

struct PlotSeries {
  std::string label;
  std::vector<double> y;  // evenly spaced over the x range
  ImU32 color = IM_COL32(255, 255, 255, 255);
};

struct PlotOptions {
  ImVec2 size{0.0f, 140.0f};  // width 0: the available width
  bool log_y = false;         // values <= 0 are clamped to the lowest decade shown
  double marker_x = -1.0;     // in [0, 1] draws a vertical line there
  const char* x_label = "";
  const char* y_label = "";
};

void draw_plot(const char* id, const std::vector<PlotSeries>& series, const PlotOptions& options);

// The legend's rows: entries of the given widths (pixels) placed left to right with `spacing` between
// them, a new row whenever the next would pass `available`; the row of each entry. An entry wider than
// the whole width gets a row of its own.
std::vector<int> legend_rows(const std::vector<float>& widths, float available, float spacing);

}  // namespace qv

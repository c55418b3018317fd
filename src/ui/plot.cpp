#include "ui/plot.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ui/number_format.h"

namespace qv {

void draw_plot(const char* id, const std::vector<PlotSeries>& series, const PlotOptions& options) {
  ImGui::PushID(id);
  ImVec2 size = options.size;
  if (size.x <= 0.0f) size.x = ImGui::GetContentRegionAvail().x;
  ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImVec2 p1(p0.x + size.x, p0.y + size.y);
  ImGui::InvisibleButton("plot", size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p0, p1, IM_COL32(20, 22, 26, 255));
  draw->AddRect(p0, p1, IM_COL32(90, 90, 100, 255));

  auto value = [&](double v) {
    if (!options.log_y) return v;
    return std::log10(std::max(v, 1e-300));
  };
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : series)
    for (double v : s.y) {
      if (!std::isfinite(v) || (options.log_y && v <= 0.0)) continue;
      lo = std::min(lo, value(v));
      hi = std::max(hi, value(v));
    }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;
  if (options.log_y) {
    lo = std::floor(lo);
    hi = std::ceil(hi);
  } else {
    lo = std::min(lo, 0.0);
  }
  if (hi - lo < 1e-12) hi = lo + 1.0;

  const float pad = 4.0f;
  auto to_screen = [&](double x01, double v) {
    double y01 = (std::clamp(value(v), lo, hi) - lo) / (hi - lo);
    return ImVec2(p0.x + pad + static_cast<float>(x01) * (size.x - 2 * pad),
                  p1.y - pad - static_cast<float>(y01) * (size.y - 2 * pad));
  };
  if (options.log_y) {                                             // decade grid
    const int decades = static_cast<int>(std::ceil(hi - lo - 1));  // an integer counter: no float drift
    for (int k = 0; k < decades; ++k) {
      const double d = lo + 1 + k;
      if (d >= hi) break;
      float y = to_screen(0.0, std::pow(10.0, d)).y;
      draw->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), IM_COL32(60, 60, 70, 255));
    }
  }
  for (const PlotSeries& s : series) {
    if (s.y.size() < 2) continue;
    for (std::size_t i = 1; i < s.y.size(); ++i) {
      double x0 = static_cast<double>(i - 1) / (s.y.size() - 1), x1 = static_cast<double>(i) / (s.y.size() - 1);
      if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
      draw->AddLine(to_screen(x0, s.y[i - 1]), to_screen(x1, s.y[i]), s.color, 1.5f);
    }
  }
  if (options.marker_x >= 0.0 && options.marker_x <= 1.0) {
    float x = to_screen(options.marker_x, lo).x;
    draw->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(255, 255, 255, 120));
  }
  // Log axes end on whole decades (lo and hi are their exponents).
  auto axis_label = [&](double v) {
    return options.log_y ? "1e" + format_number(v, NumberKind::whole).str() : format_number(v, NumberKind::world).str();
  };
  draw->AddText(ImVec2(p0.x + pad, p0.y + 1), IM_COL32(170, 170, 180, 255), axis_label(hi).c_str());
  draw->AddText(ImVec2(p0.x + pad, p1.y - ImGui::GetFontSize() - 1), IM_COL32(170, 170, 180, 255),
                axis_label(lo).c_str());
  if (ImGui::IsItemHovered() && (options.x_label[0] || options.y_label[0]))
    ImGui::SetTooltip("x: %s\ny: %s", options.x_label, options.y_label);

  // Legend: one coloured swatch and label per series, wrapped like text.
  const float swatch = 12.0f, gap = 2.0f, spacing = ImGui::GetStyle().ItemSpacing.x;
  std::vector<float> widths;
  for (const PlotSeries& s : series) widths.push_back(swatch + gap + ImGui::CalcTextSize(s.label.c_str()).x);
  const std::vector<int> rows = legend_rows(widths, ImGui::GetContentRegionAvail().x, spacing);
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (i > 0 && rows[i] == rows[i - 1]) ImGui::SameLine();
    ImVec2 c = ImGui::GetCursorScreenPos();
    float h = ImGui::GetTextLineHeight();
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(c.x, c.y + h * 0.35f), ImVec2(c.x + 10, c.y + h * 0.65f),
                                              series[i].color);
    ImGui::Dummy(ImVec2(swatch, h));
    ImGui::SameLine(0.0f, gap);
    ImGui::TextUnformatted(series[i].label.c_str());
  }
  ImGui::PopID();
}

std::vector<int> legend_rows(const std::vector<float>& widths, float available, float spacing) {
  std::vector<int> rows;
  int row = 0;
  float x = 0.0f;  // where the next entry of this row would start
  for (std::size_t i = 0; i < widths.size(); ++i) {
    if (i > 0 && x + widths[i] > available) {
      ++row;
      x = 0.0f;
    }
    rows.push_back(row);
    x += widths[i] + spacing;
  }
  return rows;
}

}  // namespace qv

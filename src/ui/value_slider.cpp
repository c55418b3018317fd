#include "ui/value_slider.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace qv {
namespace {

// The slider frame, then the value in a fixed column, then the label (ImGui's "##" convention kept).
template <typename Draw>
bool slider_row(const char* label, const char* text, const char* widest, Draw&& draw) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float full = ImGui::CalcItemWidth();
  const float column = ImGui::CalcTextSize(widest).x;
  const float slider_w = std::max(full - column - style.ItemInnerSpacing.x, ImGui::GetFontSize() * 3.0f);
  const float x0 = ImGui::GetCursorPosX();
  ImGui::BeginGroup();  // one item: a tooltip after the call belongs to the whole row, not to its label
  ImGui::PushID(label);
  ImGui::SetNextItemWidth(slider_w);
  const bool changed = draw();
  ImGui::SameLine(0.0f, style.ItemInnerSpacing.x);
  ImGui::TextUnformatted(text);
  const char* end = std::strstr(label, "##");
  if (end != label) {
    ImGui::SameLine(x0 + std::max(full, slider_w + column + style.ItemInnerSpacing.x) + style.ItemInnerSpacing.x);
    ImGui::TextUnformatted(label, end);
  }
  ImGui::PopID();
  ImGui::EndGroup();
  return changed;
}

}  // namespace

bool value_slider(const char* label, float* value, float lo, float hi, NumberKind kind, const char* unit,
                  const char* zero_text, ImGuiSliderFlags flags, const char* widest) {
  char text[64];
  if (zero_text && *value == 0.0f)
    std::snprintf(text, sizeof text, "%s", zero_text);
  else
    std::snprintf(text, sizeof text, "%s%s%s", format_number(*value, kind).c_str(), unit && *unit ? " " : "",
                  unit ? unit : "");
  char wide[64];
  if (!widest) {
    // The widest of the range's ends (and the zero text): enough for every value between them.
    char a[64], b[64];
    std::snprintf(a, sizeof a, "%s%s%s", format_number(lo, kind).c_str(), unit && *unit ? " " : "", unit ? unit : "");
    std::snprintf(b, sizeof b, "%s%s%s", format_number(hi, kind).c_str(), unit && *unit ? " " : "", unit ? unit : "");
    const char* w = ImGui::CalcTextSize(a).x >= ImGui::CalcTextSize(b).x ? a : b;
    if (zero_text && ImGui::CalcTextSize(zero_text).x > ImGui::CalcTextSize(w).x) w = zero_text;
    std::snprintf(wide, sizeof wide, "%s", w);
    widest = wide;
  }
  return slider_row(label, text, widest, [&] { return ImGui::SliderFloat("##slider", value, lo, hi, "", flags); });
}

bool value_slider_int(const char* label, int* value, int lo, int hi, const char* unit) {
  char text[48], wide[48];
  std::snprintf(text, sizeof text, "%d%s%s", *value, unit && *unit ? " " : "", unit ? unit : "");
  std::snprintf(wide, sizeof wide, "%d%s%s", std::abs(lo) > std::abs(hi) ? lo : hi, unit && *unit ? " " : "",
                unit ? unit : "");
  return slider_row(label, text, wide, [&] { return ImGui::SliderInt("##slider", value, lo, hi, ""); });
}

}  // namespace qv

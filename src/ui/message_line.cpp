#include "ui/message_line.h"

namespace qv {
namespace {

// The ellipsis the current font can draw.
const char* ellipsis() {
  ImFont* font = ImGui::GetFont();
  return font && font->FindGlyphNoFallback(0x2026) ? "\xE2\x80\xA6" : "...";
}

float text_width(std::string_view text) { return ImGui::CalcTextSize(text.data(), text.data() + text.size()).x; }

bool starts_character(std::string_view text, std::size_t at) {
  return at >= text.size() || (static_cast<unsigned char>(text[at]) & 0xC0) != 0x80;
}

// Draws the text on one line, cut to the space left, the whole text in a tooltip when cut.
void one_line(const std::string& text, const ImVec4& color, CutAt cut = CutAt::end) {
  const float room = ImGui::GetContentRegionAvail().x;
  const std::string shown = fit_to_width(text, room, ellipsis(), text_width, cut);
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextUnformatted(shown.c_str());
  ImGui::PopStyleColor();
  if (shown.size() != text.size() && ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 35.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace

std::string fit_to_width(std::string_view text, float max_width, std::string_view ellipsis,
                         const std::function<float(std::string_view)>& width_of, CutAt cut) {
  if (width_of(text) <= max_width) return std::string(text);
  const float room = max_width - width_of(ellipsis);
  if (cut == CutAt::start) {
    for (std::size_t begin = 1; begin <= text.size(); ++begin)
      if (starts_character(text, begin) && width_of(text.substr(begin)) <= room)
        return std::string(ellipsis) + std::string(text.substr(begin));
    return std::string(ellipsis);
  }
  std::size_t best = 0;
  for (std::size_t end = 1; end <= text.size(); ++end) {
    if (!starts_character(text, end)) continue;  // mid-character
    if (width_of(text.substr(0, end)) > room) break;
    best = end;
  }
  return std::string(text.substr(0, best)) + std::string(ellipsis);
}

void message_line(const std::string& text, const ImVec4& color) {
  if (text.empty()) {
    ImGui::Dummy(ImVec2(1.0f, ImGui::GetTextLineHeight()));
    return;
  }
  one_line(text, color);
}

void refusal_line(const std::string& reason) {
  message_line(reason.empty() ? "" : "refused: " + reason, kRefusalColor);
}

std::string fitted_label(const std::string& text, float width, CutAt cut) {
  return fit_to_width(text, width, ellipsis(), text_width, cut);
}

void fitted_path(const std::string& path, const ImVec4& color) { one_line(path, color, CutAt::start); }

void fitted_text(const std::string& text) { message_line(text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled)); }

}  // namespace qv

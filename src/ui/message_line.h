// message_line.h: a message inside a panel (a refusal, an error, a warning, a note) that never moves the
// widgets below it: it always takes exactly one line, empty while there is no message, so a message that
// comes or goes leaves every widget where the pointer aims. A text wider than the line ends in "…" (the
// font's ellipsis, "..." in a font without one) and the whole text shows in a tooltip.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include <imgui.h>

namespace qv {

// The colours of the panels' messages.
inline const ImVec4 kRefusalColor{1.0f, 0.45f, 0.4f, 1.0f};
inline const ImVec4 kWarningColor{1.0f, 0.85f, 0.1f, 1.0f};
inline const ImVec4 kNoteColor{0.55f, 0.8f, 1.0f, 1.0f};

// One line of `text` in `color` (nothing but the line's height when empty).
void message_line(const std::string& text, const ImVec4& color);
// "refused: REASON" in the refusal colour, or the empty line.
void refusal_line(const std::string& reason);
// One line of plain (disabled-colour) text, cut the same way: labels and notes that must not wrap.
void fitted_text(const std::string& text);
// A file path on one line: cut at its start ("…/assets/model.glb"), so the file name always shows.
void fitted_path(const std::string& path, const ImVec4& color);

enum class CutAt { end, start };
// `text` cut to `width` in the current font, as the lines above cut it (for a widget's own label).
std::string fitted_label(const std::string& text, float width, CutAt cut);
// The longest start (CutAt::end) or end (CutAt::start) of `text` in whole UTF-8 characters that, with
// `ellipsis` in place of the rest, is at most `max_width` wide as `width_of` measures; `text` itself
// when it fits.
std::string fit_to_width(std::string_view text, float max_width, std::string_view ellipsis,
                         const std::function<float(std::string_view)>& width_of, CutAt cut = CutAt::end);

}  // namespace qv

// panel_font.h: the panels' font. Dear ImGui's own (ProggyClean: pixel-exact at 13 px, the font of the
// panel goldens) keeps every glyph it has; DejaVu Sans Mono (Debian's fonts-dejavu-core) is merged in for
// what it lacks: the rest of Latin, Greek and Cyrillic (a path such as jörg/Flügel.glb or a model's
// names), the ellipsis "…" that ends a cut message, arrows and mathematical signs. Without the DejaVu file
// (or with one that is no regular file) the panels keep the default font alone and say so on stderr once.
#pragma once

#include <string>

struct ImFontAtlas;

namespace qv {

inline constexpr const char* kWideFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

// Adds the default font at size_px (13 at content scale 1) and merges the wide font into it. Returns
// whether the wide font was merged; `why_not` then says what was wrong with its file.
bool add_panel_font(ImFontAtlas& atlas, float size_px, const std::string& wide_font_path, std::string& why_not);

}  // namespace qv

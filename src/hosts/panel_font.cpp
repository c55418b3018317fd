#include "hosts/panel_font.h"

#include <cstring>

#include <imgui.h>

#include "fileio/regular_file.h"

namespace qv {
namespace {

// The code points ProggyClean has none of (pairs, zero-terminated; ImGui keeps the array's address).
const ImWchar kWideRanges[] = {
    0x00A0, 0x024F,  // Latin-1 Supplement (only where ProggyClean lacks it), Latin Extended-A and -B
    0x0370, 0x03FF,  // Greek
    0x0400, 0x04FF,  // Cyrillic
    0x2000, 0x206F,  // General Punctuation: … – — ‘ ’ “ ”
    0x2070, 0x209F,  // superscripts and subscripts
    0x2190, 0x21FF,  // arrows
    0x2200, 0x22FF,  // mathematical operators
    0,
};

constexpr std::uint64_t kMaxFontBytes = 16u << 20;

}  // namespace

bool add_panel_font(ImFontAtlas& atlas, float size_px, const std::string& wide_font_path, std::string& why_not) {
  ImFontConfig base;
  base.SizePixels = size_px;
  atlas.AddFontDefault(&base);
  // Read here, through the checks every file gets: ImGui's own reader would wait on a FIFO.
  Expected<std::string> bytes = read_bounded_file(wide_font_path, kMaxFontBytes);
  if (!bytes) {
    why_not = bytes.error().message;
    return false;
  }
  void* data = IM_ALLOC(bytes->size());  // the atlas owns it and frees it
  std::memcpy(data, bytes->data(), bytes->size());
  ImFontConfig merge;
  merge.MergeMode = true;
  merge.PixelSnapH = true;
  if (!atlas.AddFontFromMemoryTTF(data, static_cast<int>(bytes->size()), size_px, &merge, kWideRanges)) {
    why_not = "not a font ImGui can read";
    return false;
  }
  return true;
}

}  // namespace qv

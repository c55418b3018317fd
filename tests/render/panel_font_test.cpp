// The panels' font (hosts/panel_font.h): with Debian's DejaVu Sans Mono merged in, the ellipsis, accented
// and Greek letters of a path or a name have glyphs of their own, while ASCII keeps ImGui's own glyphs
// (so the panel goldens do not change); without the file the default font alone still builds.
#include "hosts/panel_font.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>

#include "support/golden_image.h"

namespace qv {
namespace {

struct BuiltFont {
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  bool merged = false;
  std::string why_not;
  explicit BuiltFont(const std::string& wide_path) {
    merged = add_panel_font(atlas, 13.0f, wide_path, why_not);
    atlas.Build();
    font = atlas.Fonts.empty() ? nullptr : atlas.Fonts[0];
  }
};

TEST(PanelFont, TheWideFontGivesTheEllipsisAndLettersBeyondLatin1) {
  if (::access(kWideFontPath, R_OK) != 0) GTEST_SKIP() << kWideFontPath << " is missing (fonts-dejavu-core)";
  BuiltFont built(kWideFontPath);
  ASSERT_TRUE(built.merged) << built.why_not;
  ASSERT_EQ(built.atlas.Fonts.Size, 1) << "merged into the one font";
  for (ImWchar c : {ImWchar(0x2026), ImWchar(0x0142) /* ł */, ImWchar(0x03B8) /* θ */, ImWchar(0x0416) /* Ж */,
                    ImWchar(0x2192) /* → */})
    EXPECT_NE(built.font->FindGlyphNoFallback(c), nullptr) << std::hex << c;
  // ASCII is ImGui's own: the same advance as in the default font alone.
  BuiltFont plain("/nonexistent/font.ttf");
  EXPECT_EQ(built.font->FindGlyph('W')->AdvanceX, plain.font->FindGlyph('W')->AdvanceX);
}

TEST(PanelFont, WithoutTheWideFontTheDefaultFontStillBuildsAndSaysWhy) {
  BuiltFont missing("/nonexistent/font.ttf");
  EXPECT_FALSE(missing.merged);
  EXPECT_FALSE(missing.why_not.empty());
  ASSERT_NE(missing.font, nullptr);
  EXPECT_NE(missing.font->FindGlyphNoFallback('A'), nullptr);
  EXPECT_EQ(missing.font->FindGlyphNoFallback(0x2026), nullptr);
  // A FIFO in its place is refused at once, not waited on.
  const std::string fifo = test_output_dir() + "/panel_font.fifo";
  std::error_code ec;
  std::filesystem::create_directories(test_output_dir(), ec);  // a fresh build has none yet
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  BuiltFont planted(fifo);
  EXPECT_FALSE(planted.merged);
  EXPECT_NE(planted.why_not.find("FIFO"), std::string::npos) << planted.why_not;
  ::unlink(fifo.c_str());
}

}  // namespace
}  // namespace qv

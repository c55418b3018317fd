// fit_to_width: a message cut to its line ends in the ellipsis, never in half a UTF-8 character, and a
// text that fits is left whole. Measured here by a font of one unit per character (code point).
#include "ui/message_line.h"

#include <gtest/gtest.h>

namespace qv {
namespace {

float code_points(std::string_view text) {
  float n = 0.0f;
  for (unsigned char c : text) n += (c & 0xC0) != 0x80;
  return n;
}

TEST(FitToWidth, ATextThatFitsIsWhole) {
  EXPECT_EQ(fit_to_width("refused: zero axis", 18.0f, "...", code_points), "refused: zero axis");
  EXPECT_EQ(fit_to_width("", 0.0f, "...", code_points), "");
}

TEST(FitToWidth, ALongerTextEndsInTheEllipsisWithinTheWidth) {
  EXPECT_EQ(fit_to_width("refused: zero axis", 10.0f, "...", code_points), "refused...");
  EXPECT_EQ(fit_to_width("refused: zero axis", 10.0f, "\xE2\x80\xA6", code_points), "refused: \xE2\x80\xA6");
  EXPECT_EQ(fit_to_width("abc", 2.0f, "...", code_points), "...") << "no room but for the ellipsis";
}

TEST(FitToWidth, NeverCutsAUtf8Character) {
  // /srv/jörg/Flügel.glb: ö and ü are two bytes each.
  const std::string path = "/srv/j\xC3\xB6rg/Fl\xC3\xBCgel.glb";
  for (float width = 1.0f; width < 22.0f; width += 1.0f) {
    const std::string cut = fit_to_width(path, width, "\xE2\x80\xA6", code_points);
    EXPECT_LE(code_points(cut), width) << cut;
    EXPECT_EQ(cut.compare(0, cut.size() - 3, path, 0, cut.size() - 3), 0) << cut;  // a start of the path
    if (cut.size() > 3) {
      EXPECT_NE(static_cast<unsigned char>(cut[cut.size() - 4]) & 0xE0, 0xC0) << "a lead byte before the ellipsis";
    }
  }
}

// A path keeps its end: the file name shows, the folders go first.
TEST(FitToWidth, APathIsCutAtItsStart) {
  const std::string path = "/srv/j\xC3\xB6rg/models/Fl\xC3\xBCgel.glb";  // 26 code points
  EXPECT_EQ(fit_to_width(path, 30.0f, "\xE2\x80\xA6", code_points, CutAt::start), path);
  EXPECT_EQ(fit_to_width(path, 18.0f, "\xE2\x80\xA6", code_points, CutAt::start),
            "\xE2\x80\xA6models/Fl\xC3\xBCgel.glb");
  EXPECT_EQ(fit_to_width(path, 9.0f, "\xE2\x80\xA6", code_points, CutAt::start), "\xE2\x80\xA6\xC3\xBCgel.glb")
      << "never half of the two bytes of the u umlaut";
}

}  // namespace
}  // namespace qv

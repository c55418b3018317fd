// Side by side at t = 0 every interpolation method gives the same orientation, so the six copies must look
// the same: each is seen from straight in front, as the model is, not from above or below by the
// perspective of where its cell lies. Measured on the picture: each copy's magenta (the nose cone and the
// port wing) pixel count and the rows it spans, and the rows its yellow fin spans, agree between the copies
// (before, the fin of the top row's copies was seen from above, 10 rows shorter than the bottom row's).
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hosts/headless_render.h"

namespace qv {
namespace {

struct Copy {
  int magenta = 0;
  int top = 1 << 30, bottom = -1;          // the rows with magenta
  int fin_top = 1 << 30, fin_bottom = -1;  // the rows with yellow
};

bool magenta(Rgba8 p) { return p.r > 150 && p.g < 90 && p.b > 100; }
bool yellow(Rgba8 p) { return p.r > 150 && p.g > 150 && p.b < 90; }

TEST(SideBySide, EqualOrientationsLookEqualInEveryCell) {
  HeadlessOptions options;
  options.flat_shading = true;
  options.ui = true;
  options.size = {1280, 800};
  options.size_given = true;
  options.panels_ini_path = std::string(QUATVIEW_PANELS_DIR) + "/side_by_side_t0.ini";
  const Expected<HeadlessPicture> result = render_headless(QUATVIEW_BUNDLED_MODEL, options);
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const Image& image = result->image;
  const ScreenRect view = result->layout.viewport;
  // The copies stand in two columns and three rows, apart by columns and rows without magenta: the
  // columns split in the middle of the widest run of magenta-free x in the view's middle half.
  std::vector<Copy> copies;
  int mid = 0, best_run = 0, run = 0;
  for (int x = static_cast<int>(view.x + 0.25f * view.w); x < static_cast<int>(view.right() - 0.25f * view.w); ++x) {
    bool any = false;
    for (int y = static_cast<int>(view.y); y < static_cast<int>(view.bottom()) && !any; ++y)
      any = magenta(image.pixel(x, y));
    run = any ? 0 : run + 1;
    if (run > best_run) {
      best_run = run;
      mid = x - run / 2;
    }
  }
  ASSERT_GT(best_run, 10) << "no gap between the columns of copies";
  for (int column = 0; column < 2; ++column) {
    const int x0 = column == 0 ? static_cast<int>(view.x) : mid,
              x1 = column == 0 ? mid : static_cast<int>(view.right());
    bool inside = false;
    for (int y = static_cast<int>(view.y); y < static_cast<int>(view.bottom()); ++y) {
      int row_magenta = 0;
      for (int x = x0; x < x1; ++x) row_magenta += magenta(image.pixel(x, y));
      if (row_magenta > 0 && !inside) {
        inside = true;
        copies.push_back({});
      }
      if (row_magenta == 0 && inside) inside = false;
      if (inside) {
        Copy& c = copies.back();
        c.top = std::min(c.top, y);
        c.bottom = y;
        c.magenta += row_magenta;
      }
    }
  }
  ASSERT_EQ(copies.size(), 6u);
  // The fin: the yellow above each copy's magenta, within its column.
  for (std::size_t i = 0; i < copies.size(); ++i) {
    const int x0 = i < 3 ? static_cast<int>(view.x) : mid, x1 = i < 3 ? mid : static_cast<int>(view.right());
    for (int y = std::max(copies[i].top - 80, 0); y <= copies[i].bottom; ++y)
      for (int x = x0; x < x1; ++x)
        if (yellow(image.pixel(x, y))) {
          copies[i].fin_top = std::min(copies[i].fin_top, y);
          copies[i].fin_bottom = std::max(copies[i].fin_bottom, y);
        }
  }
  for (std::size_t i = 1; i < copies.size(); ++i) {
    SCOPED_TRACE(testing::Message() << "copy " << i);
    EXPECT_NEAR(copies[i].magenta, copies[0].magenta, 0.05 * copies[0].magenta);
    ASSERT_GE(copies[i].fin_bottom, 0);
    EXPECT_NEAR(copies[i].fin_bottom - copies[i].fin_top, copies[0].fin_bottom - copies[0].fin_top, 2);
    EXPECT_NEAR(copies[i].bottom - copies[i].top, copies[0].bottom - copies[0].top, 2);
  }
}

}  // namespace
}  // namespace qv

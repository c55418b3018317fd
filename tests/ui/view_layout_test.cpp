// view_layout: the panels, the status line and the 3D viewport share the window without overlapping and
// without leaving it, at every size from 640x480 to 2560x1440 and at content scale 1 and 2.
#include "ui/view_layout.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace qv {
namespace {

bool overlap(const ScreenRect& a, const ScreenRect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

bool inside(const ScreenRect& r, glm::vec2 window) {
  return r.x >= 0.0f && r.y >= 0.0f && r.right() <= window.x && r.bottom() <= window.y;
}

// The quatview set: two panels on the left (both open), six on the right (one open).
std::vector<PanelRequest> requests(float scale, float wanted_h) {
  std::vector<PanelRequest> r(8);
  for (int i = 0; i < 8; ++i) {
    r[i].side = i < 2 ? PanelSide::left : PanelSide::right;
    r[i].open = i < 3;
    r[i].wanted_h = wanted_h * scale;
    r[i].tab_w = (60.0f + 8.0f * i) * scale;
  }
  return r;
}

LayoutMetrics metrics(float scale) {
  LayoutMetrics m;
  m.scale = scale;
  m.title_h *= scale;
  m.status_h *= scale;
  m.tab_h *= scale;
  m.margin *= scale;
  return m;
}

void expect_shared_cleanly(const ViewLayout& l, glm::vec2 window) {
  EXPECT_FALSE(l.viewport.empty());
  EXPECT_TRUE(inside(l.viewport, window));
  EXPECT_TRUE(inside(l.status, window));
  EXPECT_FALSE(overlap(l.viewport, l.status));
  if (!l.tabs.empty()) {
    EXPECT_FALSE(overlap(l.viewport, l.tabs));
  }
  for (std::size_t i = 0; i < l.panels.size(); ++i) {
    if (!l.panels[i].shown) continue;
    const ScreenRect& p = l.panels[i].rect;
    EXPECT_TRUE(inside(p, window)) << "panel " << i << " at " << p.x << "," << p.y << " " << p.w << "x" << p.h;
    EXPECT_FALSE(overlap(p, l.viewport)) << "panel " << i;
    EXPECT_FALSE(overlap(p, l.status)) << "panel " << i;
    for (std::size_t j = i + 1; j < l.panels.size(); ++j)
      if (l.panels[j].shown) {
        EXPECT_FALSE(overlap(p, l.panels[j].rect)) << "panels " << i << " and " << j;
      }
  }
}

TEST(ViewLayout, PanelsAndViewShareEverySizeAndScaleWithoutOverlap) {
  const glm::vec2 sizes[] = {{640, 480}, {900, 600}, {1280, 800}, {1600, 1000}, {1920, 1080}, {2560, 1440}};
  for (float scale : {1.0f, 2.0f}) {
    for (glm::vec2 size : sizes) {
      for (float wanted : {40.0f, 400.0f, 5000.0f}) {  // short, typical, far too tall (it scrolls)
        SCOPED_TRACE(testing::Message() << size.x << "x" << size.y << " scale " << scale << " wanted " << wanted);
        ViewLayout l;
        layout_view(size, metrics(scale), true, requests(scale, wanted), -1, l);
        if (!panels_fit(size, scale)) {
          EXPECT_TRUE(l.view_alone);
          continue;
        }
        expect_shared_cleanly(l, size);
        EXPECT_EQ(l.narrow, size.x < 900.0f * scale);
        if (!l.narrow) {
          // The view keeps at least 40 % of the width, between the two columns or right of the one.
          EXPECT_GE(l.viewport.w, 0.4f * size.x);
          EXPECT_GE(l.viewport.x, l.panels[0].rect.right());
          if (l.one_column)
            EXPECT_LE(l.panels[2].rect.right(), l.viewport.x);
          else
            EXPECT_LE(l.viewport.right(), l.panels[2].rect.x);
        }
        // A narrow window with a tab open: that panel alone, at the left under the tabs.
        if (l.narrow) {
          layout_view(size, metrics(scale), true, requests(scale, wanted), 3, l);
          expect_shared_cleanly(l, size);
          int shown = 0;
          for (const PanelPlace& p : l.panels) shown += p.shown;
          EXPECT_EQ(shown, 1);
          EXPECT_TRUE(l.panels[3].shown && l.panels[3].open);
          EXPECT_GE(l.panels[3].rect.y, l.tabs.bottom());
          for (const ScreenRect& t : l.tab_rects) EXPECT_TRUE(inside(t, size));
        }
      }
    }
  }
}

// Hand-worked widths: a column is 8 + 340 + 8 = 356 units. Two columns leave 1024 - 712 = 312 (30 %) at
// 1024 and 188 at 900, so those windows take one column (668 and 544); 1280 keeps two (568, 44 %).
TEST(ViewLayout, BetweenNarrowAndWideOneColumnKeepsTheViewAtLeastFortyPercent) {
  struct Case {
    glm::vec2 size;
    bool one_column;
    float view_w;
  };
  const Case cases[] = {{{900, 700}, true, 544.0f},
                        {{1024, 768}, true, 668.0f},
                        {{1186, 800}, true, 830.0f},
                        {{1187, 800}, false, 475.0f},
                        {{1280, 800}, false, 568.0f}};
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << c.size.x << "x" << c.size.y);
    ViewLayout l;
    layout_view(c.size, metrics(1.0f), true, requests(1.0f, 400.0f), -1, l);
    EXPECT_FALSE(l.narrow);
    EXPECT_EQ(l.one_column, c.one_column);
    EXPECT_FLOAT_EQ(l.viewport.w, c.view_w);
  }
}

// Four open panels in a column of 700 - 25 - 8 - 8 = 659 units, the first wanting everything: the last
// still keeps 160 units, not just its title bar.
TEST(ViewLayout, AnOpenPanelLowInAColumnKeepsItsLeastHeight) {
  std::vector<PanelRequest> r(6);
  for (int i = 0; i < 6; ++i) {
    r[i].side = i < 2 ? PanelSide::left : PanelSide::right;
    r[i].open = i >= 2;
    r[i].wanted_h = i == 2 ? 5000.0f : 600.0f;
    r[i].tab_w = 60.0f;
  }
  ViewLayout l;
  layout_view({1600, 700}, metrics(1.0f), true, r, -1, l);
  for (int i = 3; i < 6; ++i) EXPECT_FLOAT_EQ(l.panels[i].rect.h, 160.0f) << i;
  EXPECT_FLOAT_EQ(l.panels[2].rect.h, 659.0f - 3 * (160.0f + 4.0f) - 0.0f);
  expect_shared_cleanly(l, {1600, 700});
}

TEST(ViewLayout, PanelWidthsAndFontsScaleWithTheContentScale) {
  EXPECT_FLOAT_EQ(panel_width_for(1280.0f, 1.0f), 340.0f);
  EXPECT_FLOAT_EQ(panel_width_for(2560.0f, 2.0f), 680.0f);  // the same window at twice the scale
  EXPECT_GT(panel_width_for(1920.0f, 1.0f), panel_width_for(1280.0f, 1.0f));
  EXPECT_FLOAT_EQ(panel_width_for(5000.0f, 1.0f), 400.0f);
}

TEST(ViewLayout, OpeningAPanelOrHidingThemMovesTheViewport) {
  const glm::vec2 size(1280, 800);
  std::vector<PanelRequest> r = requests(1.0f, 300.0f);
  for (PanelRequest& p : r) p.side = PanelSide::left;  // one column
  ViewLayout one, hidden;
  layout_view(size, metrics(1.0f), true, r, -1, one);
  EXPECT_GT(one.viewport.x, 300.0f);
  EXPECT_FLOAT_EQ(one.viewport.right(), 1280.0f);  // no right column: the view reaches the right edge
  layout_view(size, metrics(1.0f), false, r, -1, hidden);
  EXPECT_FLOAT_EQ(hidden.viewport.x, 0.0f);
  EXPECT_FLOAT_EQ(hidden.viewport.w, 1280.0f);
  EXPECT_FALSE(hidden.status.empty());  // the status line stays with the panels hidden
  // Opening a panel in a narrow window moves the view's left edge.
  ViewLayout closed, open;
  layout_view({700, 500}, metrics(1.0f), true, r, -1, closed);
  layout_view({700, 500}, metrics(1.0f), true, r, 1, open);
  EXPECT_GT(open.viewport.x, closed.viewport.x);
}

TEST(ViewLayout, TinyAndMinimisedWindowsShowTheViewAloneWithoutNaN) {
  for (glm::vec2 size : {glm::vec2(0, 0), glm::vec2(1, 1), glm::vec2(300, 200), glm::vec2(-5, 10)}) {
    ViewLayout l;
    layout_view(size, metrics(1.0f), true, requests(1.0f, 300.0f), 2, l);
    EXPECT_TRUE(l.view_alone);
    EXPECT_TRUE(std::isfinite(l.viewport.w) && std::isfinite(l.viewport.h));
    EXPECT_GE(l.viewport.w, 0.0f);
    EXPECT_TRUE(l.status.empty());
    for (const PanelPlace& p : l.panels) EXPECT_FALSE(p.shown);
  }
}

}  // namespace
}  // namespace qv

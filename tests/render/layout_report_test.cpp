// `quatview render --ui --state-out`: STATE.json's "layout" says where the panels and the 3D viewport
// are (window pixels, origin top-left), and the trackball's ball is the viewport's: at every size from
// 640x480 to 2560x1440 and at content scale 2, the ball sits inside the viewport, no panel covers it or
// another panel, and nothing leaves the window. A window too small for the panels is the view alone.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hosts/headless_render.h"
#include "json/json_parse.h"
#include "test_scenes.h"

namespace qv {
namespace {

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

Rect rect_of(const JsonValue* v) {
  Rect r;
  if (!v || !v->is_array() || v->array.size() != 4) return r;
  r.x = v->array[0].number, r.y = v->array[1].number, r.w = v->array[2].number, r.h = v->array[3].number;
  return r;
}

bool overlap(const Rect& a, const Rect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

JsonValue render_state(glm::ivec2 size, float scale, std::vector<std::string>* warnings = nullptr,
                       const std::string& panels_ini = "") {
  HeadlessOptions options;
  options.panels_ini_path = panels_ini;
  options.ui = true;
  options.size = size;
  options.size_given = true;
  options.content_scale = scale;
  options.state = true;
  const Expected<HeadlessPicture> result = render_headless(QUATVIEW_BUNDLED_MODEL, options);
  EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().message);
  if (warnings && result) *warnings = result->warnings;
  const Expected<JsonValue> parsed = parse_json(result ? result->state_json : "");
  EXPECT_TRUE(parsed.has_value()) << (parsed ? "" : parsed.error().message);
  return parsed ? *parsed : JsonValue{};
}

TEST(LayoutReport, TheBallAndThePanelsShareTheWindowAtEverySize) {
  const struct {
    glm::ivec2 size;
    float scale;
  } cases[] = {{{640, 480}, 1},   {{1280, 800}, 1},  {{1600, 1000}, 1}, {{1920, 1080}, 1},
               {{2560, 1440}, 1}, {{2560, 1600}, 2}, {{1280, 960}, 2}};
  for (const auto& c : cases) {
    SCOPED_TRACE(testing::Message() << c.size.x << "x" << c.size.y << " scale " << c.scale);
    JsonValue state = render_state(c.size, c.scale);
    const JsonValue* layout = state.find("layout");
    ASSERT_TRUE(layout);
    const JsonValue* window = layout->find("window");
    ASSERT_TRUE(window && window->array.size() == 2);
    EXPECT_EQ(window->array[0].number, c.size.x);
    EXPECT_EQ(window->array[1].number, c.size.y);
    const Rect view = rect_of(layout->find("viewport"));
    EXPECT_GT(view.w, 100.0);
    EXPECT_GT(view.h, 100.0);
    // The ball: inside the viewport, and no larger than its shorter half side (the model fits the view).
    const JsonValue* ball = state.find("ball");
    ASSERT_TRUE(ball);
    const JsonValue* centre = ball->find("center_px");
    const JsonValue* radius = ball->find("radius_px");
    ASSERT_TRUE(centre && radius);
    const double cx = centre->array[0].number, cy = centre->array[1].number, r = radius->array[0].number;
    EXPECT_NEAR(cx, view.x + 0.5 * view.w, 1.0);  // the model is centred in the viewport
    EXPECT_NEAR(cy, view.y + 0.5 * view.h, 1.0);
    EXPECT_LE(r, 0.5 * std::min(view.w, view.h));
    EXPECT_GE(cx - r, view.x);
    EXPECT_LE(cx + r, view.x + view.w);
    const JsonValue* panels = layout->find("panels");
    ASSERT_TRUE(panels && panels->is_array());
    EXPECT_EQ(panels->array.size(), 9u);  // every panel, Quaternion space included
    for (std::size_t i = 0; i < panels->array.size(); ++i) {
      const JsonValue& p = panels->array[i];
      ASSERT_TRUE(p.find("name") && p.find("open"));
      const Rect pr = rect_of(p.find("rect"));
      EXPECT_GE(pr.x, 0.0);
      EXPECT_GE(pr.y, 0.0);
      EXPECT_LE(pr.x + pr.w, c.size.x) << p.find("name")->string;
      EXPECT_LE(pr.y + pr.h, c.size.y) << p.find("name")->string;
      EXPECT_FALSE(overlap(pr, view)) << p.find("name")->string;
      for (std::size_t j = i + 1; j < panels->array.size(); ++j)
        EXPECT_FALSE(overlap(pr, rect_of(panels->array[j].find("rect"))))
            << p.find("name")->string << " and " << panels->array[j].find("name")->string;
    }
    // Wide windows open Trackball and Orientation; narrow ones start with every tab closed.
    const bool narrow = c.size.x < 900 * c.scale;
    EXPECT_EQ(panels->array[0].find("open")->boolean, !narrow);
  }
}

// The view keeps at least 40 % of the width wherever the panels stand in columns (900 to 1186 wide: one
// column, so a 900-wide window's view is 900 - 356 = 544 px, not 188), and with the Model panel and three
// more right-hand panels open the Model panel keeps more than its title bar (19 px): 160 px where the
// column has room for that, else an equal share of what the title bars leave. Hand-worked, 900x700 in one
// column (6 open, 3 closed): (700 - 25 - 16 - 3 * 23) / 6 - 4 = 94 px; 1024x768: 105 px.
TEST(LayoutReport, TheViewKeepsItsShareAndTheModelPanelItsRoomAtTheUsualSizes) {
  const std::string ini = test::temp_folder("layout_share") + "/four_right_open.ini";
  {
    std::ofstream f(ini);
    for (const char* title : {"Euler gimbals", "Interpolation", "Arbitrary axis", "Model"})
      f << "[Window][" << title << "]\nCollapsed=0\n\n";
  }
  const struct {
    glm::ivec2 size;
    double least_view_w, least_model_h;
  } cases[] = {{{640, 480}, 0, 0},      {{900, 700}, 544, 94},     {{1024, 768}, 668, 105},
               {{1280, 800}, 568, 160}, {{1920, 1080}, 1088, 160}, {{2560, 1440}, 1728, 160}};
  for (const auto& c : cases) {
    SCOPED_TRACE(testing::Message() << c.size.x << "x" << c.size.y);
    JsonValue state = render_state(c.size, 1.0f, nullptr, ini);
    const JsonValue* layout = state.find("layout");
    ASSERT_TRUE(layout);
    const Rect view = rect_of(layout->find("viewport"));
    EXPECT_GE(view.w, c.least_view_w);
    if (c.size.x >= 900) {
      EXPECT_GE(view.w, 0.4 * c.size.x);
    }
    const JsonValue* panels = layout->find("panels");
    ASSERT_TRUE(panels && panels->is_array());
    for (const JsonValue& p : panels->array) {
      if (p.find("name")->string != "Model" || c.size.x < 900) continue;
      EXPECT_TRUE(p.find("open")->boolean);
      EXPECT_GE(rect_of(p.find("rect")).h, c.least_model_h);
    }
  }
}

TEST(LayoutReport, ASizeBelowThePanelsMinimumIsTheViewAloneAndSaysSoOnce) {
  for (glm::ivec2 size : {glm::ivec2(320, 240), glm::ivec2(1, 1)}) {
    std::vector<std::string> warnings;
    JsonValue state = render_state(size, 1.0f, &warnings);
    int said = 0;
    for (const std::string& w : warnings) said += w.find("the view alone") != std::string::npos;
    EXPECT_EQ(said, 1);
    const JsonValue* layout = state.find("layout");
    ASSERT_TRUE(layout);
    const Rect view = rect_of(layout->find("viewport"));
    EXPECT_EQ(view.w, size.x);
    EXPECT_EQ(view.h, size.y);
    EXPECT_TRUE(layout->find("panels")->array.empty());
  }
}

}  // namespace
}  // namespace qv

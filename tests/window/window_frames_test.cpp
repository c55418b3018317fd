// Interactive and still frames in the real window (viewer/frame_quality.h): while the model moves the
// window may draw a lighter picture, but once the motion stops (0.1 s after the last move, or the
// release) the screen shows the full still frame, the very picture the window draws with
// --interactive-frames off. The comparisons are of the X server's pixels (ImageMagick's import), inside
// the 3D viewport STATE.json's "layout" gives: the status line below it prints the frame time and the
// Model panel beside it the setting, both of which differ between the runs. (A window left on its
// interactive picture, half resolution on Mesa's llvmpipe, fails the comparison by over 1 % of the
// viewport's pixels; the limit is 0.1 %.) Speeds are not tested here
// (tests/bench/window_drag.py measures them); STATE.json's "frames" is checked for what it must hold.
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "image/png_io.h"
#include "window_run.h"

namespace qv {
namespace {

// The drag both runs of a comparison make: the trackball's default absolute mode turns the model by the
// press and the last position only, so both end at the same orientation whatever frames they drew.
constexpr int kPathDx = 180, kPathDy = -60;

struct PixelBox {
  int x = 0, y = 0, w = 0, h = 0;
};

// The 3D viewport of STATE.json's layout, in window units (the window's pixels under Xvfb: scale 1),
// shrunk to the whole pixels inside it.
std::optional<PixelBox> state_viewport(const WindowRun& run) {
  const JsonValue* layout = run.state ? run.state->find("layout") : nullptr;
  const JsonValue* r = layout ? layout->find("viewport") : nullptr;
  if (!r || r->array.size() != 4) return std::nullopt;
  const double x = r->array[0].number, y = r->array[1].number, w = r->array[2].number, h = r->array[3].number;
  PixelBox box;
  box.x = static_cast<int>(std::ceil(x));
  box.y = static_cast<int>(std::ceil(y));
  box.w = static_cast<int>(std::floor(x + w)) - box.x;
  box.h = static_cast<int>(std::floor(y + h)) - box.y;
  if (box.w <= 0 || box.h <= 0) return std::nullopt;
  return box;
}

Image crop(const Image& image, const PixelBox& box) {
  if (box.x < 0 || box.y < 0 || box.x + box.w > image.width || box.y + box.h > image.height) return {};
  Image out = make_image(box.w, box.h);
  for (int y = 0; y < box.h; ++y)
    for (int x = 0; x < box.w; ++x) out.set_pixel(x, y, image.pixel(box.x + x, box.y + y));
  return out;
}

// The comparison golden_image.h uses (its default tolerance), of one run's picture against another's;
// on a mismatch both crops and the difference are written beside the runs for a look.
::testing::AssertionResult same_picture(const Image& actual, const Image& expected, const std::string& name) {
  const CompareResult result = compare_images(actual, expected);
  if (result.pass) return ::testing::AssertionSuccess() << result.summary;
  (void)write_png(output_path(name + "_actual.png"), actual);
  (void)write_png(output_path(name + "_expected.png"), expected);
  if (is_valid(result.diff)) (void)write_png(output_path(name + "_diff.png"), result.diff);
  return ::testing::AssertionFailure() << name << ": " << result.summary << " (see " << output_path(name)
                                       << "_{actual,expected,diff}.png)";
}

// A member of STATE.json's "frames", e.g. frames_value(run, "interactive", "count"); NaN when missing.
double frames_value(const WindowRun& run, const char* group, const char* key = nullptr) {
  const JsonValue* v = run.state ? run.state->find("frames") : nullptr;
  if (v) v = v->find(group);
  if (v && key) v = v->find(key);
  return v && v->is_number() ? v->number : std::nan("");
}

// The nose cone and the port wing are the only saturated magenta in the picture: the model is on screen.
int magenta_pixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgba8 p = image.pixel(x, y);
      n += p.r > 150 && p.g < 90 && p.b > 100;
    }
  return n;
}

// Both runs of a comparison: the same drag with interactive frames (the default) and without.
struct RunPair {
  WindowRun on, off;
  PixelBox viewport;
};

RunPair drag_with_and_without_interactive_frames(const std::string& name, int dx, int dy) {
  RunPair pair;
  pair.on = run_window(name + "_on", "path", dx, dy);
  pair.off = run_window(name + "_off", "path", dx, dy, "--interactive-frames off");
  EXPECT_EQ(pair.on.exit_code, 0);
  EXPECT_EQ(pair.off.exit_code, 0);
  const std::optional<PixelBox> on = state_viewport(pair.on), off = state_viewport(pair.off);
  EXPECT_TRUE(on && off) << "STATE.json has no layout.viewport";
  if (on && off) {
    EXPECT_TRUE(on->x == off->x && on->y == off->y && on->w == off->w && on->h == off->h)
        << "the viewport moved between the runs";
    pair.viewport = *on;
  }
  // The drag turned the model, and both runs the same way (the comparison below is of a turned model).
  EXPECT_GT(degrees_between(pair.on.orientation, glm::dquat(1, 0, 0, 0)), 20.0);
  EXPECT_LT(degrees_between(pair.on.orientation, pair.off.orientation), 0.01);
  // The default run drew interactive frames; the other none, so its pictures are still frames only.
  EXPECT_GT(frames_value(pair.on, "interactive", "count"), 0.0);
  EXPECT_EQ(frames_value(pair.off, "interactive", "count"), 0.0);
  return pair;
}

TEST(Window, TheStillFrameAfterADragIsThePictureWithoutInteractiveFrames) {
  RunPair runs = drag_with_and_without_interactive_frames("frames_after_release", kPathDx, kPathDy);
  const Image on = crop(runs.on.rest, runs.viewport), off = crop(runs.off.rest, runs.viewport);
  ASSERT_TRUE(is_valid(on) && is_valid(off)) << "no rest.png, or the viewport is outside it";
  EXPECT_GT(magenta_pixels(off), 500) << "the model is not on screen";
  EXPECT_TRUE(same_picture(on, off, "frames_after_release"));
}

TEST(Window, HeldStillMidDragShowsTheStillFrame) {
  // Another path than the release test's, held still 0.8 s before the picture (the still frame is due
  // 0.1 s after the last move, and must reach the screen without another event).
  RunPair runs = drag_with_and_without_interactive_frames("frames_held", -150, 90);
  const Image on = crop(runs.on.held, runs.viewport), off = crop(runs.off.held, runs.viewport);
  ASSERT_TRUE(is_valid(on) && is_valid(off)) << "no held.png, or the viewport is outside it";
  EXPECT_GT(magenta_pixels(off), 500) << "the model is not on screen";
  // The whole viewport, the drag's arc included: both runs draw it at the same place.
  EXPECT_TRUE(same_picture(on, off, "frames_held"));
  // The picture was taken with the button down: the arc is there, and gone after the release.
  const Image released = crop(runs.on.rest, runs.viewport);
  EXPECT_FALSE(compare_images(on, released).pass) << "held.png shows no drag arc: was the button still down?";
}

TEST(Window, ADragReportsInteractiveFramesAndTheStillFrameThatFollowed) {
  WindowRun run = run_window("frames_report", "path", kPathDx, kPathDy);
  EXPECT_EQ(run.exit_code, 0);
  const double drawn = frames_value(run, "drawn");
  const double interactive = frames_value(run, "interactive", "count");
  const double still = frames_value(run, "still", "count");
  EXPECT_GT(drawn, 0.0);
  EXPECT_GT(interactive, 0.0) << "the drag drew no interactive frame";
  EXPECT_GE(still, 1.0) << "no still frame";
  EXPECT_GE(drawn, interactive + still) << "drawn counts every frame, with or without the scene";
  EXPECT_GE(frames_value(run, "still_after_input_ms", "count"), 1.0) << "no still frame followed the drag";
  // Every drawn frame of the drag came between two polls with the button held: a gap each.
  EXPECT_GE(frames_value(run, "input_wait_ms", "count"), interactive) << "the drag's polls were not timed";
  // Times: finite, not negative, and ordered as percentiles are (timing itself is no test).
  const struct {
    const char* group;
    const char* p50;
    const char* p95;  // nullptr: the group has none
    const char* max;
  } groups[] = {{"interactive", "p50_ms", "p95_ms", "max_ms"},
                {"still", "p50_ms", nullptr, "max_ms"},
                {"still_after_input_ms", "p50", nullptr, "max"},
                {"input_wait_ms", "p50", nullptr, "max"}};
  for (const auto& g : groups) {
    const double p50 = frames_value(run, g.group, g.p50), max = frames_value(run, g.group, g.max);
    const double p95 = g.p95 ? frames_value(run, g.group, g.p95) : p50;
    for (double t : {p50, p95, max}) {
      EXPECT_TRUE(std::isfinite(t)) << g.group;
      EXPECT_GE(t, 0.0) << g.group;
    }
    EXPECT_LE(p50, p95) << g.group;
    EXPECT_LE(p95, max) << g.group;
    EXPECT_GT(max, 0.0) << g.group << ": a frame that was drawn took no time";
  }
}

}  // namespace
}  // namespace qv

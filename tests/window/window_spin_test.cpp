// Spin only from a flick, in the real window: a person's slow drag (100 px in 1 s at 60 moves a second,
// released at once) leaves the model where it was let go; a flick (150 px in 50 ms) keeps it turning
// after the release. The pictures 0.5 s and 1 s after the release (both still frames) are compared over
// the 3D view only (the status line's frame time changes by itself).
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "window_run.h"

namespace qv {
namespace {

// Pixels of the view (1280x800, two panel columns: x 356-924, above the status line) that differ.
int view_pixels_changed(const Image& a, const Image& b) {
  int n = 0;
  for (int y = 0; y < 770; ++y)
    for (int x = 360; x < 920; ++x) {
      const Rgba8 p = a.pixel(x, y), q = b.pixel(x, y);
      n += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) > 24;
    }
  return n;
}

WindowRun release_run(const std::string& name, int dx, const char* steps, const char* step_s) {
  setenv("QUATVIEW_DRAG_STEPS", steps, 1);
  setenv("QUATVIEW_DRAG_STEP_S", step_s, 1);
  WindowRun run = run_window(name, "release", dx, 0);
  unsetenv("QUATVIEW_DRAG_STEPS");
  unsetenv("QUATVIEW_DRAG_STEP_S");
  return run;
}

// The window times an event when its frame polls it (GLFW gives no event times), so on a loaded machine a
// frame of 100 ms or more can deliver a flick's last move alone and late, and the flick then measures as
// slow. A slow drag must never spin; the flick gets up to three tries (the machine's load, not the rule).
TEST(WindowSpin, ASlowDragReleasedAtOnceStartsNoSpinAndAFlickDoes) {
  const WindowRun slow = release_run("window_release_slow", 100, "60", "0.016");
  ASSERT_EQ(slow.held.width, 1280);
  EXPECT_GT(degrees_between(slow.orientation, glm::dquat(1, 0, 0, 0)), 5.0) << "the slow drag turned nothing";
  EXPECT_LT(view_pixels_changed(slow.held, slow.rest), 50) << "the slow drag's release started a spin";
  int changed = 0;
  for (int attempt = 0; attempt < 3 && changed <= 2000; ++attempt) {
    const WindowRun flick = release_run("window_release_flick", 150, "5", "0.01");
    ASSERT_EQ(flick.held.width, 1280);
    changed = view_pixels_changed(flick.held, flick.rest);
  }
  EXPECT_GT(changed, 2000) << "the flick did not spin in three tries";
}

}  // namespace
}  // namespace qv

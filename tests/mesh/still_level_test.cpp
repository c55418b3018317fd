// Tests of mesh/still_level.h: the pixels a mesh unit covers, worked by hand for a 90° perspective and an
// orthographic view; the coarsest level under half a pixel is chosen and one just above is not; closer,
// larger or scaled up, finer levels are; nothing when the camera is inside the sphere, the triangles are
// larger than pixels, or an error is negative or NaN; and, against an independent measurement (points of
// the sphere and points moved by the chosen level's error, projected the way OpenGL does), the chosen
// level never moves a point on screen by half a pixel, over random placements towards the edges of the
// view, sizes and zooms (without the bound's slant factor for off-axis points that sweep fails).
#include "mesh/still_level.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace qv {
namespace {

// A sphere of radius 1 at depth `depth` in front of a 90° camera (P00 = P11 = 1) on a 200×200 viewport:
// f = 100 px per unit of x/z.
StillLevelView ninety_degrees(float depth) {
  StillLevelView view;
  view.full_triangles = 100000;  // more than the pixels the sphere covers in every view below
  view.bounds.center = {0.0f, 0.0f, 0.0f};
  view.bounds.radius = 1.0f;
  view.model_view = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -depth));
  view.projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
  view.viewport_px = {200, 200};
  return view;
}

TEST(StillLevel, PixelsPerUnitOfAPerspectiveViewWorkedByHand) {
  // Nearest point at depth 10 - 1 = 9; inside the view |x/z|, |y/z| <= 1, so a unit moves at most
  // f sqrt(1 + 1 + 1) / 9 = 100 sqrt(3) / 9 = 19.245 px.
  EXPECT_NEAR(pixels_per_unit_at_most(ninety_degrees(10.0f)), 19.2450f, 1e-3f);
  EXPECT_NEAR(pixels_per_unit_at_most(ninety_degrees(5.0f)), 43.3013f, 1e-3f);  // 100 sqrt(3) / 4
}

TEST(StillLevel, ChoosesTheCoarsestLevelUnderHalfAPixelAndNoneAboveIt) {
  // Half a pixel at 19.245 px per unit is 0.025981 units.
  EXPECT_EQ(choose_still_level({0.001f, 0.0259f, 0.0261f}, ninety_degrees(10.0f)), 2);
  EXPECT_EQ(choose_still_level({0.0261f, 0.05f}, ninety_degrees(10.0f)), 0);
  EXPECT_EQ(choose_still_level({0.001f, 0.0259f}, ninety_degrees(10.0f)), 2);
  // Twice as close (nearest point at 4: 0.011547 units is half a pixel): only the finest.
  EXPECT_EQ(choose_still_level({0.0115f, 0.0259f}, ninety_degrees(5.0f)), 1);
  EXPECT_EQ(choose_still_level({0.0116f, 0.0259f}, ninety_degrees(5.0f)), 0);
}

TEST(StillLevel, ALargerViewportOrAScaledModelNeedsAFinerLevel) {
  StillLevelView view = ninety_degrees(10.0f);
  view.viewport_px = {400, 400};  // 38.49 px per unit: half a pixel is 0.01299
  EXPECT_EQ(choose_still_level({0.0129f, 0.0131f}, view), 1);
  view = ninety_degrees(20.0f);
  // Scaled by 2 about the origin and moved to depth 20: a sphere of radius 2 with its nearest point at
  // 18, each mesh unit 2 view units: 100 sqrt(3) 2 / 18 = 19.245 px, the same as above.
  view.model_view = view.model_view * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  EXPECT_NEAR(pixels_per_unit_at_most(view), 19.2450f, 1e-3f);
}

TEST(StillLevel, OrthographicPixelsPerUnitWorkedByHand) {
  StillLevelView view = ninety_degrees(10.0f);
  view.projection = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f, 100.0f);  // 4 units over 200 px
  EXPECT_NEAR(pixels_per_unit_at_most(view), 50.0f, 1e-4f);
  EXPECT_EQ(choose_still_level({0.0099f, 0.0101f}, view), 1);
}

TEST(StillLevel, NothingWhenTheCameraIsInsideTheSphereOrTheViewIsEmpty) {
  EXPECT_EQ(choose_still_level({0.0f}, ninety_degrees(0.5f)), 0);
  StillLevelView view = ninety_degrees(10.0f);
  view.viewport_px = {0, 200};
  EXPECT_EQ(choose_still_level({0.0f}, view), 0);
  view = ninety_degrees(10.0f);
  view.bounds.radius = 0.0f;  // no size to measure an error against
  EXPECT_EQ(choose_still_level({0.0f}, view), 0);
  view = ninety_degrees(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(choose_still_level({0.0f}, view), 0);
}

TEST(StillLevel, NothingWhenTheTrianglesAreLargerThanPixels) {
  // The sphere's silhouette: r_px = 100 / sqrt(10² - 1) = 10.05 px, so it covers π 10.05² = 317 pixels.
  StillLevelView view = ninety_degrees(10.0f);
  view.full_triangles = 300;
  EXPECT_EQ(choose_still_level({0.001f}, view), 0);
  view.full_triangles = 330;
  EXPECT_EQ(choose_still_level({0.001f}, view), 1);
}

TEST(StillLevel, ANegativeOrNaNErrorIsNeverChosen) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(choose_still_level({0.001f, nan}, ninety_degrees(10.0f)), 1);
  EXPECT_EQ(choose_still_level({0.001f, -1.0f}, ninety_degrees(10.0f)), 1);
  EXPECT_EQ(choose_still_level({std::numeric_limits<float>::infinity()}, ninety_degrees(10.0f)), 0);
  EXPECT_EQ(choose_still_level({}, ninety_degrees(10.0f)), 0);
}

// The chosen level's error, placed anywhere on the sphere inside the view and pointing anywhere, moves
// the point's projection (computed as OpenGL does: clip, divide, viewport) by less than half a pixel.
TEST(StillLevel, TheChosenLevelsErrorNeverMovesAProjectedPointByHalfAPixel) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const auto direction = [&] {
    for (;;) {
      const glm::vec3 d(unit(random), unit(random), unit(random));
      if (glm::length(d) > 0.1f && glm::length(d) <= 1.0f) return glm::normalize(d);
    }
  };
  // Errors 5 % apart, so the chosen one is within 5 % of the limit.
  std::vector<float> errors;
  for (float e = 1e-4f; e < 0.2f; e *= 1.05f) errors.push_back(e);
  int chosen_any = 0;
  for (int trial = 0; trial < 200; ++trial) {
    StillLevelView view;
    view.full_triangles = 10'000'000;
    view.bounds.center = glm::vec3(unit(random), unit(random), unit(random));
    view.bounds.radius = 0.5f + 0.5f * (unit(random) + 1.0f);
    const float fov = glm::radians(20.0f + 30.0f * (unit(random) + 1.0f));
    view.viewport_px = {200 + int(900.0f * (unit(random) + 1.0f)), 200 + int(500.0f * (unit(random) + 1.0f))};
    const float aspect = float(view.viewport_px.x) / float(view.viewport_px.y);
    const float distance = view.bounds.radius * (1.2f + 10.0f * (unit(random) + 1.0f));
    const glm::vec3 eye = view.bounds.center + distance * direction();
    // Looking past the sphere, up to 0.8 of the half field of view, so it lies towards an edge of the view.
    const glm::vec3 aside = 0.8f * std::tan(0.5f * fov) * distance * direction() * (0.5f * (unit(random) + 1.0f));
    const glm::vec3 look = glm::normalize(view.bounds.center + aside - eye);
    view.model_view = glm::lookAt(eye, eye + look, glm::vec3(0.0f, 1.0f, 0.0f));
    view.projection = glm::perspective(fov, aspect, 0.05f * distance, 10.0f * distance);
    const int level = choose_still_level(errors, view);
    if (level == 0) continue;
    ++chosen_any;
    const float error = errors[std::size_t(level) - 1];
    const glm::vec4 viewport(0.0f, 0.0f, float(view.viewport_px.x), float(view.viewport_px.y));
    double worst = 0.0;
    for (int sample = 0; sample < 2000; ++sample) {
      const glm::vec3 p = view.bounds.center + view.bounds.radius * direction();
      const glm::vec3 a = glm::project(p, view.model_view, view.projection, viewport);
      const glm::vec3 b = glm::project(p + error * direction(), view.model_view, view.projection, viewport);
      const bool visible = a.x >= 0 && a.y >= 0 && a.x <= viewport.z && a.y <= viewport.w && a.z >= 0 && a.z <= 1;
      if (visible) worst = std::max(worst, double(glm::length(glm::vec2(b) - glm::vec2(a))));
    }
    EXPECT_LT(worst, kMaxStillLevelErrorPx) << "trial " << trial << ", level " << level;
  }
  EXPECT_GT(chosen_any, 20);  // the sweep tested choices, not only refusals
}

}  // namespace
}  // namespace qv

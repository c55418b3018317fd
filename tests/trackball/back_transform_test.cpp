// skip_back_transform, the lecture's warning made visible: the drag axis is born in camera coordinates
// and must be turned back into the frame it is applied in. Skipped in the object frame, a rightward drag
// of a model turned 90 degrees about x turns it about its own y, which the turn has put on the world's z
// (q y = z): the model spins in the screen's plane instead of turning about the screen's vertical. The
// right result, followed alongside, is the normal trackball's.
#include <cmath>

#include <gtest/gtest.h>

#include "rotation_test_util.h"
#include "trackball/trackball.h"

namespace qv {
namespace {

using test::rotation_angle;

constexpr float kHalfPi = 1.57079632679f;

glm::quat drag_right(TrackballSettings s, const glm::quat& start, glm::quat* reference = nullptr) {
  Trackball tb(s);
  tb.set_viewport({800.0f, 800.0f});
  tb.set_orientation(start);
  tb.press({400.0f, 400.0f}, {}, 0.0);
  for (int k = 1; k <= 20; ++k) tb.move({400.0f + 6.0f * k, 400.0f}, 0.01 * k);
  tb.release({520.0f, 400.0f}, 0.3);
  if (reference) *reference = tb.back_transformed_reference().value_or(glm::quat(0, 0, 0, 0));
  return tb.orientation();
}

TrackballSettings object_frame(bool skip, DragMode mode) {
  TrackballSettings s = lecture_trackball_settings();
  s.frame = RotationFrame::object;
  s.mode = mode;
  s.skip_back_transform = skip;
  return s;
}

TEST(BackTransform, SkippedInTheObjectFrameTheModelTurnsAboutTheWrongAxis) {
  const glm::quat start = glm::angleAxis(kHalfPi, glm::vec3(1, 0, 0));
  for (DragMode mode : {DragMode::absolute, DragMode::incremental}) {
    const glm::quat right = drag_right(object_frame(false, mode), start);
    glm::quat reference;
    const glm::quat wrong = drag_right(object_frame(true, mode), start, &reference);
    // The reference is the normal trackball's result.
    EXPECT_LT(rotation_angle(reference * glm::conjugate(right)), 1e-5);
    // Right: about the screen's vertical (world y), applied last.
    const glm::quat turn = right * glm::conjugate(start);
    const float theta = static_cast<float>(rotation_angle(turn));
    EXPECT_GT(theta, 0.3f);
    EXPECT_LT(rotation_angle(turn * glm::conjugate(glm::angleAxis(theta, glm::vec3(0, 1, 0)))), 1e-5);
    // Wrong: the same angle about the model's own y, which is the world's z after the start turn.
    EXPECT_LT(rotation_angle(wrong * glm::conjugate(glm::angleAxis(theta, glm::vec3(0, 0, 1)) * start)), 1e-4);
    EXPECT_GT(rotation_angle(wrong * glm::conjugate(right)), 0.3);
  }
}

TEST(BackTransform, TheWorldFrameWithAnUnturnedCameraShowsNoDifference) {
  const glm::quat start = glm::angleAxis(kHalfPi, glm::vec3(1, 0, 0));
  TrackballSettings s = object_frame(true, DragMode::absolute);
  s.frame = RotationFrame::world;
  glm::quat reference;
  const glm::quat wrong = drag_right(s, start, &reference);
  EXPECT_LT(rotation_angle(wrong * glm::conjugate(reference)), 1e-6);
}

TEST(BackTransform, TheReferenceEndsWhenSomethingElseMovesTheOrientation) {
  Trackball tb(object_frame(true, DragMode::absolute));
  tb.set_viewport({800.0f, 800.0f});
  EXPECT_FALSE(tb.back_transformed_reference().has_value());
  tb.press({400.0f, 400.0f}, {}, 0.0);
  tb.move({450.0f, 400.0f}, 0.1);
  tb.release({450.0f, 400.0f}, 0.2);
  EXPECT_TRUE(tb.back_transformed_reference().has_value());  // kept after the release, to compare
  tb.reset();
  EXPECT_FALSE(tb.back_transformed_reference().has_value());
  // Off: never a reference.
  Trackball off(object_frame(false, DragMode::absolute));
  off.set_viewport({800.0f, 800.0f});
  off.press({400.0f, 400.0f}, {}, 0.0);
  off.move({450.0f, 400.0f}, 0.1);
  EXPECT_FALSE(off.back_transformed_reference().has_value());
}

}  // namespace
}  // namespace qv

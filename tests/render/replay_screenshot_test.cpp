// Event-script replays (`quatview render MODEL --script S.jsonl --state-out STATE.json`) of the bundled
// aircraft against goldens, and what STATE.json says about them.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "hosts/headless_render.h"
#include "json/json_parse.h"
#include "support/golden_image.h"

namespace qv {
namespace {

const std::string kGoldens = QUATVIEW_GOLDEN_DIR;
const std::string kScripts = QUATVIEW_SCRIPT_DIR;
const std::string kBundled = QUATVIEW_BUNDLED_MODEL;

JsonValue replay(const std::string& script, const std::string& golden) {
  HeadlessOptions options;
  options.flat_shading = true;  // the goldens keep the teaching shading they were made with
  options.script_path = kScripts + "/" + script + ".jsonl";
  options.state = true;
  const Expected<HeadlessPicture> result = render_headless(kBundled, options);
  if (!result) {
    ADD_FAILURE() << result.error().message;
    return JsonValue{};
  }
  EXPECT_EQ(result->image.width, 400);  // the script's size line sets the picture
  EXPECT_EQ(result->image.height, 300);
  EXPECT_TRUE(matches_golden(result->image, kGoldens + "/" + golden + ".png", result->renderer));
  Expected<JsonValue> state = parse_json(result->state_json);
  EXPECT_TRUE(state.has_value()) << state.error().message;
  return state.has_value() ? *state : JsonValue{};
}

TEST(ScreenshotReplay, AbsoluteBellDrag) {
  JsonValue state = replay("absolute_bell_drag", "replay_absolute_bell_drag");
  ASSERT_TRUE(state.find("spinning"));
  EXPECT_FALSE(state.find("spinning")->boolean);
}

TEST(ScreenshotReplay, ArcballFlickKeepsSpinning) {
  JsonValue state = replay("arcball_spin", "replay_arcball_spin");
  ASSERT_TRUE(state.find("spinning"));
  EXPECT_TRUE(state.find("spinning")->boolean);
  const JsonValue* axis = state.find("spin")->find("axis");
  ASSERT_TRUE(axis && axis->array.size() == 3);
  // A horizontal flick spins about the screen's vertical: the camera's up in the world (its rotation from
  // STATE.json applied to +y; 20° from the world's vertical in the default three-quarter view).
  const JsonValue* c = state.find("camera_rotation");
  ASSERT_TRUE(c && c->array.size() == 4);
  const glm::dvec3 up =
      glm::dquat(c->array[0].number, c->array[1].number, c->array[2].number, c->array[3].number) * glm::dvec3(0, 1, 0);
  EXPECT_NEAR(up.y, std::cos(20.0 * M_PI / 180.0), 1e-6);
  const glm::dvec3 a(axis->array[0].number, axis->array[1].number, axis->array[2].number);
  EXPECT_NEAR(std::abs(glm::dot(a, up)), 1.0, 1e-3);
}

TEST(ScreenshotReplay, ShiftConstrainsTheDragToOneAxis) { replay("shift_constrained", "replay_shift_constrained"); }

TEST(ScreenshotReplay, SnapEndsOnAnAxisAlignedOrientation) {
  JsonValue state = replay("snap_after_drag", "replay_snap");
  const JsonValue* q = state.find("orientation")->find("quat_wxyz");
  ASSERT_TRUE(q && q->array.size() == 4);
  // The 24 axis-aligned orientations have quaternion components in {0, ±1/2, ±1/√2, ±1}.
  for (const JsonValue& c : q->array) {
    double a = std::abs(c.number);
    bool canonical = std::abs(a) < 1e-6 || std::abs(a - 0.5) < 1e-6 || std::abs(a - std::sqrt(0.5)) < 1e-6 ||
                     std::abs(a - 1.0) < 1e-6;
    EXPECT_TRUE(canonical) << c.number;
  }
}

TEST(ScreenshotReplay, EscapeDuringADragRestoresTheStartPicture) {
  // The cancelled drag must leave exactly the identity orientation: the plain front view.
  JsonValue state = replay("escape_cancels", "plane_front");
  const JsonValue* q = state.find("orientation")->find("quat_wxyz");
  ASSERT_TRUE(q && q->array.size() == 4);
  EXPECT_EQ(q->array[0].number, 1.0);
  EXPECT_EQ(q->array[1].number, 0.0);
}

}  // namespace
}  // namespace qv

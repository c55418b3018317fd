// The real window: quatview under Xvfb, driven by xdotool. It opens on the three-quarter view (the camera
// 20° above and 30° to the right, the model at the identity) and V looks straight on; dragging right from the
// centre turns the front of the object to the right (about the view's vertical), so the nose's magenta
// moves right.
// Also: the release keeps the last move's position, Esc never quits, Ctrl+Q does (exit 0), a recording
// replays headless to the same orientation, and with no display the window fails naming `quatview render`.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "json/json_parse.h"
#include "window_run.h"

namespace qv {
namespace {

struct MagentaBlob {
  int pixels = 0;
  double mean_x = 0.0;
};

// The nose cone and the port wing are the only saturated magenta in the picture.
MagentaBlob magenta_pixels(const Image& image) {
  MagentaBlob blob;
  double sum_x = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      Rgba8 p = image.pixel(x, y);
      if (p.r > 150 && p.g < 90 && p.b > 100) {
        ++blob.pixels;
        sum_x += x;
      }
    }
  if (blob.pixels) blob.mean_x = sum_x / blob.pixels;
  return blob;
}

TEST(Window, OpensShowsTheModelAndADragRightTurnsTheNoseRight) {
  WindowRun still = run_window("window_still", "still");
  WindowRun dragged = run_window("window_dragged", "drag", 200, 0);
  ASSERT_EQ(still.picture.width, 1280);
  ASSERT_EQ(dragged.picture.width, 1280);
  EXPECT_EQ(still.exit_code, 0) << "Ctrl+Q quits with status 0";
  EXPECT_EQ(dragged.exit_code, 0);
  MagentaBlob before = magenta_pixels(still.picture), after = magenta_pixels(dragged.picture);
  ASSERT_GT(before.pixels, 500) << "the model is not visible in the window";
  ASSERT_GT(after.pixels, 500);
  EXPECT_GT(after.mean_x, before.mean_x + 20.0)
      << "magenta centroid moved from x=" << before.mean_x << " to x=" << after.mean_x;
  EXPECT_LT(degrees_between(still.orientation, glm::dquat(1, 0, 0, 0)), 1e-9);
  EXPECT_NE(still.notes.find(std::string("title: quatview - ") + QUATVIEW_BUNDLED_MODEL), std::string::npos)
      << "the title names the model: " << still.notes;
}

// The camera's angle in STATE.json: [w, x, y, z].
glm::dquat camera_rotation(const WindowRun& run) {
  const JsonValue* c = run.state ? run.state->find("camera_rotation") : nullptr;
  if (!c || c->array.size() != 4) return glm::dquat(0, 0, 0, 0);
  return glm::dquat(c->array[0].number, c->array[1].number, c->array[2].number, c->array[3].number);
}

TEST(Window, OpensOnTheThreeQuarterViewAndVLooksStraightOnWithTheModelUnturned) {
  WindowRun opened = run_window("window_three_quarter", "still");
  setenv("QUATVIEW_KEYS", "v", 1);
  WindowRun straight = run_window("window_straight_on", "keys");
  unsetenv("QUATVIEW_KEYS");
  // The camera's up and eye in the world, by hand: 20° up, 30° towards +x.
  const double d20 = 20 * M_PI / 180, d30 = 30 * M_PI / 180;
  const glm::dvec3 eye = camera_rotation(opened) * glm::dvec3(0, 0, 1);
  EXPECT_LT(glm::length(eye - glm::dvec3(std::cos(d20) * std::sin(d30), std::sin(d20), std::cos(d20) * std::cos(d30))),
            1e-6);
  EXPECT_LT(degrees_between(camera_rotation(straight), glm::dquat(1, 0, 0, 0)), 1e-9);
  EXPECT_LT(degrees_between(opened.orientation, glm::dquat(1, 0, 0, 0)), 1e-9);  // the camera turned, not the model
  EXPECT_LT(degrees_between(straight.orientation, glm::dquat(1, 0, 0, 0)), 1e-9);
  // Straight on, the nose and the port wing balance about the view's middle; from the three-quarter view the
  // nose cone sits lower left of it and the wing nearer, to the right.
  const MagentaBlob three_quarter = magenta_pixels(opened.picture), front = magenta_pixels(straight.picture);
  ASSERT_GT(three_quarter.pixels, 500);
  ASSERT_GT(front.pixels, 500);
  EXPECT_GT(std::fabs(three_quarter.mean_x - front.mean_x), 10.0) << three_quarter.mean_x << " vs " << front.mean_x;
  // The recording (its V key) replays headless to the same camera.
  const std::string replay_state = straight.dir + "/replay_state.json";
  const std::string command = std::string(QUATVIEW_BINARY) + " render " + QUATVIEW_BUNDLED_MODEL + " --script " +
                              straight.dir + "/record.jsonl --state-out " + replay_state + " -o " + straight.dir +
                              "/replay.png";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Expected<JsonValue> replay = parse_json(read_text(replay_state));
  ASSERT_TRUE(replay.has_value()) << replay_state;
  const JsonValue* c = replay->find("camera_rotation");
  ASSERT_TRUE(c && c->array.size() == 4);
  EXPECT_EQ(c->array[0].number, 1.0) << read_text(straight.dir + "/record.jsonl");
}

// The release keeps the last move's position: moving the pointer away right after releasing changes
// nothing (a release that asked the X server for the pointer "now" turned 145-158 degrees more).
TEST(Window, MovingAwayRightAfterTheReleaseChangesNothing) {
  WindowRun held = run_window("window_drag60", "drag", 60, 0);
  WindowRun fled = run_window("window_drag60_flee", "drag_flee", 60, 0);
  const double angle = degrees_between(held.orientation, glm::dquat(1, 0, 0, 0));
  EXPECT_GT(angle, 5.0);
  EXPECT_LT(angle, 15.0);
  EXPECT_LT(degrees_between(held.orientation, fled.orientation), 0.01)
      << "held: " << angle << " deg, fled: " << degrees_between(fled.orientation, glm::dquat(1, 0, 0, 0)) << " deg";
}

TEST(Window, EscDoesNotQuitAndCtrlQDoes) {
  WindowRun run = run_window("window_escape", "escape", 80, 30);
  EXPECT_NE(run.notes.find("alive after Esc"), std::string::npos) << "Esc with no drag closed the window";
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_GT(degrees_between(run.orientation, glm::dquat(1, 0, 0, 0)), 1.0) << "Esc after the drag undid it";
}

// Typing into the Orientation panel applies on the first Enter, even a tap quicker than a frame, and is
// one undo step; the typed value replays from the recording.
TEST(Window, ATypedEulerTripleAppliesOnTheFirstEnter) {
  WindowRun run = run_window("window_type_euler", "type_euler");
  // Euler XYZ intrinsic (the panel's default convention): R = Rx(10) Ry(20) Rz(30).
  const glm::dquat expected = glm::angleAxis(glm::radians(10.0), glm::dvec3(1, 0, 0)) *
                              glm::angleAxis(glm::radians(20.0), glm::dvec3(0, 1, 0)) *
                              glm::angleAxis(glm::radians(30.0), glm::dvec3(0, 0, 1));
  EXPECT_LT(degrees_between(run.orientation, expected), 1e-4);
  EXPECT_EQ(run.exit_code, 0) << "Ctrl+Q quits even while a text field has the keyboard";
  const std::string recording = read_text(run.dir + "/record.jsonl");
  // The panel's command, recorded as the exact float quaternion it set (no text to parse back).
  EXPECT_NE(recording.find("\"event\":\"orient\",\"quat\":["), std::string::npos) << recording;
}

// A panel's button is a command, not a key: Reset after a drag is one "action" line, acts without the
// typing filter's wait, and replays from the recording.
TEST(Window, APanelButtonIsACommandNotAKey) {
  // At 1280x800 the Trackball panel's Reset button is at (125, 466).
  WindowRun run = run_window("window_panel_reset", "drag_click", 125, 466);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_LT(degrees_between(run.orientation, glm::dquat(1, 0, 0, 0)), 1e-9) << "Reset did not act";
  const std::string recording = read_text(run.dir + "/record.jsonl");
  EXPECT_NE(recording.find("\"event\":\"action\",\"action\":\"reset\""), std::string::npos) << recording;
  EXPECT_EQ(recording.find("\"key\":\"r\""), std::string::npos) << recording;
}

// What the window recorded (--record) replays headless to the orientation the window had (--state-out).
TEST(Window, ARecordingReplaysHeadlessToTheWindowsOrientation) {
  WindowRun run = run_window("window_record", "drag", 150, -70);
  const std::string replay_state = run.dir + "/replay_state.json";
  std::string command = std::string(QUATVIEW_BINARY) + " render " + QUATVIEW_BUNDLED_MODEL + " --script " + run.dir +
                        "/record.jsonl --state-out " + replay_state + " -o " + run.dir + "/replay.png";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Expected<JsonValue> replay = parse_json(read_text(replay_state));
  ASSERT_TRUE(replay.has_value()) << replay_state;
  auto replayed = state_orientation(*replay);
  ASSERT_TRUE(replayed);
  EXPECT_GT(degrees_between(run.orientation, glm::dquat(1, 0, 0, 0)), 5.0);
  EXPECT_LT(degrees_between(run.orientation, *replayed), 0.01);
}

TEST(Window, NoDisplayFailsWithOneLineNamingTheHeadlessCommand) {
  std::string out = output_path("no_display.txt");
  std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(QUATVIEW_BINARY) + " " +
                        QUATVIEW_BUNDLED_MODEL + " > " + out + " 2>&1";
  int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  FILE* f = std::fopen(out.c_str(), "r");
  ASSERT_TRUE(f);
  char buf[1024] = {};
  size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  std::string text(buf, n);
  EXPECT_NE(text.find("DISPLAY"), std::string::npos) << text;
  EXPECT_NE(text.find("quatview render"), std::string::npos) << text;
}

}  // namespace
}  // namespace qv

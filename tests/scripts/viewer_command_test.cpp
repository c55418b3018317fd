// The panels' requests as typed commands (viewer/viewer_command.h): what the panels ask becomes one
// command each, the window runs it at once, and the recorder's line replays it to the same STATE.json.
#include "viewer/viewer_command.h"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "math/quaternion.h"
#include "scripts/script_recorder.h"
#include "scripts/script_replay.h"
#include "scripts/state_json.h"
#include "viewer/viewer_panels.h"

namespace qv {
namespace {

// Two viewers after the same drag of 120 units to the right at the window's centre, ending at t = 0.2
// (no flick: it rests first); one is given a key, the other the panel's command.
struct TwoDraggedViewers {
  Viewer by_key, by_panel;
  TwoDraggedViewers() {
    for (Viewer* v : {&by_key, &by_panel}) {
      v->set_window_size({800, 600});
      v->advance(0.0);  // the ball sits in the window
      v->handle(pointer_event(InputEvent::Type::press, 0.0, 400, 300));
      v->handle(pointer_event(InputEvent::Type::move, 0.1, 520, 300));
      v->handle(pointer_event(InputEvent::Type::move, 0.15, 520, 300));
      v->advance(0.2);
      v->handle(pointer_event(InputEvent::Type::release, 0.2, 520, 300));
      EXPECT_GT(angle_between(v->trackball().orientation(), glm::quat(1, 0, 0, 0)), 0.1f);
    }
  }
};

std::vector<ViewerCommand> commands_of(Viewer& viewer, const PanelOutput& out) {
  PanelContext context;
  context.trackball = viewer.trackball().settings();
  std::vector<ViewerCommand> commands;
  panel_commands(viewer, context, out, viewer.settings().interactive_frames, commands);
  return commands;
}

// A model without GL: only its bounds and cameras count. Cameras 0, 2, 3 and 4 are placed, 1 is not.
void open_model_with_cameras(Viewer& viewer) {
  MeshData mesh;
  mesh.positions = {{-1, -1, -1}, {1, 1, 1}, {1, -1, 0}};
  mesh.indices = {0, 1, 2};
  ModelSummary summary;
  for (int i = 0; i < 5; ++i) {
    CameraSummary camera;
    camera.name = "camera " + std::to_string(i);
    camera.type = "perspective";
    camera.yfov_deg = 40.0;
    camera.znear = 0.1;
    camera.placed = i != 1;
    summary.cameras.push_back(camera);
  }
  viewer.set_model(mesh, "cameras.glb", {}, summary);
}

TEST(ViewerCommand, ChoosingTheThirdPlacedCameraIsOneCommandNotKeys) {
  Viewer viewer;
  viewer.set_window_size({800, 600});
  open_model_with_cameras(viewer);
  PanelOutput out;
  out.camera = 3;  // the panel's list: placed cameras only, so file camera 4
  const std::vector<ViewerCommand> commands = commands_of(viewer, out);
  ASSERT_EQ(commands.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<SelectCamera>(commands[0]));
  EXPECT_EQ(std::get<SelectCamera>(commands[0]).file_camera, 4);
  viewer.run(commands[0], 1.0);
  EXPECT_EQ(viewer.camera_state().file_camera, 4);  // at once: nothing waits for a typing filter
  // The script line says the same.
  EXPECT_EQ(format_script_event(script_event(commands[0], 1.0)), "{\"t\":1,\"event\":\"camera\",\"camera\":4}");
  // A camera the model does not place is refused with a notice, the view unchanged.
  viewer.run(SelectCamera{1}, 1.1);
  EXPECT_EQ(viewer.camera_state().file_camera, 4);
  EXPECT_EQ(viewer.status(), "no camera 1 to look through in this model");
}

TEST(ViewerCommand, ATypedQuaternionKeepsEveryBit) {
  // %g prints 0.123457 for this component: a print and reparse would lose its last bits.
  const glm::quat typed = glm::normalize(glm::quat(0.123456789f, -0.7071067f, 0.333333343f, 0.6f));
  char printed[32];
  std::snprintf(printed, sizeof printed, "%g", typed.w);
  ASSERT_NE(std::stof(printed), typed.w);
  Viewer viewer;
  viewer.set_window_size({800, 600});
  PanelOutput out;
  out.orientation = typed;
  out.orientation_step = true;
  const std::vector<ViewerCommand> commands = commands_of(viewer, out);
  ASSERT_EQ(commands.size(), 1u);
  viewer.run(commands[0], 0.5);
  const glm::quat live = viewer.trackball().orientation();
  EXPECT_EQ(std::memcmp(&live, &typed, sizeof typed), 0);
  EXPECT_EQ(viewer.trackball().undo_depth(), 1u);
  // Recorded and replayed: the same bits.
  const Expected<EventScript> line = parse_event_script(format_script_event(script_event(commands[0], 0.5)));
  ASSERT_TRUE(line.has_value()) << line.error().message;
  Viewer replayed;
  replayed.set_window_size({800, 600});
  replay_event_script(*line, replayed, {0, 0});
  const glm::quat back = replayed.trackball().orientation();
  EXPECT_EQ(std::memcmp(&back, &typed, sizeof typed), 0);
}

TEST(ViewerCommand, UndoFromThePanelEqualsCtrlZ) {
  TwoDraggedViewers v;
  Viewer &by_key = v.by_key, &by_panel = v.by_panel;
  by_key.handle(key_event("z", 1.0, Modifiers{false, true, false}));
  PanelOutput out;
  out.undo = true;
  const std::vector<ViewerCommand> commands = commands_of(by_panel, out);
  ASSERT_EQ(commands.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<RunAction>(commands[0]));
  EXPECT_EQ(std::get<RunAction>(commands[0]).action, ViewerAction::undo);
  by_panel.run(commands[0], 1.0);
  EXPECT_EQ(by_panel.trackball().orientation(), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(trackball_state_json(by_panel.trackball(), 1.0), trackball_state_json(by_key.trackball(), 1.0));
}

TEST(ViewerCommand, ALetterButtonActsAtOnceButItsKeyWaitsForTheTypingFilter) {
  TwoDraggedViewers v;
  Viewer &by_key = v.by_key, &by_panel = v.by_panel;
  by_key.handle(key_event("r", 1.0));
  EXPECT_NE(by_key.trackball().orientation(), glm::quat(1, 0, 0, 0));  // held 0.1 s: it may be typing
  by_panel.run(RunAction{ViewerAction::reset}, 1.0);
  EXPECT_EQ(by_panel.trackball().orientation(), glm::quat(1, 0, 0, 0));
}

TEST(ViewerCommand, ARecordedSessionOfCommandsReplaysToTheSameState) {
  Viewer live;
  live.set_window_size({800, 600});
  ScriptRecorder recorder;
  const double t0 = 50.0;  // the host's clock
  recorder.start({800, 600}, {live.trackball().settings(), live.settings().interactive_frames},
                 live.settings().ball_follows_model, t0);
  auto run = [&](const ViewerCommand& c, double t) {
    live.advance(t0 + t);
    recorder.record(c, t0 + t);
    live.run(c, t0 + t);
  };
  SettingValues values;
  values.trackball.mode = DragMode::incremental;
  values.trackball.snap_duration_s = 0.0f;
  values.interactive_frames = false;
  run(ChangeSettings{change_between(SettingValues{}, values)}, 0.1);
  run(SetOrientation{glm::normalize(glm::quat(0.9f, 0.1f, 0.2f, 0.3f)), true}, 0.2);
  run(SetOrientation{glm::normalize(glm::quat(0.8f, -0.3f, 0.2f, 0.1f)), false}, 0.3);
  run(RunAction{ViewerAction::snap_canonical}, 0.4);
  run(RunAction{ViewerAction::undo}, 0.5);
  run(RunAction{ViewerAction::redo}, 0.6);
  run(RunAction{ViewerAction::screenshot}, 0.7);  // the host's: not recorded
  run(RunAction{ViewerAction::upright}, 0.8);
  live.advance(t0 + 2.0);
  const EventScript script = recorder.stop(t0 + 2.0);
  for (const ScriptEvent& e : script.events) {
    const auto* a = e.kind == ScriptEvent::Kind::command ? std::get_if<RunAction>(&e.command) : nullptr;
    if (a) {
      EXPECT_NE(a->action, ViewerAction::screenshot);
    }
  }

  const Expected<EventScript> parsed = parse_event_script(format_event_script(script));
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message;
  Viewer replayed;
  replayed.set_window_size({800, 600});
  const double end = replay_event_script(*parsed, replayed, {0, 0});
  EXPECT_DOUBLE_EQ(end, 2.0);
  EXPECT_EQ(trackball_state_json(replayed.trackball(), 2.0), trackball_state_json(live.trackball(), 2.0));
  EXPECT_FALSE(replayed.settings().interactive_frames);
}

TEST(ViewerCommand, ActionLinesNameTheActionAndRefuseTheHosts) {
  const Expected<EventScript> ok = parse_event_script("{\"t\":0,\"event\":\"action\",\"action\":\"undo\"}");
  ASSERT_TRUE(ok.has_value()) << ok.error().message;
  EXPECT_EQ(std::get<RunAction>(ok->events[0].command).action, ViewerAction::undo);
  EXPECT_EQ(parse_event_script("{\"t\":0,\"event\":\"action\",\"action\":\"quit\"}").error().message,
            "line 1: the action \"quit\" is the window's, not a script's");
  EXPECT_EQ(parse_event_script("{\"t\":0,\"event\":\"camera\",\"camera\":1.5}").error().message,
            "line 1: \"camera\" must be a whole number in [-1, 1048576]");
  EXPECT_EQ(parse_event_script("{\"t\":0,\"event\":\"orient\",\"quat\":[2,0,0,0]}").error().message,
            "line 1: \"quat\" must be a unit quaternion [w, x, y, z]");
  for (int i = 0; i <= static_cast<int>(ViewerAction::zoom_out); ++i) {
    const ViewerAction a = static_cast<ViewerAction>(i);
    EXPECT_EQ(parse_viewer_action(name_of(a)), a) << name_of(a);
  }
}

}  // namespace
}  // namespace qv

// quatview's command line, run as a separate process: what a user or a script sees.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "json/json_parse.h"

namespace qv {
namespace {

struct CommandRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// `prefix` goes before the binary (e.g. "env -u DISPLAY").
CommandRun run(const std::string& arguments, const std::string& prefix = "") {
  std::string command = prefix + std::string(QUATVIEW_BINARY) + " " + arguments + " 2>&1";
  CommandRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string temp_path(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "quatview_cli_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(Cli, RenderWritesThePngItNames) {
  std::string out = temp_path("render.png");
  std::filesystem::remove(out);
  CommandRun r = run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " -o " + out + " --size 123x45");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, out + "\n");
  const Expected<Image> image = read_png(out);
  ASSERT_TRUE(image.has_value()) << image.error().message;
  EXPECT_EQ(image->width, 123);
  EXPECT_EQ(image->height, 45);
}

// ctest runs this with QUATVIEW_GL_CHECKS=1: a GL error anywhere in the picture (model, overlay lines,
// ImGui's renderer) makes `render` exit 1 naming the call.
TEST(Cli, RenderWithOverlayAndPanelsRaisesNoGlError) {
  std::string out = temp_path("overlay_ui.png");
  CommandRun r = run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " -o " + out + " --size 320x240 --overlay --ui");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("OpenGL"), std::string::npos) << r.out;
}

TEST(Cli, RenderIsDeterministic) {
  std::string a = temp_path("a.png"), b = temp_path("b.png");
  ASSERT_EQ(
      run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " -o " + a + " --orientation axis:1,2,3:40").exit_code, 0);
  ASSERT_EQ(
      run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " -o " + b + " --orientation axis:1,2,3:40").exit_code, 0);
  const Expected<Image> ia = read_png(a), ib = read_png(b);
  ASSERT_TRUE(ia && ib);
  EXPECT_EQ(ia->rgba, ib->rgba);
}

TEST(Cli, HelpDocumentsEveryCommandAndExitsZero) {
  CommandRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* command : {"render", "rotation", "info", "generate", "compare"})
    EXPECT_NE(r.out.find(command), std::string::npos) << command;
  CommandRun render_help = run("render --help");
  EXPECT_EQ(render_help.exit_code, 0);
  for (const char* option : {"--size", "--orientation", "--script", "--state-out", "--ui", "--panels"})
    EXPECT_NE(render_help.out.find(option), std::string::npos) << option;
}

TEST(Cli, BadArgumentsGiveOneLineOfUsageAndExitTwo) {
  for (const char* args :
       {"render", "render model.glb", "render a.glb -o x.png --size 0x0", "render a.glb -o x.png --size 12",
        "render a.glb -o x.png --orientation quat:0,0,0,0", "render a.glb -o x.png --orientation axis:0,0,0:90",
        "render a.glb -o x.png --bogus", "render a.glb -o x.png --zoom nan", "render a.glb -o x.png --panels p.ini",
        "render a.glb -o x.png --ui --panels", "frobnicate"}) {
    CommandRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_LE(lines(r.out), 2) << args << "\n" << r.out;
  }
}

// A choice of frame the option does not know: one line naming the option and what was given, then only
// the pointer to --help; nothing is written. The window's options are checked before it needs a display
// (run without one here, so an option taken by mistake fails at once instead of opening a window).
TEST(Cli, AnUnknownFrameChoiceIsOneLineNamingTheOptionAndExitsTwo) {
  const std::string png = temp_path("frame_choice.png");
  std::filesystem::remove(png);
  const struct {
    std::string prefix, arguments, option, value;
  } cases[] = {
      {"env -u DISPLAY -u WAYLAND_DISPLAY ", "--interactive-frames maybe", "--interactive-frames", "maybe"},
      {"", "render " + std::string(QUATVIEW_BUNDLED_MODEL) + " -o " + png + " --frame bogus", "--frame", "bogus"}};
  for (const auto& c : cases) {
    CommandRun r = run(c.arguments, c.prefix);
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.out;
    const std::string first = r.out.substr(0, r.out.find('\n'));
    EXPECT_NE(first.find(c.option), std::string::npos) << first;
    EXPECT_NE(first.find("'" + c.value + "'"), std::string::npos) << first;
    const std::string rest = r.out.size() > first.size() ? r.out.substr(first.size() + 1) : "";
    EXPECT_TRUE(rest.empty() || (lines(rest) == 1 && rest.find("--help)") != std::string::npos)) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(Cli, APanelsFileThatCannotBeReadIsOneLineAndExitTwo) {
  CommandRun r = run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " -o " + temp_path("p.png") +
                     " --size 64x48 --ui --panels /nonexistent/imgui.ini");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_FALSE(std::filesystem::exists(temp_path("p.png")));
}

TEST(Cli, AModelThatDoesNotLoadIsOneLineAndExitTwo) {
  CommandRun missing = run("render /nonexistent/model.glb -o " + temp_path("x.png"));
  EXPECT_EQ(missing.exit_code, 2) << missing.out;
  EXPECT_EQ(lines(missing.out), 1) << missing.out;
  int hostile = 0;
  for (const auto& entry : std::filesystem::directory_iterator(QUATVIEW_HOSTILE_DIR)) {
    if (++hostile > 12) break;  // the loader tests cover all of them; here, the process exits cleanly
    CommandRun r = run("render '" + entry.path().string() + "' -o " + temp_path("hostile.png") + " --size 32x32");
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << entry.path() << "\n" << r.out;
  }
  EXPECT_GT(hostile, 0);
}

TEST(Cli, RotationConvertJsonIsValidAndComplete) {
  CommandRun r = run("rotation convert 'euler:ZXY:30,20,10' --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  Expected<JsonValue> json = parse_json(r.out);
  ASSERT_TRUE(json.has_value()) << json.error().message << "\n" << r.out;
  for (const char* key : {"quat_wxyz", "axis", "angle_deg", "rotvec", "matrix", "euler", "gimbal_lock", "checks"})
    EXPECT_TRUE(json->find(key)) << key;
  EXPECT_EQ(json->find("euler")->object.size(), 24u);
}

TEST(Cli, InfoOnARealModelAndOnABrokenOne) {
  CommandRun ok = run("info " + std::string(QUATVIEW_SAMPLES_DIR) + "/Duck/glTF-Binary/Duck.glb --json");
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  Expected<JsonValue> json = parse_json(ok.out);
  ASSERT_TRUE(json.has_value()) << json.error().message;
  CommandRun broken = run("info /nonexistent.gltf");
  EXPECT_EQ(broken.exit_code, 2);
}

TEST(Cli, ReplayWritesStateJson) {
  std::string script = temp_path("drag.jsonl"), state = temp_path("state.json"), png = temp_path("replay.png");
  FILE* f = std::fopen(script.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs(
      "{\"t\":0,\"event\":\"size\",\"width\":200,\"height\":100}\n"
      "{\"t\":0,\"event\":\"press\",\"x\":100,\"y\":50}\n"
      "{\"t\":0.1,\"event\":\"move\",\"x\":130,\"y\":50}\n"
      "{\"t\":0.2,\"event\":\"release\",\"x\":130,\"y\":50}\n",
      f);
  std::fclose(f);
  CommandRun r = run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " --script " + script + " --state-out " + state +
                     " -o " + png + " --camera-angle straight-on");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  FILE* s = std::fopen(state.c_str(), "r");
  ASSERT_TRUE(s);
  std::string text;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, s)) > 0) text.append(buf, n);
  std::fclose(s);
  Expected<JsonValue> json = parse_json(text);
  ASSERT_TRUE(json.has_value()) << json.error().message;
  // Seen straight on, a drag to the right turns the model about +y: the quaternion's y component is the
  // large one, and the camera is the world's.
  const JsonValue* q = json->find("orientation")->find("quat_wxyz");
  ASSERT_TRUE(q && q->array.size() == 4);
  EXPECT_GT(q->array[2].number, 0.05);
  EXPECT_NEAR(q->array[1].number, 0.0, 1e-9);
  const JsonValue* camera = json->find("camera_rotation");
  ASSERT_TRUE(camera && camera->array.size() == 4);
  EXPECT_EQ(camera->array[0].number, 1.0);
  CommandRun typo = run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " -o " + png + " --camera-angle side");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.out.find("--camera-angle takes three-quarter or straight-on, got 'side'"), std::string::npos)
      << typo.out;

  CommandRun bad = run("render " + std::string(QUATVIEW_BUNDLED_MODEL) + " --script /nonexistent.jsonl -o " + png);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(lines(bad.out), 1) << bad.out;
}

}  // namespace
}  // namespace qv

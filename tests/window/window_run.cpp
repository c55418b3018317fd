#include "window_run.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "json/json_parse.h"
#include "support/golden_image.h"

namespace qv {

std::string output_path(const std::string& name) {
  std::filesystem::create_directories(test_output_dir());
  return test_output_dir() + "/" + name;
}

PreparedConfig::PreparedConfig(const std::string& name) : dir_(output_path(name)) {
  std::filesystem::remove_all(dir_ + "/config");
  std::filesystem::create_directories(settings_folder());
  ::setenv("QUATVIEW_KEEP_CONFIG", "1", 1);
}

PreparedConfig::~PreparedConfig() { ::unsetenv("QUATVIEW_KEEP_CONFIG"); }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<glm::dquat> state_orientation(const JsonValue& state) {
  const JsonValue* orientation = state.find("orientation");
  const JsonValue* q = orientation ? orientation->find("quat_wxyz") : nullptr;
  if (!q || q->array.size() != 4) return std::nullopt;
  return glm::dquat(q->array[0].number, q->array[1].number, q->array[2].number, q->array[3].number);
}

double degrees_between(const glm::dquat& a, const glm::dquat& b) {
  return glm::degrees(2.0 * std::acos(std::min(1.0, std::fabs(glm::dot(a, b)))));
}

namespace {

// A picture the scenario takes; one it does not take stays empty.
Image read_picture(const std::string& path, bool required) {
  if (!required && !std::filesystem::exists(path)) return {};
  const Expected<Image> image = read_png(path);
  EXPECT_TRUE(image.has_value()) << image.error().message;
  return image ? *image : Image{};
}

}  // namespace

WindowRun run_window(const std::string& name, const std::string& scenario, int dx, int dy,
                     const std::string& quatview_arguments) {
  WindowRun run;
  run.dir = output_path(name);
  std::string command = std::string(QUATVIEW_WINDOW_SCRIPT) + " " + QUATVIEW_BINARY + " " + QUATVIEW_BUNDLED_MODEL +
                        " " + run.dir + " " + scenario + " " + std::to_string(dx) + " " + std::to_string(dy) + " " +
                        quatview_arguments;
  int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  run.picture = read_picture(run.dir + "/window.png", true);
  run.held = read_picture(run.dir + "/held.png", false);
  run.rest = read_picture(run.dir + "/rest.png", false);
  const std::string state_path = run.dir + "/state.json";
  if (Expected<JsonValue> state = parse_json(read_text(state_path)); state.has_value()) run.state = std::move(*state);
  EXPECT_TRUE(run.state) << state_path << " is missing or no JSON";
  const std::optional<glm::dquat> q = run.state ? state_orientation(*run.state) : std::nullopt;
  EXPECT_TRUE(q) << state_path << " has no orientation";
  if (q) run.orientation = *q;
  run.exit_code = std::atoi(read_text(run.dir + "/exit_code").c_str());
  run.notes = read_text(run.dir + "/notes");
  // ctest sets QUATVIEW_GL_CHECKS=1: the window prints every GL error (render/gl_errors.h).
  const std::string stderr_text = read_text(run.dir + "/stderr");
  EXPECT_EQ(stderr_text.find("OpenGL error"), std::string::npos) << stderr_text;
  return run;
}

}  // namespace qv

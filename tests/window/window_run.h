// window_run.h: one run of drive_window.sh (quatview in a fresh Xvfb, driven by xdotool) and what the
// window tests read back from it: its pictures, STATE.json, exit status, standard error and notes. A run's
// files stay in <test output>/<name>/ for a look after a failure.
#pragma once

#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "image/image.h"
#include "json/json_value.h"

namespace qv {

struct WindowRun {
  std::string dir;
  Image picture;                   // window.png: --screenshot-on-exit, the frame drawn as Ctrl+Q quit
  Image held, rest;                // held.png, rest.png: the X server's pixels, where the scenario takes them
  std::optional<JsonValue> state;  // state.json: --state-out at exit
  glm::dquat orientation{1, 0, 0, 0};
  int exit_code = -1;
  std::string notes;
};

// Runs SCENARIO (see drive_window.sh) with the bundled aircraft; `quatview_arguments` go to the viewer
// (e.g. "--interactive-frames off"). Expects the script to succeed, the pictures it takes and STATE.json
// to be readable, and no OpenGL error on standard error (ctest sets QUATVIEW_GL_CHECKS=1).
WindowRun run_window(const std::string& name, const std::string& scenario, int dx = 0, int dy = 0,
                     const std::string& quatview_arguments = "");

std::string output_path(const std::string& name);

// A config prepared before the run (drive_window.sh keeps it with QUATVIEW_KEEP_CONFIG=1): made empty
// at construction, kept for the runs while it lives.
class PreparedConfig {
 public:
  explicit PreparedConfig(const std::string& name);
  ~PreparedConfig();
  std::string settings_folder() const { return dir_ + "/config/quatview"; }
  std::string settings_file() const { return settings_folder() + "/imgui.ini"; }

 private:
  std::string dir_;
};
std::string read_text(const std::string& path);

// The orientation in a STATE.json (the rotation report's "quat_wxyz").
std::optional<glm::dquat> state_orientation(const JsonValue& state);

// The angle of the rotation between a and b, in degrees (q and -q are the same rotation).
double degrees_between(const glm::dquat& a, const glm::dquat& b);

}  // namespace qv

// headless_render.h: one picture of a model drawn through OSMesa by the same Viewer::frame the window uses.
// `quatview render` and the screenshot tests both call it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>

#include "error/error.h"
#include "image/image.h"
#include "scripts/trajectory_trace.h"
#include "trackball/settings_fields.h"
#include "ui/view_layout.h"

namespace qv {

struct HeadlessOptions {
  glm::ivec2 size{800, 600};  // pixels; window units equal pixels headless
  bool size_given = false;    // when false, an event script's "size" event sets the size
  std::optional<glm::dquat> orientation;
  float zoom = 1.0f;
  bool overlay = false;
  bool ui = false;
  bool flat_shading = false;  // the flat teaching shading instead of the metallic-roughness PBR
  // The window's interactive frame at its coarsest (viewer/frame_quality.h) instead of the still one.
  bool interactive_frame = false;
  int file_camera = -1;  // look through the model file's camera of this index (-1: the framing)
  CameraAngle camera_angle = SettingValues{}.camera_angle;  // the framing's angle (trackball/camera_angle.h)
  std::string script_path;                                  // event script to replay first (JSON Lines)
  bool state = false;  // make STATE.json's text after the replay (HeadlessPicture::state_json)
  // With ui: an imgui.ini to start from (which panels are open, the panel choices kept there), read
  // only; the pictures of a panel's sections are made this way.
  std::string panels_ini_path;
  float content_scale = 1.0f;  // with ui: HiDPI content scale (fonts, panel widths); window units = pixels
  // --- The trajectory and picture sequences ---
  bool trace = false;  // sample the trackball after every script line (HeadlessPicture::trace)
  // > 0 (with a script, without ui): a picture at every multiple of this of script time, from 0 to the
  // script's last t, drawn during the replay (script_replay.h); HeadlessPicture::image stays empty.
  double picture_every_s = 0.0;
  // > 0: this many pictures of a full turn about the view's up axis (y), picture k turned by 360° k / N
  // after the orientation and the script; HeadlessPicture::image stays empty.
  int turntable_pictures = 0;
  // Receives each picture of a sequence (frame numbers from 0) as it is drawn; an error stops the render
  // and is returned.
  std::function<Expected<void>(int frame, const Image& picture)> on_picture;
};

struct HeadlessPicture {
  Image image;  // RGBA8, rows top to bottom
  std::vector<std::string> warnings;
  std::string renderer;            // GL_RENDERER | GL_VERSION
  ViewLayout layout;               // with ui: where the panels, the status line and the 3D viewport were
  std::vector<TraceSample> trace;  // with options.trace: one sample per script line
  // With HeadlessOptions::state: STATE.json's text, for the caller to write together with the picture.
  std::string state_json;
};

// The picture, or an error whose kind is the exit code: no_display (no OpenGL, a GL error while drawing),
// bad_input (the model, the script, the panels file). Nothing is written here.
Expected<HeadlessPicture> render_headless(const std::string& model_path, const HeadlessOptions& options);

}  // namespace qv

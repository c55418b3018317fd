// panel_context.h: what the panels read and edit in one frame, and what they hand back. The panels
// never reach into the viewer: the host fills a PanelContext, runs draw_panels(), and carries out the
// PanelOutput (set the orientation, apply trackball settings, open a file, draw lines and ghosts).
// Orientations are unit object-to-world quaternions; world units are the model's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "lab/drag_record.h"
#include "lessons/world_segment.h"
#include "trackball/trackball_settings.h"
#include "ui/viewer_settings.h"

namespace qv {

struct TrackballStatus {
  bool dragging = false;
  bool spinning = false;
  bool snapping = false;
  double spin_speed_deg_s = 0.0;
  std::size_t undo_depth = 0;
  std::size_t redo_depth = 0;
  bool axis_locked = false;     // a Shift constraint or a snapped axis is in effect in this drag
  bool constrained = false;     // ... and it is Shift's constraint
  glm::vec3 axis_camera{0.0f};  // the locked axis, camera space (unit)
  // skip_back_transform: the last drag done right (Trackball::back_transformed_reference), and whether
  // the camera's axes are the world's (then the world frame shows no difference).
  std::optional<glm::quat> reference;
  bool camera_unturned = true;
};

// The loaded model as the Model panel shows it (the host copies it from its loader's summary).
struct ModelInfo {
  std::string path;       // empty: no model
  std::string container;  // "glb", "gltf", ...
  std::uint64_t vertex_count = 0;
  std::uint64_t triangle_count = 0;
  int mesh_count = 0;
  int primitive_count = 0;
  int material_count = 0;
  int texture_count = 0;
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};
  glm::vec3 center{0.0f};  // bounding-sphere centre, world units
  float radius = 1.0f;     // bounding-sphere radius, world units (> 0)
  std::vector<std::string> warnings;
  std::string status;  // the viewer's last error or notice
  bool loading = false;
  float loading_progress = 0.0f;  // [0, 1]
  // What interactive frames draw (viewer/frame_quality.h): the simplified levels' triangle counts (none:
  // the full mesh), whether they are still being built, and why there are none.
  std::vector<std::uint64_t> level_triangles;
  bool levels_pending = false;
  std::string levels_note;
  // The file's cameras the view can look through ("name (perspective)"), in the order C steps through
  // them after the framing; the one in use (-1: the framing).
  std::vector<std::string> cameras;
  std::string cameras_path;  // the model `cameras` was made for (the host rebuilds it on a change)
  std::size_t cameras_in_file = 0;
  int active_camera = -1;
};

struct PanelContext {
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // the trackball's, now
  TrackballSettings trackball;                    // a copy the Trackball panel edits
  TrackballStatus trackball_status;
  ViewerSettings* viewer = nullptr;  // edited in place (required)
  ModelInfo model;
  glm::vec3 pivot{0.0f};               // the rotation centre, world units
  float dt_s = 0.0f;                   // since the last frame (animation)
  float frame_ms = 0.0f;               // the frame-time readout
  float content_scale = 1.0f;          // HiDPI: 1 or 2 (fonts and panel widths scale)
  bool gimbal_panel_open = false;      // set by draw_panels: the rings show only then
  float viewport_aspect = 1.0f;        // set by draw_panels: the 3D viewport's width / height
  const LabDrag* last_drag = nullptr;  // the last trackball drag (the viewer's), for the lab; null: none yet
};

struct PanelOutput {
  std::optional<glm::quat> orientation;  // set the trackball's orientation
  bool orientation_step = false;         // ... as one undo step (Enter, a button) rather than live (a slider)
  bool trackball_changed = false;        // PanelContext::trackball was edited and validates
  bool undo = false, redo = false, reset = false, snap = false, upright = false;
  std::optional<std::string> open_path;  // open this model
  bool reload = false;
  std::optional<int> camera;                // look through ModelInfo::cameras[*camera], -1 the framing
  std::optional<CameraAngle> camera_angle;  // look from this angle (ViewerSettings::camera_angle)
  std::string status;                       // a notice for the status line (e.g. "copied ...")
  bool output_folder_changed = false;       // ModelPanelState::output_folder was chosen (imgui.ini keeps it)

  // Drawn this frame in the scene.
  std::vector<WorldSegment> lines;
  std::vector<GhostCopy> ghosts;
  std::vector<SceneRing> rings;    // solid lit rings (the gimbals)
  std::vector<SceneLabel> labels;  // text at points of the scene (ring names, comparison rows)
  bool hide_model = false;         // the ghosts replace the model (comparison strips)
  bool animating = false;          // a panel animates: the host must draw the next frame too
  bool gimbal_view = false;        // the camera looks from gimbal_view_tilt() (no ring edge-on)
  bool lecture_view = false;       // ... with the lecture's up (+z) up on the screen
  // The model (and its ghosts) drawn as orientation * model_frame: shown on other axes than its own, the
  // orientation unchanged (the Euler gimbals panel's lecture frame).
  glm::quat model_frame{1.0f, 0.0f, 0.0f, 0.0f};

  // Back to "no requests", keeping the vectors' storage: the host reuses one PanelOutput every frame.
  void clear() {
    orientation.reset();
    orientation_step = false;
    trackball_changed = undo = redo = reset = snap = upright = reload = hide_model = animating = gimbal_view = false;
    lecture_view = false;
    model_frame = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    output_folder_changed = false;
    open_path.reset();
    camera.reset();
    camera_angle.reset();
    status.clear();
    lines.clear();
    ghosts.clear();
    rings.clear();
    labels.clear();
  }
};

}  // namespace qv
